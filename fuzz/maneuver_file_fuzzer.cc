// libFuzzer target: the maneuver-file loader (ManeuverFile::Parse, then
// Make for the A-4D built in code) on arbitrary text. It must never crash,
// abort, throw or report without bounds; a maneuver it accepts must give
// the trims a piloting condition.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/force_laws.h"

namespace {

const ifd::AircraftModel& A4D() {
  static const std::unique_ptr<ifd::AircraftModel> model = [] {
    ifd::AircraftData a;
    a.name = "A-4D";
    a.law = "linear_derivatives";
    a.mass = 7973.26;
    a.inertia << 10968.57, 0, -1762.56, 0, 35115.68, 0, -1762.56, 0, 39589.88;
    a.wing_area = 24.15479;
    a.span = 8.382;
    a.chord = 3.29184;
    a.max_thrust = 34251.3;
    a.altitude = 4572.0;
    a.airspeed = 193.2432;
    a.density = 0.770816;
    a.coefficients.CLa = 3.5;
    a.coefficients.Cma = -0.399;
    a.coefficients.Cmde = -0.534;
    return ifd::MakeLinearAircraftModel(a);
  }();
  return *model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  const std::unique_ptr<ifd::ManeuverFile> file =
      ifd::ManeuverFile::Parse(text, "fuzz.yaml", ".", &error);
  if (file == nullptr) {
    if (error.empty() || error.size() > 64 * 1024) __builtin_trap();
    return 0;
  }
  error.clear();
  const std::unique_ptr<ifd::Maneuver> maneuver = file->Make(A4D(), 0, &error);
  if (maneuver == nullptr) {
    if (error.empty() || error.size() > 64 * 1024) __builtin_trap();
    return 0;
  }
  std::unique_ptr<ceres::CostFunction> piloting(
      maneuver->CreatePilotingResidual(0.0, A4D().scales()));
  if (piloting == nullptr) __builtin_trap();  // accepted without a trim
  return 0;
}
