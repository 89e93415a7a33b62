# A steady 360 deg level turn to the right at 30 deg bank and 60 kn
# (30.867 m/s), the Bo105 helicopter: the turn rate g tan(30 deg) / V =
# 10.51 deg/s gives T = 2 pi V / (g tan 30 deg) = 34.2539 s and the radius
# V T / (2 pi) = 168.3 m, at a load factor of 1.155. 60 kn is near the
# Bo105's speed of minimum power, and a 30 deg bank turn there is a routine
# manoeuvre that leaves a wide power margin (the trim needs 12.7 deg of
# collective against 12.0 in straight flight).
# The maneuver is steady, the helicopter analogue of the A-4D's helicoid:
# the discrete periodic solution is the same on every element and tends to
# the steady-turn trim (ifd --problem=trim --maneuver=turn --bank_deg=30
# --speed=30.866667 --aircraft=data/aircraft/bo105.yaml, which trims the
# bank from the rate g tan(30 deg) / V) at second order in dt.
name: bo105_turn
description: 360 deg level turn to the right at 30 deg bank, 60 kn (Bo105)
aircraft: bo105               # the aircraft these numbers are chosen for
period_s: 34.25386266
elements: 61
speed_m_s: 30.866666667       # 60 kn
offset_m: [0, 0, 0]           # back where it started
motion:
  position:
    - circle: {direction: right}   # radius V T / (2 pi) = 168.3 m
constraints:
  - type: path                # 3 per node
  - type: symmetric_flight    # zero sideslip: the tail rotor coordinates
