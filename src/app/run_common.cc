#include "ifd/app/run_common.h"

#include <climits>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ceres/types.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/text.h"
#include "ifd/model/force_laws.h"

namespace ifd {

int Fail(int code, const std::string& message) {
  std::fprintf(stderr, "ifd: error: %s\n", message.c_str());
  return code;
}

void Warn(const std::string& message) {
  std::fprintf(stderr, "ifd: warning: %s\n", message.c_str());
}

namespace {

// "--flag=value: must be ..." checks. A range check is written so that NaN
// fails it.
struct RangeCheck {
  std::string* error;
  bool ok = true;

  void Real(const char* flag, double value, double lower, double upper,
            const char* unit, bool zero_is_default = false,
            const char* zero_meaning = "") {
    if (!ok) return;
    if (zero_is_default && value == 0) return;
    if (std::isfinite(value) && value >= lower && value <= upper) return;
    *error =
        std::string("--") + flag + "=" + FormatNumber(value) + ": must be " +
        (zero_is_default ? std::string("0 (") + zero_meaning + ") or " : "") +
        "a number in [" + FormatNumber(lower) + ", " + FormatNumber(upper) +
        "]" + (unit[0] != '\0' ? std::string(" ") + unit : "");
    ok = false;
  }
  void Integer(const char* flag, int value, int lower, int upper,
               bool zero_is_default = false, const char* zero_meaning = "") {
    if (!ok) return;
    if (zero_is_default && value == 0) return;
    if (value >= lower && value <= upper) return;
    *error =
        std::string("--") + flag + "=" + std::to_string(value) + ": must be " +
        (zero_is_default ? std::string("0 (") + zero_meaning + ") or " : "") +
        "an integer in [" + std::to_string(lower) + ", " +
        std::to_string(upper) + "]";
    ok = false;
  }
};

}  // namespace

bool CheckNumericOptions(const RunOptions& o, std::string* error) {
  namespace l = limits;
  RangeCheck check{error};
  check.Integer("elements", o.elements, 3, l::kMaxElements, true,
                "the maneuver's default");
  check.Real("period", o.period, l::kMinPeriod, l::kMaxPeriod, "s", true,
             "the maneuver's default");
  check.Real("tolerance", o.tolerance, l::kMinTolerance, l::kMaxTolerance, "");
  check.Integer("max_iterations", o.max_iterations, 1, l::kMaxIterations);
  check.Integer("threads", o.threads, 1, l::kMaxThreads, true, "automatic");
  check.Integer("jobs", o.jobs, 1, l::kMaxThreads, true, "the number of cores");
  check.Integer("sequencing_above", o.sequencing_above, 1, INT_MAX, true,
                "no mesh sequencing");
  check.Integer("coarsening", o.coarsening, 2, 1000);
  check.Integer("amplitude_steps", o.amplitude_steps, -1, 64);
  check.Real("time", o.time, -l::kMaxAbsTime, l::kMaxAbsTime, "s");
  check.Real("speed", o.speed, l::kMinSpeed, l::kMaxSpeed, "m/s", true,
             "the aircraft's");
  check.Real("gamma_deg", o.gamma_deg, -90, 90, "deg");
  check.Real("bank_deg", o.bank_deg, -90, 90, "deg");
  check.Real("turn_rate_deg_s", o.turn_rate_deg_s, -l::kMaxRateDegS,
             l::kMaxRateDegS, "deg/s");
  check.Real("load_factor", o.load_factor, 1, 100, "", true, "not given");
  check.Real("roll_rate_deg_s", o.roll_rate_deg_s, -l::kMaxRateDegS,
             l::kMaxRateDegS, "deg/s");
  check.Real("roll_deg", o.roll_deg, -l::kMaxAngleDeg, l::kMaxAngleDeg, "deg");
  return check.ok;
}

bool LoadModel(const RunOptions& options, std::unique_ptr<AircraftModel>* model,
               std::string* error) {
  return LoadAircraftModel(options.aircraft, model, error);
}

namespace {

// Ceres's StringTo* parsers take the enum names in any case; the flags
// offer the lower-case spellings of the supported subset.
template <typename Enum>
bool ParseCeresName(const std::string& flag, const std::string& name,
                    const std::vector<std::string>& supported,
                    bool (*parse)(std::string, Enum*), Enum* value,
                    std::string* error) {
  bool listed = false;
  for (const std::string& s : supported) listed = listed || s == name;
  if (listed && parse(name, value)) return true;
  *error = "--" + flag + "=" + name + ": unknown value (use " +
           Join(supported) + ")";
  return false;
}

}  // namespace

bool ParseTrustRegion(const std::string& name,
                      ceres::TrustRegionStrategyType* type,
                      std::string* error) {
  return ParseCeresName<ceres::TrustRegionStrategyType>(
      "trust_region", name, {"levenberg_marquardt", "dogleg"},
      &ceres::StringToTrustRegionStrategyType, type, error);
}

bool ParseLinearSolver(const std::string& name, ceres::LinearSolverType* type,
                       std::string* error) {
  return ParseCeresName<ceres::LinearSolverType>(
      "linear_solver", name,
      {"sparse_schur", "sparse_normal_cholesky", "iterative_schur",
       "dense_schur", "dense_qr", "dense_normal_cholesky"},
      &ceres::StringToLinearSolverType, type, error);
}

bool ParseSparseLibrary(const std::string& name,
                        ceres::SparseLinearAlgebraLibraryType* type,
                        std::string* error) {
  return ParseCeresName<ceres::SparseLinearAlgebraLibraryType>(
      "sparse_library", name, {"suite_sparse", "eigen_sparse", "cx_sparse"},
      &ceres::StringToSparseLinearAlgebraLibraryType, type, error);
}

}  // namespace ifd
