#include "ifd/study/sweep.h"

#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <thread>

#include "ceres/rotation.h"
#include "glog/logging.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/stopwatch.h"
#include "ifd/core/text.h"
#include "ifd/element/time_element.h"
#include "ifd/periodic/periodic_scales.h"
#include "ifd/periodic/problem_checks.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/force_laws.h"
#include "ifd/solvers/solver_util.h"
#include "ifd/trim/tentative.h"

namespace ifd {

std::vector<double> EffectiveValues(const SweepContext& context,
                                    const SweepCase& c) {
  std::vector<double> values = c.values;
  for (size_t p = 0; p < values.size(); ++p) {
    if (!std::isnan(values[p])) continue;
    const SweepParameter& parameter = context.spec->parameters[p];
    switch (parameter.kind) {
      case SweepParameterKind::kPeriod:
        values[p] = context.period;
        break;
      case SweepParameterKind::kElements:
        values[p] = context.elements;
        break;
      case SweepParameterKind::kAircraftKey: {
        std::string error;
        ReadYamlNumber(context.aircraft_text, parameter.key, &values[p],
                       &error);  // checked when the sweep loads
        break;
      }
      case SweepParameterKind::kManeuverKey: {
        std::string error;
        ReadYamlNumber(context.maneuver_text, parameter.key, &values[p], &error,
                       "maneuver file");  // checked when it loads
        break;
      }
    }
  }
  return values;
}

Trajectory ContinuationStart(const Trajectory& trims,
                             const Trajectory& previous_trims,
                             const Trajectory& previous_solution,
                             const Eigen::Matrix3d& inertia) {
  CHECK_EQ(trims.num_elements(), previous_trims.num_elements());
  CHECK_EQ(trims.num_elements(), previous_solution.num_elements());
  Trajectory start = trims;
  for (size_t j = 0; j < start.nodes.size(); ++j) {
    NodeState& node = start.nodes[j];
    const NodeState& a = previous_solution.nodes[j];
    const NodeState& b = previous_trims.nodes[j];
    // q = (q_a q_b^*) q_trims: the predecessor's attitude correction.
    const double b_conj[4] = {b.q[0], -b.q[1], -b.q[2], -b.q[3]};
    double correction[4], q[4];
    ceres::QuaternionProduct(a.q.data(), b_conj, correction);
    ceres::QuaternionProduct(correction, node.q.data(), q);
    node.q = Eigen::Map<const Eigen::Vector4d>(q).normalized();
    node.x += a.x - b.x;
    node.pb += a.pb - b.pb;
  }
  for (int i = 0; i < start.num_elements(); ++i) {
    start.elements[i] +=
        previous_solution.elements[i] - previous_trims.elements[i];
  }
  MakeQuaternionsContinuous(&start);
  for (int i = 0; i < start.num_elements(); ++i) {
    FillRotationFromAttitudes(start.nodes[i].q, start.nodes[i + 1].q,
                              start.dt(i), inertia, &start.elements[i]);
  }
  return start;
}

namespace {

// Copies the values of `from` into `to` in place (the problem's parameter
// blocks point into `to`).
void CopyValues(const Trajectory& from, Trajectory* to) {
  for (size_t i = 0; i < to->elements.size(); ++i) {
    to->elements[i] = from.elements[i];
  }
  for (size_t j = 0; j < to->nodes.size(); ++j) {
    to->nodes[j].q = from.nodes[j].q;
    to->nodes[j].x = from.nodes[j].x;
    to->nodes[j].pb = from.nodes[j].pb;
  }
}

}  // namespace

// SolveInverse (src/inverse/inverse.cc) always starts from the trims or a
// coarser grid; the sweep needs a given start, and the solver files are being
// changed elsewhere, so this repeats its step 3 (the Ceres options of
// MakeSolverOptions and the record of RecordSolve) with the start chosen
// here. To be folded into SolveInverse as an InverseOptions start once both
// have landed.
bool SolveInverseFrom(const AircraftModel& model, const Maneuver& maneuver,
                      const TentativeSolution& tentative,
                      const std::vector<const Trajectory*>& starts,
                      const InverseOptions& options, InverseSolution* solution,
                      int* chosen, double* start_residual, std::string* error) {
  CHECK(!starts.empty());
  *solution = InverseSolution();
  solution->tentative = tentative;
  const auto solve_start = Now();
  Trajectory& traj = solution->trajectory;
  traj = *starts[0];
  std::unique_ptr<PeriodicProblem> periodic =
      PeriodicProblem::Create(model, maneuver, &traj, error);
  if (periodic == nullptr) return false;
  ceres::Problem& problem = periodic->problem();
  // The start: the candidate of the smallest scaled residual max-norm.
  *chosen = 0;
  *start_residual = ResidualMaxNorm(problem);
  for (size_t k = 1; k < starts.size(); ++k) {
    CopyValues(*starts[k], &traj);
    const double r = ResidualMaxNorm(problem);
    if (r < *start_residual) {
      *start_residual = r;
      *chosen = static_cast<int>(k);
    }
  }
  CopyValues(*starts[*chosen], &traj);
  periodic.reset();  // SolvePeriodicFrom assembles its own problem
  if (!SolvePeriodicFrom(model, maneuver, options, solution, error)) {
    return false;
  }
  solution->tentative_seconds = tentative.trim_seconds + tentative.fill_seconds;
  solution->solve_seconds = SecondsSince(solve_start);
  return true;
}

bool SolveInverseFrom(const AircraftModel& model, const Maneuver& maneuver,
                      const TentativeSolution& tentative,
                      const Trajectory& start, const InverseOptions& options,
                      InverseSolution* solution, std::string* error) {
  int chosen = 0;
  double residual = 0;
  return SolveInverseFrom(model, maneuver, tentative, {&start}, options,
                          solution, &chosen, &residual, error);
}

namespace {

// The last solved case of a chain, the start of the next.
struct Predecessor {
  bool valid = false;
  int index = 0;
  Trajectory trims, solution;
};

// One case: patch, load, trim, solve, validate. Fills *result; on success
// calls `done` with the artifacts, and updates *previous.
void SolveCase(const SweepContext& context, const SweepCase& c,
               Predecessor* previous, const CaseCallback& done) {
  const auto start = Now();
  CaseResult result;
  result.index = c.index;
  result.chain = c.chain;
  result.values = EffectiveValues(context, c);
  result.start = "trims";
  auto fail = [&](const std::string& reason) {
    result.failure = reason;
    result.seconds = SecondsSince(start);
    previous->valid = false;
    done(result, nullptr);
  };
  // Parameters: the sweep's period and n, the files' patched texts.
  double period = context.period;
  double elements = context.elements;
  bool period_set = false, elements_set = false;  // by the sweep's keys
  std::string text = context.aircraft_text;
  std::string maneuver_text = context.maneuver_text;
  std::string patches, maneuver_patches;
  const SweepSpec& spec = *context.spec;
  for (size_t p = 0; p < spec.parameters.size(); ++p) {
    const SweepParameter& parameter = spec.parameters[p];
    const double value = result.values[p];
    if (parameter.kind == SweepParameterKind::kPeriod) {
      period = value;
      period_set = !std::isnan(c.values[p]);
    }
    if (parameter.kind == SweepParameterKind::kElements) {
      elements = value;
      elements_set = !std::isnan(c.values[p]);
    }
    const bool aircraft = parameter.kind == SweepParameterKind::kAircraftKey;
    if ((aircraft || parameter.kind == SweepParameterKind::kManeuverKey) &&
        !std::isnan(c.values[p])) {
      std::string error;
      std::string& patched = aircraft ? text : maneuver_text;
      if (!PatchYamlNumber(patched, parameter.key, value, &patched, &error,
                           aircraft ? "aircraft file" : "maneuver file")) {
        return fail(parameter.name + " = " + SweepNumber(value) + ": " + error);
      }
      std::string& list = aircraft ? patches : maneuver_patches;
      list += (list.empty() ? "" : ", ") + parameter.key + " = " +
              SweepNumber(value);
    }
  }
  // A maneuver file: its header now (its period_s and elements, patched or
  // not, are the case's unless the sweep gives them; ParseSweep refuses
  // both), the maneuver after the aircraft.
  std::string error;
  std::unique_ptr<ManeuverFile> file;
  if (!context.maneuver_path.empty()) {
    const std::string source =
        context.maneuver_path +
        (maneuver_patches.empty() ? "" : " with " + maneuver_patches);
    file = ManeuverFile::Parse(maneuver_text, source,
                               context.maneuver_directory, &error);
    if (file == nullptr) return fail(error);
    if (!period_set && spec.period == 0) period = file->period();
    if (!elements_set && spec.elements == 0) elements = file->elements();
  }
  if (!(elements == std::floor(elements) && elements >= 3 &&
        elements <= limits::kMaxElements)) {
    return fail("elements = " + SweepNumber(elements) +
                ": must be an odd integer in [3, " +
                std::to_string(limits::kMaxElements) + "]");
  }
  const int n = static_cast<int>(elements);
  if (!(period >= limits::kMinPeriod && period <= limits::kMaxPeriod)) {
    return fail("period = " + SweepNumber(period) + ": must be in [" +
                SweepNumber(limits::kMinPeriod) + ", " +
                SweepNumber(limits::kMaxPeriod) + "] s");
  }
  if (!CheckPeriodicGrid(n, period, &error) || !CheckProblemSize(n, &error)) {
    return fail("elements = " + std::to_string(n) + ": " + error);
  }
  const double dt = period / n;
  if (!(dt >= limits::kMinStep && dt <= limits::kMaxStep)) {
    return fail("the element length " + SweepNumber(dt) + " s is outside [" +
                SweepNumber(limits::kMinStep) + ", " +
                SweepNumber(limits::kMaxStep) + "] s");
  }
  // Load.
  std::unique_ptr<AircraftModel> model;
  const std::string source =
      context.aircraft_path + (patches.empty() ? "" : " with " + patches);
  if (!ParseAircraftModel(text, source, &model, &error)) return fail(error);
  std::unique_ptr<Maneuver> maneuver;
  if (file != nullptr) {
    maneuver = file->Make(*model, period, &error);
    if (maneuver == nullptr) return fail(error);
  } else {
    const ManeuverInfo* info = FindManeuver(context.maneuver);
    CHECK(info != nullptr);
    maneuver = info->make(*model, period);
  }
  if (!CheckManeuverSpeeds(*maneuver, &error)) return fail(error);
  // Solve: the trims, then the periodic problem from the closer start.
  InverseSolution solution;
  const InverseOptions& options = context.solver;
  if (options.sequencing_above > 0 && n > options.sequencing_above) {
    if (!SolveInverse(*model, *maneuver, n, options, &solution, &error)) {
      return fail(error);
    }
  } else {
    TentativeSolution tentative;
    if (!BuildTentativeSolution(*model, *maneuver, UniformGrid(period, n),
                                TrimOptionsOf(options), &tentative, &error)) {
      return fail(error);
    }
    std::vector<const Trajectory*> starts = {&tentative.trajectory};
    Trajectory continued;
    if (context.continuation && previous->valid &&
        previous->trims.num_elements() == n) {
      continued = ContinuationStart(tentative.trajectory, previous->trims,
                                    previous->solution, model->body().inertia);
      starts.push_back(&continued);
    }
    int chosen = 0;
    if (!SolveInverseFrom(*model, *maneuver, tentative, starts, options,
                          &solution, &chosen, &result.start_residual, &error)) {
      return fail(error);
    }
    if (chosen == 1) result.start = "case " + std::to_string(previous->index);
  }
  result.converged = solution.converged;
  result.iterations = solution.iterations;
  result.final_residual = solution.final_residual_max_norm;
  result.extremes = FindControlExtremes(solution.trajectory);
  if (!solution.converged) {
    return fail("did not converge: scaled residual max-norm " +
                FormatNumber(solution.final_residual_max_norm) +
                " > tolerance " + FormatNumber(options.tolerance) + " after " +
                std::to_string(solution.iterations) + " iterations");
  }
  // Validate.
  ValidationReport validation;
  if (context.validate) {
    if (!ValidateByFlying(*model, solution.trajectory, &validation, &error)) {
      return fail("validation: " + error);
    }
    result.validated = true;
    result.deviation_position = validation.continuous.max_position;
    result.deviation_attitude = validation.continuous.max_attitude;
  }
  result.seconds = SecondsSince(start);
  previous->valid = true;
  previous->index = c.index;
  previous->trims = solution.tentative.trajectory;
  previous->solution = solution.trajectory;
  CaseArtifacts artifacts;
  artifacts.model = model.get();
  artifacts.maneuver = maneuver.get();
  artifacts.solution = &solution;
  artifacts.validation = context.validate ? &validation : nullptr;
  artifacts.elements = n;
  artifacts.period = period;
  done(result, &artifacts);
}

}  // namespace

void RunSweepCases(const SweepContext& context,
                   const std::vector<SweepCase>& cases, int jobs,
                   const std::vector<bool>& skip, const CaseCallback& done) {
  // The chains, in order of their first case.
  std::vector<std::vector<const SweepCase*>> chains;
  std::map<int, size_t> chain_of;
  for (const SweepCase& c : cases) {
    auto [it, added] = chain_of.emplace(c.chain, chains.size());
    if (added) chains.emplace_back();
    chains[it->second].push_back(&c);
  }
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t k = next++; k < chains.size(); k = next++) {
      Predecessor previous;
      for (const SweepCase* c : chains[k]) {
        if (c->index < static_cast<int>(skip.size()) && skip[c->index]) {
          previous.valid = false;
          continue;
        }
        try {
          SolveCase(context, *c, &previous, done);
        } catch (const std::exception& e) {
          CaseResult result;
          result.index = c->index;
          result.chain = c->chain;
          result.values = EffectiveValues(context, *c);
          result.failure = std::string("internal error: ") + e.what();
          previous.valid = false;
          done(result, nullptr);
        }
      }
    }
  };
  const int threads =
      std::max(1, std::min(jobs, static_cast<int>(chains.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
}

}  // namespace ifd
