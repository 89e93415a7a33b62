// OutputFolder (src/io/files.h): a run's output folder holds exactly one run's
// complete files or is left as it was (old plots mixed with new
// files, a direct run overwriting its inputs, half-renamed .partial files).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/io/files.h"

namespace ifd {
namespace output_folder_test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("ifd_output_folder_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // The names in a folder (hidden ones included).
  static std::set<std::string> Names(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }
  static std::string Text(const fs::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  static void Put(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
  }

  fs::path root_;
};

TEST_F(OutputFolderTest, CommitsANewFolderWithItsParents) {
  const fs::path dir = root_ / "a" / "b" / "out";
  OutputFolder folder;
  std::string error;
  ASSERT_TRUE(folder.Open(dir.string(), false, {}, &error)) << error;
  ASSERT_TRUE(
      folder.Write({{"nodes.csv", "1\n"}, {"summary.json", "{}"}}, &error))
      << error;
  ASSERT_TRUE(folder.Commit(&error)) << error;
  EXPECT_EQ(Names(dir), (std::set<std::string>{"nodes.csv", "summary.json"}));
  EXPECT_EQ(Names(root_ / "a" / "b"), (std::set<std::string>{"out"}));
}

TEST_F(OutputFolderTest, ARunThatNeverCommitsLeavesNothing) {
  {
    OutputFolder folder;
    std::string error;
    ASSERT_TRUE(
        folder.Open((root_ / "x" / "y" / "out").string(), false, {}, &error))
        << error;
    ASSERT_TRUE(folder.Write({{"nodes.csv", "1\n"}}, &error)) << error;
  }
  EXPECT_TRUE(Names(root_).empty());
}

TEST_F(OutputFolderTest, NonEmptyFolderNeedsOverwrite) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  Put(dir / "summary.json", "old");
  OutputFolder folder;
  std::string error;
  EXPECT_FALSE(folder.Open(dir.string(), false, {}, &error));
  EXPECT_THAT(error, HasSubstr("--overwrite"));
  EXPECT_EQ(Text(dir / "summary.json"), "old");
}

TEST_F(OutputFolderTest, OverwriteReplacesTheEarlierRunAsAWhole) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  // An earlier inverse run with plots.
  for (const char* name : {"nodes.csv", "trim_nodes.csv", "alpha.png",
                           "plots.gp", "summary.json"}) {
    Put(dir / name, "old");
  }
  OutputFolder folder;
  std::string error;
  ASSERT_TRUE(folder.Open(dir.string(), true, {}, &error)) << error;
  ASSERT_TRUE(
      folder.Write({{"nodes.csv", "new"}, {"summary.json", "new"}}, &error))
      << error;
  ASSERT_TRUE(folder.Commit(&error)) << error;
  EXPECT_EQ(Names(dir), (std::set<std::string>{"nodes.csv", "summary.json"}));
  EXPECT_EQ(Text(dir / "nodes.csv"), "new");
  EXPECT_EQ(Names(root_), (std::set<std::string>{"out"}));  // nothing aside
}

TEST_F(OutputFolderTest, OverwriteNeverReplacesAFolderWithOtherFiles) {
  const fs::path dir = root_ / "home";
  fs::create_directories(dir);
  Put(dir / "summary.json", "old");
  Put(dir / "thesis.tex", "precious");
  OutputFolder folder;
  std::string error;
  EXPECT_FALSE(folder.Open(dir.string(), true, {}, &error));
  EXPECT_THAT(error, HasSubstr("thesis.tex"));
  // Not an ifd output folder without summary.json either.
  fs::remove(dir / "summary.json");
  fs::remove(dir / "thesis.tex");
  Put(dir / "holiday.png", "photo");
  OutputFolder second;
  EXPECT_FALSE(second.Open(dir.string(), true, {}, &error));
  EXPECT_THAT(error, HasSubstr("summary.json"));
  EXPECT_EQ(Names(dir), (std::set<std::string>{"holiday.png"}));
}

TEST_F(OutputFolderTest, NeverReplacesTheRunsOwnInputs) {
  const fs::path dir = root_ / "run";
  fs::create_directories(dir);
  Put(dir / "elements.csv", "controls");
  Put(dir / "summary.json", "old");
  OutputFolder folder;
  std::string error;
  EXPECT_FALSE(folder.Open((root_ / "run/").string(), true,
                           {(dir / "elements.csv").string()}, &error));
  EXPECT_THAT(error, HasSubstr("input"));
  EXPECT_EQ(Text(dir / "elements.csv"), "controls");
}

TEST_F(OutputFolderTest, NotAFolderOrNotWritableIsFoundAtOpen) {
  Put(root_ / "file", "x");
  std::string error;
  OutputFolder a;
  EXPECT_FALSE(a.Open((root_ / "file").string(), false, {}, &error));
  EXPECT_THAT(error, HasSubstr("not a folder"));
  OutputFolder b;
  EXPECT_FALSE(b.Open((root_ / "file" / "out").string(), false, {}, &error));
  EXPECT_THAT(error, HasSubstr("not a folder"));
  OutputFolder c;  // /proc refuses new folders, also to root
  EXPECT_FALSE(c.Open("/proc/ifd_output", false, {}, &error));
  EXPECT_THAT(error, HasSubstr("cannot write in /proc"));
  OutputFolder d;
  EXPECT_FALSE(d.Open("/", false, {}, &error));
  EXPECT_EQ(Names(root_), (std::set<std::string>{"file"}));
}

TEST_F(OutputFolderTest, AFolderFilledDuringTheRunIsLeftAlone) {
  const fs::path dir = root_ / "out";
  OutputFolder folder;
  std::string error;
  ASSERT_TRUE(folder.Open(dir.string(), false, {}, &error)) << error;
  ASSERT_TRUE(folder.Write({{"nodes.csv", "new"}}, &error)) << error;
  fs::create_directories(dir);
  Put(dir / "other.txt", "someone else's");
  EXPECT_FALSE(folder.Commit(&error));
  EXPECT_THAT(error, HasSubstr("nothing written"));
  EXPECT_EQ(Names(dir), (std::set<std::string>{"other.txt"}));
}

TEST_F(OutputFolderTest, RemoveStagedDropsHalfDrawnPlots) {
  const fs::path dir = root_ / "out";
  OutputFolder folder;
  std::string error;
  ASSERT_TRUE(folder.Open(dir.string(), false, {}, &error)) << error;
  ASSERT_TRUE(folder.Write({{"nodes.csv", "1"}, {"alpha.png", "half"}}, &error))
      << error;
  folder.RemoveStaged(".png");
  ASSERT_TRUE(folder.Commit(&error)) << error;
  EXPECT_EQ(Names(dir), (std::set<std::string>{"nodes.csv"}));
}

}  // namespace
}  // namespace output_folder_test
}  // namespace ifd
