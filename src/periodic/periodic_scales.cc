#include "ifd/periodic/periodic_scales.h"

#include "ifd/core/notation.h"

namespace ifd {

std::vector<BlockScales> PeriodicStepScales(const Trajectory& trajectory,
                                            const AircraftModel& model,
                                            bool periodic) {
  const Scales& s = model.scales();
  const double length = model.reference_length();
  const double rate = model.reference_speed() / length;
  const int n = trajectory.num_elements();
  std::vector<BlockScales> scales;
  scales.reserve(4 * n + 1);

  std::vector<double> element(ElementLayout::kSize, 1.0);
  for (int k = 0; k < 3; ++k) {
    element[ElementLayout::kVelocity + k] = s.speed;
    element[ElementLayout::kOmega + k] = rate;
    element[ElementLayout::kH + k] = s.angular_momentum;
  }
  for (int k = 0; k < kNumControls; ++k) {
    element[ElementLayout::kDelta + k] = 1.0;
  }
  std::vector<double> momenta(MomentumLayout::kSize);
  for (int k = 0; k < 3; ++k) {
    momenta[MomentumLayout::kLinear + k] = s.linear_momentum;
    momenta[MomentumLayout::kAngular + k] = s.angular_momentum;
  }
  const std::vector<double> attitude(3, s.angle);
  const std::vector<double> position(3, length);

  for (int i = 0; i < n; ++i) {
    scales.push_back({trajectory.elements[i].data(), element});
  }
  for (int j = 0; j < (periodic ? n : n + 1); ++j) {
    scales.push_back({trajectory.nodes[j].q.data(), attitude});
    scales.push_back({trajectory.nodes[j].pb.data(), momenta});
  }
  for (int j = 0; j <= n; ++j) {
    scales.push_back({trajectory.nodes[j].x.data(), position});
  }
  return scales;
}

}  // namespace ifd
