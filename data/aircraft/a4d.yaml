# Aircraft data file: Douglas A-4D Skyhawk, 15,000 ft (4572 m), 634 ft/s.
#
# ---------------------------------------------------------------------------
# FORMAT (this file is the format reference; src/aircraft.h loads it)
# ---------------------------------------------------------------------------
# All values SI; the unit of every dimensional key is part of its name. Every
# key below is required, no other key is accepted (a misspelt key is an
# error, at every level), every value is a plain (unquoted) finite number
# except `name`.
#
#   name                 display name of the aircraft (string)
#   law                  the force law: linear_derivatives (the model below)
#   mass_kg              mass m [kg], > 0
#   inertia_kg_m2        body-axis inertia about the centre of mass [kg m^2]:
#     Ixx, Iyy, Izz        moments of inertia about e_1 (nose), e_2 (right
#                          wing), e_3 (down)
#     Ixz                  product of inertia, Ixz = integral of x z dm
#                        J_bar = [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]]
#                        must be positive definite (the aircraft is symmetric
#                        about the x-z plane, so Ixy = Iyz = 0).
#   geometry
#     wing_area_m2         reference wing area S [m^2], > 0
#     span_m               wing span b [m], > 0 (lateral reference length)
#     chord_m              mean aerodynamic chord c [m], > 0 (longitudinal
#                          reference length)
#   thrust
#     max_thrust_N         T_max [N], >= 0: thrust along e_1 is T_max * dT,
#                          dT = throttle (thrust fraction, nominally 0..1)
#   flight_condition       the condition the coefficients belong to
#     altitude_m           geopotential altitude [m], 0..11000 (ISA
#                          troposphere)
#     airspeed_m_s         reference true airspeed V [m/s], > 0
#     density_kg_m3        air density rho [kg/m^3], > 0, held constant by
#                          the force law (normally ISA at altitude_m)
#   coefficients         non-dimensional, body axes, per rad for angles,
#                        per unit hat-rate for rates; the linear force law:
#     V = |v_bar|, alpha = atan2(w, u), beta = asin(v / V), qbar = rho V^2/2
#     p^ = p b/(2V), q^ = q c/(2V), r^ = r b/(2V), alpha_dot^ = alpha_dot c/(2V)
#     CL = CL0 + CLa alpha + CLde de
#     CD = CD0 + K CL^2
#     CY = CYb beta + CYda da + CYdr dr
#     Cl = Clb beta + Clp p^ + Clr r^ + Clda da + Cldr dr
#     Cm = Cm0 + Cma alpha + Cmq q^ + Cmad alpha_dot^ + Cmde de
#     Cn = Cnb beta + Cnp p^ + Cnr r^ + Cnda da + Cndr dr
#     X = qbar S (CL sin(alpha) - CD cos(alpha)) + T_max dT
#     Y = qbar S CY
#     Z = qbar S (-CL cos(alpha) - CD sin(alpha))
#     L = qbar S b Cl,  M = qbar S c Cm,  N = qbar S b Cn
#   Controls [rad]: da aileron (da_right - da_left; da > 0 rolls right wing
#   down), de elevator (trailing edge down positive), dr rudder (positive
#   gives +Y force and nose-left yaw).
#   control_limits       OPTIONAL: [lower, upper] per control, lower < upper,
#                        in the control's display unit: aileron_deg,
#                        elevator_deg, rudder_deg [deg], throttle [-]. A
#                        control without an entry is unlimited. Applied by
#                        the inverse problem only when asked (--limits or
#                        the maneuver file's limits key; docs/method.md
#                        section 10).
#
# ---------------------------------------------------------------------------
# PROVENANCE (see also docs/aircraft.md)
# ---------------------------------------------------------------------------
# The reference paper (Borri, Bottasso, Montelaghi, JGCD 20(4), 1997) uses the
# A-4D data of McRuer, Ashkenas & Graham (1973), pp. 701-704, at 15,000 ft and
# 634 ft/s; that table column is not available to us. This model is built
# from C. R. Teper, "Aircraft Stability and Control Data", NASA CR-96008
# (1969), section III (A-4D):
#   - mass, inertia and geometry: the report's summary page;
#   - coefficients: the dimensional derivatives of flight condition 1 (sea
#     level, M 0.4, alpha0 = 4.7 deg, body axes) turned into
#     non-dimensional coefficients, and the report's Mach plots for Clp and
#     Clda at M 0.6. Lateral moment coefficients are body-axis values at the
#     trim angle of attack.
# Source values (imperial) and their SI conversion:
#   weight 17,578 lb                          -> mass 7973.26 kg
#   Ixx, Iyy, Izz 8,090 / 25,900 / 29,200 slug ft^2
#                                             -> 10968.57 / 35115.68 /
#                                                39589.88 kg m^2
#   Ixz 1,300 slug ft^2                       -> 1762.56 kg m^2
#   S 260 ft^2, b 27.5 ft, c 10.8 ft          -> 24.15479 m^2, 8.382 m,
#                                                3.29184 m
#   altitude 15,000 ft                        -> 4572 m (ISA: T 258.432 K,
#                                                p 57181.9 Pa, a 322.27 m/s)
#   airspeed 634 ft/s                         -> 193.2432 m/s (M 0.60,
#                                                qbar 14392.3 Pa)
# OUR CHOICES (not from the source):
#   - Cm0 = 0.014;
#   - thrust model: T_max = 7,700 lbf = 34251.3 N (J65 class), held constant
#     with speed and altitude, along the body nose axis e_1;
#   - density held constant at ISA(4572 m) (the maneuvers change altitude by
#     less than 100 m);
#   - CORRECTION Cndr = -0.11: the flight-condition-1 transcription gives
#     N'_dr = -0.1953 1/s^2, i.e. Cndr = -0.0105, which is inconsistent with
#     its own CYdr = 0.174 (a rudder side force acting about 5.3 m behind the
#     centre of mass gives Cndr = -CYdr * 5.3 / b = about -0.11) and would need
#     rudder deflections near 170 deg in the straight roll. We use -0.11 and
#     say so wherever the data is shown.
#   - CONTROL LIMITS (control_limits below) are our choice, not data of the
#     source: throttle [0, 1] (the thrust fraction's definition); aileron
#     +-30 deg of differential deflection (+-15 deg per surface), elevator
#     -25 deg (trailing edge up) .. +20 deg, rudder +-30 deg, round figures
#     of the class. The paper's maneuvers ask for more rudder (straight roll
#     36.4 deg, helicoidal roll 64.6 deg) and throttle (helicoidal roll 1.69)
#     than these allow.
# Checks (docs/aircraft.md): level trim at 193.2432 m/s gives alpha = theta =
# 3.656 deg, elevator = -1.230 deg, throttle = 0.2642, aileron = rudder = 0.

name: A-4D
law: linear_derivatives
mass_kg: 7973.26

inertia_kg_m2:
  Ixx: 10968.57
  Iyy: 35115.68
  Izz: 39589.88
  Ixz: 1762.56

geometry:
  wing_area_m2: 24.15479
  span_m: 8.382
  chord_m: 3.29184

thrust:
  max_thrust_N: 34251.3  # our choice (see OUR CHOICES)

flight_condition:
  altitude_m: 4572
  airspeed_m_s: 193.2432
  density_kg_m3: 0.770816

coefficients:
  # lift and drag polar
  CL0: 0.008
  CLa: 3.50
  CLde: 0.377
  CD0: 0.0185
  K: 0.150
  # side force
  CYb: -0.984
  CYda: -0.023
  CYdr: 0.174
  # rolling moment
  Clb: -0.147
  Clp: -0.271
  Clr: 0.149
  Clda: 0.0795
  Cldr: 0.0392
  # pitching moment
  Cm0: 0.014  # our choice
  Cma: -0.399
  Cmq: -3.71
  Cmad: -1.10
  Cmde: -0.534
  # yawing moment
  Cnb: 0.253
  Cnp: 0.028
  Cnr: -0.348
  Cnda: 0.0107
  Cndr: -0.11  # our estimate, corrected from -0.0105 (see CORRECTION)

control_limits:  # our choice (see CONTROL LIMITS)
  aileron_deg: [-30, 30]
  elevator_deg: [-25, 20]
  rudder_deg: [-30, 30]
  throttle: [0, 1]
