// Aircraft data files (YAML, data/aircraft/*.yaml; docs/aircraft.md and the
// head of data/aircraft/a4d.yaml document every key). Every file has the
// keys of AircraftBodyData (name, law, mass, inertia, flight condition); the
// `law:` key names the force law (src/model/force_laws.h), which reads its own
// sections. AircraftData is the data of the linear-derivatives law
// (linear_aero_law.h), the A-4D's.
#ifndef IFD_MODEL_AIRCRAFT_H_
#define IFD_MODEL_AIRCRAFT_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/io/yaml_reader.h"

namespace ifd {

// One entry of the optional control_limits section: a control's key
// (ControlInfo::LimitKey, e.g. aileron_deg) and its [lower, upper] in the
// control's display unit, lower < upper (checked on reading), with where it
// is written. The force-law table resolves the keys against the law's
// controls (src/model/force_laws.cc).
struct ControlLimitEntry {
  std::string key;
  double lower = 0, upper = 0;  // display units (deg, or a fraction)
  YAML::Mark mark;
};

// The keys every aircraft file has, whatever its force law.
struct AircraftBodyData {
  std::string name;
  std::string law;                                    // force-law name
  double mass = 0;                                    // [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // J_bar [kg m^2]
  double altitude = 0;                                // flight condition [m]
  double airspeed = 0;                                // reference speed V [m/s]
  double density = 0;  // rho, held constant [kg/m^3]
  // control_limits (optional): the limits of some or all controls.
  std::vector<ControlLimitEntry> control_limits;
};

// The top-level keys of AircraftBodyData, in the order messages list them
// (control_limits is the one optional key).
const std::vector<std::string>& AircraftBodyKeys();

// Reads the AircraftBodyData keys of the top-level mapping `root`; problems
// go to *reader.
void ReadAircraftBody(const YamlEntries& root, YamlReader* reader,
                      AircraftBodyData* body);

// Non-dimensional coefficients of the linear force law, body axes, per rad.
struct LinearAeroCoefficients {
  double CL0 = 0, CLa = 0, CLde = 0;   // lift
  double CD0 = 0, K = 0;               // drag polar CD = CD0 + K CL^2
  double CYb = 0, CYda = 0, CYdr = 0;  // side force
  double Clb = 0, Clp = 0, Clr = 0, Clda = 0, Cldr = 0;  // rolling moment
  double Cm0 = 0, Cma = 0, Cmq = 0, Cmad = 0, Cmde = 0;  // pitching moment
  double Cnb = 0, Cnp = 0, Cnr = 0, Cnda = 0, Cndr = 0;  // yawing moment
};

// An aircraft of the linear-derivatives law (law: linear_derivatives).
struct AircraftData : AircraftBodyData {
  double wing_area = 0;   // S [m^2]
  double span = 0;        // b [m]
  double chord = 0;       // mean chord c [m]
  double max_thrust = 0;  // T_max along e_1 [N]
  LinearAeroCoefficients coefficients;
};

// The linear-derivatives law's own top-level keys, and their reader.
const std::vector<std::string>& LinearDerivativesKeys();
void ReadLinearDerivatives(const YamlEntries& root, YamlReader* reader,
                           AircraftData* aircraft);

// Reads and validates a linear-derivatives aircraft file. On success
// returns true and fills *aircraft. On failure returns false and sets
// *error to a message naming the file, the key and the problem (missing or
// unknown key, non-finite number, non-positive mass or geometry, inertia not
// positive definite, non-positive density, another law, ...). Never aborts
// on bad input.
bool LoadAircraft(const std::string& path, AircraftData* aircraft,
                  std::string* error);

// The same from YAML text (for tests); `source` names it in messages.
bool ParseAircraft(const std::string& yaml_text, const std::string& source,
                   AircraftData* aircraft, std::string* error);

}  // namespace ifd

#endif  // IFD_MODEL_AIRCRAFT_H_
