#include "ifd/periodic/problem_checks.h"

#include <unistd.h>

#include <cmath>
#include <sstream>

#include "ifd/core/input_limits.h"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"

namespace ifd {

bool CheckPeriodicGrid(int n, double period, std::string* error,
                       bool periodic) {
  std::ostringstream message;
  if (!(period > 0.0) || !std::isfinite(period)) {
    message << "period " << period << " s: the period of a periodic "
            << "maneuver must be a positive number of seconds";
  } else if (!periodic) {
    // A two-point grid: the ends' conditions fix the alternating mode.
    if (n >= 2) return true;
    message << "elements " << n << ": a two-point problem needs at least 2 "
            << "elements";
  } else if (n < 3) {
    message << "elements " << n << ": a periodic problem needs at least 3 "
            << "elements";
  } else if (n % 2 == 0) {
    message << "elements " << n << ": a periodic problem needs an odd number "
            << "of elements. With constant force interpolation the nodal "
            << "momenta enter only through the averages pb_i + pb_{i+1} = "
            << "2 p_i; around a cycle of even length these equations are "
            << "singular (an alternating spurious mode). Use " << (n - 1)
            << " or " << (n + 1) << ".";
  } else {
    return true;
  }
  *error = message.str();
  return false;
}

bool CheckHeadingChange(double dpsi, int n, std::string* error) {
  if (n % 2 == 0) {
    *error = "elements " + std::to_string(n) +
             ": a periodic maneuver with a heading change needs an odd number "
             "of elements (the alternating mode of the boundary momenta "
             "closes in the vertical for even n, docs/method.md section 4.1)";
    return false;
  }
  const std::string singular = HeadingChangeSingularity(dpsi);
  if (!singular.empty()) {
    *error =
        "heading change " + FormatNumber(dpsi / kDegree) + " deg: " + singular;
    return false;
  }
  return true;
}

bool CheckProblemSize(int n, std::string* error) {
  const double needed = limits::kBytesPerElement * n;
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return true;  // unknown: no estimate
  const double physical = static_cast<double>(pages) * page_size;
  if (needed <= 0.8 * physical) return true;
  *error = "--elements=" + std::to_string(n) + ": the problem needs about " +
           FormatNumber(needed / 1e9) + " GB of memory (" +
           FormatNumber(limits::kBytesPerElement / 1e3) +
           " kB per element), more than 80% of this machine's " +
           FormatNumber(physical / 1e9) + " GB";
  return false;
}

bool CheckManeuverSpeeds(const Maneuver& maneuver, std::string* error,
                         bool hover_allowed) {
  constexpr int kSamples = 16;
  const double min_speed = hover_allowed ? 0.0 : limits::kMinSpeed;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = maneuver.period() * k / kSamples;
    const double speed = maneuver.reference().Velocity(t).norm();
    if (!(speed >= min_speed && speed <= limits::kMaxSpeed)) {
      *error = "--period=" + FormatNumber(maneuver.period()) + ": the " +
               maneuver.name() + " reference speed at t = " + FormatNumber(t) +
               " s is " + FormatNumber(speed) + " m/s, outside [" +
               FormatNumber(min_speed) + ", " +
               FormatNumber(limits::kMaxSpeed) + "] m/s";
      return false;
    }
  }
  return true;
}

}  // namespace ifd
