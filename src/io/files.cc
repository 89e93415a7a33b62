#include "ifd/io/files.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "glog/logging.h"

namespace ifd {

bool ReadWholeFile(const std::string& path, std::string* text,
                   std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    *error = path + ": cannot open the file (" +
             (ec ? ec.message() : std::string("no such file")) + ")";
    return false;
  }
  if (!fs::is_regular_file(status)) {
    *error = path + ": cannot open the file (not a regular file)";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open the file";
    return false;
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) {
    *error = path + ": cannot read the file";
    return false;
  }
  *text = contents.str();
  return true;
}

bool WriteFiles(const std::string& dir,
                const std::map<std::string, std::string>& files,
                std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "--output_dir=" + dir + ": cannot create the directory (" +
             ec.message() + ")";
    return false;
  }
  std::vector<std::pair<fs::path, fs::path>> staged;
  for (const auto& [name, content] : files) {
    const fs::path final_path = fs::path(dir) / name;
    const fs::path temp_path = fs::path(dir) / ("." + name + ".partial");
    std::ofstream out(temp_path, std::ios::binary);
    out << content;
    out.close();
    if (!out) {
      *error = final_path.string() + ": cannot write the file";
      for (const auto& s : staged) fs::remove(s.first, ec);
      fs::remove(temp_path, ec);
      return false;
    }
    staged.emplace_back(temp_path, final_path);
  }
  for (size_t k = 0; k < staged.size(); ++k) {
    const auto& [temp_path, final_path] = staged[k];
    fs::rename(temp_path, final_path, ec);
    if (ec) {
      *error = final_path.string() + ": cannot move the file into place (" +
               ec.message() + ")";
      std::error_code ignored;
      for (size_t r = k; r < staged.size(); ++r) {
        fs::remove(staged[r].first, ignored);
      }
      return false;
    }
  }
  return true;
}

bool IsRunOutputName(const std::string& name) {
  static const char* const kNames[] = {
      "nodes.csv",         "elements.csv", "trim_nodes.csv",
      "trim_elements.csv", "summary.json", "plots.gp",
      "path.csv",          "outputs.csv",  "limits.csv"};
  for (const char* known : kNames) {
    if (name == known) return true;
  }
  // --compare's control histories.
  if (name.rfind("compare_", 0) == 0 && name.size() > 12 &&
      name.compare(name.size() - 4, 4, ".csv") == 0) {
    return true;
  }
  return name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0 &&
         name[0] != '.';
}

namespace {

namespace fs = std::filesystem;

// `inner` is `outer` or inside it (both absolute and normal).
bool IsInside(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

// A fresh folder "<parent>/<prefix>XXXXXX"; "" with *error on failure.
std::string MakeUniqueFolder(const fs::path& parent, const std::string& prefix,
                             std::string* error) {
  std::string pattern = (parent / (prefix + "XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr) {
    *error = std::strerror(errno);
    return "";
  }
  return buffer.data();
}

// The folder of --output_dir (`flag` names it in messages), absolute and
// normal, through symbolic links when it exists (*exists says so).
bool ResolveTarget(const std::string& dir, const std::string& flag,
                   fs::path* target, bool* exists, std::string* error) {
  std::error_code ec;
  *target = fs::absolute(dir, ec).lexically_normal();
  if (ec) {
    *error = flag + ": cannot resolve the path (" + ec.message() + ")";
    return false;
  }
  if (!target->has_filename()) *target = target->parent_path();
  if (!target->has_filename() || *target == target->root_path()) {
    *error = flag + ": cannot be the root folder";
    return false;
  }
  const fs::file_status status = fs::status(*target, ec);
  *exists = !ec && fs::exists(status);
  if (ec && status.type() != fs::file_type::not_found) {
    *error = flag + ": cannot examine the folder (" + ec.message() + ")";
    return false;
  }
  if (*exists) {
    if (!fs::is_directory(status)) {
      *error = flag + ": exists and is not a folder";
      return false;
    }
    *target = fs::canonical(*target, ec);  // through symbolic links
    if (ec) {
      *error = flag + ": cannot resolve the path (" + ec.message() + ")";
      return false;
    }
  }
  return true;
}

// The run's own inputs are never in the folder it replaces.
bool CheckInputsOutside(const std::vector<std::string>& inputs,
                        const fs::path& target, const std::string& flag,
                        std::string* error) {
  std::error_code ec;
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    const fs::path path = fs::weakly_canonical(fs::absolute(input, ec), ec);
    if (!ec && IsInside(path, target)) {
      *error = flag + ": the folder holds the run's input " + input +
               ", which the output would replace; write to another folder";
      return false;
    }
  }
  return true;
}

// An existing folder may be replaced when it is empty, or with `overwrite`
// when it holds an earlier run's output: only ifd's regular files, among
// them a summary.json.
bool CheckReplaceable(const fs::path& target, bool overwrite,
                      const std::string& flag, std::string* error) {
  std::error_code ec;
  bool empty = true, has_summary = false;
  std::string foreign;
  for (fs::directory_iterator it(target, ec), end; !ec && it != end;
       it.increment(ec)) {
    empty = false;
    const std::string name = it->path().filename().string();
    has_summary = has_summary || name == "summary.json";
    if (foreign.empty() && (!IsRunOutputName(name) ||
                            !it->is_regular_file(ec) || it->is_symlink(ec))) {
      foreign = name;
    }
  }
  if (ec) {
    *error = flag + ": cannot list the folder (" + ec.message() + ")";
    return false;
  }
  if (!empty && !overwrite) {
    *error = flag +
             ": the folder is not empty; give a new folder, or "
             "--overwrite to replace an earlier run's output";
    return false;
  }
  if (!empty && !foreign.empty()) {
    *error = flag + ": the folder holds '" + foreign +
             "', which is not an ifd output file; not replaced";
    return false;
  }
  if (!empty && !has_summary) {
    *error = flag +
             ": the folder has no summary.json, so it is not an ifd "
             "output folder; not replaced";
    return false;
  }
  return true;
}

// The missing folders of `parent`, created now; *created lists them,
// deepest last, as they are made (removed again if the run fails).
bool CreateParents(const fs::path& parent, const std::string& flag,
                   std::vector<std::string>* created, std::string* error) {
  std::error_code ec;
  fs::path existing = parent;
  std::vector<fs::path> missing;
  while (!fs::exists(existing, ec) && existing.has_relative_path()) {
    missing.push_back(existing);
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) {
    *error = flag + ": " + existing.string() + " is not a folder";
    return false;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) || ec) {
      *error = flag + ": cannot create the folder " + it->string() + " (" +
               (ec ? ec.message() : std::string("exists")) + ")";
      return false;
    }
    created->push_back(it->string());
  }
  return true;
}

}  // namespace

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  for (auto it = created_parents_.rbegin(); it != created_parents_.rend();
       ++it) {
    fs::remove(*it, ec);  // only if still empty
  }
}

bool OutputFolder::Open(const std::string& dir, bool overwrite,
                        const std::vector<std::string>& inputs,
                        std::string* error) {
  CHECK(staging_.empty()) << "OutputFolder opened twice";
  flag_ = "--output_dir=" + dir;
  if (dir.empty()) {
    *error = "--output_dir is required";
    return false;
  }
  fs::path target;
  bool exists = false;
  if (!ResolveTarget(dir, flag_, &target, &exists, error) ||
      !CheckInputsOutside(inputs, target, flag_, error) ||
      (exists && !CheckReplaceable(target, overwrite, flag_, error))) {
    return false;
  }
  const fs::path parent = target.parent_path();
  if (!CreateParents(parent, flag_, &created_parents_, error)) return false;
  std::string problem;
  staging_ = MakeUniqueFolder(
      parent, "." + target.filename().string() + ".ifd-", &problem);
  if (staging_.empty()) {
    *error =
        flag_ + ": cannot write in " + parent.string() + " (" + problem + ")";
    return false;
  }
  target_ = target.string();
  overwrite_ = overwrite;
  return true;
}

bool OutputFolder::Write(const std::map<std::string, std::string>& files,
                         std::string* error) {
  CHECK(!staging_.empty()) << "OutputFolder::Write before Open";
  for (const auto& [name, content] : files) {
    CHECK(name.find('/') == std::string::npos) << name;
    const fs::path path = fs::path(staging_) / name;
    std::ofstream out(path, std::ios::binary);
    out << content;
    out.close();
    if (!out) {
      *error =
          flag_ + ": cannot write " + name + " (" + std::strerror(errno) + ")";
      return false;
    }
  }
  return true;
}

void OutputFolder::RemoveStaged(const std::string& suffix) {
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (fs::directory_iterator it(staging_, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      doomed.push_back(it->path());
    }
  }
  for (const fs::path& path : doomed) fs::remove(path, ec);
}

bool OutputFolder::Commit(std::string* error) {
  CHECK(!staging_.empty() && !committed_) << "OutputFolder::Commit";
  std::error_code ec;
  // A folder that is empty now is replaced by the rename itself; one with
  // files (--overwrite, checked by Open) is moved aside first.
  std::string aside;
  if (fs::exists(target_, ec) && !fs::is_empty(target_, ec)) {
    if (!overwrite_) {
      *error = flag_ +
               ": the folder was filled by something else during the run; "
               "nothing written";
      return false;
    }
    std::string problem;
    aside = MakeUniqueFolder(
        fs::path(target_).parent_path(),
        "." + fs::path(target_).filename().string() + ".ifd-old-", &problem);
    if (aside.empty()) {
      *error = flag_ + ": cannot move the earlier output aside (" + problem +
               "); nothing changed";
      return false;
    }
    fs::rename(target_, aside, ec);  // onto the empty unique folder
    if (ec) {
      *error = flag_ + ": cannot move the earlier output aside (" +
               ec.message() + "); nothing changed";
      fs::remove(aside, ec);
      return false;
    }
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    *error =
        flag_ + ": cannot move the output into place (" + ec.message() + ")";
    if (!aside.empty()) {
      std::error_code restore;
      fs::rename(aside, target_, restore);
      *error += restore ? "; the earlier output is in " + aside
                        : "; the earlier output is unchanged";
    }
    return false;
  }
  committed_ = true;
  if (!aside.empty()) {
    fs::remove_all(aside, ec);
    if (ec) {
      std::fprintf(stderr,
                   "ifd: warning: cannot remove the earlier output moved to "
                   "%s (%s)\n",
                   aside.c_str(), ec.message().c_str());
    }
  }
  return true;
}

}  // namespace ifd
