// Test helpers for the periodic problem built by hand: the trimmed start
// (the tentative solution) of a maneuver on a uniform grid, and the
// trajectory's own blocks with the translation gauge held and (a)-(e) of
// every element, as PeriodicProblem lays them out.
#ifndef IFD_TESTS_TESTING_PERIODIC_H_
#define IFD_TESTS_TESTING_PERIODIC_H_

#include <string>
#include <vector>

#include "ceres/problem.h"
#include "glog/logging.h"
#include "ifd/core/trajectory.h"
#include "ifd/element/time_element.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/trim/tentative.h"

namespace ifd {
namespace test {

// The tentative solution's trajectory of `maneuver` on n elements.
inline Trajectory TrimmedStart(const AircraftModel& model,
                               const Maneuver& maneuver, int n) {
  TentativeSolution tentative;
  std::string error;
  CHECK(BuildTentativeSolution(model, maneuver,
                               UniformGrid(maneuver.period(), n), TrimOptions(),
                               &tentative, &error))
      << error;
  return tentative.trajectory;
}

// Adds the periodic trajectory's own blocks to *problem, holds x_0 and adds
// (a)-(e) of every element; returns their ids.
inline std::vector<ElementEquationIds> AddPeriodicElementEquations(
    const AircraftModel& model, Trajectory* trajectory,
    ceres::Problem* problem) {
  AddTrajectoryBlocks(trajectory, true, nullptr, problem);
  problem->SetParameterBlockConstant(trajectory->nodes[0].x.data());
  return AddAllElementEquations(model, trajectory, true, problem);
}

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_TESTING_PERIODIC_H_
