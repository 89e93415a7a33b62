// Helpers of the maneuver-file tests (tests/maneuvers/maneuver_file*_test.cc):
// a file's text edited, the refusal (EXPECT_REFUSED: the message holds
// `message`) of loading and making it for the A-4D,
// and its inverse solution.
#ifndef IFD_TESTS_MANEUVERS_MANEUVER_FILE_CHECKS_H_
#define IFD_TESTS_MANEUVERS_MANEUVER_FILE_CHECKS_H_

#include <memory>
#include <string>

#include "glog/logging.h"
#include "gtest/gtest.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace test {

// `text` with its first `from` replaced by `to` (which must be there).
inline std::string Replace(std::string text, const std::string& from,
                           const std::string& to) {
  const size_t at = text.find(from);
  CHECK(at != std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The error of loading and making `text` ("" if none).
inline std::string Refusal(const std::string& text,
                           const std::string& dir = "") {
  std::string error;
  std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(text, "test.yaml", dir, &error);
  if (file == nullptr) return error;
  if (file->Make(A4DModelFromFile(), 0, &error) == nullptr) return error;
  return "";
}

#define EXPECT_REFUSED(text, message)                                 \
  do {                                                                \
    const std::string refusal_ = ::ifd::test::Refusal(text);          \
    EXPECT_NE(refusal_.find(message), std::string::npos) << refusal_; \
  } while (0)

// The inverse solution of the maneuver file `text` for the A-4D on n
// elements (a failure to load, make or solve fails the test).
inline InverseSolution SolveFile(const std::string& text, int n) {
  std::string error;
  std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(text, "test.yaml", "", &error);
  EXPECT_NE(file, nullptr) << error;
  InverseSolution solution;
  if (file == nullptr) return solution;
  const std::unique_ptr<Maneuver> m = file->Make(A4DModelFromFile(), 0, &error);
  EXPECT_NE(m, nullptr) << error;
  if (m == nullptr) return solution;
  InverseOptions options;
  options.print_iterations = false;
  EXPECT_TRUE(
      SolveInverse(A4DModelFromFile(), *m, n, options, &solution, &error))
      << error;
  return solution;
}

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_MANEUVERS_MANEUVER_FILE_CHECKS_H_
