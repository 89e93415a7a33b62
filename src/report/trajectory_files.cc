#include "ifd/report/trajectory_files.h"

#include <algorithm>
#include <cmath>

#include "glog/logging.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/rotation.h"
#include "ifd/element/time_element.h"
#include "ifd/io/csv.h"
#include "ifd/io/files.h"

namespace ifd {
namespace {

void AppendValues(std::string* out, std::initializer_list<double> v) {
  for (double value : v) AppendExact(value, out, true);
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

}  // namespace ifd
