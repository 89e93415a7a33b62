#include "ifd/maneuvers/registry.h"

#include "ifd/core/name_table.h"
#include "ifd/maneuvers/helicoidal_roll.h"
#include "ifd/maneuvers/straight_roll.h"

namespace ifd {
namespace {

std::unique_ptr<Maneuver> StraightRollFor(const AircraftModel& aircraft,
                                          double period) {
  return MakeStraightRoll(aircraft.reference_speed(), period);
}

std::unique_ptr<Maneuver> HelicoidalRollFor(const AircraftModel&,
                                            double period) {
  return MakeHelicoidalRoll(HelicoidalRollMotion::kDefaultRadius,
                            HelicoidalRollMotion::kDefaultPitch, period);
}

}  // namespace

const std::vector<ManeuverInfo>& Maneuvers() {
  static const std::vector<ManeuverInfo> table = {
      {"straight_roll", "360 deg roll along a straight level path",
       StraightRollMotion::kDefaultPeriod, StraightRollMotion::kDefaultElements,
       &StraightRollFor},
      {"helicoidal_roll", "360 deg roll along a helix (R 50 ft, pitch 7608 ft)",
       HelicoidalRollMotion::kDefaultPeriod,
       HelicoidalRollMotion::kDefaultElements, &HelicoidalRollFor},
  };
  return table;
}

const ManeuverInfo* FindManeuver(const std::string& name) {
  return FindByName(Maneuvers(), name);
}

std::string ManeuverNames() { return NamesOf(Maneuvers()); }

}  // namespace ifd
