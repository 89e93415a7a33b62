// The report of a maneuver between two trims (docs/method.md section 11):
// the console lines and summary.json's "two_point".
#include <cstdio>
#include <string>

#include "ifd/report/report.h"

namespace ifd {
namespace {

Json EndJson(const EndDeviation& d) {
  return {{"attitude_deg", d.attitude_deg},
          {"velocity_m_s", d.velocity_m_s},
          {"rate_deg_s", d.rate_deg_s}};
}

}  // namespace

std::string TwoPointFormName(const Maneuver& maneuver) {
  return maneuver.specification().form == SpecificationForm::kSoft
             ? "soft"
             : BoundaryFormName(maneuver.boundary());
}

void PrintTwoPointSummary(const InverseReport& r) {
  const InverseSolution& s = *r.solution;
  const BoundaryGrowth& iv = s.initial_value_growth;
  if (iv.ok) {
    std::printf(
        "two-point (%s form): the initial-value form grows as e^(%.3g t) "
        "(10^%.3g over T), %d attitude direction%s unstable; this form "
        "as e^(%.3g t)\n",
        TwoPointFormName(*r.maneuver).c_str(), iv.rate, iv.log10_factor,
        static_cast<int>(s.unstable_directions.rows()),
        s.unstable_directions.rows() == 1 ? "" : "s", s.growth.rate);
  }
  std::printf(
      "ends: node 1 from trim A %.3e deg, %.3e m/s, %.3e deg/s; node n+1 "
      "from trim B %.3e deg, %.3e m/s, %.3e deg/s\n",
      s.start_deviation.attitude_deg, s.start_deviation.velocity_m_s,
      s.start_deviation.rate_deg_s, s.end_deviation.attitude_deg,
      s.end_deviation.velocity_m_s, s.end_deviation.rate_deg_s);
}

Json TwoPointJson(const InverseReport& r) {
  const InverseSolution& s = *r.solution;
  return {
      {"form", TwoPointFormName(*r.maneuver)},
      {"growth_measured", s.growth.ok},
      {"growth_rate_per_s", s.growth.rate},
      {"growth_log10_factor", s.growth.log10_factor},
      {"initial_value_growth_rate_per_s", s.initial_value_growth.rate},
      {"initial_value_growth_log10_factor",
       s.initial_value_growth.log10_factor},
      {"unstable_attitude_directions",
       static_cast<int>(s.unstable_directions.rows())},
      {"start_from_trim_a", EndJson(s.start_deviation)},
      {"end_from_trim_b", EndJson(s.end_deviation)},
  };
}

}  // namespace ifd
