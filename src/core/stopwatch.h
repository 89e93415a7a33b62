// The one clock of the project's timings: wall-clock seconds on
// std::chrono::steady_clock (monotonic, unaffected by changes of the
// system time).
#ifndef IFD_CORE_STOPWATCH_H_
#define IFD_CORE_STOPWATCH_H_

#include <chrono>

namespace ifd {

using TimePoint = std::chrono::steady_clock::time_point;

inline TimePoint Now() { return std::chrono::steady_clock::now(); }

// Seconds from `start` to now.
inline double SecondsSince(TimePoint start) {
  return std::chrono::duration<double>(Now() - start).count();
}

}  // namespace ifd

#endif  // IFD_CORE_STOPWATCH_H_
