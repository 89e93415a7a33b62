// Helicopter trims through the common trim driver (src/trim/trim.h): the steady
// conditions a helicopter needs (hover at a heading, straight level flight
// with zero sideslip), a start that does not assume forward flight, a speed
// sweep with continuation, and the body-axis derivatives of the force law
// at a trim, normalized as Helisim's (Padfield 2007, appendix 4B).
#ifndef IFD_TRIM_HELICOPTER_TRIM_H_
#define IFD_TRIM_HELICOPTER_TRIM_H_

#include <string>
#include <vector>

#include "ifd/model/aircraft_model.h"
#include "ifd/trim/trim.h"

namespace ifd {

// Hover with the nose at `heading` [rad], at v = 0 exactly (the law is
// smooth there, src/model/helicopter_law.h): the piloting condition is the yaw
// angle (zero sideslip means nothing without a velocity).
SteadyCondition HelicopterHover(double heading);

// Straight flight at `speed` > 0 [m/s] along i_1 at flight-path angle
// `gamma` [rad] (climb positive), zero sideslip (the heading follows from
// the piloting condition).
SteadyCondition HelicopterLevelFlight(double speed, double gamma = 0.0);

// A start for a helicopter trim: pitch 3 deg, roll -2 deg, heading along
// the velocity (or the yaw condition's heading at hover), mid-range
// controls (collective 13 deg, cyclics 0, tail rotor 6 deg).
void HelicopterTrimGuess(const SteadyCondition& condition, double heading,
                         TrimResult* trim);

// Trims straight level flight at each speed [kn] (0: hover at heading 0),
// each from the previous trim (the first from HelicopterTrimGuess).
// False with *error naming the speed on the first failure.
bool HelicopterLevelSweep(const AircraftModel& model,
                          const std::vector<double>& speeds_kn,
                          std::vector<TrimResult>* trims, std::string* error);

// Derivatives of the force law at a trim, by central differences of
// AircraftModel::BodyForces in body axes, normalized as Helisim's: forces
// divided by the mass, moments by the inertia as J_bar^-1 (dL, dM, dN),
// i.e. M' = M / Iyy and the "primed" L' = (Izz L + Ixz N) / (Ixx Izz -
// Ixz^2), N' = (Ixz L + Ixx N) / (Ixx Izz - Ixz^2).
struct HelicopterDerivatives {
  double z_th0 = 0;   // Z_th0 [m/s^2/rad]
  double m_th1s = 0;  // M'_th1s [1/s^2/rad]
  double l_th1c = 0;  // L'_th1c
  double y_th0t = 0;  // Y_th0T [m/s^2/rad]
  double n_th0t = 0;  // N'_th0T [1/s^2/rad]
  double m_q = 0;     // M'_q [1/s]
  double l_p = 0;     // L'_p [1/s]
  double z_w = 0;     // Z_w [1/s]
};
bool ComputeHelicopterDerivatives(const AircraftModel& model,
                                  const TrimResult& trim,
                                  HelicopterDerivatives* derivatives);

}  // namespace ifd

#endif  // IFD_TRIM_HELICOPTER_TRIM_H_
