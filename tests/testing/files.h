// Test helpers for files: a temporary folder per test, text files written
// and read back whole, their lines and a folder's entries, a CSV text
// parsed here (not by the readers under test) and strict JSON.
#ifndef IFD_TESTS_TESTING_FILES_H_
#define IFD_TESTS_TESTING_FILES_H_

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"

namespace ifd {
namespace test {

// A fresh directory under the system temporary directory, removed with its
// contents at the end of the test.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const ::testing::TestInfo* info =
        ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "ifd_io_test_" + std::to_string(::getpid()) + "_" +
                       std::to_string(counter++);
    if (info != nullptr) name += std::string("_") + info->name();
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const {
    return (path_ / name).string();
  }

 private:
  std::filesystem::path path_;
};

// Writes `text` to `path`, its folder created if needed.
inline void WriteText(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(
      std::filesystem::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// The whole file at `path` ("" if it cannot be read).
inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The lines of `text`, without their newlines.
inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

// Names of the entries of a directory (empty if it does not exist).
inline std::vector<std::string> DirectoryEntries(
    const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A CSV text with a header, parsed here (not by ReadCsv): header names and
// one map column -> value per row.
struct ParsedCsv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, double>> rows;
};

inline ParsedCsv ParseCsvText(const std::string& text) {
  ParsedCsv csv;
  const std::vector<std::string> lines = Lines(text);
  auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return fields;
  };
  if (lines.empty()) return csv;
  csv.header = split(lines[0]);
  for (size_t l = 1; l < lines.size(); ++l) {
    const std::vector<std::string> fields = split(lines[l]);
    EXPECT_EQ(fields.size(), csv.header.size()) << "line " << l + 1;
    std::map<std::string, double> row;
    for (size_t c = 0; c < fields.size() && c < csv.header.size(); ++c) {
      row[csv.header[c]] = std::stod(fields[c]);
    }
    csv.rows.push_back(row);
  }
  return csv;
}

// Strict JSON (RFC 8259), as other tools read summary.json.
inline bool ValidJson(const std::string& text) {
  return nlohmann::json::accept(text);
}

// The header of a controls file (--controls, the columns ReadControls
// needs).
constexpr const char* kControlsHeader =
    "element,t0,t1,aileron,elevator,rudder,throttle\n";

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_TESTING_FILES_H_
