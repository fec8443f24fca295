"""Sphinx configuration of the granmix documentation.

Build (from the repository root): ``pip install ".[docs]"`` then
``python -m sphinx -W --keep-going -b html docs docs/_build/html``.

Sphinx + numpydoc because granmix's docstrings are numpydoc reStructuredText (``:math:``,
``.. math::``, ``:func:`` roles), which Sphinx renders natively; MyST reads the Markdown pages
(theory, errata, DSMC, ...) unchanged.  The figure gallery is drawn at build time by
``granmix.figures.draw_all`` (the code behind ``granmix figures``).
"""

from __future__ import annotations

import json
from pathlib import Path

import granmix

HERE = Path(__file__).resolve().parent
GENERATED = HERE / "_generated"

project = "granmix"
author = "granmix developers"
copyright = "granmix developers"
release = version = granmix.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "myst_parser",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "LAYOUT.md", "**/.ipynb_checkpoints"]
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence"]
myst_heading_anchors = 3
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_validation_checks = set()
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
autodoc_typehints = "none"
autosummary_generate = False
html_theme = "pydata_sphinx_theme"
html_title = f"granmix {release}"
html_theme_options = {"navigation_with_keys": False, "show_prev_next": True}
html_static_path: list[str] = []


def _gallery(app) -> None:
    """Draw GMD06's figures with granmix.figures and write the gallery page."""
    from granmix import figures

    out = GENERATED / "gallery"
    out.mkdir(parents=True, exist_ok=True)
    written = figures.draw_all(out, formats=("png",))
    names = sorted({p.stem for p in written if p.suffix == ".png"}, key=lambda s: (len(s), s))
    lines = ["# Figure gallery", "",
             "GMD06's Figs. 1-10 and the companion Fig. 4b, drawn when this documentation was built by",
             "`granmix.figures.draw_all` -- the code behind `granmix figures --out DIR` -- from",
             "`granmix.evaluate`. The CSV next to each image has the plotted numbers; the comparison",
             "with the paper's text is in [the figures page](../figures.md).", ""]
    for name in names:
        meta = json.loads((out / f"{name}.json").read_text())
        lines += [f"## {meta.get('title', name)}", "", f"![{name}](gallery/{name}.png)", ""]
        if meta.get("note"):
            lines += [str(meta["note"]), ""]
        lines += [f"Data: {{download}}`{name}.csv <gallery/{name}.csv>`.", ""]
    (GENERATED / "gallery.md").write_text("\n".join(lines))


_ABS = None


def _absolute_value_bars(app, what, name, obj, options, lines) -> None:
    """``|V|`` in a docstring means an absolute value, not an RST substitution: escape it."""
    import re

    global _ABS
    if _ABS is None:
        # |x| or |r(s) - r(0)|: a bar glued to its content on both sides (RST table bars are not)
        _ABS = re.compile(r"(?<![|\\\w])\|(?=[^\s|])([^|`]*?[^\s|\\])\|(?![|_\w])")
    out = []
    for line in lines:  # not inside inline literals or roles (`...`)
        parts = re.split(r"(`+[^`]*`+)", line)
        out.append("".join(p if k % 2 else _ABS.sub(r"\\|\1\\|", p) for k, p in enumerate(parts)))
    lines[:] = out


def setup(app):
    app.connect("builder-inited", _gallery)
    app.connect("autodoc-process-docstring", _absolute_value_bars)
    return {"parallel_read_safe": True}
