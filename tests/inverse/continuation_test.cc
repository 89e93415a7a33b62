// Tests of the amplitude continuation (src/inverse/continuation.h,
// ManeuverFile::Make's amplitude): the scaled path and offset, the same
// solution by continuation as from the trims where both converge, and a
// maneuver that Newton from the trims does not solve, solved by
// continuation and confirmed by flying its controls (the direct problem).
#include "ifd/inverse/continuation.h"

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/direct/validation.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "tests/testing/a4d.h"

namespace ifd {
namespace continuation_test {
namespace {

const AircraftModel& A4D() { return test::A4DModelFromFile(); }

std::string ShippedText(const std::string& name) {
  std::ifstream in(std::string(IFD_SOURCE_DIR) + "/data/maneuvers/" + name +
                   ".yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Replace(std::string text, const std::string& from,
                    const std::string& to) {
  const size_t at = text.find(from);
  CHECK(at != std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::unique_ptr<ManeuverFile> Parse(const std::string& text) {
  std::string error;
  std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(text, "test.yaml", "", &error);
  EXPECT_NE(file, nullptr) << error;
  return file;
}

InverseOptions Quiet() {
  InverseOptions options;
  options.print_iterations = false;
  return options;
}

// The popup's quintic climb (100 m, a z offset) at half amplitude: the path
// is the line plus half the climb, and the offset the maneuver file states
// is scaled with it (Make accepts it; the full offset would be refused).
TEST(AmplitudeContinuation, ScalesThePathsDeparturesAndTheirOffset) {
  const std::unique_ptr<ManeuverFile> file = Parse(ShippedText("popup"));
  ASSERT_NE(file, nullptr);
  EXPECT_TRUE(file->HasDepartures());
  std::string error;
  const std::unique_ptr<Maneuver> full = file->Make(A4D(), 0, &error);
  ASSERT_NE(full, nullptr) << error;
  const std::unique_ptr<Maneuver> half = file->Make(A4D(), 0, &error, 0.5);
  ASSERT_NE(half, nullptr) << error;
  const std::unique_ptr<Maneuver> steady = file->Make(A4D(), 0, &error, 0.0);
  ASSERT_NE(steady, nullptr) << error;
  const double T = full->period();
  for (double t : {0.0, 0.3 * T, 0.5 * T, 0.8 * T, T}) {
    const Eigen::Vector3d x1 = *full->reference().Position(t);
    const Eigen::Vector3d x0 = *steady->reference().Position(t);
    const Eigen::Vector3d xh = *half->reference().Position(t);
    EXPECT_LT((xh - 0.5 * (x0 + x1)).norm(), 1e-9) << t;
  }
  // The steady flight is a straight line at the reference speed.
  EXPECT_LT((steady->reference().Velocity(0.4 * T) -
             steady->reference().Velocity(0.9 * T))
                .norm(),
            1e-9);
  // A path of line, helix or circle alone has nothing to scale.
  const std::unique_ptr<ManeuverFile> turn =
      Parse(ShippedText("coordinated_turn"));
  ASSERT_NE(turn, nullptr);
  EXPECT_FALSE(turn->HasDepartures());
}

// Where Newton from the trims converges, the continuation (two steps) ends
// on the same solution.
TEST(AmplitudeContinuation, EndsOnTheSolutionFromTheTrims) {
  const std::unique_ptr<ManeuverFile> file = Parse(ShippedText("hurdle_hop"));
  ASSERT_NE(file, nullptr);
  std::string error;
  const std::unique_ptr<Maneuver> m = file->Make(A4D(), 0, &error);
  ASSERT_NE(m, nullptr) << error;
  const int n = 31;
  InverseSolution direct;
  ASSERT_TRUE(SolveInverse(A4D(), *m, n, Quiet(), &direct, &error)) << error;
  ASSERT_TRUE(direct.converged);
  ContinuationOptions steps;
  steps.steps = 2;
  InverseSolution continued;
  std::unique_ptr<Maneuver> last;
  std::vector<ContinuationStep> record;
  ASSERT_TRUE(SolveByContinuation(
      A4D(),
      [&](double a, std::string* e) { return file->Make(A4D(), 0, e, a); }, n,
      Quiet(), steps, &continued, &last, &record, &error))
      << error;
  ASSERT_EQ(record.size(), 2u);
  EXPECT_EQ(record[0].amplitude, 0.5);
  EXPECT_EQ(record[1].amplitude, 1.0);
  EXPECT_TRUE(record[1].converged);
  double difference = 0;
  for (int i = 0; i < n; ++i) {
    difference = std::max(difference, (continued.trajectory.elements[i] -
                                       direct.trajectory.elements[i])
                                          .segment<4>(ElementLayout::kDelta)
                                          .lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(difference, 1e-9);
}

// A slalom of 100 m in 3 s (an extreme the A-4D cannot fly: 45 g
// sideways; chosen because Newton from the trims fails on it): from the
// trims the solve does not converge in 20 iterations; by continuation it
// does, with at least one halved step, and the direct problem flying its
// controls reproduces its path.
TEST(AmplitudeContinuation, SolvesWhatTheTrimsDoNot) {
  const std::string text =
      Replace(ShippedText("slalom"), "period_s: 24", "period_s: 3");
  const std::unique_ptr<ManeuverFile> file = Parse(text);
  ASSERT_NE(file, nullptr);
  std::string error;
  const std::unique_ptr<Maneuver> m = file->Make(A4D(), 0, &error);
  ASSERT_NE(m, nullptr) << error;
  const int n = 61;
  InverseSolution from_trims;
  ASSERT_TRUE(SolveInverse(A4D(), *m, n, Quiet(), &from_trims, &error))
      << error;
  EXPECT_FALSE(from_trims.converged);
  InverseSolution continued;
  std::unique_ptr<Maneuver> last;
  std::vector<ContinuationStep> record;
  ASSERT_TRUE(SolveByContinuation(
      A4D(),
      [&](double a, std::string* e) { return file->Make(A4D(), 0, e, a); }, n,
      Quiet(), ContinuationOptions(), &continued, &last, &record, &error))
      << error;
  ASSERT_TRUE(continued.converged);
  EXPECT_EQ(record.back().amplitude, 1.0);
  bool halved = false;
  for (const ContinuationStep& step : record) halved |= !step.converged;
  EXPECT_TRUE(halved);
  ValidationReport report;
  ASSERT_TRUE(ValidateByFlying(A4D(), continued.trajectory, &report, &error))
      << error;
  EXPECT_LE(report.direct.max_position, 1e-5);
  // And it is the slalom: the nodes on the prescribed path.
  for (int j = 0; j <= n; ++j) {
    EXPECT_LT((continued.trajectory.nodes[j].x -
               *m->reference().Position(continued.trajectory.t[j]))
                  .norm(),
              1e-6);
  }
}

}  // namespace
}  // namespace continuation_test
}  // namespace ifd
