// Prints the Bo105 trim and derivative comparisons of
// docs/helicopter.md as Markdown tables (for docs/helicopter.md):
//   ifd_helicopter_tables [aircraft.yaml] [--gradient]
// --gradient switches the inflow to the linear (k_x) gradient.
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "ifd/core/notation.h"
#include "ifd/io/data_paths.h"
#include "ifd/model/force_laws.h"
#include "ifd/model/helicopter_data.h"
#include "ifd/model/helicopter_law.h"
#include "ifd/trim/helicopter_trim.h"

namespace {

using namespace ifd;

// docs/helicopter.md, flight test (0..100 kn) and Helisim (0..120 kn).
const double kSpeeds[] = {0, 20, 40, 60, 80, 100, 120};
const double kTestCollective[] = {14.26, 13.06, 12.2, 12.14, 13.0, 14.5};
const double kTestLongitudinal[] = {2.0, -0.05, -0.7, -1.25, -1.8, -3.0};
const double kTestLateral[] = {1.1, 2.7, 2.4, 1.7, 1.3, 1.15};
const double kTestTail[] = {10.6, 6.5, 2.6, 3.1, 3.8, 4.6};
const double kTestPitch[] = {2.7, 3.2, -0.2, -0.7, -2.4, -4.3};
const double kHelisimPitch[] = {2.25, 1.97, 1.28, 0.21, -1.17, -2.77, -4.54};
const double kHelisimRoll[] = {-2.60, -2.20, -1.67, -1.50, -1.58, -1.87, -2.36};

std::string Cell(double model, const double* reference, int k, int n) {
  char buffer[64];
  if (k < n) {
    std::snprintf(buffer, sizeof(buffer), "%.2f (%.2f)", model, reference[k]);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%.2f (-)", model);
  }
  return buffer;
}

// The trims against the flight test (and Helisim for the attitudes).
void PrintTrims(const std::vector<double>& speeds,
                const std::vector<TrimResult>& trims, bool gradient) {
  std::printf(
      "Trim, straight level flight, sea level, %s inflow: model "
      "(flight test; Helisim for the roll) [deg]\n\n",
      gradient ? "linear-gradient" : "uniform");
  std::printf(
      "| V [kn] | collective | long. cyclic th1s | lat. cyclic th1c | "
      "tail rotor th0T | pitch (test) | pitch (Helisim) | roll "
      "(Helisim) |\n|---|---|---|---|---|---|---|---|\n");
  for (size_t k = 0; k < trims.size(); ++k) {
    const TrimResult& t = trims[k];
    const int i = static_cast<int>(k);
    std::printf("| %g | %s | %s | %s | %s | %s | %s | %s |\n", speeds[k],
                Cell(t.delta[0] / kDegree, kTestCollective, i, 6).c_str(),
                Cell(t.delta[1] / kDegree, kTestLongitudinal, i, 6).c_str(),
                Cell(t.delta[2] / kDegree, kTestLateral, i, 6).c_str(),
                Cell(t.delta[3] / kDegree, kTestTail, i, 6).c_str(),
                Cell(t.euler[1] / kDegree, kTestPitch, i, 6).c_str(),
                Cell(t.euler[1] / kDegree, kHelisimPitch, i, 7).c_str(),
                Cell(t.euler[0] / kDegree, kHelisimRoll, i, 7).c_str());
  }
}

// The rotor state at each trim, for the record.
void PrintRotorStates(const HelicopterLaw& law,
                      const std::vector<double>& speeds,
                      const std::vector<TrimResult>& trims) {
  std::printf(
      "\nRotor state: V [kn], v_0 [m/s], b0, b1c, b1s [deg], T [N], "
      "Q [N m], Y_T [N], iterations\n");
  for (size_t k = 0; k < trims.size(); ++k) {
    const TrimResult& t = trims[k];
    double f[3], m[3];
    HelicopterLaw::RotorState s;
    law.EvaluateWithState(t.v_b.data(), t.omega_b.data(), t.delta.data(), f, m,
                          &s);
    std::printf("%5g %7.3f %7.3f %7.3f %7.3f %8.1f %8.1f %7.1f %d\n", speeds[k],
                s.inflow, s.b0 / kDegree, s.b1c / kDegree, s.b1s / kDegree,
                s.thrust, s.torque, s.tail_thrust, t.iterations);
  }
}

// The derivatives at hover and 100 kn against Helisim's; false (exit 2)
// when the force law fails.
bool PrintDerivatives(const AircraftModel& model,
                      const std::vector<TrimResult>& trims) {
  struct Row {
    const char* name;
    double HelicopterDerivatives::*member;
    double helisim[2];
  };
  const Row rows[] = {
      {"Z_th0 [m/s^2/rad]", &HelicopterDerivatives::z_th0, {-92.96, -126.78}},
      {"M_th1s [1/s^2/rad]", &HelicopterDerivatives::m_th1s, {45.00, 48.33}},
      {"L'_th1c [1/s^2/rad]",
       &HelicopterDerivatives::l_th1c,
       {-170.08, -169.63}},
      {"Y_th0T [m/s^2/rad]", &HelicopterDerivatives::y_th0t, {5.04, 6.98}},
      {"N'_th0T [1/s^2/rad]", &HelicopterDerivatives::n_th0t, {-15.46, -21.40}},
      {"M_q [1/s]", &HelicopterDerivatives::m_q, {-3.747, -4.101}},
      {"L'_p [1/s]", &HelicopterDerivatives::l_p, {-14.19, -13.47}},
      {"Z_w [1/s]", &HelicopterDerivatives::z_w, {-0.322, -0.882}},
  };
  HelicopterDerivatives d[2];
  if (!ComputeHelicopterDerivatives(model, trims[0], &d[0]) ||
      !ComputeHelicopterDerivatives(model, trims[5], &d[1])) {
    std::fprintf(stderr, "derivatives: the force law failed\n");
    return false;
  }
  std::printf(
      "\nDerivatives at the trims (body axes; forces / m, moments "
      "J^-1 (L, M, N))\n\n| derivative | hover model | hover "
      "Helisim | diff | 100 kn model | 100 kn Helisim | diff "
      "|\n|---|---|---|---|---|---|---|\n");
  for (const Row& row : rows) {
    const double a = d[0].*row.member, b = d[1].*row.member;
    std::printf("| %s | %.3f | %.3f | %+.0f %% | %.3f | %.3f | %+.0f %% |\n",
                row.name, a, row.helisim[0], 100.0 * (a / row.helisim[0] - 1.0),
                b, row.helisim[1], 100.0 * (b / row.helisim[1] - 1.0));
  }
  return true;
}

// The tables of the helicopter file at `path`, uniform or linear-gradient
// inflow.
int Run(const std::string& path, bool gradient) {
  HelicopterData data;
  std::string error;
  if (!LoadHelicopter(path, &data, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (gradient) data.main_rotor.inflow = InflowModel::kLinearGradient;
  const HelicopterLaw law(data, data.density);
  const std::unique_ptr<AircraftModel> model = MakeHelicopterModel(data);
  const std::vector<double> speeds(std::begin(kSpeeds), std::end(kSpeeds));
  std::vector<TrimResult> trims;
  if (!HelicopterLevelSweep(*model, speeds, &trims, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  PrintTrims(speeds, trims, gradient);
  PrintRotorStates(law, speeds, trims);
  return PrintDerivatives(*model, trims) ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = ifd::DataPath("aircraft/bo105.yaml");
  bool gradient = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--gradient") == 0) {
      gradient = true;
    } else {
      path = argv[i];
    }
  }
  return Run(path, gradient);
}
