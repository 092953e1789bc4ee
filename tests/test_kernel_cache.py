"""numba's kernel cache is keyed by moorsim's whole source (:mod:`moorsim.kernel_cache`).

numba checks a cached function against its own file only, so a caller's cache entry kept a
changed callee's old code (reproduced below with two throwaway modules: the reference is
numba's own behaviour, run here). The folder moorsim uses changes with any source file.
"""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

from moorsim.kernel_cache import PREFIX, cache_folder, source_digest

CALLEE = "from numba import njit\n\n@njit(cache=True)\ndef g(x):\n    return x + {k}\n"
CALLER = "from numba import njit\nfrom callee import g\n\n@njit(cache=True)\ndef f(x):\n    return g(x)\n"


def _run(pkg: Path, cache: Path) -> int:
    code = "import caller; print(caller.f(1))"
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache), "PYTHONPATH": str(pkg)}
    return int(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                              check=True).stdout)


def test_numba_cache_keeps_a_changed_callee_and_the_digest_moves(tmp_path):
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "callee.py").write_text(CALLEE.format(k=1))
    (pkg / "caller.py").write_text(CALLER)
    before = source_digest(pkg)
    assert _run(pkg, tmp_path / "one") == 2
    (pkg / "callee.py").write_text(CALLEE.format(k=100))
    after = source_digest(pkg)
    # numba alone: the caller's entry is still valid and runs the old callee
    assert _run(pkg, tmp_path / "one") == 2
    # a folder keyed by the source digest starts afresh
    assert before != after
    assert _run(pkg, tmp_path / after) == 101


def test_folder_follows_the_environment(tmp_path):
    root = Path(__file__).resolve().parents[1] / "src" / "moorsim"
    d = source_digest(root)
    assert cache_folder(root, {"XDG_CACHE_HOME": str(tmp_path)}) == tmp_path / "moorsim" / f"{PREFIX}{d}"
    user = tmp_path / "mine"
    assert cache_folder(root, {"NUMBA_CACHE_DIR": str(user)}) == user / f"{PREFIX}{d}"
    # a child process inherits the folder moorsim set: the same folder, not one inside it
    assert cache_folder(root, {"NUMBA_CACHE_DIR": str(user / f"{PREFIX}{d}")}) == user / f"{PREFIX}{d}"


def test_import_sets_numbas_folder(tmp_path):
    code = textwrap.dedent("""
        import numba, moorsim, os
        print(numba.config.CACHE_DIR == os.environ["NUMBA_CACHE_DIR"], os.path.basename(numba.config.CACHE_DIR))
    """)
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path)}
    env.pop("NUMBA_CACHE_DIR", None)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    same, name = out.split()
    assert same == "True" and name.startswith(PREFIX)
    assert (tmp_path / "moorsim" / name).is_dir()


def test_folders_of_other_sources_unused_for_a_month_are_deleted(tmp_path):
    from moorsim.kernel_cache import STALE_AFTER_S, prune

    now = 2.0e9
    keep, fresh, stale, other = (tmp_path / f"{PREFIX}{k}" for k in ("keep", "fresh", "stale", "x"))
    for d in (keep, fresh, stale):
        d.mkdir()
        (d / "f.nbi").write_bytes(b"x")
    other = tmp_path / "hydro"  # not a kernel folder: never touched
    other.mkdir()
    for d, age in ((keep, 2 * STALE_AFTER_S), (fresh, STALE_AFTER_S - 60.0), (stale, STALE_AFTER_S + 60.0),
                   (other, 10 * STALE_AFTER_S)):
        os.utime(d, (now - age, now - age))
    gone = prune(tmp_path, keep, now=now)
    assert gone == [stale]
    assert keep.is_dir() and fresh.is_dir() and other.is_dir() and not stale.exists()


def test_import_marks_its_folder_used_and_prunes_stale_ones(tmp_path):
    stale = tmp_path / "moorsim" / f"{PREFIX}0000000000000000"
    stale.mkdir(parents=True)
    os.utime(stale, (1.0e9, 1.0e9))  # 2001
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path)}
    env.pop("NUMBA_CACHE_DIR", None)
    out = subprocess.run([sys.executable, "-c", "import moorsim, os; print(os.environ['NUMBA_CACHE_DIR'])"],
                         env=env, capture_output=True, text=True, check=True).stdout.strip()
    assert not stale.exists()
    import time

    assert time.time() - Path(out).stat().st_mtime < 600.0
