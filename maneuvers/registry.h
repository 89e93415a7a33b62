// The explicit name-to-factory table of maneuvers (no self-registration).
#ifndef IFD_MANEUVERS_REGISTRY_H_
#define IFD_MANEUVERS_REGISTRY_H_

#include <memory>
#include <string>
#include <vector>

#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

struct ManeuverInfo {
  std::string name;
  std::string summary;
  double default_period;  // [s]
  int default_elements;
  // Makes the maneuver for the aircraft (its reference speed) and a period.
  std::unique_ptr<Maneuver> (*make)(const AircraftModel& aircraft,
                                    double period);
};

const std::vector<ManeuverInfo>& Maneuvers();

// nullptr if unknown.
const ManeuverInfo* FindManeuver(const std::string& name);

// "straight_roll, helicoidal_roll" for messages.
std::string ManeuverNames();

}  // namespace ifd

#endif  // IFD_MANEUVERS_REGISTRY_H_
