#include "src/run_common.h"

#include <cstdio>

#include "ceres/types.h"
#include "src/force_laws.h"

namespace ifd {

int Fail(int code, const std::string& message) {
  std::fprintf(stderr, "ifd: error: %s\n", message.c_str());
  return code;
}

void Warn(const std::string& message) {
  std::fprintf(stderr, "ifd: warning: %s\n", message.c_str());
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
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
  std::string choices;
  for (const std::string& s : supported) {
    choices += (choices.empty() ? "" : ", ") + s;
  }
  *error = "--" + flag + "=" + name + ": unknown value (use " + choices + ")";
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
