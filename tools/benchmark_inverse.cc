// Benchmarks of the periodic inverse solve (Google Benchmark, Release):
// the straight roll at n = 61 .. 100001 elements with the default solver,
// and the same runs across linear solvers, sparse libraries, trust-region
// strategies, threads and mesh sequencing.
//
//   build/bin/ifd_benchmark --benchmark_filter=... --benchmark_format=json
//
// Counters (per run of one whole solve, trims to convergence):
//   trim_s, tentative_s   the nodal trims; trims + filling the elements
//   sequencing_s          the coarse levels of mesh sequencing (if any)
//   solve_s               the periodic Newton solve on the final grid
//   iterations            Newton iterations on the final grid
//   jacobian_s_per_iter   Ceres Jacobian evaluation time / evaluations
//   linear_s_per_iter     Ceres linear solver time / linear solves
//   us_per_element_iter   (one Jacobian evaluation + one linear solve) / n
//   total_s               trims + sequencing + solve
//   peak_rss_mb           the process's peak resident set so far; run one
//                         case per process (tools/benchmark_table.py does)
//   converged             1 if the tolerance 1e-10 was reached
//   final_residual        |r|_inf at the end
//
// The newton_lu_* configurations are the square-system Newton of
// src/solvers/newton_lu.h (KLU or UMFPACK), one thread; there "Jacobian" is its
// own evaluation into the fixed pattern and "linear solve" the numeric LU and
// the solve. newton_block* is the same Newton with the element-block
// elimination of src/solvers/newton_block.h (Jacobian: the hand-derived element
// blocks and, fused with them, the forward elimination; linear solve: the
// back substitution). node_blocks: the Ceres path on the node-block layout
// of src/periodic/node_blocks.h.
#include <sys/resource.h>

#include <memory>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "glog/logging.h"
#include "ifd/direct/direct.h"
#include "ifd/inverse/inverse.h"
#include "ifd/io/data_paths.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/trim/trim.h"

namespace ifd {
namespace {

struct Config {
  const char* name;
  ceres::LinearSolverType linear_solver;
  ceres::SparseLinearAlgebraLibraryType library;
  ceres::TrustRegionStrategyType trust_region;
  int threads;           // 0: the InverseOptions default (automatic)
  int sequencing_above;  // -1: the InverseOptions default
  int max_n;             // skip larger grids (dense solvers)
  const char* solver = "ceres";
  SparseLu sparse_lu = SparseLu::kKlu;
  bool node_blocks = false;  // InverseOptions::node_blocks
  int coarsening = -1;       // -1: the InverseOptions default
};

const Config kConfigs[] = {
    {"default", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 0, -1, 1 << 30},
    {"sparse_schur_eigen", ceres::SPARSE_SCHUR, ceres::EIGEN_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30},
    {"sparse_schur_cxsparse", ceres::SPARSE_SCHUR, ceres::CX_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30},
    {"normal_cholesky_suitesparse", ceres::SPARSE_NORMAL_CHOLESKY,
     ceres::SUITE_SPARSE, ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30},
    {"normal_cholesky_eigen", ceres::SPARSE_NORMAL_CHOLESKY,
     ceres::EIGEN_SPARSE, ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30},
    {"normal_cholesky_cxsparse", ceres::SPARSE_NORMAL_CHOLESKY,
     ceres::CX_SPARSE, ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30},
    {"iterative_schur", ceres::ITERATIVE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30},
    {"dense_schur", ceres::DENSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 101},
    {"dense_qr", ceres::DENSE_QR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 61},
    {"dogleg", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE, ceres::DOGLEG, 1, -1,
     1 << 30},
    {"threads1", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30},
    // The node-block layout (src/periodic/node_blocks.h), one thread: compare
    // with threads1.
    {"node_blocks", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30, "ceres", SparseLu::kKlu, true},
    {"threads2", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 2, -1, 1 << 30},
    {"no_sequencing", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, 0, 1 << 30},
    {"sequencing_above_100", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, 100, 1 << 30},
    // Mesh sequencing's coarse grid 32 times coarser (8: the default).
    {"coarsening_32", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 0, -1, 1 << 30, "ceres", SparseLu::kKlu, false,
     32},
    // The square-system Newton (src/solvers/newton_lu.h), one thread.
    {"newton_lu_klu", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30, "newton_lu", SparseLu::kKlu},
    {"newton_lu_umfpack", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30, "newton_lu",
     SparseLu::kUmfpack},
    {"newton_lu_no_sequencing", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, 0, 1 << 30, "newton_lu", SparseLu::kKlu},
    // The element-block Newton (src/solvers/newton_block.h), one thread.
    {"newton_block", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30, "newton_block",
     SparseLu::kKlu},
    {"newton_block_no_sequencing", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, 0, 1 << 30, "newton_block", SparseLu::kKlu},
    {"newton_block_coarsening_32", ceres::SPARSE_SCHUR, ceres::SUITE_SPARSE,
     ceres::LEVENBERG_MARQUARDT, 1, -1, 1 << 30, "newton_block", SparseLu::kKlu,
     false, 32},
};

// --ifd_print_iterations (read before Google Benchmark's flags): print the
// Newton table of every solve.
bool print_iterations = false;

const AircraftModel& Model(AircraftData* aircraft_out = nullptr) {
  static AircraftData aircraft;
  static std::unique_ptr<AircraftModel> model;
  if (!model) {
    std::string error;
    CHECK(LoadAircraft(DefaultAircraftPath(), &aircraft, &error)) << error;
    model = MakeLinearAircraftModel(aircraft);
  }
  if (aircraft_out) *aircraft_out = aircraft;
  return *model;
}

double PeakRssMb() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

void BM_StraightRoll(benchmark::State& state, const Config& config) {
  const int n = static_cast<int>(state.range(0));
  if (n > config.max_n) {
    state.SkipWithError("grid too large for this solver");
    return;
  }
  AircraftData aircraft;
  const AircraftModel& model = Model(&aircraft);
  std::unique_ptr<Maneuver> maneuver =
      FindManeuver("straight_roll")->make(model, 6.0);
  InverseOptions options;
  options.print_iterations = print_iterations;
  options.solver = config.solver;
  options.sparse_lu = config.sparse_lu;
  options.node_blocks = config.node_blocks;
  options.linear_solver = config.linear_solver;
  options.sparse_library = config.library;
  options.trust_region = config.trust_region;
  if (config.threads > 0) options.threads = config.threads;
  if (config.sequencing_above >= 0) {
    options.sequencing_above = config.sequencing_above;
  }
  if (config.coarsening > 0) options.coarsening = config.coarsening;
  InverseSolution solution;
  for (auto _ : state) {
    std::string error;
    if (!SolveInverse(model, *maneuver, n, options, &solution, &error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    state.SetIterationTime(solution.tentative_seconds +
                           solution.sequencing_seconds +
                           solution.solve_seconds);
  }
  const double jac =
      solution.jacobian_seconds / std::max(solution.jacobian_evaluations, 1);
  const double lin =
      solution.linear_solver_seconds / std::max(solution.linear_solves, 1);
  state.counters["trim_s"] = solution.tentative.trim_seconds;
  state.counters["tentative_s"] = solution.tentative_seconds;
  state.counters["sequencing_s"] = solution.sequencing_seconds;
  state.counters["solve_s"] = solution.solve_seconds;
  state.counters["total_s"] = solution.tentative_seconds +
                              solution.sequencing_seconds +
                              solution.solve_seconds;
  state.counters["iterations"] = solution.iterations;
  state.counters["jacobian_s_per_iter"] = jac;
  state.counters["linear_s_per_iter"] = lin;
  // One Newton iteration = one Jacobian evaluation + one linear solve.
  state.counters["us_per_element_iter"] = 1e6 * (jac + lin) / n;
  state.counters["peak_rss_mb"] = PeakRssMb();
  state.counters["converged"] = solution.converged ? 1 : 0;
  state.counters["final_residual"] = solution.final_residual_max_norm;
}

// The direct problem: an aileron doublet (+-2 deg on [1, 3) s) from the
// level trim over 6 s, marched element by element or assembled.
void BM_Direct(benchmark::State& state, bool assembled) {
  const int n = static_cast<int>(state.range(0));
  const AircraftModel& model = Model();
  const SteadyCondition level = LevelFlight(model.reference_speed(), 0.0);
  TrimResult trim;
  DefaultTrimGuess(level, &trim.q, &trim.delta);
  std::string error;
  CHECK(SolveTrim(model, level, TrimOptions(), &trim, &error)) << error;
  const NodeState initial = MakeNodeState(
      model.body(), trim.q, Eigen::Vector3d::Zero(), trim.v_b, trim.omega_b);
  const std::vector<double> t = UniformGrid(6.0, n);
  std::vector<Eigen::Vector4d> controls(n, trim.delta);
  for (int i = 0; i < n; ++i) {
    const double tm = 0.5 * (t[i] + t[i + 1]);
    if (tm >= 1.0 && tm < 2.0) controls[i][0] += 2.0 * kDegree;
    if (tm >= 2.0 && tm < 3.0) controls[i][0] -= 2.0 * kDegree;
  }
  DirectOptions options;
  options.assembled = assembled;
  Trajectory trajectory;
  DirectReport report;
  for (auto _ : state) {
    if (!SolveDirect(model, t, controls, initial, options, &trajectory, &report,
                     &error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    state.SetIterationTime(report.seconds);
  }
  state.counters["newton_iterations"] = report.total_iterations;
}

void RegisterAll() {
  for (int n : {60, 480, 4800}) {
    for (bool assembled : {false, true}) {
      auto* b = benchmark::RegisterBenchmark(
          assembled ? "Direct/assembled" : "Direct/march",
          [assembled](benchmark::State& s) { BM_Direct(s, assembled); });
      b->Arg(n)->UseManualTime()->Unit(benchmark::kMillisecond);
      b->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
    }
  }
  const std::vector<int> grids = {61, 101, 1001, 10001, 100001};
  for (const Config& config : kConfigs) {
    for (int n : grids) {
      auto* b = benchmark::RegisterBenchmark(
          (std::string("StraightRoll/") + config.name).c_str(),
          [&config](benchmark::State& s) { BM_StraightRoll(s, config); });
      b->Arg(n)->UseManualTime()->Unit(benchmark::kMillisecond);
      b->Iterations(1)->Repetitions(n >= 100001 ? 1 : (n >= 10001 ? 3 : 5));
      b->ReportAggregatesOnly(true);
    }
  }
}

}  // namespace
}  // namespace ifd

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--ifd_print_iterations") {
      ifd::print_iterations = true;
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      break;
    }
  }
  ifd::RegisterAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
