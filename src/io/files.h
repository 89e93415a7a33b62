// Files as a whole: reading one (a regular file, named in every message),
// writing several all-or-nothing, and a run's output folder committed as a
// whole.
#ifndef IFD_IO_FILES_H_
#define IFD_IO_FILES_H_

#include <map>
#include <string>
#include <vector>

namespace ifd {

// The whole file as text; false with *error naming the file (missing, not a
// regular file, unreadable).
bool ReadWholeFile(const std::string& path, std::string* text,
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

#endif  // IFD_IO_FILES_H_
