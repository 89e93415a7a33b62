// The A-4D of docs/aircraft.md (15,000 ft, 634 ft/s) built in code, with no
// YAML loader involved: its data, rigid body and residual scales.
#ifndef IFD_TESTS_TESTING_A4D_H_
#define IFD_TESTS_TESTING_A4D_H_

#include <memory>
#include <string>

#include "Eigen/Core"
#include "glog/logging.h"
#include "ifd/core/rigid_body.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/force_laws.h"

namespace ifd {
namespace test {

// ---------------------------------------------------------------------------
inline AircraftData A4DAircraftData() {
  AircraftData a;
  a.name = "A-4D (test copy of docs/aircraft.md)";
  a.mass = 7973.26;
  const double ixx = 10968.57, iyy = 35115.68, izz = 39589.88, ixz = 1762.56;
  a.inertia << ixx, 0, -ixz, 0, iyy, 0, -ixz, 0, izz;
  a.wing_area = 24.15479;
  a.span = 8.382;
  a.chord = 3.29184;
  a.max_thrust = 34251.3;
  a.altitude = 4572.0;
  a.airspeed = 193.2432;
  a.density = 0.770816;
  LinearAeroCoefficients& c = a.coefficients;
  c.CL0 = 0.008;
  c.CLa = 3.50;
  c.CLde = 0.377;
  c.CD0 = 0.0185;
  c.K = 0.150;
  c.CYb = -0.984;
  c.CYda = -0.023;
  c.CYdr = 0.174;
  c.Clb = -0.147;
  c.Clp = -0.271;
  c.Clr = 0.149;
  c.Clda = 0.0795;
  c.Cldr = 0.0392;
  c.Cm0 = 0.014;
  c.Cma = -0.399;
  c.Cmq = -3.71;
  c.Cmad = -1.10;
  c.Cmde = -0.534;
  c.Cnb = 0.253;
  c.Cnp = 0.028;
  c.Cnr = -0.348;
  c.Cnda = 0.0107;
  c.Cndr = -0.11;
  return a;
}

inline RigidBody A4DBody() {
  const AircraftData a = A4DAircraftData();
  RigidBody body;
  body.mass = a.mass;
  body.inertia = a.inertia;
  body.gravity = 9.80665;
  return body;
}

// Scales of the A-4D: V_ref = 193.2432 m/s, c_ref = mean chord.
inline Scales A4DScales() {
  const AircraftData a = A4DAircraftData();
  return Scales::For(A4DBody(), a.airspeed, a.chord);
}

// The A-4D as loaded from data/aircraft/a4d.yaml of the source tree, once.
inline const AircraftModel& A4DModelFromFile() {
  static const std::unique_ptr<AircraftModel> model = [] {
    std::unique_ptr<AircraftModel> m;
    std::string error;
    CHECK(LoadAircraftModel(
        std::string(IFD_SOURCE_DIR) + "/data/aircraft/a4d.yaml", &m, &error))
        << error;
    return m;
  }();
  return *model;
}

// The Bo105 as loaded from data/aircraft/bo105.yaml of the source tree,
// once (the helicopter of the tests that also fly the A-4D).
inline const AircraftModel& Bo105ModelFromFile() {
  static const std::unique_ptr<AircraftModel> model = [] {
    std::unique_ptr<AircraftModel> m;
    std::string error;
    CHECK(LoadAircraftModel(
        std::string(IFD_SOURCE_DIR) + "/data/aircraft/bo105.yaml", &m, &error))
        << error;
    return m;
  }();
  return *model;
}

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_TESTING_A4D_H_
