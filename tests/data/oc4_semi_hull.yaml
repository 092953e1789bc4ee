# OC4-DeepCwind semi-submersible hull and mooring. Mooring (NREL/TP-5000-60601, via REFERENCES.md):
# depth 200 m, 3 lines at 60/180/300 deg, anchors at radius 837.6 m on the seabed,
# fairleads at radius 40.868 m and z = -14 m, unstretched length 835.5 m,
# d = 0.0766 m, 113.35 kg/m, EA = 753.6e6 N. Hydrodynamic coefficients as in the
# OpenFAST OC4 MoorDyn example (Cd 2.0, Ca 0.8, CdAx 0.4, CaAx 0.25, BA -1).
name: oc4_semi_hull
description: OC4-DeepCwind semi, hull and mooring, intact
water: {depth: 200.0, density: 1025.0, gravity: 9.80665}
seabed: {friction: 0.0}
line_types:
  main:
    diameter: 0.0766
    mass_per_length: 113.35
    ea: 7.536e8
    axial_damping: -1.0
    cd_normal: 2.0
    ca_normal: 0.8
    cd_axial: 0.4
    ca_axial: 0.25
body:
  mass: 1.3473e7          # platform mass (kg), OC4 definition report; not used by the case tests
  cog: [0.0, 0.0, -13.46]
  external_load: [0, 0, 0, 0, 0, 0]
hydro:
  # OC4-DeepCwind semi hull (Robertson et al. 2014, NREL/TP-5000-60601: displacement 13 917 m3).
  # Members from the OpenFAST r-test HydroDyn input
  # glue-codes/openfast/5MW_OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat:
  # main column D 6.5 m to 20 m draft; offset (upper) columns D 12 m from z = -14 m, 50 m apart
  # (column 0 on -x, at x = -28.868 m); base columns D 24 m x 6 m at the keel; pontoons and braces
  # D 1.6 m. Joints as there, except that an end meeting a column on its surface is moved 2 m
  # along the member into the column (an end on the surface leaves a sliver of water under its
  # flat cap): the lower pontoons end 10 m from the base columns' axes (HydroDyn joints 22-23 at
  # 12 m), the lower Y pontoons on the main column's axis (joints 32-33 start on its surface), the
  # cross braces 2 m beyond joint 38 (-3.25, 0, -16.2).
  # One 120-degree sector, each member its own mirror image in y = 0 (so the mesh keeps that
  # symmetry): the Y pontoons and the cross brace to column 0, the pontoons between columns 1
  # and 2 (opposite column 0); repeat_braces adds the other two sectors.
  hull:
    type: semisubmersible
    column_diameter: 12.0
    column_spacing: 50.0
    draft: 20.0
    heave_plate_diameter: 24.0       # base columns
    heave_plate_height: 6.0
    center_column_diameter: 6.5      # main column
    repeat_braces: true
    braces:
      - {from: [14.43376, -15.0, -17.0], to: [14.43376, 15.0, -17.0], diameter: 1.6}  # lower delta pontoon
      - {from: [0.0, 0.0, -17.0], to: [-18.86751, 0.0, -17.0], diameter: 1.6}        # lower Y pontoon
      - {from: [-2.02528, 0.0, -17.78115], to: [-22.87, 0.0, 9.13], diameter: 1.6}    # cross brace (cut at z = 0)
      - {from: [14.43376, -19.0, 10.0], to: [14.43376, 19.0, 10.0], diameter: 1.6}    # upper delta pontoon (dry)
      - {from: [-3.25, 0.0, 10.0], to: [-22.87, 0.0, 10.0], diameter: 1.6}           # upper Y pontoon (dry)
    panel_size: 2.0
  omega: {min: 0.1, max: 2.0, n: 20}
  headings_deg: [0.0]
lines:
  - name: L1
    anchor: [418.8, 725.383]           # [x, y]: on the seabed
    fairlead: [20.434, 35.393, -14.0]  # body coordinates
    segments: [{type: main, length: 835.5, n_elements: 20}]
  - name: L2
    anchor: [-837.6, 0.0, -200.0]
    fairlead: [-40.868, 0.0, -14.0]
    segments: [{type: main, length: 835.5, n_elements: 20}]
  - name: L3
    anchor: [418.8, -725.383]
    fairlead: [20.434, -35.393, -14.0]
    segments: [{type: main, length: 835.5, n_elements: 20}]
analyses:
  restoring_curves: {dofs: [surge, sway, yaw], max_offset: 20.0, n_points: 11}
  damaged: [L2]
