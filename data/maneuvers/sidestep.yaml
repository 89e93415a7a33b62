# A lateral sidestep: 100 m to the right by a quintic transition over 12 s
# of a 16 s period, coordinated (zero sideslip), from straight level flight
# to straight level flight on a parallel track. The peak lateral
# acceleration 5.77 * 100 / 12^2 = 4.0 m/s^2 needs about 22 deg of bank
# each way: a line-up correction on final or in formation.
name: sidestep
description: 100 m quintic lateral offset over 12 s, coordinated
period_s: 16
elements: 61
speed_m_s: aircraft
motion:
  position:
    - line: {direction: [1, 0, 0]}
    - quintic: {axis: y, amplitude: 100, start_s: 2, end_s: 14}
constraints:
  - type: path
  - type: symmetric_flight
