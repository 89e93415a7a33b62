// Tests of the run-time data location (src/io/data_paths.h): the IFD_DATA_DIR
// override, and the rule relative to the executable checked in the build
// tree, whose layout repeats the installed one (build/bin, build/share/ifd).
// The expected directory is recomputed here from /proc/self/exe by string
// operations, not with std::filesystem's normalisation.
#include "ifd/io/data_paths.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "ifd/model/force_laws.h"

namespace ifd {
namespace data_paths_test {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file),
                     std::istreambuf_iterator<char>());
}

// <directory of this test executable>/../share/ifd, by string operations.
std::string ExpectedBuildTreeDataDir() {
  char buffer[4096];
  const ssize_t size = readlink("/proc/self/exe", buffer, sizeof(buffer) - 1);
  EXPECT_GT(size, 0);
  const std::string exe(buffer, size > 0 ? size : 0);
  const std::string bin = exe.substr(0, exe.rfind('/'));   // build/bin
  const std::string root = bin.substr(0, bin.rfind('/'));  // build
  return root + "/share/ifd";
}

// Sets IFD_DATA_DIR for the scope of the test (nullptr: unset) and restores
// it after.
class ScopedDataDir {
 public:
  explicit ScopedDataDir(const char* value) {
    const char* old = std::getenv("IFD_DATA_DIR");
    if (old != nullptr) old_ = std::make_unique<std::string>(old);
    if (value == nullptr) {
      unsetenv("IFD_DATA_DIR");
    } else {
      setenv("IFD_DATA_DIR", value, 1);
    }
  }
  ~ScopedDataDir() {
    if (old_) {
      setenv("IFD_DATA_DIR", old_->c_str(), 1);
    } else {
      unsetenv("IFD_DATA_DIR");
    }
  }

 private:
  std::unique_ptr<std::string> old_;
};

TEST(DataPathsTest, EnvironmentVariableOverrides) {
  ScopedDataDir scoped("/opt/ifd-data");
  EXPECT_EQ(DataDir(), "/opt/ifd-data");
  EXPECT_EQ(DataPath("aircraft/bo105.yaml"),
            "/opt/ifd-data/aircraft/bo105.yaml");
  EXPECT_EQ(DefaultAircraftPath(), "/opt/ifd-data/aircraft/a4d.yaml");
}

TEST(DataPathsTest, EnvironmentVariableLosesTrailingSlashAndDots) {
  ScopedDataDir scoped("/opt/ifd/../ifd-data/");
  EXPECT_EQ(DataDir(), "/opt/ifd-data");
}

TEST(DataPathsTest, EmptyEnvironmentVariableIsIgnored) {
  ScopedDataDir scoped("");
  EXPECT_EQ(DataDir(), ExpectedBuildTreeDataDir());
}

TEST(DataPathsTest, RelativeToTheExecutable) {
  ScopedDataDir scoped(nullptr);
  EXPECT_EQ(DataDir(), ExpectedBuildTreeDataDir());
  EXPECT_EQ(DefaultAircraftPath(),
            ExpectedBuildTreeDataDir() + "/aircraft/a4d.yaml");
}

// The build tree's data are the repository's data/ (a link or a copy).
TEST(DataPathsTest, BuildTreeHoldsTheRepositoryData) {
  ScopedDataDir scoped(nullptr);
  for (const char* file : {"aircraft/a4d.yaml", "aircraft/bo105.yaml"}) {
    const std::string text = ReadText(DataPath(file));
    EXPECT_FALSE(text.empty()) << DataPath(file);
    EXPECT_EQ(text, ReadText(std::string(IFD_SOURCE_DIR) + "/data/" + file))
        << file;
  }
}

TEST(DataPathsTest, DefaultAircraftLoads) {
  ScopedDataDir scoped(nullptr);
  std::unique_ptr<AircraftModel> model;
  std::string error;
  ASSERT_TRUE(LoadAircraftModel(DefaultAircraftPath(), &model, &error))
      << error;
  EXPECT_GT(model->reference_speed(), 0.0);
}

}  // namespace
}  // namespace data_paths_test
}  // namespace ifd
