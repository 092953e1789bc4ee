"""Test-session settings shared by every test file."""
from __future__ import annotations

import os

import pytest
from hypothesis import settings

# MoorPy 1.3 calls breakpoint() before some of its errors: never stop a test run there.
os.environ.setdefault("PYTHONBREAKPOINT", "0")

# Property tests draw the same examples on every run, so that CI passes or fails on the code, not
# on the draw (a random draw found a short_repr bug in one CI run and not in the next);
# MOORSIM_FUZZ_RANDOM=1 draws new ones, to explore: a find then becomes an @example or a test.
settings.register_profile("moorsim", derandomize=True, database=None)
settings.register_profile("moorsim-random", derandomize=False)
settings.load_profile("moorsim-random" if os.environ.get("MOORSIM_FUZZ_RANDOM") == "1" else "moorsim")


@pytest.fixture(autouse=True, scope="session")
def _hydro_cache_in_a_temporary_folder(tmp_path_factory):
    """BEM results are cached for the session in a temporary folder, not in the user's home."""
    old = os.environ.get("MOORSIM_CACHE_DIR")
    os.environ["MOORSIM_CACHE_DIR"] = str(tmp_path_factory.mktemp("hydro_cache"))
    yield
    if old is None:
        os.environ.pop("MOORSIM_CACHE_DIR", None)
    else:
        os.environ["MOORSIM_CACHE_DIR"] = old
