// International Standard Atmosphere (ICAO / ISO 2533), troposphere only.
#ifndef IFD_CORE_ATMOSPHERE_H_
#define IFD_CORE_ATMOSPHERE_H_

namespace ifd {

struct AtmosphereState {
  double temperature = 0;     // [K]
  double pressure = 0;        // [Pa]
  double density = 0;         // [kg/m^3]
  double speed_of_sound = 0;  // [m/s]
};

// ISA at geopotential altitude h in [0, 11000] m:
//   T = T0 - L h, p = p0 (T/T0)^(g0/(R L)), rho = p/(R T), a = sqrt(gamma R T),
// T0 = 288.15 K, p0 = 101325 Pa, L = 0.0065 K/m, R = 287.05287 J/(kg K),
// gamma = 1.4. Returns false (and leaves *state untouched) outside the range.
bool IsaAtmosphere(double altitude, AtmosphereState* state);

}  // namespace ifd

#endif  // IFD_CORE_ATMOSPHERE_H_
