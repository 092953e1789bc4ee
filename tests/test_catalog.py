"""Tests of moorsim.catalog against independent references.

References used (none of the expected values below was produced by moorsim):
- REFERENCES.md / DNV-OS-E302 check value: 50 mm R3 chain MBL = 2230 kN.
- MISSION.md case D (floating wind): 122 mm R3 chain MBL 11 365 kN, R3S 12 690 kN,
  296.2 kg/m, EA 1.27e9 N; case C (floating PV): 9.5 mm 6x19 IWRC, MBL 58.35 kN,
  0.39 kg/m (vendor data).
- MoorPy 1.3.0's own catalogue, run here through moorpy.helpers.getLineProps.
- Hand computations (submerged weight, DNV E-modulus, force equivalence of the
  drag-coefficient conversion).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from moorsim.catalog import (
    CHAIN_GRADES,
    FIBRE_MATERIALS,
    MATERIALS,
    LineProperties,
    added_mass_on_diameter,
    axial_drag_on_diameter,
    diameter_range,
    ea_models,
    line_properties,
    normal_drag_on_diameter,
)
from moorsim.errors import CaseError

RHO = 1025.0
G = 9.80665


# --------------------------------------------------------------------------- published values


def test_dnv_mbl_check_value_50mm_r3() -> None:
    # REFERENCES.md check of the DNV-OS-E302 form: 50 mm R3 = 2230 kN.
    p = line_properties("chain_studless", 0.050, "R3")
    assert p.mbl == pytest.approx(2230e3, rel=1e-9)


def test_floating_wind_case_d_chain() -> None:
    # MISSION.md case D: values published to 4-5 significant figures (EA to 3).
    r3 = line_properties("chain_studless", 0.122, "R3")
    r3s = line_properties("chain_studless", 0.122, "R3S")
    assert r3.mbl == pytest.approx(11_365e3, rel=1e-4)
    assert r3s.mbl == pytest.approx(12_690e3, rel=1e-4)
    assert r3.mass_per_length == pytest.approx(296.2, rel=2e-4)
    assert r3s.mass_per_length == pytest.approx(296.2, rel=2e-4)
    assert r3.ea == pytest.approx(1.27e9, rel=1e-3)


def test_floating_pv_case_c_wire_against_vendor_data() -> None:
    # MISSION.md case C: 6x19 IWRC, 9.5 mm, MBL 58.35 kN (a supplier's catalogue,
    # independent of OrcaFlex); measured agreement 2.0 %. Its 0.39 kg/m is that
    # product's mass, 7.7 % above the standard's class value (next test): a product
    # figure, not a bound on a generic formula, so it is not asserted. (Case C's EA
    # 13 467.62 kN is E = 190 GPa on the full pi d^2/4, not a rope stiffness.)
    p = line_properties("wire_six_strand_iwrc", 0.0095)
    assert p.mbl == pytest.approx(58.35e3, rel=0.03)


# EN 12385-4 (stranded ropes for general lifting) calculation factors, IWRC, as
# tabulated by a rope maker (Vornbaeumen Stahlseile, "Technical notes: calculation
# variables"): length mass m = W d^2 kg/100 m, minimum breaking force F_min = K R_r d^2 /
# 1000 kN (d in mm, rope grade R_r in N/mm^2). Class 6x19: W 0.400, K 0.356; class 6x36:
# W 0.409, K 0.356.
_EN12385_IWRC_W = (0.400, 0.409)
_EN12385_IWRC_K = 0.356


def test_six_strand_iwrc_against_en_12385_4_factors() -> None:
    # Out of sample for the OrcaFlex wizard's generic six-strand IWRC coefficients
    # (3.9897e3 d^2 kg/m, 633 358 d^2 kN). Mass: the 6x19 class factor, 0.26 % above the
    # wizard, asserted at 0.5 % (a tenth of the 2.2 % between the 6x19 and 6x36 classes,
    # so a wrong class or a unit slip fails). Strength: within the common rope grades
    # 1770 to 1960 N/mm^2 with the standard's K.
    for d_mm in (10.0, 40.0, 80.0):
        p = line_properties("wire_six_strand_iwrc", d_mm / 1e3)
        w = p.mass_per_length / d_mm**2 * 100.0
        assert w == pytest.approx(_EN12385_IWRC_W[0], rel=5e-3)
        k_rr = p.mbl / d_mm**2  # N per mm^2 of d^2 = K * R_r
        assert _EN12385_IWRC_K * 1770.0 <= k_rr <= _EN12385_IWRC_K * 1960.0, k_rr


# ASTM A586 (1998) Table 1, "Properties of zinc-coated steel structural strand"
# (helical strand, Grade 1, Class A coating throughout): nominal diameter (in),
# minimum breaking strength (short tons), gross metallic area (in^2), weight (lb/ft).
_ASTM_A586_TABLE_1 = (
    (1 / 2, 15.0, 0.150, 0.52),
    (9 / 16, 19.0, 0.190, 0.66),
    (5 / 8, 24.0, 0.234, 0.82),
    (11 / 16, 29.0, 0.284, 0.99),
    (3 / 4, 34.0, 0.338, 1.18),
    (13 / 16, 40.0, 0.396, 1.39),
    (7 / 8, 46.0, 0.459, 1.61),
)
_INCH, _SHORT_TON_FORCE, _LB_PER_FT = 0.0254, 2000.0 * 4.4482216152605, 0.45359237 / 0.3048


@pytest.mark.parametrize("row", _ASTM_A586_TABLE_1)
def test_spiral_strand_against_astm_a586_table(row: tuple[float, float, float, float]) -> None:
    d_in, mbs_tons, area_in2, weight_lbft = row
    p = line_properties("wire_spiral_strand", d_in * _INCH)
    # The catalogue's d^2 laws are fits to these rows: measured scatter 1.5 % on
    # MBL and 0.9 % on mass, asserted at 2 % and 1.5 %.
    assert p.mbl == pytest.approx(mbs_tons * _SHORT_TON_FORCE, rel=0.02)
    assert p.mass_per_length == pytest.approx(weight_lbft * _LB_PER_FT, rel=0.015)
    # Displaced volume: the steel of the wires, the voids flooded. The table's
    # weight includes zinc and the lay of the helical wires (2-3 % over the
    # metallic area at 7850 kg/m^3), which the volume-equivalent diameter counts
    # as steel.
    area = area_in2 * _INCH**2
    assert math.pi * p.diameter**2 / 4.0 == pytest.approx(area, rel=0.04)
    assert math.pi * p.diameter**2 / 4.0 > area


@pytest.mark.parametrize("held_out", range(len(_ASTM_A586_TABLE_1)))
def test_spiral_strand_d2_law_predicts_a_row_it_was_not_fitted_to(held_out: int) -> None:
    # Out of sample: refit the catalogue's d^2 laws (least squares of y = c d^2) on the other
    # six rows and predict the held-out one. A d^2 law holds when the fill factor does not
    # change with size; the prediction must stay within the tolerances the catalogue claims
    # (2 % MBL, 1.5 % mass), and the full seven-row fit is the catalogue's constant itself.
    d = np.array([r[0] * _INCH for r in _ASTM_A586_TABLE_1])
    mbl = np.array([r[1] * _SHORT_TON_FORCE for r in _ASTM_A586_TABLE_1])
    mass = np.array([r[3] * _LB_PER_FT for r in _ASTM_A586_TABLE_1])
    rest = np.arange(d.size) != held_out
    p = line_properties("wire_spiral_strand", float(d[held_out]))
    for y, got, tol in ((mbl, p.mbl, 0.02), (mass, p.mass_per_length, 0.015)):
        c_rest = np.sum(y[rest] * d[rest] ** 2) / np.sum(d[rest] ** 4)
        c_all = np.sum(y * d**2) / np.sum(d**4)
        assert c_rest * d[held_out] ** 2 == pytest.approx(y[held_out], rel=tol)
        assert got == pytest.approx(c_all * d[held_out] ** 2, rel=2e-4)  # constants to 4 figures


def test_spiral_strand_stiffness_dnv_modulus_by_hand() -> None:
    # DNV-OS-E301 (2008) Ch.2 Sec.2 B106: spiral rope E = 1.13e11 N/m^2 on the
    # nominal area pi d^2 / 4.
    for d in (0.04, 0.09, 0.16):
        p = line_properties("wire_spiral_strand", d)
        assert p.ea == pytest.approx(1.13e11 * math.pi * d**2 / 4.0, rel=1e-12)
        assert p.contact_diameter == d
    # Spiral strand is about twice as stiff as six-strand IWRC of the same size
    # (a higher fill factor and flatter lay): 0.887e11 d^2 against 0.404e11 d^2.
    assert line_properties("wire_spiral_strand", 0.1).ea > 2.0 * line_properties("wire_six_strand_iwrc", 0.1).ea
    assert ea_models("wire_spiral_strand") == ("dnv",)


def test_grade_order_and_mbl_increasing_with_diameter() -> None:
    d = np.linspace(0.01, diameter_range("chain_studless")[1], 60)
    previous = np.zeros_like(d)
    for grade in CHAIN_GRADES:  # listed from weakest to strongest
        mbl = np.array([line_properties("chain_studlink", x, grade).mbl for x in d])
        assert np.all(np.diff(mbl) > 0.0), grade
        assert np.all(mbl > previous), grade
        previous = mbl


# --------------------------------------------------------------------------- hand computations


def test_submerged_weight_by_hand_122mm_studless() -> None:
    d = 0.122
    m = 19.9e3 * d**2  # OrcaFlex wizard, kg/m
    dv = 1.80 * d
    expected = (m - RHO * math.pi * dv**2 / 4.0) * G
    p = line_properties("chain_studless", d, "R4")
    assert p.submerged_weight() == pytest.approx(expected, rel=1e-12)
    # OrcaFlex's 1.80 d comes from steel at 7850 kg/m^3, so w ~ m g (1 - rho/rho_s);
    # the rounding of 1.80 leaves 0.3 % here.
    assert p.submerged_weight() == pytest.approx(m * G * (1.0 - RHO / 7850.0), rel=5e-3)
    # Other water density and gravity are honoured.
    assert p.submerged_weight(1000.0, 9.81) == pytest.approx((m - 1000.0 * math.pi * dv**2 / 4.0) * 9.81, rel=1e-12)


def test_volume_equivalent_diameter_is_the_material_volume() -> None:
    # Wire: steel 7850 kg/m^3; fibres: specific gravity (1.38, 1.14, 0.975).
    density = {"wire_six_strand_iwrc": 7850.0, "polyester": 1380.0, "nylon": 1140.0, "hmpe": 975.0}
    for material, rho_s in density.items():
        p = line_properties(material, 0.08)
        assert math.pi * p.diameter**2 / 4.0 * rho_s == pytest.approx(p.mass_per_length, rel=1e-12)
        assert p.submerged_weight() == pytest.approx(p.mass_per_length * G * (1 - RHO / rho_s), rel=1e-12)
    # HMPE is lighter than sea water: it floats.
    assert line_properties("hmpe", 0.1).submerged_weight() < 0.0


def test_dnv_e_modulus_option_by_hand() -> None:
    d_mm = 76.0
    e = (5.40 - 0.0040 * d_mm) * 1e4 * 1e6  # Pa, DNV-OS-E301 R3 studless
    expected = e * 2.0 * math.pi * (d_mm / 1e3) ** 2 / 4.0
    p = line_properties("chain_studless", d_mm / 1e3, "R3", ea_model="dnv")
    assert p.ea == pytest.approx(expected, rel=1e-12)
    # OrcaFlex's studless EA 0.854e8 d^2 kN on the two-bar area 2 pi d^2/4 implies
    # E = 5.437e10 Pa: between DNV's R3 and R4 moduli at d -> 0 (5.40e10, 5.45e10).
    d = 0.1
    e_orcaflex = line_properties("chain_studless", d, "R3").ea / (2.0 * math.pi * d**2 / 4.0)
    assert 5.40e10 < e_orcaflex < 5.45e10


def test_drag_conversion_keeps_the_force() -> None:
    # OrcaFlex: f_n = 1/2 rho 2.4 d v^2 ; f_t = 1/2 rho 1.15 pi (d/pi) v^2.
    # moorsim: f_n = 1/2 rho Cdn D v^2 ; f_t = 1/2 rho Cda pi D v^2.
    for material, cdn, cda in (("chain_studless", 2.4, 1.15), ("chain_studlink", 2.6, 1.4)):
        p = line_properties(material, 0.1, "R4")
        d, dv, v = p.nominal_diameter, p.diameter, 1.7
        assert 0.5 * RHO * p.cd_normal * dv * v**2 == pytest.approx(0.5 * RHO * cdn * d * v**2, rel=1e-12)
        assert 0.5 * RHO * p.cd_axial * math.pi * dv * v**2 == pytest.approx(
            0.5 * RHO * cda * math.pi * (d / math.pi) * v**2, rel=1e-12)
    # Fibre ropes: DNV-OS-E301 normal drag 1.6 on the nominal diameter.
    p = line_properties("polyester", 0.15)
    assert p.cd_normal * p.diameter == pytest.approx(1.6 * p.nominal_diameter, rel=1e-12)


def test_conversion_helpers() -> None:
    assert normal_drag_on_diameter(2.0, 1.0, 2.0) == pytest.approx(1.0)
    assert axial_drag_on_diameter(math.pi, 2.0, 2.0) == pytest.approx(1.0)
    # Added mass per metre is preserved: Ca' (pi D'^2/4) = Ca (pi D^2/4).
    assert added_mass_on_diameter(1.0, 1.0, 2.0) * 4.0 == pytest.approx(1.0)
    with pytest.raises(CaseError, match="diameter"):
        normal_drag_on_diameter(1.0, 1.0, 0.0)


# --------------------------------------------------------------------------- MoorPy's catalogue

# Only the tests that take this fixture need MoorPy (in the test extra): without it they
# skip, and the published-value tests above still run.
@pytest.fixture(scope="module")
def moorpy_props() -> dict:
    helpers = pytest.importorskip("moorpy.helpers")
    return helpers.loadLineProps("default")


# MoorPy's 'wire' entry is not the OrcaFlex six-strand wizard rope (mass 5293 d^2
# vs 3990 d^2 kg/m, MBL 1022e6 d^2 vs 633e6 d^2 N, EA 97.1e9 d^2 vs 40.4e9 d^2 N,
# d_vol 1.18 d from a "wet" sheathed density 4875 kg/m^3): it is a fit to sheathed
# mooring-wire catalogues, compared below with moorsim's spiral strand.


def _moorpy(props: dict, d: float, material: str) -> dict:
    from moorpy import helpers

    return helpers.getLineProps(d * 1e3, material, lineProps=props)


def test_chain_against_moorpy(moorpy_props: dict) -> None:
    # MoorPy's chain entries are R4 (studless 'chain', 'chain_studlink').
    for d in (0.05, 0.1, 0.15, 0.2):
        for ours, theirs in (("chain_studless", "chain"), ("chain_studlink", "chain_studlink")):
            p = line_properties(ours, d, "R4")
            mp = _moorpy(moorpy_props, d, theirs)
            # Same DNV-OS-E302 R4 polynomial; MoorPy rounds 1.2056e9 to 1.21e9
            # and adds 911 d: measured difference 0.5-0.7 % (largest at 200 mm).
            assert p.mbl == pytest.approx(mp["MBL"], rel=1e-2)
            assert p.diameter == pytest.approx(mp["d_vol"], rel=1e-12)
            # Normal drag: both are DNV/OrcaFlex 2.4 (2.6) on d moved to d_vol.
            assert p.cd_normal == pytest.approx(mp["Cd"], rel=1e-3)
            # Axial drag: MoorPy keeps the reference length d_vol, moorsim uses
            # pi d_vol (MoorDyn's), so MoorPy's value is pi times ours.
            assert p.cd_axial * math.pi == pytest.approx(mp["CdAx"], rel=1e-3)
            assert (p.ca_normal, p.ca_axial) == (mp["Ca"], mp["CaAx"])
        # Studlink masses are the same fit (21.9 d^2); studless: MoorPy 20.0 d^2,
        # OrcaFlex 19.9 d^2 (different catalogues), 0.5 % apart.
        assert line_properties("chain_studlink", d, "R4").mass_per_length == pytest.approx(
            _moorpy(moorpy_props, d, "chain_studlink")["m"], rel=1e-12)
        assert line_properties("chain_studless", d, "R4").mass_per_length == pytest.approx(
            _moorpy(moorpy_props, d, "chain")["m"], rel=6e-3)
        p = line_properties("chain_studlink", d, "R4")
        mp = _moorpy(moorpy_props, d, "chain_studlink")
        assert p.submerged_weight(RHO, 9.81) == pytest.approx(mp["w"], rel=1e-9)


def test_dnv_ea_against_moorpy_and_its_cubic_term(moorpy_props: dict) -> None:
    # MoorPy's studless chain EA is DNV-OS-E301 R4: 85.6e9 d^2 + EA_d3 d^3.
    # The d^2 term matches ours (5.45e10 pi/2 = 8.561e10); MoorPy's d^3 term
    # (-3.93e7) is 1000x too small (REFERENCES.md), ours is -3.93e10.
    chain = moorpy_props["chain"]
    d = np.array([0.05, 0.1, 0.2])
    ours = np.array([line_properties("chain_studless", x, "R4", ea_model="dnv").ea for x in d])
    c2, c3 = np.linalg.lstsq(np.column_stack([d**2, d**3]), ours, rcond=None)[0]
    assert c2 == pytest.approx(chain["EA_d2"], rel=1e-3)
    assert c3 / chain["EA_d3"] == pytest.approx(1000.0, rel=2e-3)


def test_polyester_stiffness_model_against_moorpy(moorpy_props: dict) -> None:
    # Krs = 14 and Krd = 11.6 + 0.40 Lm in both; MoorPy applies them to its
    # own MBL fit (308e6 d^2), moorsim to OrcaFlex's (170 466 d^2 kN): the
    # ratios EA/MBL are the comparable quantity. (Mass and MBL differ on
    # purpose: OrcaFlex's 8-strand polyester vs MoorPy's modern mooring ropes.)
    for d in (0.1, 0.2):
        for f in (0.1, 0.3):
            p = line_properties("polyester", d, mean_load_fraction=f)
            mp = _moorpy(moorpy_props, d, "polyester")
            assert p.ea / p.mbl == pytest.approx(mp["EA"] / mp["MBL"], rel=1e-12)
            moorpy_ead = mp["EAd"] + mp["EAd_Lm"] * f * mp["MBL"]
            assert p.ea_dynamic / p.mbl == pytest.approx(moorpy_ead / mp["MBL"], rel=1e-12)
            # Same density 1380 kg/m^3 behind both volume-equivalent diameters.
            assert p.diameter**2 / p.mass_per_length == pytest.approx(mp["d_vol"] ** 2 / mp["m"], rel=1e-12)


@pytest.mark.parametrize("material", ["nylon", "hmpe"])
def test_nylon_hmpe_transcribed_from_moorpy(moorpy_props: dict, material: str) -> None:
    # These two come *from* MoorPy's catalogue (no OrcaFlex source found):
    # this is a transcription check, not an independent validation.
    for d in (0.08, 0.16, 0.25):
        p = line_properties(material, d, mean_load_fraction=0.2)
        mp = _moorpy(moorpy_props, d, material)
        assert p.mass_per_length == pytest.approx(mp["m"], rel=1e-12)
        assert p.mbl == pytest.approx(mp["MBL"], rel=1e-12)
        assert p.diameter == pytest.approx(mp["d_vol"], rel=1e-12)
        assert p.ea == pytest.approx(mp["EA"], rel=1e-12)
        assert p.ea_dynamic == pytest.approx(mp["EAd"] + mp["EAd_Lm"] * 0.2 * mp["MBL"], rel=1e-12)
        assert p.cd_normal == pytest.approx(mp["Cd"], rel=1e-3)
        assert (p.ca_normal, p.ca_axial) == (mp["Ca"], mp["CaAx"])
        assert p.submerged_weight(RHO, 9.81) == pytest.approx(mp["w"], rel=1e-9)


# --------------------------------------------------------------------------- behaviour and errors


@settings(max_examples=60, deadline=None)
@given(material=st.sampled_from(MATERIALS), u=st.floats(0.02, 1.0))
def test_every_material_gives_valid_properties(material: str, u: float) -> None:
    d = u * diameter_range(material)[1]
    grade = "R4" if material.startswith("chain") else None
    kwargs = {"mean_load_fraction": 0.25} if material in FIBRE_MATERIALS else {}
    p = line_properties(material, d, grade, **kwargs)
    assert p.material == material and p.nominal_diameter == d
    assert all(math.isfinite(v) and v > 0 for v in (p.diameter, p.contact_diameter, p.mass_per_length, p.ea, p.mbl))
    assert p.contact_diameter >= p.nominal_diameter
    assert (p.ea_dynamic is not None) == (material in FIBRE_MATERIALS)
    assert p.source


def test_to_dict_round_trip_and_case_insensitivity() -> None:
    p = line_properties("Chain_Studless", 0.1, "r3s")
    assert p.grade == "R3S"
    q = LineProperties.from_dict(p.to_dict())
    assert q == p
    assert set(p.to_dict()) >= {"name", "diameter", "ea", "ea_dynamic", "cd_axial", "source"}


def test_defaults_of_ea_model() -> None:
    assert ea_models("chain_studless") == ("orcaflex", "dnv")
    assert ea_models("nylon") == ("stiffness_ratio",)
    p = line_properties("polyester", 0.1)
    assert p.ea == pytest.approx(14.0 * p.mbl) and p.ea_dynamic is None
    # OrcaFlex's polyester EA: 1.09e6 d^2 kN.
    assert line_properties("polyester", 0.1, ea_model="orcaflex").ea == pytest.approx(1.09e9 * 0.01)
    assert line_properties("chain_studless", 0.1, "R3", ea_model="orcaflex").ea == pytest.approx(0.854e11 * 0.01)


@pytest.mark.parametrize(
    ("call", "needle"),
    [
        (lambda: line_properties("kevlar", 0.1), "accepted materials are ['chain_studless'"),
        (lambda: line_properties("chain_studless", 0.1), "needs a grade: accepted grades are ['R3', 'R3S'"),
        (lambda: line_properties("chain_studlink", 0.1, "ORQ"), "grade 'ORQ' is not accepted"),
        (lambda: line_properties("chain_studless", 0.0, "R3"), "0.0 < d <= 0.36 m"),
        (lambda: line_properties("chain_studless", -0.1, "R3"), "outside the range"),
        (lambda: line_properties("chain_studless", 76, "R3"), "is it in mm"),
        (lambda: line_properties("polyester", float("nan")), "outside the range"),
        (lambda: line_properties("wire_six_strand_iwrc", "thick"), "expected a number in m"),
        (lambda: line_properties("wire_six_strand_iwrc", 0.05, "R3"), "grades apply to chain only"),
        (lambda: line_properties("nylon", 0.05, "R4"), "grades apply to chain only"),
        (lambda: line_properties("chain_studless", 0.1, "R3", mean_load_fraction=0.2), "fibre ropes only"),
        (lambda: line_properties("polyester", 0.1, mean_load_fraction=1.5), "in [0, 1)"),
        (lambda: line_properties("nylon", 0.1, ea_model="orcaflex"), "accepted ea_model values are ['stiffness_ratio']"),
        (lambda: line_properties("chain_studless", 0.1, "R3", ea_model="stiff"), "accepted ea_model values"),
        (lambda: line_properties("chain_studlink", 0.1, "R3", ea_model="dnv"), "studless chain of grades"),
        (lambda: line_properties("chain_studless", 0.1, "R4S", ea_model="dnv"), "'R4S'"),
    ],
)
def test_bad_input_names_field_value_and_expectation(call, needle: str) -> None:
    with pytest.raises(CaseError) as info:
        call()
    assert needle in str(info.value)


def test_hand_built_line_type_is_validated() -> None:
    good = line_properties("chain_studless", 0.1, "R3").to_dict()
    with pytest.raises(CaseError, match="mass_per_length = -1.0"):
        LineProperties(**{**good, "mass_per_length": -1.0})
    with pytest.raises(CaseError, match="cd_normal"):
        LineProperties(**{**good, "cd_normal": float("nan")})
    with pytest.raises(CaseError, match="unknown keys \\['colour'\\]"):
        LineProperties.from_dict({**good, "colour": "black"})
    with pytest.raises(CaseError, match="density"):
        LineProperties(**good).submerged_weight(density=0.0)


def test_spiral_strand_against_moorpy_wire(moorpy_props: dict) -> None:
    # MoorPy 1.3.0's 'wire' is a catalogue fit of sheathed mooring wire, a spiral
    # strand product. Measured: EA 8.6 % below MoorPy's (DNV-OS-E301 modulus against
    # catalogue data), MBL 18.3 % below (ASTM A586 Grade 1 bridge strand is drawn
    # from weaker wire than modern mooring strand), mass 8.5 % below (no sheath).
    for d in (0.06, 0.1, 0.14):
        p = line_properties("wire_spiral_strand", d)
        mp = _moorpy(moorpy_props, d, "wire")
        assert p.ea == pytest.approx(mp["EA"], rel=0.10)
        # Different products, so no window around the measured ratios: only the directions
        # physics fixes. moorsim's strand has no sheath, MoorPy's does: lighter; bridge
        # strand is drawn from lower-grade wire than mooring strand: weaker.
        assert p.mbl < mp["MBL"]
        assert p.mass_per_length < mp["m"]
