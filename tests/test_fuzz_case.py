"""Fuzzing the YAML case reader: every corrupted case file gives a clean CaseError, or loads.

The corruptions (``tests/fuzz_cases.py``) start from the example studies and the test
cases: wrong types and signs, NaN/inf, missing and unknown keys, duplicated names,
broken references, variants that set a path the case does not have, and damage to the
text itself (truncation, a lost or doubled line, a stray character, a tab, an alias bomb,
deep nesting). The property, for each: :func:`moorsim.case.load_case` returns a Case or
raises :class:`CaseError` whose every line names the file and a place (a field path or a
line number), in bounded time (a hang guard turns a hang into a failure) and with no other
exception. A handful go through ``moorsim statics`` too: exit status 0 or 1, no traceback.

The default suite runs 150 + 150 examples through ``load_case`` and 10 through the command
(about 25 s on a busy shared machine); the ``slow`` test runs 2000 more (derandomised unless ``MOORSIM_FUZZ_RANDOM=1``).
"""
from __future__ import annotations

import logging
import pytest
from fuzz_cases import (
    RANDOM,
    Hang,
    check_case_error_message,
    corrupted_data,
    corrupted_text,
    hang_guard,
)
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from moorsim.case import Case, load_case
from moorsim.cli import app
from moorsim.errors import CaseError

# generous: an honest load of these files takes well under a second
HANG_SECONDS = 120
FUZZ = settings(deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
                derandomize=True, database=None)


def _load_or_case_error(text: str, tmp_path, name: str = "fuzz.yaml") -> Case | None:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    logging.getLogger("moorsim").setLevel(logging.ERROR)  # slack-line warnings are expected here
    try:
        with hang_guard(HANG_SECONDS):
            return load_case(path)
    except CaseError as exc:
        check_case_error_message(str(exc), str(path))
        assert exc.__cause__ is None, "a chained exception would print a traceback"
        return None
    except Hang:
        pytest.fail(f"load_case did not answer in {HANG_SECONDS} s")
    finally:
        logging.getLogger("moorsim").setLevel(logging.NOTSET)


@settings(FUZZ, max_examples=150)
@given(case=corrupted_data())
def test_fuzz_corrupted_case_data(case, tmp_path_factory):
    kind, text = case
    _load_or_case_error(text, tmp_path_factory.mktemp("fuzz"))


@settings(FUZZ, max_examples=150)
@given(case=corrupted_text())
def test_fuzz_corrupted_case_text(case, tmp_path_factory):
    kind, text = case
    result = _load_or_case_error(text, tmp_path_factory.mktemp("fuzz"))
    if kind in ("alias_bomb", "deep"):
        # the added key is unknown to the schema; a bomb must be stopped before validation
        assert result is None


@pytest.mark.slow
@settings(FUZZ, max_examples=2000, derandomize=not RANDOM)
@given(case=st.one_of(corrupted_data(), corrupted_text()))
def test_fuzz_case_files_long(case, tmp_path_factory):
    kind, text = case
    _load_or_case_error(text, tmp_path_factory.mktemp("fuzz"))


@settings(FUZZ, max_examples=10)
@given(case=st.one_of(corrupted_data(), corrupted_text()))
def test_fuzz_statics_command_has_no_traceback(case, tmp_path_factory):
    """Through the command line: a one-line error (status 1) or a result (status 0), never a traceback."""
    kind, text = case
    path = tmp_path_factory.mktemp("fuzz") / "fuzz.yaml"
    path.write_text(text, encoding="utf-8")
    with hang_guard(HANG_SECONDS):
        res = CliRunner().invoke(app, ["statics", str(path)])
    assert res.exception is None or isinstance(res.exception, SystemExit), (kind, repr(res.exception))
    assert res.exit_code in (0, 1), (kind, res.output)
    assert "Traceback" not in res.output and "internal error" not in res.output, res.output
    if res.exit_code == 1:
        assert "error:" in res.output
