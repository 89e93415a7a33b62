// WriteFiles (src/io/files.h): several files written all or nothing, no
// partial file left. The output folder is output_folder_test.cc's.
#include "ifd/io/files.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/files.h"

namespace ifd {
namespace files_test {
namespace {

namespace fs = std::filesystem;
using test::DirectoryEntries;
using test::ReadText;
using test::TempDir;
using test::WriteText;
using ::testing::HasSubstr;

TEST(WriteFilesTest, WritesAllFilesAndNoPartialFiles) {
  const TempDir dir;
  const fs::path out = dir.path() / "nested" / "out";
  const std::map<std::string, std::string> files = {
      {"nodes.csv", "a,b\n1,2\n"},
      {"summary.json", "{\"k\": 1}\n"},
      {"empty.txt", ""}};
  std::string error;
  ASSERT_TRUE(WriteFiles(out.string(), files, &error)) << error;
  EXPECT_EQ(
      DirectoryEntries(out),
      std::vector<std::string>({"empty.txt", "nodes.csv", "summary.json"}));
  for (const auto& [name, content] : files) {
    EXPECT_EQ(ReadText((out / name).string()), content) << name;
  }
  // Writing again replaces the files in place.
  ASSERT_TRUE(WriteFiles(out.string(), {{"nodes.csv", "c\n3\n"}}, &error))
      << error;
  EXPECT_EQ(ReadText((out / "nodes.csv").string()), "c\n3\n");
  EXPECT_EQ(DirectoryEntries(out).size(), 3u);
}

TEST(WriteFilesTest, UnwritableDirectoryFailsWithoutFiles) {
  const TempDir dir;
  const std::string blocker = dir / "a_file";
  WriteText(blocker, "not a directory\n");
  std::string error;
  EXPECT_FALSE(WriteFiles(blocker, {{"nodes.csv", "x\n"}}, &error));
  EXPECT_THAT(error, HasSubstr(blocker));
  EXPECT_EQ(DirectoryEntries(dir.path()), std::vector<std::string>({"a_file"}));
  EXPECT_EQ(ReadText(blocker), "not a directory\n");
}

}  // namespace
}  // namespace files_test
}  // namespace ifd
