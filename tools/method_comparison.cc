// The three inverse methods on one maneuver (docs/validation.md section 5,
// docs/baselines.md; the paper's Figs. 3-5 and its convergence statement):
// ifd's periodic time elements, the differentiation method (Kato & Sugiura
// 1986) and the integration method (Hess, Gao & Wang 1991), on the same
// aircraft model and grids.
//
//   build/bin/ifd_method_comparison --maneuver=straight_roll
//       --grids=61,121,241,481 --overlay_n=61 --output_dir=out/methods
//
// Prints Markdown: per grid and method the max |control| of each surface,
// the max deviation from the finest time-element solution (linear in time
// between the reference's element mid-times, at the method's element
// mid-times), the continuous 6-DOF flight of the method's controls from its
// own initial state against its own trajectory (ValidateByFlying), and the
// median time per solve over --repeats solves in this process. A march that
// stops is reported with where and why. Writes the overlay data of
// n = --overlay_n (one CSV per method, controls in deg against time; the
// marches' nodal controls up to where they stopped) and overlay.gp, and runs
// gnuplot on it (aileron.png, elevator.png, rudder.png).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

#include "gflags/gflags.h"
#include "glog/logging.h"
#include "ifd/app/compare.h"
#include "ifd/baselines/differentiation.h"
#include "ifd/baselines/integration.h"
#include "ifd/direct/validation.h"
#include "ifd/inverse/inverse.h"
#include "ifd/io/data_paths.h"
#include "ifd/io/files.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/report/plots.h"

DEFINE_string(maneuver, "straight_roll", "maneuver name");
DEFINE_string(aircraft, ifd::DefaultAircraftPath().c_str(),
              "aircraft data file");
DEFINE_double(period, 0, "maneuver period T [s]; 0: the maneuver's default");
DEFINE_string(grids, "61,121,241,481", "numbers of steps/elements n");
DEFINE_int32(overlay_n, 61, "grid of the overlay data (0: none)");
DEFINE_string(output_dir, "", "where the overlay data go (empty: none)");
DEFINE_int32(repeats, 5, "solves per method and grid for the median time");
DEFINE_bool(zero_direct_control_forces, false,
            "linear-derivatives aircraft only: set CLde = CYda = CYdr = 0 "
            "(the surfaces then give moments only: no zero dynamics)");
DEFINE_int32(difference_order, 2,
             "differentiation method: order of the backward differences");

namespace ifd {
namespace {

std::vector<int> ParseList(const std::string& text) {
  std::vector<int> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) values.push_back(std::stoi(item));
  return values;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The aircraft of --aircraft, with --zero_direct_control_forces the
// linear-derivatives model without the surfaces' forces.
bool LoadComparedModel(std::unique_ptr<AircraftModel>* model) {
  std::string error;
  if (FLAGS_zero_direct_control_forces) {
    AircraftData data;
    if (!LoadAircraft(FLAGS_aircraft, &data, &error)) {
      std::fprintf(stderr, "ifd_method_comparison: %s\n", error.c_str());
      return false;
    }
    data.coefficients.CLde = data.coefficients.CYda = 0;
    data.coefficients.CYdr = 0;
    *model = MakeLinearAircraftModel(data);
  } else if (!LoadAircraftModel(FLAGS_aircraft, model, &error)) {
    std::fprintf(stderr, "ifd_method_comparison: %s\n", error.c_str());
    return false;
  }
  return true;
}

// The table's row of one method on one grid: --repeats solves for the
// median time, the amplitudes and the deviations from the reference, the
// flight of its controls; a march that stopped adds a note.
void PrintRow(const std::string& method, int n, const AircraftModel& model,
              const Maneuver& maneuver, const MarchingOptions& marching,
              const MethodRun& reference, std::vector<std::string>* notes) {
  MethodRun run;
  std::vector<double> times;
  for (int r = 0; r < std::max(1, FLAGS_repeats); ++r) {
    RunMethod(method, model, maneuver, n, marching, &run);
    times.push_back(run.seconds);
  }
  double amplitude[3] = {0, 0, 0}, deviation[3] = {0, 0, 0};
  for (size_t i = 0; i < run.t.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      amplitude[c] = std::max(amplitude[c], std::abs(run.controls[i][c]));
      deviation[c] = std::max(
          deviation[c],
          std::abs(run.controls[i][c] - ControlAt(reference, c, run.t[i])));
    }
  }
  char flown[96] = "-";
  if (run.ok) {
    ValidationReport validation;
    std::string error;
    if (ValidateByFlying(model, run.trajectory, &validation, &error)) {
      std::snprintf(flown, sizeof(flown), "%.3g, %.3g",
                    validation.continuous.max_position,
                    validation.continuous.max_attitude / kDegree);
    } else {
      std::snprintf(flown, sizeof(flown), "flight failed");
    }
  }
  std::string result = "completed";
  if (!run.ok) {
    result = "stopped (note " + std::to_string(notes->size() + 1) + ")";
    notes->push_back(std::string(method) + ", n = " + std::to_string(n) + ": " +
                     run.failure);
  }
  std::printf(
      "| %s | %d | %.4f | %.3g, %.3g, %.3g | %.3g, %.3g, %.3g | %s | "
      "%.2f | %s |\n",
      method.c_str(), n, maneuver.period() / n, amplitude[0] / kDegree,
      amplitude[1] / kDegree, amplitude[2] / kDegree, deviation[0] / kDegree,
      deviation[1] / kDegree, deviation[2] / kDegree, flown,
      1e3 * Median(times), result.c_str());
  std::fflush(stdout);
}

// The overlay data of n = --overlay_n into --output_dir (one CSV per
// method and overlay.gp) and gnuplot's PNGs (a gnuplot failure is a
// warning); false when the files cannot be written.
bool WriteOverlay(const AircraftModel& model, const Maneuver& maneuver,
                  const MarchingOptions& marching) {
  std::map<std::string, std::string> files;
  for (const std::string& method : ComparedMethods()) {
    MethodRun run;
    RunMethod(method, model, maneuver, FLAGS_overlay_n, marching, &run);
    files["compare_" + method + ".csv"] = OverlayCsv(run, model.controls());
  }
  files["overlay.gp"] =
      OverlayScript(maneuver.name(), FLAGS_overlay_n, model.controls());
  std::string error;
  if (!WriteFiles(FLAGS_output_dir, files, &error)) {
    std::fprintf(stderr, "ifd_method_comparison: %s\n", error.c_str());
    return false;
  }
  if (!RunGnuplot(FLAGS_output_dir, "overlay.gp", &error)) {
    std::fprintf(stderr, "ifd_method_comparison: warning: %s\n", error.c_str());
  }
  std::printf(
      "\nwrote %s/compare_{time_elements,differentiation,integration}.csv, "
      "overlay.gp and the PNGs\n",
      FLAGS_output_dir.c_str());
  return true;
}

int Main() {
  MarchingOptions marching;
  marching.difference_order = FLAGS_difference_order;
  std::unique_ptr<AircraftModel> model;
  if (!LoadComparedModel(&model)) return 2;
  const ManeuverInfo* info = FindManeuver(FLAGS_maneuver);
  if (info == nullptr) {
    std::fprintf(stderr, "ifd_method_comparison: unknown maneuver %s\n",
                 FLAGS_maneuver.c_str());
    return 2;
  }
  const std::unique_ptr<Maneuver> maneuver = info->make(
      *model, FLAGS_period > 0 ? FLAGS_period : info->default_period);
  const std::vector<int> grids = ParseList(FLAGS_grids);
  const int finest = *std::max_element(grids.begin(), grids.end());
  MethodRun reference;
  if (!RunMethod("time_elements", *model, *maneuver, finest, marching,
                 &reference)) {
    std::fprintf(stderr, "ifd_method_comparison: reference n = %d: %s\n",
                 finest, reference.failure.c_str());
    return 1;
  }

  std::printf(
      "%s, T = %g s; deviation from the time elements at n = %d; flown: "
      "continuous 6-DOF (DOPRI5) flight of the method's controls from its "
      "initial state against its own trajectory; time: median of %d "
      "solves.\n\n",
      maneuver->name().c_str(), maneuver->period(), finest, FLAGS_repeats);
  std::printf(
      "| method | n | dt [s] | max \\|da\\|, \\|de\\|, \\|dr\\| [deg] (*) | "
      "dev. from finest TE da, de, dr [deg] (*) | flown dev. [m], [deg] | "
      "time per solve [ms] (**) | result "
      "|\n|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> notes;
  for (const std::string& method : ComparedMethods()) {
    for (int n : grids) {
      PrintRow(method, n, *model, *maneuver, marching, reference, &notes);
    }
  }
  std::printf(
      "\n(*) for a march that stopped: over its history up to the stop. "
      "(**) for a march that stopped: the time to the stop.\n\n");
  for (size_t i = 0; i < notes.size(); ++i) {
    std::printf("%zu. %s\n", i + 1, notes[i].c_str());
  }
  if (FLAGS_overlay_n > 0 && !FLAGS_output_dir.empty() &&
      !WriteOverlay(*model, *maneuver, marching)) {
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace ifd

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  return ifd::Main();
}
