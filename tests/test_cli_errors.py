"""Every CLI error, on every subcommand: one line on stderr, exit code 2, no traceback.

The cases cover usage errors raised by the CLI framework (unknown options and
subcommands, missing or malformed values) and input errors found by granmix (values out
of range), for every subcommand, through :func:`granmix.cli.main` (the console script's
entry point).  The last tests run the console script in a subprocess with and without a
separate ``click`` package importable (typer >= 0.20 vendors click as ``typer._click``
and raises its exceptions even when ``click`` is installed).
"""

import importlib.util
import subprocess
import sys

import pytest

import granmix
from granmix.cli import main

STATE = ["--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.9"]
# DSMC arguments that keep an accidentally valid run tiny
SMALL = ["--mass-ratio", "2", "--size-ratio", "1", "--x1", "0.5", "--alpha", "0.9",
         "--particles", "400", "--runs", "1", "--transient", "1", "--duration", "2", "--workers", "1"]

CASES = [
    # root
    (["--bogus"], "--bogus"),
    (["nosuch"], "nosuch"),
    # coefficients
    (["coefficients", "--bogus"] + STATE, "--bogus"),
    (["coefficients"] + STATE[2:], "--mass-ratio"),
    (["coefficients"] + STATE[:-1], "--alpha"),
    (["coefficients"] + STATE[:-1] + ["abc"], "alpha"),
    (["coefficients"] + STATE[:-1] + ["nan"], "alpha"),
    (["coefficients"] + STATE[:-1] + ["1.5"], "alpha"),
    (["coefficients"] + STATE + ["--dimension", "x"], "--dimension"),
    (["coefficients"] + STATE + ["--dimension", "4"], "dimension"),
    (["coefficients"] + STATE + ["extra"], "extra"),
    # eval
    (["eval"], "infile"),
    (["eval", "in.csv"], "--output"),
    (["eval", "in.csv", "-o"], "-o"),
    (["eval", "in.csv", "-o", "out.csv", "--bogus"], "--bogus"),
    (["eval", "in.csv", "-o", "out.csv", "--dimension", "5"], "dimension"),
    (["eval", "missing.csv", "-o", "out.csv"], "missing.csv"),
    # modes / onsager
    (["modes", "--bogus"] + STATE, "--bogus"),
    (["modes"] + STATE[:-1] + ["1.5"], "alpha"),
    (["modes"] + STATE + ["--nk", "abc"], "--nk"),
    (["modes"] + STATE + ["--kmax", "-1"], "kmax"),
    (["onsager", "--bogus"] + STATE, "--bogus"),
    (["onsager"] + STATE[:4], "--x1"),
    (["onsager"] + STATE[:-1] + ["0"], "alpha"),
    # figures
    (["figures"], "--out"),
    (["figures", "--out"], "--out"),
    (["figures", "--out", "figs", "--format", "bogus"], "--format"),
    (["figures", "--bogus"], "--bogus"),
    # dsmc group and dsmc hcs
    (["dsmc", "nosuch"], "nosuch"),
    (["dsmc", "--bogus"], "--bogus"),
    (["dsmc", "hcs", "--bogus"] + SMALL, "--bogus"),
    (["dsmc", "hcs"] + SMALL + ["--alpha", "1.5"], "alpha"),
    (["dsmc", "hcs"] + SMALL + ["--alpha", "abc"], "--alpha"),
    (["dsmc", "hcs"] + SMALL + ["--x1", "1.2"], "x1"),
    (["dsmc", "hcs"] + SMALL + ["--mass-ratio", "-4"], "mass_ratio"),
    (["dsmc", "hcs"] + SMALL + ["--dimension", "4"], "dimension"),
    (["dsmc", "hcs", "--particles", "400"], "--mass-ratio"),
    (["dsmc", "hcs"] + SMALL + ["--particles", "1"], "particles"),
    (["dsmc", "hcs"] + SMALL + ["--runs", "0"], "runs"),
    (["dsmc", "hcs"] + SMALL + ["--seed", "-1"], "seed"),
    (["dsmc", "hcs"] + SMALL + ["--duration", "0"], "duration"),
    # validate
    (["validate", "--bogus"], "--bogus"),
    (["validate", "--alphas", "1.5"], "alpha"),
    (["validate", "--alphas", "abc"], "alphas"),
    (["validate", "--alphas", ""], "alphas"),
    (["validate", "--mass-ratios", "-1"], "mass_ratios"),
    (["validate", "--particles", "10"], "particles"),
    (["validate", "--x1", "0"], "x1"),
]


@pytest.mark.parametrize("args, names", CASES, ids=[" ".join(a) for a, _ in CASES])
def test_every_error_is_one_line_exit_2(args, names, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code = main(args)
    out, err = capsys.readouterr()
    assert code == 2, (code, out, err)
    assert out == ""
    assert err.endswith("\n") and err.count("\n") == 1, err
    assert names.lower() in err.lower(), err  # click capitalizes argument names in some versions
    assert "Traceback" not in err
    assert list(tmp_path.iterdir()) == []  # nothing written, no validation/ directory


def test_version(capsys):
    assert main(["--version"]) == 0
    out, err = capsys.readouterr()
    assert out == f"granmix {granmix.__version__}\n" and err == ""


def test_help_and_no_arguments_exit_0(capsys):
    assert main(["--help"]) == 0
    assert "Usage" in capsys.readouterr().out
    assert main([]) == 0
    assert "coefficients" in capsys.readouterr().out


# ---- the console script in a subprocess, with and without a separate click ---------------

HIDE_CLICK = "import sys; sys.modules['click'] = None; "  # import click -> ImportError, as if absent
RUN = "from granmix.cli import main; sys.exit(main(sys.argv[1:]))"


def _script(hide_click: bool) -> list:
    return [sys.executable, "-c", ("import sys; " + (HIDE_CLICK if hide_click else "")) + RUN]


def _typer_vendors_click() -> bool:
    import typer

    return not typer.BadParameter.__module__.startswith("click")


@pytest.mark.parametrize("hide_click", [False, True], ids=["click-installed", "click-absent"])
@pytest.mark.parametrize("args", [["--bogus"], ["nosuch"], ["coefficients", "--bogus"],
                                  ["dsmc", "hcs", "--mass-ratio", "2", "--size-ratio", "1", "--x1", "0.5",
                                   "--alpha", "1.5"], ["eval", "x.csv"]])
def test_console_script_with_and_without_click(hide_click, args, tmp_path):
    if hide_click and not _typer_vendors_click():
        pytest.skip("this typer depends on click: it cannot run without it")
    if not hide_click:
        # the test extra installs click (as dask and many tools do); without it this case
        # would silently test nothing
        assert importlib.util.find_spec("click") is not None, "install the test extra: click is missing"
    p = subprocess.run(_script(hide_click) + args, capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 2, p.stderr
    assert p.stdout == ""
    assert p.stderr.count("\n") == 1 and "Traceback" not in p.stderr, p.stderr


@pytest.mark.parametrize("hide_click", [False, True], ids=["click-installed", "click-absent"])
def test_console_script_success_with_and_without_click(hide_click, tmp_path):
    if hide_click and not _typer_vendors_click():
        pytest.skip("this typer depends on click: it cannot run without it")
    p = subprocess.run(_script(hide_click) + ["--version"], capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 0 and p.stdout == f"granmix {granmix.__version__}\n" and p.stderr == ""
