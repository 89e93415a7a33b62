// The three inverse methods side by side (the paper's Figs. 3-5): the
// periodic time elements, the differentiation method and the integration
// method on one maneuver and grid, their control histories as data and as
// overlay plots. Behind `ifd --compare` (RunCompare) and the refinement
// tool tools/method_comparison.cc.
#ifndef IFD_APP_COMPARE_H_
#define IFD_APP_COMPARE_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/app/run.h"
#include "ifd/baselines/marching.h"
#include "ifd/core/trajectory.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// The methods, in the order they are compared.
const std::vector<std::string>& ComparedMethods();

// One solve of one method: the trajectory (complete or not), the control
// history to plot (t, controls) and, when it did not complete, why.
struct MethodRun {
  bool ok = false;
  std::string failure;
  Trajectory trajectory;
  std::vector<double> t;                  // [s]
  std::vector<Eigen::Vector4d> controls;  // at t
  double seconds = 0;
};

// Runs `method` ("time_elements", "differentiation" or "integration") on
// n elements or steps. True when it completed.
bool RunMethod(const std::string& method, const AircraftModel& model,
               const Maneuver& maneuver, int n, const MarchingOptions& marching,
               MethodRun* run);

// Control k of a run at time t, linear between samples, clamped.
double ControlAt(const MethodRun& run, int k, double t);

// t and the controls in display units, with the aircraft's control names:
// "t,<name>_<unit>,...".
std::string OverlayCsv(const MethodRun& run,
                       const std::vector<ControlInfo>& controls);
// The gnuplot script drawing compare_<control>.png for every control from
// compare_<method>.csv.
std::string OverlayScript(const std::string& title, int n,
                          const std::vector<ControlInfo>& controls);

// --compare: the three methods on --maneuver at --elements, into
// --output_dir: compare_<method>.csv, compare.gp and its PNGs, summary.json
// (each method's result, where a march stopped and why). Exit 0 when the
// time elements converged (a baseline that stops is a result, reported),
// 1 when they did not, 2 on bad input.
// The maneuver that a marching run (--method) or --compare names: a C++
// maneuver, or a maneuver file (--maneuver_file, or a shipped one by
// --maneuver) with a known period, periodic or between two trims; its
// default period and n.
struct MarchedManeuver {
  const ManeuverInfo* info = nullptr;
  std::unique_ptr<ManeuverFile> file;
  double period = 0;
  int elements = 0;
};
bool FindMarchedManeuver(const RunOptions& options, MarchedManeuver* m,
                         std::string* error);
// The aircraft file it flies: --aircraft, or without it a file's own.
std::string MarchedAircraft(const RunOptions& options,
                            const MarchedManeuver& m);
// The maneuver for `model` over `period`; nullptr with *error.
std::unique_ptr<Maneuver> MakeMarchedManeuver(const MarchedManeuver& m,
                                              const AircraftModel& model,
                                              double period,
                                              std::string* error);

int RunCompare(const RunOptions& options);

}  // namespace ifd

#endif  // IFD_APP_COMPARE_H_
