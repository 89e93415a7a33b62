// Solves this example's level turn (level_turn.h) for the A-4D of the
// installed ifd with ifd's periodic inverse problem, then checks the
// solution by routes of its own: the bank about the flight path recomputed
// at every node with Eigen's quaternion (not the residual's formula), and
// the controls the same on every element (the discrete problem is
// invariant under the rotation by Omega dt about i_3 that maps each element
// onto the next). Exit 0 if it converges and both checks pass, 1 if not,
// 2 on bad input.
//   level_turn [aircraft.yaml [bank_deg [elements]]]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/inverse/inverse.h"
#include "ifd/model/force_laws.h"
#include "level_turn.h"

#ifndef LEVEL_TURN_AIRCRAFT
#define LEVEL_TURN_AIRCRAFT "a4d.yaml"
#endif

namespace {

// Bank of the wing axis about v_i [rad], as the residual defines it.
double FlightPathBank(const Eigen::Vector4d& q, const Eigen::Vector3d& v_i) {
  const Eigen::Quaterniond q_ib(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d e2_i = q_ib.normalized() * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = v_i.normalized();
  const Eigen::Vector3d h = Eigen::Vector3d::UnitZ().cross(u).normalized();
  return std::atan2(e2_i.dot(u.cross(h)), e2_i.dot(h));
}

}  // namespace

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  const std::string aircraft = argc > 1 ? argv[1] : LEVEL_TURN_AIRCRAFT;
  const double bank = (argc > 2 ? std::atof(argv[2]) : 30.0) * ifd::kDegree;
  const int n = argc > 3 ? std::atoi(argv[3]) : 61;
  if (!(bank > 0.0 && bank < 80.0 * ifd::kDegree)) {
    std::fprintf(stderr, "level_turn: the bank must be in (0, 80) deg\n");
    return 2;
  }

  std::unique_ptr<ifd::AircraftModel> model;
  std::string error;
  if (!ifd::LoadAircraftModel(aircraft, &model, &error)) {
    std::fprintf(stderr, "level_turn: %s\n", error.c_str());
    return 2;
  }
  const std::unique_ptr<ifd::Maneuver> maneuver =
      level_turn::MakeLevelTurn(model->reference_speed(), bank);
  const level_turn::LevelTurnMotion turn(model->reference_speed(), bank);
  if (!ifd::CheckPeriodicGrid(n, turn.period(), &error)) {
    std::fprintf(stderr, "level_turn: %s\n", error.c_str());
    return 2;
  }
  std::printf(
      "level_turn: %s, V = %.1f m/s, bank %.1f deg, turn rate %.4f deg/s, "
      "T = %.2f s, n = %d\n",
      model->name().c_str(), turn.speed(), bank / ifd::kDegree,
      turn.turn_rate() / ifd::kDegree, turn.period(), n);

  ifd::InverseOptions options;
  ifd::InverseSolution solution;
  if (!ifd::SolveInverse(*model, *maneuver, n, options, &solution, &error)) {
    std::fprintf(stderr, "level_turn: %s\n", error.c_str());
    return 1;
  }
  if (!solution.converged) {
    std::fprintf(stderr, "level_turn: not converged, |r|_inf = %.3e\n",
                 solution.final_residual_max_norm);
    return 1;
  }
  std::printf("converged in %d iterations, |r|_inf = %.3e\n",
              solution.iterations, solution.final_residual_max_norm);

  const ifd::Trajectory& traj = solution.trajectory;
  double bank_error = 0;
  for (int j = 0; j < traj.num_elements(); ++j) {
    const double mu = FlightPathBank(traj.nodes[j].q, turn.Velocity(traj.t[j]));
    bank_error = std::max(bank_error, std::abs(mu - bank));
  }
  double control_spread = 0;
  const std::vector<ifd::ControlInfo>& controls = model->controls();
  for (int k = 0; k < ifd::kNumControls; ++k) {
    double lo = traj.controls(0)[k], hi = lo;
    for (int i = 1; i < traj.num_elements(); ++i) {
      lo = std::min(lo, traj.controls(i)[k]);
      hi = std::max(hi, traj.controls(i)[k]);
    }
    control_spread = std::max(control_spread, hi - lo);
    std::printf("  %-10s %10.5f %s (spread over the turn %.1e)\n",
                controls[k].name.c_str(), lo / controls[k].display_scale,
                controls[k].display_unit.c_str(), hi - lo);
  }
  std::printf("  bank about the path: max error %.1e deg over the nodes\n",
              bank_error / ifd::kDegree);
  const bool ok = bank_error < 1e-6 && control_spread < 1e-6;
  std::printf("%s\n", ok ? "ok" : "FAILED: not a steady banked turn");
  return ok ? 0 : 1;
}
