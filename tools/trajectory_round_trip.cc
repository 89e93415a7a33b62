// The round trip of a recorded trajectory (docs/validation.md section 7):
// the straight roll's controls (the periodic inverse solution at n elements)
// flown by the direct problem; the flown nodes written as a record (t, x, y, z,
// roll, pitch, heading: maneuvers/files/flight_record.h); Gaussian noise of
// sigma metres on x, y, z and sigma degrees on the three angles added
// (std::mt19937 seeded per case, so the table is reproducible); the record
// inverted as a redundant problem (6 outputs per node, 4 controls, the soft
// form with its default references 1 m and 1 deg) through the same reader and
// maneuver as --trajectory.
//
//   build/bin/ifd_round_trip --noise=0,0.1,1,10 --seeds=5 --elements=61
//       [--write_dir=out/records]
//
// Prints Markdown: per noise level the median over the seeds of the max and
// RMS control error (deg for the surfaces, throttle in fraction), the RMS
// deviation of the solution's path and attitude from the noisy record (what
// the least squares leaves) and from the noise-free flight (what it
// recovers), and the iterations (medians over the converged seeds; those
// that did not converge, or whose trims failed, are counted). --write_dir
// writes each record (record_<sigma>_<seed>.csv), for `ifd --trajectory=...`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

#include "Eigen/Geometry"
#include "gflags/gflags.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rotation.h"
#include "ifd/direct/direct.h"
#include "ifd/inverse/inverse.h"
#include "ifd/io/data_paths.h"
#include "ifd/maneuvers/files/flight_record.h"
#include "ifd/maneuvers/straight_roll.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/force_laws.h"

DEFINE_string(aircraft, ifd::DefaultAircraftPath().c_str(),
              "aircraft data file");
DEFINE_string(noise, "0,0.1,1,10",
              "noise levels sigma: metres on x, y, z and degrees on roll, "
              "pitch, heading");
DEFINE_string(rates, "0",
              "rate regularization references [deg/s] (0: none), each a row "
              "per noise level");
DEFINE_int32(seeds, 5, "noisy records per level (medians over them)");
DEFINE_int32(elements, 61, "grid of the straight roll and of the inverse");
DEFINE_string(write_dir, "", "where the records go (empty: none)");

namespace ifd {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::vector<double> ParseList(const std::string& text) {
  std::vector<double> values;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) values.push_back(std::stod(item));
  return values;
}

// The noisy record: sigma [m] on positions and sigma [deg] on the angles of
// every row but the first and the last: node 1 holds the translation gauge
// (its noise would only shift the whole path), and the last row is the same
// instant of the cycle as the first (one measurement of it; with its own
// noise, 10 deg on the angles would break the record's closure check).
std::string NoisyRecord(const Trajectory& flown, double sigma, int seed) {
  std::mt19937 rng(1000 + seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Trajectory noisy = flown;
  for (size_t j = 1; sigma > 0 && j + 1 < noisy.nodes.size(); ++j) {
    NodeState& node = noisy.nodes[j];
    Eigen::Vector3d e = QuaternionToEuler321(node.q.data());
    for (int k = 0; k < 3; ++k) node.x[k] += sigma * noise(rng);
    for (int k = 0; k < 3; ++k) e[k] += sigma * kDegree * noise(rng);
    Euler321ToQuaternion(e[0], e[1], e[2], node.q.data());
  }
  return FlightRecordCsv(noisy);
}

// RMS over the distinct nodes of the position [m] and attitude [deg]
// differences between a solution and a flight.
void NodeRms(const Trajectory& a, const Trajectory& b, double* position,
             double* angle) {
  double p = 0, q = 0;
  const int n = a.num_elements();
  for (int j = 1; j <= n; ++j) p += (a.nodes[j].x - b.nodes[j].x).squaredNorm();
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector4d& qa = a.nodes[j].q;
    const Eigen::Vector4d& qb = b.nodes[j].q;
    const double d =
        Eigen::Quaterniond(qa[0], qa[1], qa[2], qa[3])
            .angularDistance(Eigen::Quaterniond(qb[0], qb[1], qb[2], qb[3]));
    q += d * d;
  }
  *position = std::sqrt(p / n);
  *angle = std::sqrt(q / n) / kDegree;
}

// The noise-free flight: the straight roll's inverse solution at n
// elements (its controls in *controls) flown by the direct problem; false
// with the message printed when either fails.
bool FlyStraightRoll(const AircraftModel& model, int n,
                     const InverseOptions& options,
                     std::vector<Eigen::Vector4d>* controls,
                     Trajectory* flown) {
  std::string error;
  const std::unique_ptr<Maneuver> roll = MakeStraightRoll(
      model.reference_speed(), StraightRollMotion::kDefaultPeriod);
  InverseSolution nominal;
  if (!SolveInverse(model, *roll, n, options, &nominal, &error) ||
      !nominal.converged) {
    std::fprintf(stderr, "straight roll: %s\n", error.c_str());
    return false;
  }
  for (int i = 0; i < n; ++i)
    controls->push_back(nominal.trajectory.controls(i));
  DirectReport direct;
  if (!SolveDirect(model, nominal.trajectory.t, *controls,
                   nominal.trajectory.nodes[0], DirectOptions(), flown, &direct,
                   &error)) {
    std::fprintf(stderr, "direct problem: %s\n", error.c_str());
    return false;
  }
  return true;
}

// The title and the header of the Markdown table.
void PrintHeader(const std::vector<ControlInfo>& info, int n) {
  std::printf(
      "Straight roll, T = %g s, n = %d: controls flown by the direct problem, "
      "the nodes recorded with noise, inverted (soft form, 6 outputs per "
      "node); medians over %d seeds\n\n",
      StraightRollMotion::kDefaultPeriod, n, FLAGS_seeds);
  std::printf("| sigma [m, deg] | rate ref [deg/s] |");
  for (const ControlInfo& c : info) {
    std::printf(" %s max [%s] | %s RMS |", c.name.c_str(),
                c.display_unit.empty() ? "-" : c.display_unit.c_str(),
                c.name.c_str());
  }
  std::printf(
      " path/attitude RMS vs record [m, deg] | vs noise-free flight [m, deg] | "
      "iterations |\n|---|");
  for (size_t k = 0; k < info.size(); ++k) std::printf("---|---|");
  std::printf("---|---|---|---|\n");
}

// The figures of the converged seeds of one noise level and rate.
struct LevelFigures {
  std::vector<std::vector<double>> max{kNumControls}, rms{kNumControls};
  std::vector<double> rec_p, rec_a, true_p, true_a, iterations;
};

// A converged inversion's figures: the control errors against the flown
// controls, the node deviations from the noisy record (parsed back into a
// trajectory's nodes) and from the noise-free flight.
void AddFigures(const InverseSolution& back, const FlightRecord& record,
                const Trajectory& flown,
                const std::vector<Eigen::Vector4d>& controls,
                const std::vector<ControlInfo>& info, int n,
                LevelFigures* figures) {
  for (int k = 0; k < kNumControls; ++k) {
    double m = 0, s = 0;
    for (int i = 0; i < n; ++i) {
      const double d = back.trajectory.controls(i)[k] - controls[i][k];
      m = std::max(m, std::abs(d));
      s += d * d;
    }
    figures->max[k].push_back(m / info[k].display_scale);
    figures->rms[k].push_back(std::sqrt(s / n) / info[k].display_scale);
  }
  Trajectory noisy = flown;
  for (int j = 0; j <= n; ++j) {
    noisy.nodes[j].x = Eigen::Vector3d(record.value[kX][j], record.value[kY][j],
                                       record.value[kZ][j]);
    Euler321ToQuaternion(record.value[kRoll][j], record.value[kPitch][j],
                         record.value[kHeading][j], noisy.nodes[j].q.data());
  }
  double p, a;
  NodeRms(back.trajectory, noisy, &p, &a);
  figures->rec_p.push_back(p);
  figures->rec_a.push_back(a);
  NodeRms(back.trajectory, flown, &p, &a);
  figures->true_p.push_back(p);
  figures->true_a.push_back(a);
  figures->iterations.push_back(back.iterations);
}

// One seed of a noise level: the noisy record (written with --write_dir),
// read back and inverted with the rate regularization `rate`; the figures
// when it converged. False when the record cannot be read (exit 1).
bool InvertSeed(const AircraftModel& model, const Trajectory& flown,
                const std::vector<Eigen::Vector4d>& controls, double sigma,
                double rate, int seed, const InverseOptions& options,
                LevelFigures* figures) {
  const int n = FLAGS_elements;
  std::string error;
  const std::string csv = NoisyRecord(flown, sigma, seed);
  char name[64];
  std::snprintf(name, sizeof(name), "record_%g_%d.csv", sigma, seed);
  if (!FLAGS_write_dir.empty()) {
    std::ofstream(FLAGS_write_dir + "/" + name) << csv;
  }
  FlightRecord record;
  std::unique_ptr<Maneuver> maneuver;
  InverseSolution back;
  if (!ParseFlightRecord(csv, name, &record, &error) ||
      (maneuver = MakeRecordedManeuver(model, record, &error)) == nullptr) {
    std::fprintf(stderr, "sigma %g seed %d: %s\n", sigma, seed, error.c_str());
    return false;
  }
  Specification spec = maneuver->specification();
  spec.rate_regularization.fill(rate * kDegree);
  maneuver->set_specification(spec);
  if (!SolveInverse(model, *maneuver, n, options, &back, &error)) {
    std::fprintf(stderr, "sigma %g, rate %g, seed %d: failed (%s)\n", sigma,
                 rate, seed, error.c_str());
    return true;
  }
  if (!back.converged) {
    std::fprintf(stderr, "sigma %g, rate %g, seed %d: did not converge (%s)\n",
                 sigma, rate, seed, back.ceres_message.c_str());
    return true;
  }
  AddFigures(back, record, flown, controls, model.controls(), n, figures);
  return true;
}

// The table's row of a noise level and rate: the medians over its seeds.
void PrintRow(double sigma, double rate, int seeds,
              const LevelFigures& figures) {
  std::printf("| %g | %g |", sigma, rate);
  if (figures.iterations.empty()) {
    for (int k = 0; k < kNumControls; ++k) std::printf(" - | - |");
    std::printf(" - | - | not converged or failed (%d of %d) |\n", seeds,
                seeds);
    return;
  }
  for (int k = 0; k < kNumControls; ++k) {
    std::printf(" %.3g | %.3g |", Median(figures.max[k]),
                Median(figures.rms[k]));
  }
  std::printf(" %.3g, %.3g | %.3g, %.3g | %g", Median(figures.rec_p),
              Median(figures.rec_a), Median(figures.true_p),
              Median(figures.true_a), Median(figures.iterations));
  const int failed = seeds - static_cast<int>(figures.iterations.size());
  if (failed > 0)
    std::printf(" (%d of %d not converged or failed)", failed, seeds);
  std::printf(" |\n");
  std::fflush(stdout);
}

int Main() {
  std::unique_ptr<AircraftModel> model;
  std::string error;
  if (!LoadAircraftModel(FLAGS_aircraft, &model, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  const int n = FLAGS_elements;
  InverseOptions options;
  options.print_iterations = false;
  std::vector<Eigen::Vector4d> controls;
  Trajectory flown;
  if (!FlyStraightRoll(*model, n, options, &controls, &flown)) return 1;
  PrintHeader(model->controls(), n);
  for (double sigma : ParseList(FLAGS_noise)) {
    for (double rate : ParseList(FLAGS_rates)) {
      const int seeds = sigma > 0 ? FLAGS_seeds : 1;
      LevelFigures figures;
      for (int seed = 0; seed < seeds; ++seed) {
        if (!InvertSeed(*model, flown, controls, sigma, rate, seed, options,
                        &figures)) {
          return 1;
        }
      }
      PrintRow(sigma, rate, seeds, figures);
    }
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
