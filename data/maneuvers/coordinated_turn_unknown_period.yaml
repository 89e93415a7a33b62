# The 360 deg coordinated level turn of coordinated_turn.yaml posed by its
# bank and airspeed instead of its path, with the period an unknown
# (docs/method.md section 4.3): 60 deg of bank, zero sideslip (of the
# aircraft's own velocity: symmetric_flight takes the prescribed velocity's
# direction, which with an unknown period would tie the heading to the
# phase instead), constant
# altitude and the A-4D's reference 634 ft/s (193.2432 m/s), 4 equations
# per element and node, and one phase condition (the heading at node 1 is
# 0) for the one unknown more, the period. The solver finds the time the
# turn takes: 2 pi over the turn rate at which the A-4D holds 60 deg of bank
# with zero sideslip at this speed, about g tan(60 deg) / V (T = 71.48 s;
# the side forces of the coordinating surfaces move it a little).
# The first guess, 65 s, is 9 % short: the trims of the tentative solution
# fly the guessed rate (their bank comes out steeper), and Newton corrects
# the period with the rest.
name: coordinated_turn_unknown_period
description: 360 deg level turn at 60 deg bank and 193.2 m/s, its period found
period_s: unknown
period_guess_s: 65
elements: 61
speed_m_s: aircraft
offset_m: [0, 0, 0]          # back where it started
motion:
  position:
    - circle: {direction: right}   # the reference path of the first guess
  roll_deg:
    - polynomial: {coefficients: [60]}
  angular_velocity: derived
constraints:
  - type: sideslip             # zero sideslip of the node's own velocity
  - type: roll_angle           # 60 deg of bank
  - type: altitude             # level
  - type: airspeed             # |v| = V
  - type: phase                # heading 0 at node 1: fixes the period
