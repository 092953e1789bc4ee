"""Where numba keeps moorsim's compiled kernels: one folder per version of moorsim's source.

numba's on-disk cache (``@njit(cache=True)``) checks each function against the modification
time and size of *its own* source file only. A kernel that calls kernels of other modules has
their machine code compiled into its own cache entry: change only the callee's module (an
upgrade, a ``git pull`` into an editable install) and the caller's entry still loads, running
the old callee without a word. (Found on 2026-12-25: a change to ``lines/galpha_newton.py``
had no effect on the coupled time loop until the caches were deleted.) So the cache folder is
keyed by a hash of the whole package's source: any change to any module starts a fresh cache.

The folder is ``<base>/moorsim-numba-<hash>``, ``<base>`` being ``NUMBA_CACHE_DIR`` if the user
set it, else ``$XDG_CACHE_HOME/moorsim`` (``~/.cache/moorsim``). It is set as numba's
``NUMBA_CACHE_DIR`` for this process and the processes it starts (Dask workers share it), so
numba functions of the user's own that are cached after ``import moorsim`` go there too. Each
import marks its folder as used (its modification time); the folders of other sources unused
for :data:`STALE_AFTER_S` are deleted then (up to 60 MB each, one per upgrade or edit of
an editable install; one still in use elsewhere would only be compiled again). Where no
folder can be made, numba's default (``__pycache__`` beside the sources) is left alone.
"""
from __future__ import annotations

import hashlib
import os
import shutil
import sys
import time
from pathlib import Path

PREFIX = "moorsim-numba-"
#: a cache folder of another version of the source unused for this long is deleted (s): 30 days
STALE_AFTER_S = 30 * 86400.0


def source_digest(root: Path) -> str:
    """A hash (16 hex digits) of every ``.py`` file under ``root``: relative paths and contents."""
    h = hashlib.blake2b(digest_size=8)
    for f in sorted(root.rglob("*.py")):
        h.update(f.relative_to(root).as_posix().encode())
        h.update(b"\0")
        h.update(f.read_bytes())
        h.update(b"\0")
    return h.hexdigest()


def cache_folder(root: Path, environ: dict | None = None) -> Path:
    """The cache folder for the package at ``root`` (see the module notes); ``environ``:
    the environment to read (``os.environ``)."""
    env = os.environ if environ is None else environ
    user = env.get("NUMBA_CACHE_DIR")
    if user and Path(user).name.startswith(PREFIX):  # set by moorsim in a parent process
        user = str(Path(user).parent)
    if user:
        base = Path(user)
    else:
        base = Path(env.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "moorsim"
    return base / f"{PREFIX}{source_digest(root)}"


def configure() -> Path | None:
    """Point numba's cache at :func:`cache_folder` of this package; returns it (None if it
    could not be made, numba's default then stays)."""
    try:
        folder = cache_folder(Path(__file__).resolve().parent)
        folder.mkdir(parents=True, exist_ok=True)
        if not os.access(folder, os.W_OK):
            return None
    except OSError:
        return None
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    if "numba" in sys.modules:  # numba read its configuration at import: tell it directly
        sys.modules["numba"].config.CACHE_DIR = str(folder)
    try:
        os.utime(folder)  # in use: see prune
        prune(folder.parent, folder)
    except OSError:  # a read-only or shared base: leave it as it is
        pass
    return folder


def prune(base: Path, keep: Path, now: float | None = None) -> list[Path]:
    """Delete the ``moorsim-numba-*`` folders under ``base`` other than ``keep`` whose
    modification time is more than :data:`STALE_AFTER_S` before ``now`` (s since the epoch;
    default: now); returns them. Nothing else under ``base`` is touched."""
    now = time.time() if now is None else now
    gone = []
    for d in base.glob(f"{PREFIX}*"):
        try:
            if d == keep or not d.is_dir() or now - d.stat().st_mtime <= STALE_AFTER_S:
                continue
        except OSError:
            continue
        shutil.rmtree(d, ignore_errors=True)
        gone.append(d)
    return gone
