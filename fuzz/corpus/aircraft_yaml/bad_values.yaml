name: x
law: linear_derivatives
mass_kg: 1e-200
inertia_kg_m2: {Ixx: 1, Iyy: 1, Izz: 1, Ixz: 0}
flight_condition: {altitude_m: 0, airspeed_m_s: .nan, density_kg_m3: "1"}
geometry:
thrust: [1, 2]
coefficients: {CL0: 1, CL0: 2}
