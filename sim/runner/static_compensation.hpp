#pragma once
// Static torque compensation for the posture hold: for every joint, the torque that holds the part
// of the robot beyond it (away from the pelvis) in static equilibrium against gravity and the
// external wrenches the F/T sensors on that part measure (ground at the ankles, loads at the
// wrists):
//   tau_j = -a_j . ( sum_{b beyond j} (c_b - p_j) x m_b g  +  sum_{sensors s beyond j} (p_s - p_j) x f_s + n_s )
// with a_j, p_j the joint's world axis and position and c_b the body's centre of mass (the model's
// kinematics at the current state). Loads applied elsewhere (body grasps on forearms/chest) are
// not measured and are left to the PD. Joints of the support legs (a foot beyond them) get no
// compensation: the ground wrench they would need is what they produce (see the .cpp).
#include <vector>

#include "sim/plant/plant.hpp"

namespace cocarry::sim {

class StaticCompensation {
 public:
  explicit StaticCompensation(const Plant& plant);
  /// tau (model joint order) for the plant's current state and last F/T readings.
  void compute(const Plant& plant, std::vector<double>& tau) const;

 private:
  std::vector<std::vector<int>> beyond_;  ///< per joint: bodies in the subtree it moves (incl. its own)
  std::vector<std::vector<int>> sensors_; ///< per joint: F/T sites on that subtree
};

}  // namespace cocarry::sim
