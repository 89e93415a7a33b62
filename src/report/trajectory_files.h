// The trajectory files of a solve (docs/method.md section 9; stable names and
// columns, other tools read them):
//   nodes.csv     node,t,x,y,z,qw,qx,qy,qz,phi,theta,psi,u,v,w,p,q,r
//   elements.csv  element,t0,t1,aileron,elevator,rudder,throttle,u,v,w,p,q,r,
//                 alpha,beta
// Nodal body velocity (u,v,w) = alpha_j^T lb_j / m and body rates
// (p,q,r) = J_bar^{-1} alpha_j^T hb_j; element body velocity
// v_bar = alpha_mid^T v_i and rates alpha_i^T omega_i, angles [rad].
#ifndef IFD_REPORT_TRAJECTORY_FILES_H_
#define IFD_REPORT_TRAJECTORY_FILES_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/core/rigid_body.h"
#include "ifd/core/trajectory.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

inline constexpr const char* kNodesHeader =
    "node,t,x,y,z,qw,qx,qy,qz,phi,theta,psi,u,v,w,p,q,r";
// The airplane's elements.csv header; other aircraft name their own
// controls in the four control columns (ElementsHeader).
inline constexpr const char* kElementsHeader =
    "element,t0,t1,aileron,elevator,rudder,throttle,u,v,w,p,q,r,alpha,beta";
std::string ElementsHeader(const std::vector<ControlInfo>& controls);

std::string NodesCsv(const RigidBody& body, const Trajectory& trajectory);
std::string ElementsCsv(
    const Trajectory& trajectory,
    const std::vector<ControlInfo>& controls = AirplaneControls());

// Reads an elements.csv-style control file: grid t (from t0 of each row and
// t1 of the last) and controls per element. Checks the columns
// (t0,t1,aileron,elevator,rudder,throttle at least; others are ignored),
// strictly increasing times, contiguity (t1 of a row equals t0 of the next
// within 1e-6 of the element length), the ranges of src/core/input_limits.h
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
// airspeed and rates must lie in the ranges of src/core/input_limits.h.
// ParseInitialNode: the same on text.
bool ReadInitialNode(const std::string& path, const RigidBody& body,
                     NodeState* node, double* t0, std::string* error);
bool ParseInitialNode(const std::string& text, const std::string& source,
                      const RigidBody& body, NodeState* node, double* t0,
                      std::string* error);

}  // namespace ifd

#endif  // IFD_REPORT_TRAJECTORY_FILES_H_
