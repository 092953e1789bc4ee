# Case C of MISSION.md: floating PV pentamaran in 18 m of water, four catenary wires from
# the outer corners at 45 deg. LoA 3.24 m, breadth 11.94 m, draft 0.12 m, five demihulls
# 0.74 m wide at 2.80 m spacing, waterplane 9.65 m2, displacement 1094.17 kg, CoG
# (1.62, 0, 0.26) m from the aft end and the keel, Kxx 3.69, Kyy 0.70, Kzz 3.75 m.
# Body frame: origin at the waterplane centre, x along the 3.24 m length.
# Wire 6x19 IWRC 9.5 mm: MBL 58.35 kN, 0.39 kg/m, EA 13 467.62 kN, allowable 30.69 kN.
# Volume-equivalent wire diameter from 0.39 kg/m of steel (7850 kg/m3): 7.95 mm (drag Cd 1.2 on it,
# i.e. about 1.0 on the nominal 9.5 mm).
#
# RECONSTRUCTED (python examples/fpv_calibration.py re-runs both; tests/test_fpv_calibration.py checks them):
# - Hull: the given width 0.74 m, draft 0.12 m and length 3.24 m, demihulls with their ends pointed in plan
#   over 0.632 m and raked back 0.204 m over the draft (hydro.hull form: pointed), the shape whose
#   waterplane and displacement are the given 9.65 m2 and 1094.17 kg exactly: waterplane coefficient
#   9.65 / (5 x 3.24 x 0.74) = 0.804972, block coefficient (1094.17 / 1025) / (5 x 3.24 x 0.74 x 0.12) =
#   0.742050 (five boxes of that width and draft would float 11.99 m2 and 1474 kg). All faces are
#   planar, so every mesh has the exact volume and waterplane; body.hydrostatics holds its exact
#   waterplane moments. BEM: 720 panels (panel_size 0.2 m), no irregular-frequency lid (the first
#   irregular frequency of a 0.74 x 3.24 x 0.12 m demihull is about 9 rad/s, above the 3 rad/s range).
# - Anchors: Table 4 of the study (SEED_DATA.md section C) gives, per unstretched length, the
#   "maximum touchdown length" with the anchors fixed: 304.53/137.71, 254.53/88.44, 204.53/40.26,
#   154.53/9.83 m. Read as the grounded length of the lines in still water at the float's static
#   equilibrium (all four alike; it depends on the given inputs only). One fairlead-to-anchor
#   distance for every line and length, along the 45 deg diagonals, fitted on row E1 (the least-squares
#   fit over the four rows gives the same value: rows B1-D1 do not depend on the distance):
#   153.058 m from the fairlead, anchor radius 158.455 m from the body origin; E1 pretension 1.97 kN.
#   Predicted B1, C1, D1: 286.53, 236.53, 186.53 m on the seabed against 137.71, 88.44, 40.26 m
#   (+146 to +149 m): NO fixed anchor radius reproduces Table 4. Any radius at which the 154.53 m line
#   reaches its anchor leaves the longer lines 50-150 m more than the distance plus the depth, so they
#   hang straight down from the fairlead (59.9 N) and lay the rest on the seabed, at any radius.
#   The table is reproduced to the centimetre if each length has its own anchor, 1.24-1.47 m short of
#   the length (pretension 2.6, 2.58, 2.53, 1.97 kN): the paper's anchors seem to move with the length.
#   With the anchors fixed as SEED_DATA.md states, B1-D1 are slack moorings: the float drifts
#   50-170 m downstream under the mean loads until the upstream lines hold it.
# Frequency domain (MISSION.md case C: RAOs 0.05-3.00 rad/s free vs moored at 0, 45, 90 deg; Hs 0.77 m,
# Tp 3.66 s, gamma 2.5, wind 7.44 m/s, current 0.52 m/s, 10 800 s). Down to 0.05 rad/s (k h = 0.068) the BEM
# uses Capytaine's "fortran" Prony decomposition of the finite-depth Green function (its default one
# refuses k h < 0.1; tests/test_hydro_shallow.py checks the long-wave limits). The moored RAOs include the
# lines' drag damping (analyses.frequency.line_damping: frequency-domain lumped-mass lines).
# PREDICTED mean positions (B1, 304.53 m, fixed anchors): the slack wires let the float drift until the
# upstream ones hold it: 170.9 m downstream at 0 deg, 170.3 m at 90 deg; at 45 deg the upstream line L3
# holds it alone and the float swings to a mean yaw of -30.3 deg, where L3's line of action balances
# the drift yaw moment (the equilibrium search needs the 2-norm line search for this one).
# ASSUMED wind/current coefficients (no data given): Cx, Cy = 1.0 on the frontal/lateral areas
# (freeboard 0.18 m + panels ~0.3 m: 6.0 / 1.6 m2 in wind; 0.44 / 1.0 m2 underwater), no yaw moment.
# ASSUMED wire internal damping (the study gives none): segment damping ratio 1 (axial_damping: -1, MoorDyn's
# BA/-zeta), as MoorDyn's documentation recommends (docs/troubleshooting.rst: a ratio "approaching the critical
# value" damps the axial resonance of the segments, an artefact of the discretization, here at 1540 rad/s for a
# 7.6 m element of B1). It is 0.1 % of critical at the wave frequencies (1.7 rad/s): E1 in head seas over 60 s,
# undamped against damped, mean tension within 0.1 %, std within 1 %, maxima within 0.7 %. Undamped, the slack
# B1-D1 wires ring at that resonance (tension std 55-123 N on a 60-75 N mean), the line integrator sub-steps
# down to dt/128 in 30 % of the steps, the line-body coupling does not converge and mirror lines differ; damped,
# B1 is symmetric (mean tensions to 2e-3 over 300 s) and 2-3 times faster (tests/test_fpv_coupling.py).
# ASSUMED damping: LF 5 % of critical in surge/sway/yaw, quadratic hull drag Cd = 1 in surge/sway,
# 5 % of critical linear roll and pitch damping at wave frequency (viscous, not in potential flow).
# hydro/mesh_convergence.md: GCI of the BEM mesh over 0.4, 0.2, 0.13 m panels (Celik et al. 2008).
name: fpv_pentamaran
description: Floating PV pentamaran, four wire catenaries in 18 m (MISSION.md case C)
water: {depth: 18.0, density: 1025.0}
seabed: {friction: 0.6}
line_types:
  wire_9p5:
    diameter: 0.00795
    mass_per_length: 0.39
    ea: 13467.62e3
    mbl: 30690.0                     # the allowable tension, flagged as the limit
    cd_normal: 1.2
    cd_axial: 0.008
    axial_damping: -1.0              # segment damping ratio 1 (ASSUMED, see the header)
body:
  mass: 1094.17
  cog: [0.0, 0.0, 0.14]
  radii_of_gyration: [3.69, 0.70, 3.75]
  wind_coefficients:
    source: ASSUMED (no wind tunnel data for case C)
    heading_deg: [0, 45, 90, 135, 180, 225, 270, 315]
    cx: [1.0, 0.71, 0.0, -0.71, -1.0, -0.71, 0.0, 0.71]
    cy: [0.0, 0.71, 1.0, 0.71, 0.0, -0.71, -1.0, -0.71]
    cmz: [0, 0, 0, 0, 0, 0, 0, 0]
    area_x: 6.0
    area_y: 1.6
    length: 3.24
  current_coefficients:
    source: ASSUMED (bluff pontoons, Cd = 1)
    heading_deg: [0, 45, 90, 135, 180, 225, 270, 315]
    cx: [1.0, 0.71, 0.0, -0.71, -1.0, -0.71, 0.0, 0.71]
    cy: [0.0, 0.71, 1.0, 0.71, 0.0, -0.71, -1.0, -0.71]
    cmz: [0, 0, 0, 0, 0, 0, 0, 0]
    area_x: 0.44
    area_y: 1.0
    length: 3.24
    depth: 0.06
  hydrostatics:
    waterplane:
      area: 9.65
      ixx: 151.699                   # five pointed demihulls at y = 0, +-2.8, +-5.6 (examples/fpv_calibration.py)
      iyy: 5.7912
      centroid: [0.0, 0.0]
      cob: [0.0, 0.0, -0.0583]
hydro:
  hull: {type: multihull, n_hulls: 5, hull_width: 0.74, spacing: 2.80, length: 3.24, draft: 0.12,
         form: pointed, waterplane_coefficient: 0.804972, block_coefficient: 0.742050, panel_size: 0.2}
  lid: false
  mesh_convergence: {panel_sizes: [0.4, 0.2, 0.13], omega: [0.6, 1.7167, 2.5], heading_deg: 0.0}
  omega: {min: 0.05, max: 3.0, n: 30}
  headings_deg: [0.0, 45.0, 90.0]
  # roll/pitch: 5 % of critical, 2 zeta sqrt(C (I + A)) with A ~ 0.3 I (ASSUMED)
  linear_damping: [0, 0, 0, 1.7e4, 7.7e2, 0]
  quadratic_damping: [730, 1000, 0, 0, 0, 0]   # 1/2 rho Cd A, Cd = 1 (ASSUMED)
environment:
  waves: {type: jonswap, hs: 0.77, tp: 3.66, gamma: 2.5, heading_deg: 0.0}
  wind: {speed: 7.44, heading_deg: 0.0}
  current: {speed: 0.52, heading_deg: 0.0}
lines:
  - name: L1
    anchor: [109.8485, 114.1985]
    fairlead: [1.62, 5.97, 0]
    segments:
      - {type: wire_9p5, length: 304.53, n_elements: 40}
  - name: L2
    anchor: [-109.8485, 114.1985]
    fairlead: [-1.62, 5.97, 0]
    segments:
      - {type: wire_9p5, length: 304.53, n_elements: 40}
  - name: L3
    anchor: [-109.8485, -114.1985]
    fairlead: [-1.62, -5.97, 0]
    segments:
      - {type: wire_9p5, length: 304.53, n_elements: 40}
  - name: L4
    anchor: [109.8485, -114.1985]
    fairlead: [1.62, -5.97, 0]
    segments:
      - {type: wire_9p5, length: 304.53, n_elements: 40}
analyses:
  statics: true
  equilibrium: true
  restoring_curves: {dofs: [surge, sway, yaw], max_offset: 10.0, max_rotation_deg: 10.0, n_points: 21, heading_deg: [0.0, 45.0, 90.0]}
  frequency:
    duration: 10800.0
    line_damping: true
    lf_damping: {fraction_of_critical: [0.05, 0.05, 0.0, 0.0, 0.0, 0.05]}
    sea_states:
      - name: heading_0
        waves: {type: jonswap, hs: 0.77, tp: 3.66, gamma: 2.5, heading_deg: 0.0}
        wind: {speed: 7.44, heading_deg: 0.0}
        current: {speed: 0.52, heading_deg: 0.0}
      - name: heading_45
        waves: {type: jonswap, hs: 0.77, tp: 3.66, gamma: 2.5, heading_deg: 45.0}
        wind: {speed: 7.44, heading_deg: 45.0}
        current: {speed: 0.52, heading_deg: 45.0}
      - name: heading_90
        waves: {type: jonswap, hs: 0.77, tp: 3.66, gamma: 2.5, heading_deg: 90.0}
        wind: {speed: 7.44, heading_deg: 90.0}
        current: {speed: 0.52, heading_deg: 90.0}
  # Coupled time domain (MISSION.md case C): 10 800 s in each of the three seas above (headings 0, 45,
  # 90 deg; the frequency analysis's sea states) for the original length and the three alternatives:
  # 12 runs with dynamic wires (lumped-mass, 40 elements, implicit generalized-alpha at dt 0.05 s: the
  # maximum tension within 1 % of a dt/2 run in forced fairlead motion, tests/test_fpv_wire_convergence.py).
  # time_domain/tension_boxes_cases.png: box plots of each line's tension per length and heading
  # (whiskers 1.5 IQR, outliers drawn) against the 30.69 kN allowable; paper/max_tension.md: the
  # largest outlier of each box (the study's maximum tension) and its ratio to 30.69 kN. The start-up
  # (1800 s) is left out of the statistics. PREDICTED: on the slack B1-D1 wires the float does not settle
  # within the 3 hours: held back by the friction of the wire it drags over the seabed it creeps downstream
  # (B1 head seas: mean surge 79.5 m in the first hour after the start-up, 95.4 m in the last; the
  # frictionless static equilibrium is 170.9 m), and the verdict flags those runs offset_drift (README).
  # ASSUMED (no data in the study): one seed; LF damping from the hull drag (hydro section), the
  # wave-drift damping and the lines' own drag; line drag in still water (the current acts on the hull).
  time_domain:
    duration: 10800.0
    dt: 0.05
    ramp: 60.0
    discard: 1800.0
    seeds: [1]
    lines: dynamic
    # Coupling: the float is light (1.1 t) and the wire stiff (EA/l of an element 1.8-3.5 MN/m), so
    # the staggered line-body step leaves the fairleads 1.8-3.3 mm from the body's with one pass:
    # flagged coupling_error, L1-L4 not symmetric in head seas. Iterated down to 1e-5 m (below the
    # 0.054 mm the taut E1 wire tolerates; passes relaxed with Aitken's factor, the lines' re-steps
    # at a fixed sub-step level), E1 in head seas over 600 s ends every step within 1e-5 m (not
    # flagged), its statistics are symmetric (means to 5e-5; maxima L1 3.81 / L4 3.72 kN,
    # L2 = L3 5.41 kN) and it runs faster than one pass. The slack B1-D1 moorings stay flagged
    # (B1: 8.8 mm with one pass, 0.92 mm iterated) while their wires were undamped (see the header); with the
    # segment damping they are symmetric, and iterated to 1e-6 m (the EA/l measure of the flag tolerates
    # 4e-6 m on B1's 95 N) all but 0.2 % of their steps end within it: see the README.
    # python benchmarks/fpv_coupling.py re-measures it.
    coupling_iterations: 20
    coupling_tol: 1.0e-6
    output_dt: 0.2
    allowable_tension: 30690.0
    variants: [length_254.53, length_204.53, length_154.53]
  paper_tables:
    - name: max_tension
      kind: tension_maxima
      title: Maximum tension per line, line length and heading, and its ratio to the allowable 30.69 kN
      source: FPV study (MISSION.md case C), tension box plots per line and case; the largest outlier is the maximum
      options:
        allowable: 30690.0
        cases: [base, length_254.53, length_204.53, length_154.53]
        case_labels: {base: B1 304.53 m, length_254.53: C1 254.53 m, length_204.53: D1 204.53 m,
                      length_154.53: E1 154.53 m}
        sea_labels: {heading_0: 0 deg, heading_45: 45 deg, heading_90: 90 deg}
    - name: rao_reduction
      kind: rao_reduction
      title: RAO peaks free and moored (0.05-3.00 rad/s) and the reduction by the mooring, per DOF
      source: FPV study (MISSION.md case C), RAOs free vs moored
      options:
        cases: [base, length_254.53, length_204.53, length_154.53]
        case_labels: {base: B1 304.53 m, length_254.53: C1 254.53 m, length_204.53: D1 204.53 m,
                      length_154.53: E1 154.53 m}
        sea_state_by_heading: {"0": heading_0, "45": heading_45, "90": heading_90}
    - name: touchdown_table4
      kind: touchdown_lengths
      title: Touchdown length per line length against the study's Table 4
      source: FPV study, Table 4 (SEED_DATA.md section C)
      options:
        cases: [base, length_254.53, length_204.53, length_154.53]
        case_labels: {base: B1 304.53 m, length_254.53: C1 254.53 m, length_204.53: D1 204.53 m,
                      length_154.53: E1 154.53 m}
      reference: {base: 137.71, length_254.53: 88.44, length_204.53: 40.26, length_154.53: 9.83}
      notes: ["Calibration: E1 (the anchor distance is fitted on it); B1-D1 are predictions.",
              "Still water, static equilibrium: the reading of Table 4 the example's calibration uses."]
  variants:
    - {name: length_254.53, set: {lines.*.segments.0.length: 254.53}}
    - {name: length_204.53, set: {lines.*.segments.0.length: 204.53}}
    - {name: length_154.53, set: {lines.*.segments.0.length: 154.53}}
    - {name: tide_21.39m, set: {water.depth: 21.39}}

# Design checks (issue 11; moorsim check RESULTS_DIR recomputes them): the paper's allowable
# tension 30.69 kN with its rule that the maximum tension is the largest outlier of the tension
# box plot (whiskers 1.5 IQR: the largest outlier, or the whisker when there is none, is the
# record's largest sample); API RP 2SK on the line MBL as well. ASSUMED a permanent mooring (a
# solar array stays for years): its damaged condition and dynamic analysis are then required,
# and the verdict names them as missing (the runs above are intact, quasi-static).
design:
  rule: api_rp_2sk
  mooring: permanent
  allowable_tension: 30690.0
  allowable_source: "paper: allowable tension 30.69 kN"
  tension_method: largest_outlier
  anchor: {type: drag}
