// Grid refinement study of an inverse solution (docs/validation.md section 2):
//  1. the deviation of the continuous 6-DOF flight of the computed controls
//     from the inverse trajectory, for n, 2n-1, ... (second order in dt);
//  2. the convergence of the control histories: the max difference between
//     the controls at n and at 2n+1 (the fine history linearly interpolated
//     at the coarse element mid-times).
//
//   build/bin/ifd_refinement --maneuver=straight_roll --grids=61,121,241,481
//       --chain=31,63,127,255,511
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <vector>

#include "gflags/gflags.h"
#include "glog/logging.h"
#include "ifd/direct/validation.h"
#include "ifd/inverse/inverse.h"
#include "ifd/io/data_paths.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"

DEFINE_string(maneuver, "straight_roll", "maneuver name");
DEFINE_string(aircraft, ifd::DefaultAircraftPath().c_str(),
              "aircraft data file");
DEFINE_string(grids, "61,121,241,481", "element counts for the deviation");
DEFINE_string(chain, "31,63,127,255,511",
              "element counts n, 2n+1, ... for the control convergence");

namespace {

std::vector<int> ParseList(const std::string& text) {
  std::vector<int> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) values.push_back(std::stoi(item));
  return values;
}

bool Solve(const ifd::AircraftModel& model, const ifd::Maneuver& maneuver,
           int n, ifd::InverseSolution* solution) {
  ifd::InverseOptions options;
  options.print_iterations = false;
  std::string error;
  if (!ifd::SolveInverse(model, maneuver, n, options, solution, &error) ||
      !solution->converged) {
    std::fprintf(stderr, "ifd_refinement: n = %d: %s\n", n,
                 error.empty() ? "not converged" : error.c_str());
    return false;
  }
  return true;
}

// Control k of the trajectory at time t, linear between element mid-times.
double ControlAt(const ifd::Trajectory& traj, int k, double t) {
  const int n = traj.num_elements();
  auto mid = [&](int i) { return 0.5 * (traj.t[i] + traj.t[i + 1]); };
  if (t <= mid(0)) return traj.controls(0)[k];
  if (t >= mid(n - 1)) return traj.controls(n - 1)[k];
  int i = 0;
  while (mid(i + 1) < t) ++i;
  const double s = (t - mid(i)) / (mid(i + 1) - mid(i));
  return (1 - s) * traj.controls(i)[k] + s * traj.controls(i + 1)[k];
}

}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  ifd::AircraftData aircraft;
  std::string error;
  if (!ifd::LoadAircraft(FLAGS_aircraft, &aircraft, &error)) {
    std::fprintf(stderr, "ifd_refinement: %s\n", error.c_str());
    return 2;
  }
  const ifd::ManeuverInfo* info = ifd::FindManeuver(FLAGS_maneuver);
  if (info == nullptr) {
    std::fprintf(stderr, "ifd_refinement: unknown maneuver %s\n",
                 FLAGS_maneuver.c_str());
    return 2;
  }
  auto model = ifd::MakeLinearAircraftModel(aircraft);
  auto maneuver = info->make(*model, info->default_period);

  std::printf(
      "Continuous 6-DOF flight of the computed controls vs the "
      "inverse solution (%s):\n\n",
      FLAGS_maneuver.c_str());
  std::printf(
      "| n | dt [s] | max position dev. [m] | ratio | max attitude "
      "dev. [deg] | ratio | direct-problem dev. [m] |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  double previous_x = 0, previous_a = 0;
  for (int n : ParseList(FLAGS_grids)) {
    ifd::InverseSolution solution;
    if (!Solve(*model, *maneuver, n, &solution)) return 1;
    ifd::ValidationReport report;
    if (!ifd::ValidateByFlying(*model, solution.trajectory, &report, &error)) {
      std::fprintf(stderr, "ifd_refinement: %s\n", error.c_str());
      return 1;
    }
    const double dx = report.continuous.max_position;
    const double da = report.continuous.max_attitude / ifd::kDegree;
    char rx[16] = "", ra[16] = "";
    if (previous_x > 0) {
      std::snprintf(rx, sizeof(rx), "%.2f", previous_x / dx);
      std::snprintf(ra, sizeof(ra), "%.2f", previous_a / da);
    }
    std::printf("| %d | %.4f | %.4e | %s | %.4e | %s | %.1e |\n", n,
                maneuver->period() / n, dx, rx, da, ra,
                report.direct.max_position);
    previous_x = dx;
    previous_a = da;
  }

  std::printf(
      "\nControl histories at n against 2n+1 (max over the "
      "maneuver, fine history interpolated at coarse mid-times):\n\n");
  std::printf(
      "| n -> 2n+1 | aileron [deg] | elevator [deg] | rudder [deg] | "
      "throttle [-] |\n|---|---|---|---|---|\n");
  std::vector<int> chain = ParseList(FLAGS_chain);
  std::unique_ptr<ifd::InverseSolution> coarse;
  for (int n : chain) {
    auto fine = std::make_unique<ifd::InverseSolution>();
    if (!Solve(*model, *maneuver, n, fine.get())) return 1;
    if (coarse) {
      const ifd::Trajectory& c = coarse->trajectory;
      double diff[4] = {0, 0, 0, 0};
      for (int i = 0; i < c.num_elements(); ++i) {
        const double tm = 0.5 * (c.t[i] + c.t[i + 1]);
        for (int k = 0; k < 4; ++k) {
          diff[k] = std::max(
              diff[k],
              std::abs(c.controls(i)[k] - ControlAt(fine->trajectory, k, tm)));
        }
      }
      std::printf("| %d -> %d | %.3e | %.3e | %.3e | %.3e |\n",
                  c.num_elements(), n, diff[0] / ifd::kDegree,
                  diff[1] / ifd::kDegree, diff[2] / ifd::kDegree, diff[3]);
    }
    coarse = std::move(fine);
  }
  return 0;
}
