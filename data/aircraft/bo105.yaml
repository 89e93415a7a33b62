# Aircraft data file: MBB Bo105 helicopter, sea level, quasi-steady rotor
# ("level 1" physics of docs/helicopter.md).
#
# ---------------------------------------------------------------------------
# FORMAT (law: helicopter_quasi_steady; src/helicopter_data.h reads it)
# ---------------------------------------------------------------------------
# SI values; the unit of every dimensional key is part of its name. Every key
# is required, no other key is accepted (at every level), every value is a
# plain finite number inside its range, except name, law and inflow.
# Body axes x forward, y right, z down; angles in rad unless the key says deg.
#
#   name, law, mass_kg, inertia_kg_m2, flight_condition: as in a4d.yaml.
#     flight_condition.airspeed_m_s is only the REFERENCE SPEED of the
#     residual scales (a helicopter trims from hover, where the speed is 0):
#     here the nominal forward speed 100 kn = 51.444 m/s. The reference
#     length is main_rotor.radius_m. density_kg_m3 is held constant.
#   main_rotor           (turns anticlockwise seen from above; azimuth psi
#                        from the tail, anticlockwise)
#     radius_m             R
#     rotor_speed_rad_s    Omega
#     blades               Nb (integer, 3..12)
#     chord_m              c
#     twist_rad            linear twist th_tw, theta = th0 + th_tw r/R + ...
#     lift_slope_per_rad   a0
#     profile_drag_d0/_d2  delta = d0 + d2 C_T^2
#     flap_inertia_kg_m2   I_beta
#     flap_stiffness_N_m_per_rad  centre spring K_beta (no hinge offset)
#     shaft_tilt_deg       gamma_s, forward tilt of the shaft
#     hub_height_m         h_R, hub above the cg
#     cg_ahead_of_hub_m    x_cg, cg ahead of the hub
#     inflow               uniform | linear_gradient (Glauert uniform inflow,
#                          or with the wake-skew gradient k_x = tan(chi/2))
#     azimuth_points       quadrature points, uniform in psi (>= 8 is exact)
#     radial_points        Gauss-Legendre points on [0, R] (>= 3 is exact)
#   tail_rotor           thrust along +y body; no flapping
#     radius_m, blades, chord_m, rotor_speed_rad_s, lift_slope_per_rad,
#     profile_drag_d0      (power only: no effect on the forces)
#     arm_m                l_T, hub aft of the cg
#     height_m             h_T, hub above the cg (lateral offset neglected)
#   fuselage             forces at the reference condition, scaled by
#                        (rho / rho_ref)(V / V_ref)^2, polynomials
#                        c0 + c1 a + c2 a^2 + c3 a^3 in a = alpha_f (X, Z,
#                        M) or b = beta_f (Y) [rad]; N = N_N_m_per_rad b
#     reference_speed_m_s, reference_density_kg_m3, X_N, Z_N, M_N_m, Y_N
#     N_N_m_per_rad
#   tailplane            Z = -1/2 rho V^2 S a (incidence + alpha_tp)
#     area_m2, incidence_rad, lift_slope_per_rad, arm_m (aft of the cg)
#   fin                  Y = -1/2 rho V^2 S a (incidence + beta_fn)
#     area_m2, incidence_rad, lift_slope_per_rad, arm_m, height_m (above cg)
#   Controls (the element block's delta, rad): collective th0, longitudinal
#   cyclic th1s (> 0 tilts the disc aft), lateral cyclic th1c (> 0 tilts it
#   left), tail-rotor collective th0T (> 0: thrust to the right).
#
# ---------------------------------------------------------------------------
# PROVENANCE
# ---------------------------------------------------------------------------
# G. D. Padfield, Helicopter Flight Dynamics, 2nd ed. (Blackwell, 2007):
# chapter 3 (model), chapter 4 and appendix 4B (Bo105 data, Helisim trims
# and derivatives), as transcribed in the open HEROES MATLAB toolbox of UPM
# (heroes/heroesData/rigidHe/rigidBo105.m and PadfieldBo105.m, fuselage
# PadBo105Fus.m, empennage HTPBo105Padf.m and vfBo105Padf.m), collected in
# docs/helicopter.md. Values marked (choice) resolve an ambiguity
# of the sources (docs/helicopter.md); they are kept as given, no number here is tuned
# to a published trim or derivative.
#   derived (not keys): Lock number gamma = rho a0 c R^4 / I_beta = 5.07,
#   lambda_beta^2 = 1 + K_beta / (I_beta Omega^2) = 1.248, solidity
#   Nb c / (pi R) = 0.0700, tip speed Omega R = 218.0 m/s.
# Model simplifications (docs/helicopter.md): rigid blades, linear lift, no stall, no
# lag, no rotor downwash on fuselage or empennage, no vortex-ring model.
# Formulation note (src/helicopter_law.h): to stay smooth at hover the
# fuselage polynomials are evaluated in sin(alpha_f) = w/V and
# sin(beta_f) = v/V, and the empennage angles in the same small-angle form
# (0.5 % from the angles at 10 deg, 2 % at 20 deg).

name: MBB Bo105 (Padfield 2007)
law: helicopter_quasi_steady
mass_kg: 2200

inertia_kg_m2:
  Ixx: 1433
  Iyy: 4973
  Izz: 4099
  Ixz: 660

flight_condition:
  altitude_m: 0
  airspeed_m_s: 51.444  # reference speed only: 100 kn (see FORMAT)
  density_kg_m3: 1.225

main_rotor:
  radius_m: 4.91
  rotor_speed_rad_s: 44.4
  blades: 4
  chord_m: 0.27
  twist_rad: -0.14
  lift_slope_per_rad: 6.113
  profile_drag_d0: 0.0074
  profile_drag_d2: 38.66
  flap_inertia_kg_m2: 231.7
  flap_stiffness_N_m_per_rad: 113330
  shaft_tilt_deg: 3.0
  hub_height_m: 1.48
  cg_ahead_of_hub_m: 0.08  # (choice) 0.0163 R
  inflow: uniform  # linear_gradient for the lateral cyclic at 20-60 kn
  azimuth_points: 24  # docs/helicopter.md's quadrature (exact from 8 x 3)
  radial_points: 12

tail_rotor:
  radius_m: 0.95
  blades: 2
  chord_m: 0.18
  rotor_speed_rad_s: 233.1  # (choice)
  lift_slope_per_rad: 5.7
  profile_drag_d0: 0.008
  arm_m: 6.0
  height_m: 1.72

fuselage:  # PadBo105Fus.m, at V_ref = 100 ft/s
  reference_speed_m_s: 30.48
  reference_density_kg_m3: 1.225
  X_N: {c0: -580.6, c1: -454.0, c2: 6.2, c3: 4648.9}
  Z_N: {c0: -51.1, c1: -1202.0, c2: 1515.7, c3: -604.2}
  M_N_m: {c0: -1191.8, c1: 12752, c2: 8201.3, c3: -5796.7}
  Y_N: {c0: -6.9, c1: -2399.0, c2: -1.7, c3: 12.7}
  N_N_m_per_rad: -10028

tailplane:  # HTPBo105Padf.m
  area_m2: 0.803
  incidence_rad: 0.0698
  lift_slope_per_rad: 3.262
  arm_m: 4.56

fin:  # vfBo105Padf.m
  area_m2: 0.805
  incidence_rad: -0.08116  # (choice) sign as in the fin equation of docs/helicopter.md
  lift_slope_per_rad: 2.704
  arm_m: 5.416
  height_m: 0.86
