"""Fuzzing the MoorDyn v2 reader: every damaged file gives a clean CaseError, or loads.

MoorDyn files are case input too. Seeds: the hand-written OC4 file in ``tests/data`` and
the MoorDyn files moorsim writes for the example studies and test cases. A column gets a
hostile token (NaN, inf, 1e400, a word, a 5000-digit number, a rod or body reference), a
token is lost or added, a row is lost or doubled, a section header is lost or doubled,
the file is truncated, or an OPTIONS row is added. The property is that of
``test_fuzz_case.py``: a Case, or a CaseError whose lines name the file and a place, in
bounded time, with nothing else escaping.
"""
from __future__ import annotations

import logging

import pytest
from fuzz_cases import RANDOM, Hang, check_case_error_message, corrupted_moordyn, hang_guard
from hypothesis import HealthCheck, given, settings

from moorsim.case import load_case
from moorsim.errors import CaseError

HANG_SECONDS = 60
FUZZ = settings(deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
                derandomize=True, database=None)


def _check(text: str, tmp_path) -> None:
    path = tmp_path / "fuzz.dat"
    path.write_text(text, encoding="utf-8")
    logging.getLogger("moorsim").setLevel(logging.ERROR)
    try:
        with hang_guard(HANG_SECONDS):
            load_case(path)
    except CaseError as exc:
        check_case_error_message(str(exc), str(path))
        assert exc.__cause__ is None
    except Hang:
        pytest.fail(f"load_case did not answer in {HANG_SECONDS} s")
    finally:
        logging.getLogger("moorsim").setLevel(logging.NOTSET)


@settings(FUZZ, max_examples=300)
@given(case=corrupted_moordyn())
def test_fuzz_moordyn_files(case, tmp_path_factory):
    kind, text = case
    _check(text, tmp_path_factory.mktemp("md"))


@pytest.mark.slow
@settings(FUZZ, max_examples=3000, derandomize=not RANDOM)
@given(case=corrupted_moordyn())
def test_fuzz_moordyn_files_long(case, tmp_path_factory):
    kind, text = case
    _check(text, tmp_path_factory.mktemp("md"))
