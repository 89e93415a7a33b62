#include "src/io.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "glog/logging.h"
#include "src/input_limits.h"
#include "src/rotation.h"
#include "src/time_element.h"

namespace ifd {
namespace {

void AppendValues(std::string* out, std::initializer_list<double> v) {
  for (double value : v) AppendExact(value, out, true);
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::string NodesCsv(const RigidBody& body, const Trajectory& trajectory) {
  std::string out = std::string(kNodesHeader) + "\n";
  for (size_t j = 0; j < trajectory.nodes.size(); ++j) {
    const NodeState& node = trajectory.nodes[j];
    const Eigen::Vector3d euler = QuaternionToEuler321(node.q.data());
    const Eigen::Vector3d v_b = NodeBodyVelocity(body, node);
    const Eigen::Vector3d omega_b = NodeBodyRates(body, node);
    out += std::to_string(j + 1);
    AppendValues(&out,
                 {trajectory.t[j], node.x[0], node.x[1], node.x[2], node.q[0],
                  node.q[1], node.q[2], node.q[3], euler[0], euler[1], euler[2],
                  v_b[0], v_b[1], v_b[2], omega_b[0], omega_b[1], omega_b[2]});
    out += '\n';
  }
  return out;
}

std::string ElementsHeader(const std::vector<ControlInfo>& controls) {
  CHECK_EQ(static_cast<int>(controls.size()), kNumControls);
  std::string header = "element,t0,t1";
  for (const ControlInfo& c : controls) header += "," + c.name;
  return header + ",u,v,w,p,q,r,alpha,beta";
}

std::string ElementsCsv(const Trajectory& trajectory,
                        const std::vector<ControlInfo>& controls) {
  std::string out = ElementsHeader(controls) + "\n";
  for (int i = 0; i < trajectory.num_elements(); ++i) {
    const ElementKinematics k = ElementBodyKinematics(trajectory, i);
    const Eigen::Vector4d d = trajectory.controls(i);
    out += std::to_string(i + 1);
    AppendValues(&out, {trajectory.t[i], trajectory.t[i + 1], d[0], d[1], d[2],
                        d[3], k.v_b[0], k.v_b[1], k.v_b[2], k.omega_b[0],
                        k.omega_b[1], k.omega_b[2], k.alpha_aoa, k.beta});
    out += '\n';
  }
  return out;
}

int CsvTable::Column(const std::string& name) const {
  for (size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == name) return static_cast<int>(c);
  }
  return -1;
}

namespace {

// A CSV number, locale-independently (std::from_chars), with an optional
// sign: the whole field or nothing.
bool ParseCsvNumber(const std::string& field, double* value) {
  std::string text = field;
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  if (text.empty() || text[0] == '+') return false;
  const char* const end = text.data() + text.size();
  const std::from_chars_result result =
      std::from_chars(text.data(), end, *value, std::chars_format::general);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(*value);
}

// The whole file as text; false with *error naming it.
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

}  // namespace

void AppendExact(double value, std::string* out, bool comma) {
  // Sign, 17 digits, point and exponent: 24 characters at most.
  char buffer[32];
  char* begin = buffer;
  if (comma) *begin++ = ',';
  const std::to_chars_result end = std::to_chars(
      begin, buffer + sizeof(buffer), value, std::chars_format::general, 17);
  CHECK(end.ec == std::errc()) << "to_chars";
  out->append(buffer, end.ptr);
}

std::string Exact(double value) {
  std::string text;
  AppendExact(value, &text);
  return text;
}

bool ParseCsv(const std::string& text, const std::string& source,
              CsvTable* table, std::string* error) {
  *table = CsvTable();
  // A UTF-8 byte-order mark before the header (spreadsheet exports).
  const size_t begin = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  int line_number = 0;
  size_t at = begin;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    ++line_number;
    if (Trim(line).empty()) continue;
    std::vector<std::string> fields = SplitCsvLine(line);
    for (std::string& f : fields) f = Trim(f);
    if (table->columns.empty()) {
      for (size_t c = 0; c < fields.size(); ++c) {
        for (size_t d = 0; d < c; ++d) {
          if (fields[c] == fields[d]) {
            *error = source + ":" + std::to_string(line_number) +
                     ": duplicate column '" + fields[c] + "' in the header";
            return false;
          }
        }
      }
      table->columns = fields;
      continue;
    }
    if (fields.size() != table->columns.size()) {
      *error = source + ":" + std::to_string(line_number) + ": " +
               std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(table->columns.size());
      return false;
    }
    std::vector<double> row(fields.size());
    for (size_t c = 0; c < fields.size(); ++c) {
      if (!ParseCsvNumber(fields[c], &row[c])) {
        // Bounded: a field is quoted up to 40 characters.
        const std::string shown =
            fields[c].size() > 40 ? fields[c].substr(0, 40) + "..." : fields[c];
        *error = source + ":" + std::to_string(line_number) + ": column " +
                 table->columns[c] + ": '" + shown + "' is not a finite number";
        return false;
      }
    }
    table->rows.push_back(std::move(row));
  }
  if (table->columns.empty()) {
    *error = source + ": the file is empty (no header row)";
    return false;
  }
  if (table->rows.empty()) {
    *error = source + ": the file has a header but no data rows";
    return false;
  }
  return true;
}

bool ReadCsv(const std::string& path, CsvTable* table, std::string* error) {
  std::string text;
  return ReadWholeFile(path, &text, error) &&
         ParseCsv(text, path, table, error);
}

bool ParseControls(const std::string& text, const std::string& source,
                   std::vector<double>* t,
                   std::vector<Eigen::Vector4d>* controls, std::string* error,
                   const std::vector<ControlInfo>& names) {
  CsvTable table;
  if (!ParseCsv(text, source, &table, error)) return false;
  CHECK_EQ(static_cast<int>(names.size()), kNumControls);
  std::vector<std::string> required = {"t0", "t1"};
  for (const ControlInfo& c : names) required.push_back(c.name);
  int col[6];
  for (int k = 0; k < 6; ++k) {
    col[k] = table.Column(required[k]);
    if (col[k] < 0) {
      *error = source + ": missing column '" + required[k] +
               "' (a control file has the columns of elements.csv: " +
               ElementsHeader(names) + ")";
      return false;
    }
  }
  t->clear();
  controls->clear();
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& row = table.rows[r];
    const std::string where = source + ": data row " + std::to_string(r + 1);
    const double t0 = row[col[0]], t1 = row[col[1]];
    if (!(t1 > t0)) {
      *error = where + ": t1 = " + std::to_string(t1) +
               " is not after t0 = " + std::to_string(t0) +
               " (times must increase)";
      return false;
    }
    if (!(std::abs(t0) <= limits::kMaxAbsTime &&
          std::abs(t1) <= limits::kMaxAbsTime)) {
      *error = where + ": t0 = " + Exact(t0) + ", t1 = " + Exact(t1) +
               ": times must lie within +-" + Exact(limits::kMaxAbsTime) + " s";
      return false;
    }
    const double dt = t1 - t0;
    if (!(dt >= limits::kMinStep && dt <= limits::kMaxStep)) {
      *error = where + ": the element length t1 - t0 = " + Exact(dt) +
               " s is outside [" + Exact(limits::kMinStep) + ", " +
               Exact(limits::kMaxStep) + "] s";
      return false;
    }
    // Contiguity relative to the element lengths (not to |t|: at large
    // times a relative-to-t test lets gaps and overlaps of whole elements
    // pass).
    if (!t->empty()) {
      const double previous_dt = t->back() - (*t)[t->size() - 2];
      const double gap = t0 - t->back();
      if (!(std::abs(gap) <= 1e-6 * std::min(dt, previous_dt))) {
        *error = where + ": t0 = " + std::to_string(t0) +
                 " does not continue the previous row's t1 = " +
                 std::to_string(t->back()) +
                 " (elements must be contiguous); gap " + Exact(gap) +
                 " s, more than 1e-6 of the element length";
        return false;
      }
    }
    const Eigen::Vector4d delta(row[col[2]], row[col[3]], row[col[4]],
                                row[col[5]]);
    if (!(delta.cwiseAbs().maxCoeff() <= limits::kMaxControl)) {
      *error = where + ": a control is beyond +-" + Exact(limits::kMaxControl) +
               " (rad or fraction)";
      return false;
    }
    if (t->empty()) t->push_back(t0);
    t->push_back(t1);
    controls->push_back(delta);
  }
  return true;
}

bool ReadControls(const std::string& path, std::vector<double>* t,
                  std::vector<Eigen::Vector4d>* controls, std::string* error,
                  const std::vector<ControlInfo>& names) {
  std::string text;
  return ReadWholeFile(path, &text, error) &&
         ParseControls(text, path, t, controls, error, names);
}

bool ParseInitialNode(const std::string& text, const std::string& source,
                      const RigidBody& body, NodeState* node, double* t0,
                      std::string* error) {
  CsvTable table;
  if (!ParseCsv(text, source, &table, error)) return false;
  const char* required[] = {"t",  "x", "y", "z", "qw", "qx", "qy",
                            "qz", "u", "v", "w", "p",  "q",  "r"};
  double value[14];
  for (int k = 0; k < 14; ++k) {
    const int c = table.Column(required[k]);
    if (c < 0) {
      *error = source + ": missing column '" + required[k] +
               "' (an initial state file has the columns of nodes.csv: " +
               kNodesHeader + ")";
      return false;
    }
    value[k] = table.rows[0][c];
  }
  const std::string where = source + ": first data row: ";
  const Eigen::Vector4d q(value[4], value[5], value[6], value[7]);
  if (!(std::abs(q.norm() - 1.0) <= limits::kMaxQuaternionNormError)) {
    *error = where +
             "the quaternion (qw,qx,qy,qz) is not a unit quaternion "
             "(|q| = " +
             Exact(q.norm()) + ", must be 1 within " +
             Exact(limits::kMaxQuaternionNormError) + ")";
    return false;
  }
  const Eigen::Vector3d x(value[1], value[2], value[3]);
  const Eigen::Vector3d v_b(value[8], value[9], value[10]);
  const Eigen::Vector3d omega_b(value[11], value[12], value[13]);
  if (!(std::abs(value[0]) <= limits::kMaxAbsTime)) {
    *error = where + "t = " + Exact(value[0]) + " s is beyond +-" +
             Exact(limits::kMaxAbsTime) + " s";
    return false;
  }
  if (!(x.cwiseAbs().maxCoeff() <= limits::kMaxPosition)) {
    *error = where + "the position (x,y,z) is beyond +-" +
             Exact(limits::kMaxPosition) + " m";
    return false;
  }
  if (!(v_b.norm() >= limits::kMinSpeed && v_b.norm() <= limits::kMaxSpeed)) {
    *error = where + "the airspeed |(u,v,w)| = " + Exact(v_b.norm()) +
             " m/s is outside [" + Exact(limits::kMinSpeed) + ", " +
             Exact(limits::kMaxSpeed) + "] m/s";
    return false;
  }
  if (!(omega_b.cwiseAbs().maxCoeff() <= limits::kMaxBodyRate)) {
    *error = where + "a body rate (p,q,r) is beyond +-" +
             Exact(limits::kMaxBodyRate) + " rad/s";
    return false;
  }
  *t0 = value[0];
  *node = MakeNodeState(body, q.normalized(), x, v_b, omega_b);
  return true;
}

bool ReadInitialNode(const std::string& path, const RigidBody& body,
                     NodeState* node, double* t0, std::string* error) {
  std::string text;
  return ReadWholeFile(path, &text, error) &&
         ParseInitialNode(text, path, body, node, t0, error);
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
  std::error_code ec;
  fs::path target = fs::absolute(dir, ec).lexically_normal();
  if (ec) {
    *error = flag_ + ": cannot resolve the path (" + ec.message() + ")";
    return false;
  }
  if (!target.has_filename()) target = target.parent_path();
  if (!target.has_filename() || target == target.root_path()) {
    *error = flag_ + ": cannot be the root folder";
    return false;
  }
  const fs::file_status status = fs::status(target, ec);
  const bool exists = !ec && fs::exists(status);
  if (ec && status.type() != fs::file_type::not_found) {
    *error = flag_ + ": cannot examine the folder (" + ec.message() + ")";
    return false;
  }
  if (exists) {
    if (!fs::is_directory(status)) {
      *error = flag_ + ": exists and is not a folder";
      return false;
    }
    target = fs::canonical(target, ec);  // through symbolic links
    if (ec) {
      *error = flag_ + ": cannot resolve the path (" + ec.message() + ")";
      return false;
    }
  }
  // The run's own inputs are never in the folder it replaces.
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    const fs::path path = fs::weakly_canonical(fs::absolute(input, ec), ec);
    if (!ec && IsInside(path, target)) {
      *error = flag_ + ": the folder holds the run's input " + input +
               ", which the output would replace; write to another folder";
      return false;
    }
  }
  if (exists) {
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
      *error = flag_ + ": cannot list the folder (" + ec.message() + ")";
      return false;
    }
    if (!empty && !overwrite) {
      *error = flag_ +
               ": the folder is not empty; give a new folder, or "
               "--overwrite to replace an earlier run's output";
      return false;
    }
    if (!empty && !foreign.empty()) {
      *error = flag_ + ": the folder holds '" + foreign +
               "', which is not an ifd output file; not replaced";
      return false;
    }
    if (!empty && !has_summary) {
      *error = flag_ +
               ": the folder has no summary.json, so it is not an ifd "
               "output folder; not replaced";
      return false;
    }
  }
  // The parent folders, created now and removed again if the run fails.
  const fs::path parent = target.parent_path();
  fs::path existing = parent;
  std::vector<fs::path> missing;
  while (!fs::exists(existing, ec) && existing.has_relative_path()) {
    missing.push_back(existing);
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) {
    *error = flag_ + ": " + existing.string() + " is not a folder";
    return false;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) || ec) {
      *error = flag_ + ": cannot create the folder " + it->string() + " (" +
               (ec ? ec.message() : std::string("exists")) + ")";
      return false;
    }
    created_parents_.push_back(it->string());
  }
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
