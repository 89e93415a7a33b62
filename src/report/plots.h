// PNG plots of a solve with gnuplot (as the paper's Figs. 1-12): angle of
// attack, sideslip, aileron, elevator, rudder and thrust against time, the
// dynamic solution thick and the trimmed (tentative) solution thin.
#ifndef IFD_REPORT_PLOTS_H_
#define IFD_REPORT_PLOTS_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// The gnuplot script that reads elements.csv and trim_elements.csv in the
// current directory and writes the PNGs there: alpha.png, beta.png and one
// <control>.png per control (the airplane's throttle as thrust.png).
// Without `with_trims` only elements.csv is drawn (a marching method has no
// trimmed tentative solution).
std::string PlotScript(const std::string& title,
                       const std::vector<ControlInfo>& controls,
                       bool with_trims = true);

// The box the path picture shows (all the paths of path.csv): positions
// [m] and the largest distance along the prescribed path [m].
struct PathBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  double s_max = 0;
  bool flown = false;  // path.csv has the flown path's columns
};

// The gnuplot script that reads path.csv (src/report/report.h) in the current
// directory and writes path.png: the top view (y, i_2, east, to the right;
// x, i_1, north, up; as seen from above, equal scales) and the side view
// (altitude -z against the distance s along the prescribed path), the
// prescribed path thin, the solution's nodes thick and, with `box.flown`,
// the continuous 6-DOF flight of the validation dashed. The ranges are set
// from `box` (a straight path has no width: no empty-range warnings).
std::string PathPlotScript(const std::string& title, const PathBox& box);

// Runs gnuplot on `script_name` inside `dir`: the gnuplot found on $PATH,
// started with posix_spawn in `dir` (no shell, so `dir` may hold any
// character), its output on stderr. Returns false with *error if gnuplot is
// missing, cannot start in `dir` or fails (the CSV outputs are unaffected).
bool RunGnuplot(const std::string& dir, const std::string& script_name,
                std::string* error);

}  // namespace ifd

#endif  // IFD_REPORT_PLOTS_H_
