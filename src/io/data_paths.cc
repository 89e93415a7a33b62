#include "ifd/io/data_paths.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

// The path from the installed executables to the installed data, from the
// install directories (CMake: src/CMakeLists.txt); the build tree repeats it.
#ifndef IFD_DATA_FROM_BIN
#define IFD_DATA_FROM_BIN "../share/ifd"
#endif

namespace ifd {
namespace {

namespace fs = std::filesystem;

// The directory of the running executable, or "." where /proc/self/exe
// cannot be read.
fs::path ExecutableDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error || exe.empty()) return fs::path(".");
  return exe.parent_path();
}

// lexically_normal keeps a trailing separator ("a/b/" for "a/b/c/.."); the
// root "/" stays as it is.
std::string Normal(const fs::path& path) {
  fs::path normal = path.lexically_normal();
  if (!normal.has_filename() && normal.has_relative_path()) {
    normal = normal.parent_path();
  }
  return normal.string();
}

}  // namespace

std::string DataDir() {
  const char* env = std::getenv("IFD_DATA_DIR");
  if (env != nullptr && env[0] != '\0') {
    return Normal(env);
  }
  return Normal(ExecutableDir() / IFD_DATA_FROM_BIN);
}

std::string DataPath(const std::string& relative) {
  return (fs::path(DataDir()) / relative).string();
}

std::string DefaultAircraftPath() { return DataPath("aircraft/a4d.yaml"); }

}  // namespace ifd
