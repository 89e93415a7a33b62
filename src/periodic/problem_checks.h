// The checks of a periodic inverse problem's inputs that the runners make
// before any solve: the grid, the memory it needs and the speeds of the
// maneuver's reference motion.
#ifndef IFD_PERIODIC_PROBLEM_CHECKS_H_
#define IFD_PERIODIC_PROBLEM_CHECKS_H_

#include <string>

#include "ifd/maneuvers/maneuver.h"

namespace ifd {

// Checks a periodic problem's inputs: n >= 3 and odd, period > 0. With
// constant force interpolation an even n makes the averaging
// pb_i + pb_{i+1} = 2 p_i around the cycle singular (a spurious mode).
// periodic false: a two-point problem's grid, n >= 2 of either parity (the
// boundary conditions fix that mode, docs/method.md section 11).
bool CheckPeriodicGrid(int n, double period, std::string* error,
                       bool periodic = true);

// A periodic maneuver up to a heading change dpsi [rad] on n elements: the
// alternating mode pb_j = (-1)^j c of section 4.1 closes when
// (-1)^n c = R_3(dpsi) c, so n must be odd (R has the eigenvalue 1, the
// vertical) and dpsi must not be 180 deg (mod 360: R then has -1, the
// horizontal: HeadingChangeSingularity of maneuvers/maneuver.h). False
// with *error naming the reason.
bool CheckHeadingChange(double dpsi, int n, std::string* error);

// The memory a periodic problem of n elements needs, against the machine's
// physical memory; false with *error naming --elements.
bool CheckProblemSize(int n, std::string* error);

// The speeds of a maneuver's reference motion over its period lie in
// [kMinSpeed, kMaxSpeed] (a long period can make a prescribed path's speed
// underflow); false with *error naming --period. With `hover_allowed` (a
// model whose law holds at v = 0, TrimProfile::hover) any speed from 0 up.
bool CheckManeuverSpeeds(const Maneuver& maneuver, std::string* error,
                         bool hover_allowed = false);

}  // namespace ifd

#endif  // IFD_PERIODIC_PROBLEM_CHECKS_H_
