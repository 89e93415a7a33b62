// RunGnuplot: gnuplot started without a shell in the output folder, whatever
// characters the folder name holds (issue 16: a quote in --output_dir ran
// arbitrary commands through system()).
#include "src/plots.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "gtest/gtest.h"

namespace ifd {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("ifd_plots_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

bool GnuplotAvailable() {
  std::string error;
  const fs::path dir = FreshDir("probe");
  WriteText(dir / "probe.gp", "print 1\n");
  return RunGnuplot(dir.string(), "probe.gp", &error);
}

TEST(RunGnuplotTest, QuotesAndShellSyntaxInTheFolderAreJustCharacters) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  // A folder name that, pasted into "cd '<dir>' && gnuplot", would run
  // `touch <marker>`.
  const fs::path base = FreshDir("injection");
  const fs::path marker = base / "injected";
  const std::string name = "pilot's run'; touch '" + marker.string() + "'; '";
  const fs::path dir = base / name;
  fs::create_directories(dir);
  WriteText(dir / "plot.gp",
            "set terminal dumb\nset output 'out.txt'\nplot sin(x)\n");
  std::string error;
  ASSERT_TRUE(RunGnuplot(dir.string(), "plot.gp", &error)) << error;
  EXPECT_TRUE(fs::exists(dir / "out.txt"));
  EXPECT_FALSE(fs::exists(marker));
}

TEST(RunGnuplotTest, MissingFolderIsAnErrorNotAShellMessage) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  std::string error;
  EXPECT_FALSE(RunGnuplot("/nonexistent/ifd/folder", "plot.gp", &error));
  EXPECT_NE(error.find("/nonexistent/ifd/folder"), std::string::npos) << error;
}

TEST(RunGnuplotTest, FailingScriptIsReported) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = FreshDir("failing");
  WriteText(dir / "bad.gp", "this is not gnuplot\n");
  std::string error;
  EXPECT_FALSE(RunGnuplot(dir.string(), "bad.gp", &error));
  EXPECT_NE(error.find("bad.gp"), std::string::npos) << error;
}

TEST(RunGnuplotTest, GnuplotNotOnPath) {
  const char* saved = std::getenv("PATH");
  const std::string path = saved != nullptr ? saved : "";
  ::setenv("PATH", "/nonexistent", 1);
  std::string error;
  const fs::path dir = FreshDir("nopath");
  const bool ran = RunGnuplot(dir.string(), "plot.gp", &error);
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(ran);
  EXPECT_NE(error.find("gnuplot not found"), std::string::npos) << error;
}

}  // namespace
}  // namespace ifd
