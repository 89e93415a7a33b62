// Tests of the ISA troposphere (src/core/atmosphere.h) against tabulated
// values.
#include "ifd/core/atmosphere.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"
#include "ifd/core/notation.h"

namespace ifd {
namespace atmosphere_test {
namespace {

struct TableRow {
  double altitude;        // geopotential [m]
  double temperature;     // [K]
  double pressure;        // [Pa]
  double density;         // [kg/m^3]
  double speed_of_sound;  // [m/s]
};

// Standard-atmosphere tables (ICAO Doc 7488 / ISO 2533 / U.S. Standard
// Atmosphere 1976, which agree below 11 km), by geopotential altitude, to
// the digits they print. Each value is checked to one unit of its last
// printed digit: the tables round, and the published standards differ in
// the 7th digit of R (U.S. 1976 R*/M0 = 287.05307 gives p(11 km) =
// 22632.06 Pa where ISO 2533's R = 287.05287 gives 22632.04 Pa).
constexpr TableRow kTable[] = {
    {0.0, 288.15, 101325.0, 1.2250, 340.29},
    {1000.0, 281.65, 89874.6, 1.11164, 336.43},
    {5000.0, 255.65, 54019.9, 0.73612, 320.53},
    {11000.0, 216.65, 22632.1, 0.36392, 295.07},
};

TEST(IsaAtmosphereTest, MatchesStandardTables) {
  for (const TableRow& row : kTable) {
    SCOPED_TRACE(row.altitude);
    AtmosphereState state;
    ASSERT_TRUE(IsaAtmosphere(row.altitude, &state));
    EXPECT_NEAR(state.temperature, row.temperature, 1e-9);
    EXPECT_NEAR(state.pressure, row.pressure, 0.1);
    EXPECT_NEAR(state.density, row.density, row.altitude == 0.0 ? 1e-4 : 1e-5);
    EXPECT_NEAR(state.speed_of_sound, row.speed_of_sound, 0.01);
  }
}

TEST(IsaAtmosphereTest, SeaLevelIsExact) {
  AtmosphereState state;
  ASSERT_TRUE(IsaAtmosphere(0.0, &state));
  EXPECT_DOUBLE_EQ(state.temperature, 288.15);
  EXPECT_DOUBLE_EQ(state.pressure, 101325.0);
  // rho0 = p0 / (R T0) = 1.225000018 kg/m^3 with R = 287.05287.
  EXPECT_NEAR(state.density, 1.225, 1e-7);
}

// The reference flight condition of docs/aircraft.md.
TEST(IsaAtmosphereTest, FifteenThousandFeet) {
  AtmosphereState state;
  ASSERT_TRUE(IsaAtmosphere(15000.0 * kFoot, &state));
  EXPECT_NEAR(15000.0 * kFoot, 4572.0, 1e-9);
  EXPECT_NEAR(state.temperature, 258.432, 5e-4);
  EXPECT_NEAR(state.pressure, 57181.9, 0.05);
  EXPECT_NEAR(state.density, 0.770816, 5e-7);
  EXPECT_NEAR(state.speed_of_sound, 322.27, 5e-3);
}

// Independent route: hydrostatic balance dp/dh = -rho g0 and the ideal gas
// law rho = p / (R T), checked by central differences of the ISA itself.
TEST(IsaAtmosphereTest, HydrostaticAndIdealGas) {
  const double kR = 287.05287;  // [J/(kg K)]
  for (double h = 500.0; h <= 10500.0; h += 1000.0) {
    SCOPED_TRACE(h);
    AtmosphereState below, at, above;
    const double dh = 1.0;
    ASSERT_TRUE(IsaAtmosphere(h - dh, &below));
    ASSERT_TRUE(IsaAtmosphere(h, &at));
    ASSERT_TRUE(IsaAtmosphere(h + dh, &above));
    const double dp_dh = (above.pressure - below.pressure) / (2.0 * dh);
    EXPECT_NEAR(dp_dh / (-at.density * kStandardGravity), 1.0, 1e-7);
    EXPECT_NEAR(at.density * kR * at.temperature / at.pressure, 1.0, 1e-14);
    EXPECT_NEAR(
        at.speed_of_sound * at.speed_of_sound / (1.4 * kR * at.temperature),
        1.0, 1e-14);
  }
}

TEST(IsaAtmosphereTest, AcceptsTheRangeEnds) {
  AtmosphereState state;
  EXPECT_TRUE(IsaAtmosphere(0.0, &state));
  EXPECT_TRUE(IsaAtmosphere(11000.0, &state));
}

TEST(IsaAtmosphereTest, RejectsOutOfRangeAndNonFinite) {
  const double kBad[] = {-1e-9,
                         -100.0,
                         11000.0001,
                         20000.0,
                         std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()};
  for (double h : kBad) {
    SCOPED_TRACE(h);
    AtmosphereState state;
    state.temperature = -1.0;
    state.pressure = -2.0;
    state.density = -3.0;
    state.speed_of_sound = -4.0;
    EXPECT_FALSE(IsaAtmosphere(h, &state));
    // Left untouched.
    EXPECT_EQ(state.temperature, -1.0);
    EXPECT_EQ(state.pressure, -2.0);
    EXPECT_EQ(state.density, -3.0);
    EXPECT_EQ(state.speed_of_sound, -4.0);
  }
}

}  // namespace
}  // namespace atmosphere_test
}  // namespace ifd
