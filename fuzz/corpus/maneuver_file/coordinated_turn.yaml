# A 360 deg coordinated level turn to the right at 60 deg bank (2 g), the
# A-4D at its reference 634 ft/s (193.2432 m/s) and 15,000 ft: the turn rate
# g tan(60 deg) / V = 4.54 deg/s gives T = 2 pi V / (g tan 60 deg) = 71.483 s
# and the radius V T / (2 pi) = 2198.5 m. A 2 g turn is a routine fighter
# turn; the trim (ifd --problem=trim --maneuver=turn --bank_deg=60) needs
# 0.49 of the maximum thrust, inside what the A-4D has.
# The maneuver is steady: the discrete periodic solution is the same at
# every node and tends to the steady-turn trim at second order in dt.
name: coordinated_turn
description: 360 deg level turn to the right at 60 deg bank (2 g)
period_s: 71.483
elements: 61
speed_m_s: aircraft
offset_m: [0, 0, 0]          # back where it started
motion:
  position:
    - circle: {direction: right}   # radius V T / (2 pi)
  heading_deg:                 # for reference; not constrained here
    - ramp: {change: 360}
  angular_velocity: derived    # v x a / |v|^2 = (2 pi / T) i_3
constraints:
  - type: path                 # 3 per node
  - type: symmetric_flight     # zero sideslip: the rudder coordinates
