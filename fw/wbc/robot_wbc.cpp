// Default settings and standing configuration of the firmware robot's controller.
#include "fw/wbc/robot_wbc.hpp"

namespace cocarry::wbc {

template <typename S>
Status robot_default_settings(WbcSettings<S>& s) {
  const model::RobotTables& t = model::robot::kTables;
  const char* feet[kFeet] = {"LeftFoot", "RightFoot"};
  for (int f = 0; f < kFeet; ++f) {
    const int frame = model::find_frame(t, feet[f]);
    if (frame < 0 || t.frames[frame].surface < 0) return Status::kInvalidInput;
    const model::SurfaceRecord& surf = t.surfaces[t.frames[frame].surface];
    if (surf.ncorners != kFootCorners) return Status::kInvalidInput;
    s.foot_frame[f] = frame;
    for (int c = 0; c < kFootCorners; ++c) {
      const double* p = t.corners[surf.first_corner + c].p;
      s.foot_corners[f][c] = Eigen::Matrix<S, 3, 1>(static_cast<S>(p[0]), static_cast<S>(p[1]), static_cast<S>(p[2]));
    }
  }
  s.torso_frame = model::find_frame(t, "WAIST_R_S");
  s.grasp_frame[0] = model::find_frame(t, "RightGrasp");
  s.grasp_frame[1] = model::find_frame(t, "LeftGrasp");
  if (s.torso_frame < 0 || s.grasp_frame[0] < 0 || s.grasp_frame[1] < 0) return Status::kInvalidInput;
  s.n_grasp = 2;
  s.object_anchor = 0;
  return Status::kOk;
}

template <typename S>
Status robot_standing_configuration(const model::RobotModel<S>& m, model::RobotData<S>& d,
                                    typename model::RobotModel<S>::ConfigVector& q) {
  const model::RobotTables& t = model::robot::kTables;
  q.setZero();
  q(6) = S(1);
  q(2) = S(1);
  struct JointValue {
    const char* name;
    double value;
  };
  // Half-sitting (knees bent away from the singularity) and arms forward, elbows bent.
  const JointValue posture[] = {
      {"R_HIP_P", -0.38},       {"R_KNEE", 0.72},         {"R_ANKLE_P", -0.33},   {"L_HIP_P", -0.38},
      {"L_KNEE", 0.72},         {"L_ANKLE_P", -0.33},     {"R_SHOULDER_P", -0.5}, {"R_SHOULDER_R", -0.25},
      {"R_ELBOW_P", -0.9},      {"L_SHOULDER_P", -0.5},   {"L_SHOULDER_R", 0.25}, {"L_ELBOW_P", -0.9},
  };
  for (const JointValue& jv : posture) {
    const int j = model::find_joint(t, jv.name);
    if (j < 0) return Status::kInvalidInput;
    q(7 + j) = static_cast<S>(jv.value);
  }
  const int left = model::find_frame(t, "LeftFoot");
  if (left < 0) return Status::kInvalidInput;
  model::forward_kinematics(m, d, q);
  model::update_frame_placement(m, d, left);
  q(2) -= d.opf[left].z();
  return Status::kOk;
}

template Status robot_default_settings<double>(WbcSettings<double>&);
template Status robot_default_settings<float>(WbcSettings<float>&);
template Status robot_standing_configuration<double>(const model::RobotModel<double>&, model::RobotData<double>&,
                                                     model::RobotModel<double>::ConfigVector&);
template Status robot_standing_configuration<float>(const model::RobotModel<float>&, model::RobotData<float>&,
                                                    model::RobotModel<float>::ConfigVector&);

}  // namespace cocarry::wbc
