// Data of the quasi-steady helicopter force law (src/model/helicopter_law.h,
// law: helicopter_quasi_steady), read from the aircraft file's sections
// main_rotor, tail_rotor, fuselage, tailplane and fin. The keys, their units
// and the provenance of the Bo105 numbers are documented at the head of
// data/aircraft/bo105.yaml; the model is docs/helicopter.md.
// All values SI, angles in rad.
#ifndef IFD_MODEL_HELICOPTER_DATA_H_
#define IFD_MODEL_HELICOPTER_DATA_H_

#include <string>
#include <vector>

#include "ifd/io/yaml_reader.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// Uniform Glauert inflow, or with the longitudinal (wake-skew) gradient
// v_i (1 + k_x (r/R) cos psi_w), k_x = tan(chi/2).
enum class InflowModel { kUniform, kLinearGradient };

struct MainRotorData {
  double radius = 0;           // R [m]
  double rotor_speed = 0;      // Omega [rad/s], anticlockwise from above
  int blades = 0;              // Nb
  double chord = 0;            // c [m]
  double twist = 0;            // th_tw, linear, root to tip [rad]
  double lift_slope = 0;       // a0 [1/rad]
  double drag_d0 = 0;          // delta = d0 + d2 C_T^2 [-]
  double drag_d2 = 0;          // [-]
  double flap_inertia = 0;     // I_beta [kg m^2]
  double flap_stiffness = 0;   // K_beta, centre spring [N m/rad]
  double shaft_tilt = 0;       // gamma_s, forward [rad]
  double hub_height = 0;       // h_R, hub above the cg [m]
  double cg_ahead_of_hub = 0;  // x_cg [m]
  InflowModel inflow = InflowModel::kUniform;
  int azimuth_points = 24;  // quadrature: uniform in psi
  int radial_points = 12;   // Gauss-Legendre on [0, R]
};

struct TailRotorData {
  double radius = 0;       // R_T [m]
  int blades = 0;          // Nb_T
  double chord = 0;        // c_T [m]
  double rotor_speed = 0;  // Omega_T [rad/s]
  double lift_slope = 0;   // a0_T [1/rad]
  double drag_d0 = 0;      // profile drag (power only; no force effect)
  double arm = 0;          // l_T, hub aft of the cg [m]
  double height = 0;       // h_T, hub above the cg [m]
};

// Fuselage polynomials at (reference_speed, reference_density):
// X = sum x[k] a^k, Z = sum z[k] a^k, M = sum m[k] a^k [N, N m],
// Y = sum y[k] b^k, N = n_beta b, scaled by (rho / rho_ref)(V / V_ref)^2.
struct FuselageData {
  double reference_speed = 0;    // V_ref [m/s]
  double reference_density = 0;  // rho_ref [kg/m^3]
  double x[4] = {0, 0, 0, 0};    // [N]
  double z[4] = {0, 0, 0, 0};    // [N]
  double m[4] = {0, 0, 0, 0};    // [N m]
  double y[4] = {0, 0, 0, 0};    // [N]
  double n_beta = 0;             // [N m/rad]
};

// A lifting surface of the empennage. Tailplane: lift along -z, arm aft of
// the cg (height unused, 0). Fin: side force along -y, arm aft and height
// above the cg.
struct SurfaceData {
  double area = 0;        // [m^2]
  double incidence = 0;   // alpha_tp0 or beta_fn0 [rad]
  double lift_slope = 0;  // [1/rad]
  double arm = 0;         // aft of the cg [m]
  double height = 0;      // above the cg [m]
};

struct HelicopterData : AircraftBodyData {
  MainRotorData main_rotor;
  TailRotorData tail_rotor;
  FuselageData fuselage;
  SurfaceData tailplane;
  SurfaceData fin;
};

// The controls of a helicopter (order of the element block's delta):
// collective th0, longitudinal cyclic th1s, lateral cyclic th1c, tail-rotor
// collective th0T, all [rad], shown in deg.
std::vector<ControlInfo> HelicopterControls();

// The helicopter law's own top-level keys, and their reader: every key
// required, no other accepted, numbers finite and in range (problems go to
// *reader as file:line: key.path: problem).
const std::vector<std::string>& HelicopterKeys();
void ReadHelicopterData(const YamlEntries& root, YamlReader* reader,
                        HelicopterData* data);

// Loads a helicopter aircraft file (law: helicopter_quasi_steady); false
// with *error naming file, line, key and problem.
bool LoadHelicopter(const std::string& path, HelicopterData* data,
                    std::string* error);

// The TrimProfile of a helicopter (src/model/aircraft_model.h): the start of
// HelicopterTrimGuess, hover allowed, and the control limits of
// docs/helicopter.md (collective [0, 20] deg, |th1s| <= 10 deg,
// |th1c| <= 8 deg, tail rotor [-10, 20] deg).
TrimProfile HelicopterTrimProfile();

}  // namespace ifd

#endif  // IFD_MODEL_HELICOPTER_DATA_H_
