"""The moored/free RAO reduction table (paper kind ``rao_reduction``) on RAOs written here.

Two headings, 0 and 90 deg, of a hull symmetric about both planes: in head seas sway is not
excited (its RAO is round-off, 1e-16 free and 1e-11 moored) and its reduction has no meaning;
surge goes from 2 m/m free to 0.5 m/m moored: a reduction of 75 % worked out by hand.
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

from moorsim.report.paper.kinds.study_tables import NOT_EXCITED, RaoReductionOptions, rao_reduction


class _Results:
    path = "by hand"

    def __init__(self) -> None:
        w = np.array([0.5, 1.0, 2.0])
        free = np.zeros((3, 2, 6))
        moored = np.zeros((3, 2, 6))
        free[:, 0, 0] = [2.0, 1.0, 0.1]     # surge, head seas
        moored[:, 0, 0] = [0.5, 0.4, 0.1]
        free[:, 0, 1] = 1e-16               # sway, head seas: round-off
        moored[:, 0, 1] = 1e-11
        free[:, 1, 1] = [3.0, 1.0, 0.2]     # sway, beam seas
        moored[:, 1, 1] = [1.5, 0.9, 0.2]
        free[:, :, 2] = moored[:, :, 2] = 1.0  # heave follows the wave
        self.ds = xr.Dataset({"rao_free_bem_amplitude": (("omega_bem", "heading", "dof"), free),
                              "rao_moored_bem_amplitude": (("omega_bem", "heading", "dof"), moored)},
                             coords={"omega_bem": w, "heading": np.radians([0.0, 90.0])})

    def case_labels(self):
        return ["base"]

    def frequency_sea_states(self, label):
        return ["sea"]

    def frequency(self, sea, label):
        return self.ds


def test_reduction_by_hand_and_none_where_the_heading_does_not_excite_the_dof():
    spec = SimpleNamespace(name="rao", title="", source="hand", notes=[])
    opts = RaoReductionOptions(dofs=["surge", "sway", "heave"])
    table = rao_reduction(_Results(), spec, opts)[0]
    rows = {r[1].split()[0]: r for r in table.rows}
    assert rows["surge"][2:5] == [2.0, 0.5, pytest.approx(75.0)]
    assert rows["sway"][4] is None                              # head seas: not excited
    assert rows["sway"][7] == pytest.approx(50.0)               # beam seas: 3 -> 1.5 m/m
    assert rows["surge"][7] is None                             # beam seas: surge not excited
    assert rows["heave"][4] == pytest.approx(0.0)
    assert any("does not excite" in n and f"{NOT_EXCITED:g}" in n for n in table.notes)
