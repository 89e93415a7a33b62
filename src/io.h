// Output and input files of a solve (docs/method.md section 9; stable names and
// columns, other tools read them):
//   nodes.csv     node,t,x,y,z,qw,qx,qy,qz,phi,theta,psi,u,v,w,p,q,r
//   elements.csv  element,t0,t1,aileron,elevator,rudder,throttle,u,v,w,p,q,r,
//                 alpha,beta
// Nodal body velocity (u,v,w) = alpha_j^T lb_j / m and body rates
// (p,q,r) = J_bar^{-1} alpha_j^T hb_j; element body velocity
// v_bar = alpha_mid^T v_i and rates alpha_i^T omega_i, angles [rad].
#ifndef IFD_SRC_IO_H_
#define IFD_SRC_IO_H_

#include <map>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "src/aircraft_model.h"
#include "src/rigid_body.h"
#include "src/trajectory.h"

namespace ifd {

inline constexpr const char* kNodesHeader =
    "node,t,x,y,z,qw,qx,qy,qz,phi,theta,psi,u,v,w,p,q,r";
// The airplane's elements.csv header; other aircraft name their own
// controls in the four control columns (ElementsHeader).
inline constexpr const char* kElementsHeader =
    "element,t0,t1,aileron,elevator,rudder,throttle,u,v,w,p,q,r,alpha,beta";
std::string ElementsHeader(const std::vector<ControlInfo>& controls);

// Numbers in the CSV files: the characters of printf's "%.17g" (17
// significant digits, so that every double reads back exactly), written by
// std::to_chars, which the standard defines as that conversion and which
// does it without printf's multi-precision arithmetic (printf took 3-4 s
// of the files of n = 100001). Appends value to *out, after a comma if
// `comma`.
void AppendExact(double value, std::string* out, bool comma = false);
std::string Exact(double value);

std::string NodesCsv(const RigidBody& body, const Trajectory& trajectory);
std::string ElementsCsv(
    const Trajectory& trajectory,
    const std::vector<ControlInfo>& controls = AirplaneControls());

// A CSV table with a header row; values parsed as doubles.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int Column(const std::string& name) const;  // -1 if absent
};
// Reads a CSV file; false with *error naming the file, line and problem
// (unreadable, empty, duplicate column, ragged row, non-numeric or
// non-finite value). A UTF-8 byte-order mark before the header is skipped;
// numbers are read locale-independently. ParseCsv does the same on text,
// `source` naming it in messages (also the entry point of fuzz/).
bool ReadCsv(const std::string& path, CsvTable* table, std::string* error);
bool ParseCsv(const std::string& text, const std::string& source,
              CsvTable* table, std::string* error);

// Reads an elements.csv-style control file: grid t (from t0 of each row and
// t1 of the last) and controls per element. Checks the columns
// (t0,t1,aileron,elevator,rudder,throttle at least; others are ignored),
// strictly increasing times, contiguity (t1 of a row equals t0 of the next
// within 1e-6 of the element length), the ranges of src/input_limits.h
// (|t|, element length, |control|). The control columns are those named by
// `names` (the aircraft's). ParseControls: the same on text.
bool ReadControls(const std::string& path, std::vector<double>* t,
                  std::vector<Eigen::Vector4d>* controls, std::string* error,
                  const std::vector<ControlInfo>& names = AirplaneControls());
bool ParseControls(const std::string& text, const std::string& source,
                   std::vector<double>* t,
                   std::vector<Eigen::Vector4d>* controls, std::string* error,
                   const std::vector<ControlInfo>& names = AirplaneControls());

// Reads the first row of a nodes.csv file as a node state. The quaternion
// must have unit norm within 1e-6 (it is then normalized); time, position,
// airspeed and rates must lie in the ranges of src/input_limits.h.
// ParseInitialNode: the same on text.
bool ReadInitialNode(const std::string& path, const RigidBody& body,
                     NodeState* node, double* t0, std::string* error);
bool ParseInitialNode(const std::string& text, const std::string& source,
                      const RigidBody& body, NodeState* node, double* t0,
                      std::string* error);

// Writes files into `dir` (created if needed) only when all can be written:
// each goes to a temporary name first and is renamed into place (a failed
// rename removes the temporary files left). For a run's output folder use
// OutputFolder, which commits the folder as a whole.
bool WriteFiles(const std::string& dir,
                const std::map<std::string, std::string>& files,
                std::string* error);

// A run's output folder (--output_dir), committed all-or-nothing: after a
// run it holds exactly that run's complete files, or it is as it was.
//   Open    before any work: checks the folder (below) and makes a fresh
//           staging folder beside it, "<parent>/.<name>.ifd-XXXXXX", which
//           also proves the parent writable (so an unwritable output is bad
//           input, found before the solve).
//   Write   the files into the staging folder; plots are drawn there too.
//   Commit  renames the staging folder into place. With `overwrite` the old
//           folder is first renamed aside, and removed only once the new one
//           is in place (restored if that rename fails).
// Without Commit (a failed solve, an error) the destructor removes the
// staging folder and the parent folders Open created.
// Open refuses: a path that is not a folder; a non-empty folder unless
// `overwrite`; with `overwrite`, a folder holding anything ifd does not
// write (IsRunOutputName) or without summary.json, so that --overwrite never
// deletes a user's files; a folder holding one of `inputs` (the run's input
// files: a run never replaces its own inputs).
class OutputFolder {
 public:
  OutputFolder() = default;
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  ~OutputFolder();

  bool Open(const std::string& dir, bool overwrite,
            const std::vector<std::string>& inputs, std::string* error);
  bool Write(const std::map<std::string, std::string>& files,
             std::string* error);
  // Removes the staging folder's files whose names end in `suffix` (plots
  // a failed gnuplot left half drawn).
  void RemoveStaged(const std::string& suffix);
  bool Commit(std::string* error);

  const std::string& staging() const { return staging_; }
  const std::string& target() const { return target_; }

 private:
  std::string flag_;     // "--output_dir=<as given>", for messages
  std::string target_;   // the folder, absolute
  std::string staging_;  // the staging folder, absolute; empty: none
  std::vector<std::string> created_parents_;  // deepest last
  bool overwrite_ = false;
  bool committed_ = false;
};

// The names of the files an ifd run writes into its output folder:
// the CSV files, summary.json, plots.gp and *.png.
bool IsRunOutputName(const std::string& name);

}  // namespace ifd

#endif  // IFD_SRC_IO_H_
