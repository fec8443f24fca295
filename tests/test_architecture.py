"""The package's data flow runs one way: no module imports a higher layer (also not lazily
inside a function), and there are no import cycles (docs/architecture.md)."""

import ast
from pathlib import Path

import granmix

ROOT = Path(granmix.__file__).parent

# layer of each module (prefix match, longest first); a module may import only modules of its
# own or a lower layer, and modules of one layer must not import each other in a cycle
LAYERS = {
    "granmix._jit": 0, "granmix._dual": 0, "granmix.status": 0, "granmix.inputs": 0,
    "granmix.models": 1,
    "granmix.theory": 2,
    "granmix.analyses": 3,
    "granmix.kernel": 4,
    "granmix.api": 5,
    "granmix.figures": 6,
    "granmix.io": 6,
    "granmix.cli": 7,
    "granmix.dsmc.cli": 7,
    "granmix.dsmc": 1,
    "granmix": 8,  # the package __init__ re-exports the public API
}


def _layer(name):
    for prefix in sorted(LAYERS, key=len, reverse=True):
        if name == prefix or name.startswith(prefix + "."):
            return LAYERS[prefix]
    raise KeyError(name)


def _modules():
    for path in ROOT.rglob("*.py"):
        rel = path.relative_to(ROOT.parent).with_suffix("")
        parts = list(rel.parts)
        is_pkg = parts[-1] == "__init__"
        if is_pkg:
            parts = parts[:-1]
        yield ".".join(parts), path, is_pkg


def _imports(name, path, is_pkg):
    """granmix modules imported by ``name`` (anywhere in the file)."""
    package = name if is_pkg else name.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == "granmix"}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if mod.split(".")[0] != "granmix":
                continue
            for a in node.names:  # `from pkg import submodule` imports the submodule
                sub = f"{mod}.{a.name}"
                out.add(sub if (ROOT.parent / Path(*sub.split("."))).with_suffix(".py").exists()
                        or (ROOT.parent / Path(*sub.split(".")) / "__init__.py").exists() else mod)
    out.discard(name)
    return out


GRAPH = {name: _imports(name, path, is_pkg) for name, path, is_pkg in _modules()}


def test_no_module_imports_a_higher_layer():
    bad = [(m, i) for m, deps in GRAPH.items() for i in deps
           if i != "granmix" and _layer(i) > _layer(m)]
    assert not bad, bad


def test_the_top_level_package_is_imported_only_by_presentation_and_tools():
    users = sorted(m for m, deps in GRAPH.items() if "granmix" in deps)
    assert all(_layer(m) >= 6 or m.endswith("__main__") for m in users), users


def test_no_import_cycles():
    state = {}

    def visit(m, stack):
        state[m] = 1
        for n in GRAPH.get(m, ()):
            if n not in GRAPH:
                continue
            if state.get(n) == 1:
                raise AssertionError(" -> ".join(stack + [m, n]))
            if n not in state:
                visit(n, stack + [m])
        state[m] = 2

    for m in GRAPH:
        if m not in state:
            visit(m, [])


def test_the_check_sees_known_edges():
    """The graph is not vacuous: a few edges that must be there are found."""
    assert "granmix.theory.kernel" in GRAPH["granmix.kernel"]
    assert "granmix.inputs" in GRAPH["granmix.theory.transport"]
    assert "granmix.analyses.onsager" in GRAPH["granmix.api"]  # lazy import inside a function
    assert "granmix.cli.state" in GRAPH["granmix.cli.analyses"]
