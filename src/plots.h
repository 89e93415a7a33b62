// PNG plots of a solve with gnuplot (as the paper's Figs. 1-12): angle of
// attack, sideslip, aileron, elevator, rudder and thrust against time, the
// dynamic solution thick and the trimmed (tentative) solution thin.
#ifndef IFD_SRC_PLOTS_H_
#define IFD_SRC_PLOTS_H_

#include <string>
#include <vector>

#include "src/aircraft_model.h"

namespace ifd {

// The gnuplot script that reads elements.csv and trim_elements.csv in the
// current directory and writes the PNGs there: alpha.png, beta.png and one
// <control>.png per control (the airplane's throttle as thrust.png).
// Without `with_trims` only elements.csv is drawn (a marching method has no
// trimmed tentative solution).
std::string PlotScript(const std::string& title,
                       const std::vector<ControlInfo>& controls,
                       bool with_trims = true);

// Runs gnuplot on `script_name` inside `dir`: the gnuplot found on $PATH,
// started with posix_spawn in `dir` (no shell, so `dir` may hold any
// character), its output on stderr. Returns false with *error if gnuplot is
// missing, cannot start in `dir` or fails (the CSV outputs are unaffected).
bool RunGnuplot(const std::string& dir, const std::string& script_name,
                std::string* error);

}  // namespace ifd

#endif  // IFD_SRC_PLOTS_H_
