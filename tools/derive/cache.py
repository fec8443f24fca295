"""Two-level cache (memory + pickle files in tools/derive/_cache/) for derived expressions.

The disk key contains a hash of the source of engine.py, integrals.py and this file, so
editing the derivation code invalidates old entries automatically.  Set the environment
variable ``DERIVE_NO_DISK_CACHE=1`` to bypass the disk level (the memory level stays).
"""
from __future__ import annotations

import functools
import hashlib
import os
import pickle
import tempfile
from pathlib import Path

_HERE = Path(__file__).resolve().parent
CACHE_DIR = _HERE / "_cache"
_SOURCES = ("engine.py", "integrals.py", "cache.py")


@functools.lru_cache(maxsize=1)
def _code_hash() -> str:
    h = hashlib.sha256()
    for name in _SOURCES:
        p = _HERE / name
        if p.exists():
            h.update(p.read_bytes())
    return h.hexdigest()


def _disk_enabled() -> bool:
    return not os.environ.get("DERIVE_NO_DISK_CACHE")


def disk_cache(fn):
    """Memoize ``fn`` (hashable, repr-stable arguments) in memory and on disk."""
    memo = {}

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        key = (fn.__module__, fn.__qualname__, repr(args), repr(sorted(kwargs.items())))
        if key in memo:
            return memo[key]
        path = None
        if _disk_enabled():
            digest = hashlib.sha256((_code_hash() + repr(key)).encode()).hexdigest()[:32]
            path = CACHE_DIR / f"{fn.__name__}-{digest}.pkl"
            if path.exists():
                try:
                    with open(path, "rb") as fh:
                        val = pickle.load(fh)
                    memo[key] = val
                    return val
                except Exception:  # corrupt/unreadable entry: recompute
                    pass
        val = fn(*args, **kwargs)
        memo[key] = val
        if path is not None:
            try:
                CACHE_DIR.mkdir(exist_ok=True)
                fd, tmp = tempfile.mkstemp(dir=CACHE_DIR, suffix=".tmp")
                with os.fdopen(fd, "wb") as fh:
                    pickle.dump(val, fh)
                os.replace(tmp, path)
            except Exception:
                pass
        return val

    wrapper.cache_clear = memo.clear  # type: ignore[attr-defined]
    return wrapper
