// The report step of every problem: the console tables, summary.json (with
// nlohmann::json), the CSV files and the plots. The runners of src/run_*.cc
// call these and nothing else prints results or writes files.
#ifndef IFD_REPORT_REPORT_H_
#define IFD_REPORT_REPORT_H_

#include <map>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/direct/direct.h"
#include "ifd/direct/validation.h"
#include "ifd/inverse/continuation.h"
#include "ifd/inverse/inverse.h"
#include "ifd/io/files.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/report/plots.h"
#include "ifd/report/run_options.h"
#include "ifd/trim/trim.h"
#include "nlohmann/json.hpp"

namespace ifd {

using Json = nlohmann::ordered_json;
using OutputFiles = std::map<std::string, std::string>;  // name -> contents

// The trim table on stdout, in the aircraft's control names and units.
void PrintTrim(const AircraftModel& model, const SteadyCondition& condition,
               const TrimResult& trim);

// Control extremes over the elements of a trajectory.
struct ControlExtremes {
  Eigen::Vector4d min = Eigen::Vector4d::Constant(1e300);
  Eigen::Vector4d max = Eigen::Vector4d::Constant(-1e300);
};
ControlExtremes FindControlExtremes(const Trajectory& trajectory);

// Everything the inverse report shows.
struct InverseReport {
  const RunOptions* options = nullptr;
  const AircraftModel* model = nullptr;
  const Maneuver* maneuver = nullptr;
  int elements = 0;
  double period = 0;
  const InverseSolution* solution = nullptr;
  const ValidationReport* validation = nullptr;  // nullptr: not validated
  // The amplitude continuation's steps (nullptr or empty: none).
  const std::vector<ContinuationStep>* continuation = nullptr;
  ControlExtremes extremes;
  // Per control its limits and the time on them.
  std::vector<ControlLimitUse> limit_use;
};

// Warns on stderr where a fraction control (the throttle) leaves [0, 1].
void WarnControlExtremes(const InverseReport& report);
// The header line before the solve, and the summary lines after it.
void PrintInverseStart(const InverseReport& report);
void PrintInverseSummary(const InverseReport& report);
Json InverseSummaryJson(const InverseReport& report, double total_seconds);
// A maneuver between two trims (src/report/two_point_report.cc): the
// lines of its boundary analysis and end states, and summary.json's
// "two_point" (its "form": TwoPointFormName).
void PrintTwoPointSummary(const InverseReport& report);
// "split", "initial_value", or "soft" (the soft form: both end states
// held).
std::string TwoPointFormName(const Maneuver& maneuver);
Json TwoPointJson(const InverseReport& report);
// summary.json's "specification": the form, the prescribed
// outputs' max and RMS deviations, per control its limits and the seconds
// on each.
Json SpecificationJson(const InverseReport& report);
// outputs.csv: per prescribed output and residual block, its time and the
// norm of its deviation in the output's display unit.
std::string OutputsCsv(const InverseReport& report);
// nodes.csv, elements.csv, trim_nodes.csv, trim_elements.csv, path.csv,
// summary.json, in the soft form outputs.csv, with limits applied
// limits.csv and, with --plots, plots.gp (the control plots and the path
// picture path.png).
OutputFiles InverseFiles(const InverseReport& report, const Json& summary);

// The prescribed path at the times t: ReferenceMotion::Position where the
// maneuver prescribes one, else x0 plus the integral of the reference
// velocity; s is the distance along it, the integral of the reference
// speed (composite Simpson, 16 intervals per step of t).
struct PrescribedPath {
  bool given = false;  // Position prescribed (else integrated)
  std::vector<Eigen::Vector3d> x;
  std::vector<double> s;
};
PrescribedPath SamplePrescribedPath(const ReferenceMotion& reference,
                                    const std::vector<double>& t,
                                    const Eigen::Vector3d& x0);

// path.csv, one row per node j = 1..n+1 [s, m]:
//   node,t,s,x_prescribed,y_prescribed,z_prescribed,x,y,z
// (x, y, z the solution's node positions), and with `flown` (the
// validation's continuous 6-DOF positions at t_j)
//   ...,x_flown,y_flown,z_flown.
// *box, if given, is the box of all of them (for PathPlotScript).
std::string PathCsv(const PrescribedPath& prescribed,
                    const Trajectory& solution,
                    const std::vector<Eigen::Vector3d>* flown,
                    PathBox* box = nullptr);

// path.csv of an inverse run: the maneuver's prescribed path from the
// solution's first node, the solution and, where `validation` has it, the
// continuous 6-DOF flight.
std::string InversePathCsv(const Maneuver& maneuver, const Trajectory& solution,
                           const ValidationReport* validation, PathBox* box);

// The direct problem's report.
struct DirectRunReport {
  const RunOptions* options = nullptr;
  const AircraftModel* model = nullptr;
  const Trajectory* trajectory = nullptr;
  const DirectReport* direct = nullptr;
};
void PrintDirectSummary(const DirectRunReport& report);
Json DirectSummaryJson(const DirectRunReport& report, double total_seconds);
OutputFiles DirectFiles(const DirectRunReport& report, const Json& summary);

// Writes the files into the opened output folder's staging folder, then,
// if `plots`, runs gnuplot on plots.gp there (a failure there is a warning:
// the files stand, half-drawn plots are removed), and commits the folder as
// a whole (OutputFolder, src/io/files.h).
bool WriteOutput(OutputFolder* folder, const OutputFiles& files, bool plots,
                 std::string* error);

}  // namespace ifd

#endif  // IFD_REPORT_REPORT_H_
