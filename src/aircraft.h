// Aircraft data: rigid-body properties, geometry, flight condition, thrust
// model and the coefficients of the linear force law (linear_aero_law.h),
// loaded from a YAML file (data/aircraft/*.yaml; format in that folder's
// a4d.yaml, which documents every key).
#ifndef IFD_SRC_AIRCRAFT_H_
#define IFD_SRC_AIRCRAFT_H_

#include <string>

#include "Eigen/Core"

namespace ifd {

// Non-dimensional coefficients of the linear force law, body axes, per rad.
struct LinearAeroCoefficients {
  double CL0 = 0, CLa = 0, CLde = 0;   // lift
  double CD0 = 0, K = 0;               // drag polar CD = CD0 + K CL^2
  double CYb = 0, CYda = 0, CYdr = 0;  // side force
  double Clb = 0, Clp = 0, Clr = 0, Clda = 0, Cldr = 0;  // rolling moment
  double Cm0 = 0, Cma = 0, Cmq = 0, Cmad = 0, Cmde = 0;  // pitching moment
  double Cnb = 0, Cnp = 0, Cnr = 0, Cnda = 0, Cndr = 0;  // yawing moment
};

struct AircraftData {
  std::string name;
  double mass = 0;                                    // [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // J_bar [kg m^2]
  double wing_area = 0;                               // S [m^2]
  double span = 0;                                    // b [m]
  double chord = 0;                                   // mean chord c [m]
  double max_thrust = 0;                              // T_max along e_1 [N]
  double altitude = 0;                                // flight condition [m]
  double airspeed = 0;                                // reference speed V [m/s]
  double density = 0;  // rho, held constant [kg/m^3]
  LinearAeroCoefficients coefficients;
};

// Reads and validates an aircraft file. On success returns true and fills
// *aircraft. On failure returns false and sets *error to a message naming the
// file, the key and the problem (missing or unknown key, non-finite number,
// non-positive mass or geometry, inertia not positive definite, non-positive
// density, ...). Never aborts on bad input.
bool LoadAircraft(const std::string& path, AircraftData* aircraft,
                  std::string* error);

// The same from YAML text (for tests); `source` names it in messages.
bool ParseAircraft(const std::string& yaml_text, const std::string& source,
                   AircraftData* aircraft, std::string* error);

}  // namespace ifd

#endif  // IFD_SRC_AIRCRAFT_H_
