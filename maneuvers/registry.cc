#include "maneuvers/registry.h"

#include "maneuvers/helicoidal_roll.h"
#include "maneuvers/straight_roll.h"

namespace ifd {
namespace {

std::unique_ptr<Maneuver> MakeStraightRoll(const AircraftData& aircraft,
                                           double period) {
  return std::make_unique<StraightRoll>(aircraft.airspeed, period);
}

std::unique_ptr<Maneuver> MakeHelicoidalRoll(const AircraftData&,
                                             double period) {
  return std::make_unique<HelicoidalRoll>(
      HelicoidalRoll::kDefaultRadius, HelicoidalRoll::kDefaultPitch, period);
}

}  // namespace

const std::vector<ManeuverInfo>& Maneuvers() {
  static const std::vector<ManeuverInfo> table = {
      {"straight_roll", "360 deg roll along a straight level path",
       StraightRoll::kDefaultPeriod, StraightRoll::kDefaultElements,
       &MakeStraightRoll},
      {"helicoidal_roll", "360 deg roll along a helix (R 50 ft, pitch 7608 ft)",
       HelicoidalRoll::kDefaultPeriod, HelicoidalRoll::kDefaultElements,
       &MakeHelicoidalRoll},
  };
  return table;
}

const ManeuverInfo* FindManeuver(const std::string& name) {
  for (const ManeuverInfo& info : Maneuvers()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

std::string ManeuverNames() {
  std::string names;
  for (const ManeuverInfo& info : Maneuvers()) {
    if (!names.empty()) names += ", ";
    names += info.name;
  }
  return names;
}

}  // namespace ifd
