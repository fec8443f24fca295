"""The commands in README.md and docs run as written from the repository root.

Every fenced code block of the Markdown documentation is read.  The checks: no absolute
path of a development machine and no internal wording anywhere in the docs; every script
or test path a command names exists; every ``granmix`` subcommand and option a command
uses exists (checked against the CLI's own ``--help``); the cheap single-state commands
are run and must exit 0; the README's Python example runs.
"""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from granmix.cli import main

ROOT = Path(__file__).resolve().parents[1]
MARKDOWN = sorted(
    [p for p in [ROOT / "README.md", ROOT / "CHANGELOG.md"] if p.exists()]
    + [p for p in (ROOT / "docs").rglob("*.md") if not {"_build", "_generated"} & set(p.parts)]
    + list((ROOT / "tools").rglob("*.md"))
    + list((ROOT / "benchmarks").rglob("*.md"))
)
MACHINE_PATH = re.compile(r"(?<![\w.~-])(/work|/home|/root|/tmp|/Users|/mnt|/opt|/var/folders)/|[A-Za-z]:\\\\")
INTERNAL = re.compile(r"\b(the lead|lead's|mounted by)\b|shared/(seed|notes)", re.IGNORECASE)
FENCE = re.compile(r"^```(\S*)")


def blocks(path: Path):
    """(language, text, first line number) of every fenced block."""
    out, lang, buf, start = [], None, [], 0
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        m = FENCE.match(line.strip())
        if m and lang is None:
            lang, buf, start = m.group(1) or "text", [], n + 1
        elif line.strip() == "```" and lang is not None:  # a closing fence
            out.append((lang, "\n".join(buf), start))
            lang = None
        elif lang is not None:
            buf.append(line)
    return out


def shell_commands(path: Path):
    """(command, line) of every shell command (bash/sh/console/untyped blocks)."""
    cmds = []
    for lang, text, start in blocks(path):
        if lang not in ("bash", "sh", "shell", "console", "text"):
            continue
        joined = text.replace("\\\n", " ")
        for k, line in enumerate(joined.splitlines()):
            line = re.sub(r"(^|\s)#.*$", "", line).strip()
            line = line.removeprefix("$ ").strip()
            first = line.split(" ", 1)[0] if line else ""
            # untyped blocks also hold program output: only lines that start with a command
            if line and (lang != "text" or Path(first).name in COMMAND_WORDS or "=" in first):
                cmds.append((line, start + k))
    return cmds


PROJECT_PYTHONS = {"python", "python3", ".venv/bin/python", ".venv/bin/python3"}
COMMAND_WORDS = {"granmix", "python", "python3", "pip", "bash", "cd", "pytest", "mkdocs", "git"}


def without_optional(command: str) -> str:
    """Drop usage-style optional groups ``[--json]`` and alternatives, keep the rest."""
    return re.sub(r"\s\[[^\]]*\]", "", command)


ALL_COMMANDS = [(p, c, n) for p in MARKDOWN for c, n in shell_commands(p)]


def _id(item):
    p, c, n = item
    return f"{p.relative_to(ROOT)}:{n}"


def test_docs_were_found():
    names = {p.relative_to(ROOT).as_posix() for p in MARKDOWN}
    assert {"README.md", "docs/theory.md", "docs/dsmc.md", "tools/derive/README.md"} <= names
    assert sum("granmix" in c for _, c, _ in ALL_COMMANDS) >= 10


@pytest.mark.parametrize("path", MARKDOWN, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_no_machine_paths_or_internal_wording(path):
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        assert not MACHINE_PATH.search(line), f"{path.name}:{n}: absolute machine path: {line.strip()}"
        assert not INTERNAL.search(line), f"{path.name}:{n}: internal wording: {line.strip()}"


def _paths_named(tokens):
    """Relative files or directories a command needs to exist (scripts, test paths)."""
    need = []
    for tok in tokens:
        tok = tok.split("::")[0]
        if tok.endswith(".py") and not tok.startswith("-"):
            need.append(tok)
        elif tok.startswith("tests/") or tok.startswith("tools/") or tok.startswith("benchmarks/"):
            need.append(tok)
    return need


@pytest.mark.parametrize("item", ALL_COMMANDS, ids=[_id(i) for i in ALL_COMMANDS])
def test_command_references_exist(item):
    path, command, n = item
    for part in re.split(r"\s*(?:&&|\|\||;|\|)\s*", without_optional(command)):
        try:
            tokens = shlex.split(part)
        except ValueError:
            pytest.fail(f"{path.name}:{n}: not a valid shell command: {part}")
        while tokens and re.fullmatch(r"\w+=\S*", tokens[0]):  # VAR=value prefixes
            tokens = tokens[1:]
        for p in _paths_named(tokens):
            assert (ROOT / p).exists(), f"{path.name}:{n}: {p} does not exist (command: {command})"
        if not tokens:
            continue
        if Path(tokens[0]).name == "granmix":
            _check_granmix_usage(tokens[1:], f"{path.name}:{n}")
        elif Path(tokens[0]).name.startswith("python") and tokens[1:3] == ["-m", "granmix.cli"]:
            _check_granmix_usage(tokens[3:], f"{path.name}:{n}")
        elif tokens[0] in PROJECT_PYTHONS and len(tokens) > 1 and tokens[1].endswith(".py"):
            # (a script run by another interpreter, e.g. a separate venv with a test-only
            # package, cannot be imported here: only its path is checked)
            _check_script_options(tokens[1], [t for t in tokens[2:] if t.startswith("--")], f"{path.name}:{n}")


_HELP: dict = {}


def _help(args) -> str:
    key = tuple(args)
    if key not in _HELP:
        import contextlib
        import io

        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            code = main(list(args) + ["--help"])
        assert code == 0, f"granmix {' '.join(args)} --help failed"
        _HELP[key] = buf.getvalue()
    return _HELP[key]


def _check_granmix_usage(args, where):
    groups = {"dsmc"}
    sub = []
    for a in args:
        if a.startswith("-"):
            break
        sub.append(a)
        if a not in groups:
            break
    text = _help(sub)
    flags = [a.split("=")[0] for a in args if a.startswith("--")]
    for flag in flags:
        assert re.search(rf"(?<![\w-]){re.escape(flag)}(?![\w-])", text), \
            f"{where}: granmix {' '.join(sub)} has no option {flag}"


def _check_script_options(script, flags, where):
    """The options a documented ``python script.py --opt`` uses are in the script's --help."""
    if not flags:
        return
    import subprocess
    import sys

    p = subprocess.run([sys.executable, script, "--help"], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, f"{where}: {script} --help failed: {p.stderr[-500:]}"
    for flag in flags:
        flag = flag.split("=")[0]
        assert re.search(rf"(?<![\w-]){re.escape(flag)}(?![\w-])", p.stdout), f"{where}: {script} has no option {flag}"


CHEAP = ("coefficients", "modes", "onsager", "--version")


def _cheap(item):
    _, command, _ = item
    tokens = shlex.split(without_optional(command))
    return len(tokens) > 1 and Path(tokens[0]).name == "granmix" and tokens[1] in CHEAP


@pytest.mark.parametrize("item", [i for i in ALL_COMMANDS if _cheap(i)],
                         ids=[_id(i) for i in ALL_COMMANDS if _cheap(i)])
def test_cheap_commands_run(item, capsys, tmp_path, monkeypatch):
    path, command, n = item
    monkeypatch.chdir(tmp_path)  # anything they write goes to a scratch directory
    tokens = shlex.split(without_optional(command))
    assert main(tokens[1:]) == 0, f"{path.name}:{n}: {command}"
    assert capsys.readouterr().out


def test_readme_python_example_runs(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    code = [text for lang, text, _ in blocks(ROOT / "README.md") if lang == "python"]
    assert code, "README.md has no Python example"
    for text in code:
        exec(compile(text, "README.md", "exec"), {"__name__": "readme_example"})


def test_readme_keeps_the_two_fresh_machine_commands():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    for marker in ("<!-- main-command -->", "<!-- test-command -->"):
        after = text.split(marker, 1)[1].lstrip().splitlines()
        assert after[0].startswith("```") and after[1].startswith("python3 -m venv .venv && "), marker
