#include "src/io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "glog/logging.h"
#include "src/rotation.h"
#include "src/time_element.h"

namespace ifd {
namespace {

void AppendValues(std::ostringstream* out, std::initializer_list<double> v) {
  char buffer[40];
  for (double value : v) {
    std::snprintf(buffer, sizeof(buffer), ",%.17g", value);
    *out << buffer;
  }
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
  std::ostringstream out;
  out << kNodesHeader << "\n";
  for (size_t j = 0; j < trajectory.nodes.size(); ++j) {
    const NodeState& node = trajectory.nodes[j];
    const Eigen::Vector3d euler = QuaternionToEuler321(node.q.data());
    const Eigen::Vector3d v_b = NodeBodyVelocity(body, node);
    const Eigen::Vector3d omega_b = NodeBodyRates(body, node);
    out << (j + 1);
    AppendValues(&out,
                 {trajectory.t[j], node.x[0], node.x[1], node.x[2], node.q[0],
                  node.q[1], node.q[2], node.q[3], euler[0], euler[1], euler[2],
                  v_b[0], v_b[1], v_b[2], omega_b[0], omega_b[1], omega_b[2]});
    out << "\n";
  }
  return out.str();
}

std::string ElementsHeader(const std::vector<ControlInfo>& controls) {
  CHECK_EQ(static_cast<int>(controls.size()), kNumControls);
  std::string header = "element,t0,t1";
  for (const ControlInfo& c : controls) header += "," + c.name;
  return header + ",u,v,w,p,q,r,alpha,beta";
}

std::string ElementsCsv(const Trajectory& trajectory,
                        const std::vector<ControlInfo>& controls) {
  std::ostringstream out;
  out << ElementsHeader(controls) << "\n";
  for (int i = 0; i < trajectory.num_elements(); ++i) {
    const ElementKinematics k = ElementBodyKinematics(trajectory, i);
    const Eigen::Vector4d d = trajectory.controls(i);
    out << (i + 1);
    AppendValues(&out, {trajectory.t[i], trajectory.t[i + 1], d[0], d[1], d[2],
                        d[3], k.v_b[0], k.v_b[1], k.v_b[2], k.omega_b[0],
                        k.omega_b[1], k.omega_b[2], k.alpha_aoa, k.beta});
    out << "\n";
  }
  return out.str();
}

int CsvTable::Column(const std::string& name) const {
  for (size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == name) return static_cast<int>(c);
  }
  return -1;
}

bool ReadCsv(const std::string& path, CsvTable* table, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open the file";
    return false;
  }
  *table = CsvTable();
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (Trim(line).empty()) continue;
    std::vector<std::string> fields = SplitCsvLine(line);
    for (std::string& f : fields) f = Trim(f);
    if (table->columns.empty()) {
      table->columns = fields;
      continue;
    }
    if (fields.size() != table->columns.size()) {
      *error = path + ":" + std::to_string(line_number) + ": " +
               std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(table->columns.size());
      return false;
    }
    std::vector<double> row;
    for (size_t c = 0; c < fields.size(); ++c) {
      char* end = nullptr;
      const double value = std::strtod(fields[c].c_str(), &end);
      if (fields[c].empty() || *end != '\0' || !std::isfinite(value)) {
        *error = path + ":" + std::to_string(line_number) + ": column " +
                 table->columns[c] + ": '" + fields[c] +
                 "' is not a finite number";
        return false;
      }
      row.push_back(value);
    }
    table->rows.push_back(row);
  }
  if (table->columns.empty()) {
    *error = path + ": the file is empty (no header row)";
    return false;
  }
  if (table->rows.empty()) {
    *error = path + ": the file has a header but no data rows";
    return false;
  }
  return true;
}

bool ReadControls(const std::string& path, std::vector<double>* t,
                  std::vector<Eigen::Vector4d>* controls, std::string* error,
                  const std::vector<ControlInfo>& names) {
  CsvTable table;
  if (!ReadCsv(path, &table, error)) return false;
  CHECK_EQ(static_cast<int>(names.size()), kNumControls);
  std::vector<std::string> required = {"t0", "t1"};
  for (const ControlInfo& c : names) required.push_back(c.name);
  int col[6];
  for (int k = 0; k < 6; ++k) {
    col[k] = table.Column(required[k]);
    if (col[k] < 0) {
      *error = path + ": missing column '" + required[k] +
               "' (a control file has the columns of elements.csv: " +
               ElementsHeader(names) + ")";
      return false;
    }
  }
  t->clear();
  controls->clear();
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& row = table.rows[r];
    const double t0 = row[col[0]], t1 = row[col[1]];
    if (!(t1 > t0)) {
      *error = path + ": data row " + std::to_string(r + 1) +
               ": t1 = " + std::to_string(t1) +
               " is not after t0 = " + std::to_string(t0) +
               " (times must increase)";
      return false;
    }
    if (!t->empty() && std::abs(t->back() - t0) > 1e-9 * (1 + std::abs(t0))) {
      *error = path + ": data row " + std::to_string(r + 1) +
               ": t0 = " + std::to_string(t0) +
               " does not continue the previous row's t1 = " +
               std::to_string(t->back()) + " (elements must be contiguous)";
      return false;
    }
    if (t->empty()) t->push_back(t0);
    t->push_back(t1);
    controls->emplace_back(row[col[2]], row[col[3]], row[col[4]], row[col[5]]);
  }
  return true;
}

bool ReadInitialNode(const std::string& path, const RigidBody& body,
                     NodeState* node, double* t0, std::string* error) {
  CsvTable table;
  if (!ReadCsv(path, &table, error)) return false;
  const char* required[] = {"t",  "x", "y", "z", "qw", "qx", "qy",
                            "qz", "u", "v", "w", "p",  "q",  "r"};
  double value[14];
  for (int k = 0; k < 14; ++k) {
    const int c = table.Column(required[k]);
    if (c < 0) {
      *error = path + ": missing column '" + required[k] +
               "' (an initial state file has the columns of nodes.csv: " +
               kNodesHeader + ")";
      return false;
    }
    value[k] = table.rows[0][c];
  }
  const Eigen::Vector4d q(value[4], value[5], value[6], value[7]);
  if (!(q.norm() > 0.5 && q.norm() < 1.5)) {
    *error = path +
             ": the quaternion (qw,qx,qy,qz) of the first row is not a "
             "unit quaternion";
    return false;
  }
  *t0 = value[0];
  *node = MakeNodeState(body, q, Eigen::Vector3d(value[1], value[2], value[3]),
                        Eigen::Vector3d(value[8], value[9], value[10]),
                        Eigen::Vector3d(value[11], value[12], value[13]));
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
  for (const auto& [temp_path, final_path] : staged) {
    fs::rename(temp_path, final_path, ec);
    if (ec) {
      *error = final_path.string() + ": cannot move the file into place (" +
               ec.message() + ")";
      return false;
    }
  }
  return true;
}

}  // namespace ifd
