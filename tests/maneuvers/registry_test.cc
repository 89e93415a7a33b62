// Tests of the explicit name-to-factory table of maneuvers
// (maneuvers/registry.h): the paper maneuvers with their defaults (straight
// roll 6 s / 61 elements, helicoidal roll 12 s / 101 elements, both odd as a
// periodic problem needs), factories that honour the period and the
// aircraft's flight condition, nullptr for an unknown name, and the names
// list used in messages.
#include "ifd/maneuvers/registry.h"

#include <memory>
#include <set>
#include <string>

#include "gtest/gtest.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/helicoidal_roll.h"
#include "ifd/maneuvers/straight_roll.h"
#include "ifd/model/force_laws.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace registry_test {
namespace {

struct Expected {
  const char* name;
  double period;  // [s]
  int elements;
};

TEST(Registry, PaperManeuversWithTheirDefaults) {
  const std::unique_ptr<AircraftModel> aircraft =
      MakeLinearAircraftModel(test::A4DAircraftData());
  for (const Expected& e : {Expected{"straight_roll", 6.0, 61},
                            Expected{"helicoidal_roll", 12.0, 101}}) {
    SCOPED_TRACE(e.name);
    const ManeuverInfo* info = FindManeuver(e.name);
    ASSERT_NE(info, nullptr);
    EXPECT_EQ(info->name, e.name);
    EXPECT_FALSE(info->summary.empty());
    EXPECT_EQ(info->default_period, e.period);
    EXPECT_EQ(info->default_elements, e.elements);
    std::string error;
    EXPECT_TRUE(
        CheckPeriodicGrid(info->default_elements, info->default_period, &error))
        << error;
    ASSERT_NE(info->make, nullptr);
    const std::unique_ptr<Maneuver> maneuver =
        info->make(*aircraft, info->default_period);
    ASSERT_NE(maneuver, nullptr);
    EXPECT_EQ(maneuver->name(), e.name);
    EXPECT_EQ(maneuver->period(), e.period);
    // The factory honours another period.
    const std::unique_ptr<Maneuver> other = info->make(*aircraft, 9.0);
    EXPECT_EQ(other->period(), 9.0);
  }
}

// The straight roll flies at the aircraft's airspeed; the helix is the
// paper's (R 50 ft, p 7608 ft), whatever the aircraft.
TEST(Registry, FactoriesUseTheAircraftAndThePaperGeometry) {
  AircraftData data = test::A4DAircraftData();
  data.airspeed = 150.0;
  const std::unique_ptr<AircraftModel> aircraft = MakeLinearAircraftModel(data);
  const std::unique_ptr<Maneuver> roll =
      FindManeuver("straight_roll")->make(*aircraft, 6.0);
  EXPECT_EQ(roll->reference().Velocity(2.0), Eigen::Vector3d(150.0, 0, 0));
  ASSERT_NE(dynamic_cast<const StraightRollMotion*>(&roll->reference()),
            nullptr);

  const std::unique_ptr<Maneuver> helix =
      FindManeuver("helicoidal_roll")->make(*aircraft, 12.0);
  ASSERT_NE(dynamic_cast<const HelicoidalRollMotion*>(&helix->reference()),
            nullptr);
  const Eigen::Vector3d x0 = *helix->reference().Position(0.0);
  const Eigen::Vector3d xT = *helix->reference().Position(12.0);
  EXPECT_NEAR(x0[1], 50.0 * 0.3048, 1e-12);           // R
  EXPECT_NEAR(xT[0] - x0[0], 7608.0 * 0.3048, 1e-9);  // p
}

TEST(Registry, UnknownNameIsNull) {
  EXPECT_EQ(FindManeuver("nonsense"), nullptr);
  EXPECT_EQ(FindManeuver(""), nullptr);
  EXPECT_EQ(FindManeuver("straight_roll "), nullptr);
  EXPECT_EQ(FindManeuver("level"), nullptr);  // a trim, not a maneuver
}

TEST(Registry, NamesListsEveryManeuverOnce) {
  EXPECT_EQ(ManeuverNames(), "straight_roll, helicoidal_roll");
  std::set<std::string> names;
  for (const ManeuverInfo& info : Maneuvers()) {
    EXPECT_TRUE(names.insert(info.name).second) << "duplicate " << info.name;
    EXPECT_NE(ManeuverNames().find(info.name), std::string::npos);
    EXPECT_EQ(FindManeuver(info.name), &info);
  }
  EXPECT_EQ(names.size(), 2u);
}

}  // namespace
}  // namespace registry_test
}  // namespace ifd
