// International Standard Atmosphere, troposphere (see atmosphere.h).
#include "ifd/core/atmosphere.h"

#include <cmath>

#include "glog/logging.h"
#include "ifd/core/notation.h"

namespace ifd {
namespace {

constexpr double kSeaLevelTemperature = 288.15;  // T0 [K]
constexpr double kSeaLevelPressure = 101325.0;   // p0 [Pa]
constexpr double kLapseRate = 0.0065;            // L [K/m]
constexpr double kGasConstant = 287.05287;       // R [J/(kg K)]
constexpr double kHeatCapacityRatio = 1.4;       // gamma [-]
constexpr double kTropopause = 11000.0;          // [m]

}  // namespace

bool IsaAtmosphere(double altitude, AtmosphereState* state) {
  CHECK(state != nullptr);
  // Written so that NaN fails the test as well as out-of-range values.
  if (!(altitude >= 0.0 && altitude <= kTropopause)) return false;
  const double temperature = kSeaLevelTemperature - kLapseRate * altitude;
  const double exponent = kStandardGravity / (kGasConstant * kLapseRate);
  const double pressure =
      kSeaLevelPressure *
      std::pow(temperature / kSeaLevelTemperature, exponent);
  state->temperature = temperature;
  state->pressure = pressure;
  state->density = pressure / (kGasConstant * temperature);
  state->speed_of_sound =
      std::sqrt(kHeatCapacityRatio * kGasConstant * temperature);
  return true;
}

}  // namespace ifd
