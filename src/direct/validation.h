// Validation of an inverse solution by flying its controls (docs/method.md
// section 7): from the solution's node-1 state, (1) the direct problem with
// the same element, which must reproduce the trajectory to solver precision
// (it is the same discrete system), and (2) the continuous 6-DOF equations
// with an adaptive Dormand-Prince integrator, whose deviation is the
// discretization error of the element (second order in dt).
#ifndef IFD_DIRECT_VALIDATION_H_
#define IFD_DIRECT_VALIDATION_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/core/trajectory.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

struct Deviation {
  double max_position = 0;  // max_j |x_j - x_ref_j| [m]
  double max_attitude = 0;  // max_j rotation angle between attitudes [rad]
  double seconds = 0;       // time to fly
};

struct ValidationReport {
  Deviation direct;
  Deviation continuous;
  // The continuous 6-DOF flight's positions at the node times t_j [m] (the
  // flown path of the reports' path picture).
  std::vector<Eigen::Vector3d> continuous_path;
};

// Max position and attitude deviation between two node sequences of the
// same grid (attitude by the sign-invariant angle of q_a q_b^*).
Deviation CompareNodes(const std::vector<NodeState>& a,
                       const std::vector<NodeState>& b);

bool ValidateByFlying(const AircraftModel& model, const Trajectory& solution,
                      ValidationReport* report, std::string* error);

}  // namespace ifd

#endif  // IFD_DIRECT_VALIDATION_H_
