// The command-line robustness table (cli_robustness_test.cc, the flags and
// files of every problem; cli_file_cases_test.cc, the maneuver files and
// recorded trajectories): the built `ifd` binary run on bad and edge
// invocations, one row (Case) each, by the parameterized CliRobustnessTest.
#ifndef IFD_TESTS_APP_CLI_ROBUSTNESS_H_
#define IFD_TESTS_APP_CLI_ROBUSTNESS_H_

#include <filesystem>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "gtest/gtest.h"

// A named namespace (not an unnamed one): the fixture is one class in both
// files, so that their rows instantiate the same parameterized test.
namespace ifd_cli_test {

struct Outcome {
  bool exited = false;
  int code = -1;
  int signal = 0;
  std::string out, err;
  bool log_files = false;  // glog wrote files (it must log to stderr only)
};

// Runs ifd with `args`, stdout and stderr to files in `logs`.
Outcome RunIfd(const std::vector<std::string>& args,
               const std::filesystem::path& logs);

// A row of the table. In args and files, {dir} is the case's own folder;
// a file whose content starts with "@" is a copy of that file of the good
// run ("@elements.csv", "@nodes.csv", "@a4d.yaml"), optionally followed by
// "|from|to" edits.
struct Case {
  std::string name;
  std::vector<std::string> args;
  int code;
  std::vector<std::string> messages;  // each must appear in stderr
  std::map<std::string, std::string> files = {};
  std::vector<std::string> outputs = {};  // files a successful run writes
};

// The rows of `tables`, in order.
inline std::vector<Case> Concatenated(
    std::initializer_list<std::vector<Case>> tables) {
  std::vector<Case> all;
  for (const std::vector<Case>& table : tables) {
    all.insert(all.end(), table.begin(), table.end());
  }
  return all;
}

// The name of a row's test.
inline std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  return info.param.name;
}

// Reads the default aircraft and the outputs of one good, small run.
class CliRobustnessTest : public ::testing::TestWithParam<Case> {
 public:
  static void SetUpTestSuite();
  static void TearDownTestSuite();

 protected:
  // A file's content of a row: the text, or "@<file>|from|to..." a copy of
  // a file of the good run with the edits.
  static std::string Content(std::string spec);

  static std::filesystem::path base_;
  static std::map<std::string, std::string> good_;
};

inline const std::string kOut = "--output_dir={dir}/out";
inline const std::string kFast = "--plots=false";
inline const std::string kNoValidate = "--validate=false";
inline const std::string kN31 = "--elements=31";
inline const std::string kRoll = "--maneuver=straight_roll";

}  // namespace ifd_cli_test

#endif  // IFD_TESTS_APP_CLI_ROBUSTNESS_H_
