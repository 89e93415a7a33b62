// Where ifd finds its data files (the aircraft definitions of data/), found
// at run time with no path of the build machine compiled in:
//   1. the environment variable IFD_DATA_DIR, if it is set and not empty;
//   2. otherwise the installed layout, relative to the running executable
//      (/proc/self/exe with its links resolved):
//        <prefix>/bin/ifd  ->  <prefix>/share/ifd/aircraft/a4d.yaml
//      (the path from bin to the data is the install's, ../share/ifd by
//      default). The build tree repeats that layout: executables in
//      build/bin, and build/share/ifd a link to data/ made by CMake.
// Where the executable's path cannot be read, the rule applies to the
// working directory instead. A file that is not there is reported by its
// reader, with the full path.
#ifndef IFD_IO_DATA_PATHS_H_
#define IFD_IO_DATA_PATHS_H_

#include <string>

namespace ifd {

// The data directory (rules above), without a trailing slash.
std::string DataDir();

// DataDir() joined with a path relative to it: "aircraft/bo105.yaml".
std::string DataPath(const std::string& relative);

// The default aircraft file: DataPath("aircraft/a4d.yaml").
std::string DefaultAircraftPath();

}  // namespace ifd

#endif  // IFD_IO_DATA_PATHS_H_
