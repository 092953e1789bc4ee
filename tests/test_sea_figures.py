"""The figures of a sea state, as its summary holds them: a failure to draw is said, not raised."""
from __future__ import annotations

from moorsim.jobs.sea_figures import sea_figures_entry


def test_a_run_whose_file_is_gone_gives_a_figures_error_not_an_exception(tmp_path):
    runs = [{"condition": "intact", "seed": 1, "lines_model": "dynamic", "file": str(tmp_path / "gone.nc")}]
    entry = sea_figures_entry("case", runs, [], tmp_path, 0.0, "sea", None)
    assert entry["figures"] == []
    assert "gone.nc" in entry["figures_error"]


def test_nothing_to_draw_is_no_figure_and_no_error(tmp_path):
    assert sea_figures_entry("case", [], [], tmp_path, 0.0, "sea", None) == {"figures": []}
