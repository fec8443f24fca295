"""Print pip constraints pinning every dependency of pyproject.toml at its declared lower bound.

Usage: python .ci/lower_bounds.py [EXTRA ...] > constraints.txt
Reads [project].dependencies and the named optional-dependency groups; a requirement
"name>=X" becomes "name==X".  A requirement without a lower bound is an error: every
dependency must declare the oldest version that CI tests.
"""

import re
import sys
import tomllib
from pathlib import Path

root = Path(__file__).resolve().parent.parent
project = tomllib.loads((root / "pyproject.toml").read_text())["project"]
name = project["name"]
reqs = list(project["dependencies"])
extras = project.get("optional-dependencies", {})
todo = list(sys.argv[1:])
seen = set()
while todo:
    extra = todo.pop()
    if extra in seen:
        continue
    seen.add(extra)
    for req in extras[extra]:
        m = re.fullmatch(rf"{name}\[(.+)\]", req.replace(" ", ""))
        if m:  # self-reference such as granmix[io]
            todo += m.group(1).split(",")
        else:
            reqs.append(req)
pins = {}
for req in reqs:
    m = re.fullmatch(r"\s*([A-Za-z0-9_.\-]+)\s*>=\s*([0-9][^,;\s]*)\s*(?:,.*)?(?:;.*)?", req)
    if not m:
        sys.exit(f"{req!r}: every dependency needs a lower bound 'name>=X'")
    pins[m.group(1).lower()] = m.group(2)
for pkg, version in sorted(pins.items()):
    print(f"{pkg}=={version}")
