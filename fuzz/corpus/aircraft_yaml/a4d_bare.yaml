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
  max_thrust_N: 34251.3
flight_condition:
  altitude_m: 4572
  airspeed_m_s: 193.2432
  density_kg_m3: 0.770816
coefficients:
  CL0: 0.008
  CLa: 3.50
  CLde: 0.377
  CD0: 0.0185
  K: 0.150
  CYb: -0.984
  CYda: -0.023
  CYdr: 0.174
  Clb: -0.147
  Clp: -0.271
  Clr: 0.149
  Clda: 0.0795
  Cldr: 0.0392
  Cm0: 0.014
  Cma: -0.399
  Cmq: -3.71
  Cmad: -1.10
  Cmde: -0.534
  Cnb: 0.253
  Cnp: 0.028
  Cnr: -0.348
  Cnda: 0.0107
  Cndr: -0.11
