// Explicit instantiation of every algorithm for the firmware robot in double and float, so that
// the firmware flags (-Werror -Wconversion -Wdouble-promotion, no exceptions) apply to the code
// that ships.
#include "fw/model/robot.hpp"

namespace cocarry::model {

#define COCARRY_MODEL_INSTANTIATE(S)                                                                    \
  using M_##S = RobotModel<S>;                                                                         \
  using D_##S = RobotData<S>;                                                                          \
  template Status build_model<S, kNbodies, kNframes>(const RobotTables&, M_##S&);                      \
  template void forward_kinematics<S, kNbodies, kNframes>(const M_##S&, D_##S&, const M_##S::ConfigVector&); \
  template void forward_kinematics<S, kNbodies, kNframes>(const M_##S&, D_##S&, const M_##S::ConfigVector&, \
                                                          const M_##S::TangentVector&);                \
  template void forward_kinematics<S, kNbodies, kNframes>(const M_##S&, D_##S&, const M_##S::ConfigVector&, \
                                                          const M_##S::TangentVector&,                 \
                                                          const M_##S::TangentVector&);                \
  template void update_frame_placements<S, kNbodies, kNframes>(const M_##S&, D_##S&);                  \
  template void update_frame_placement<S, kNbodies, kNframes>(const M_##S&, D_##S&, int);              \
  template const D_##S::Matrix6xNv& compute_joint_jacobians<S, kNbodies, kNframes>(                     \
      const M_##S&, D_##S&, const M_##S::ConfigVector&);                                               \
  template void frame_jacobian<S, kNbodies, kNframes>(const M_##S&, D_##S&, int, ReferenceFrame,        \
                                                      D_##S::Matrix6xNv&);                             \
  template Eigen::Matrix<S, 6, 1> frame_bias_acceleration<S, kNbodies, kNframes>(const M_##S&, D_##S&, int, \
                                                                                 ReferenceFrame);      \
  template const Eigen::Matrix<S, 3, 1>& center_of_mass<S, kNbodies, kNframes>(const M_##S&, D_##S&,   \
                                                                              const M_##S::ConfigVector&); \
  template const Eigen::Matrix<S, 3, 1>& center_of_mass<S, kNbodies, kNframes>(                        \
      const M_##S&, D_##S&, const M_##S::ConfigVector&, const M_##S::TangentVector&);                 \
  template const D_##S::Matrix3xNv& com_jacobian<S, kNbodies, kNframes>(const M_##S&, D_##S&,           \
                                                                       const M_##S::ConfigVector&);   \
  template const D_##S::MatrixNv& crba<S, kNbodies, kNframes>(const M_##S&, D_##S&,                     \
                                                             const M_##S::ConfigVector&);             \
  template const M_##S::TangentVector& rnea<S, kNbodies, kNframes>(                                     \
      const M_##S&, D_##S&, const M_##S::ConfigVector&, const M_##S::TangentVector&,                   \
      const M_##S::TangentVector&);                                                                    \
  template const M_##S::TangentVector& nonlinear_effects<S, kNbodies, kNframes>(                        \
      const M_##S&, D_##S&, const M_##S::ConfigVector&, const M_##S::TangentVector&);                 \
  template const M_##S::TangentVector& gravity_torques<S, kNbodies, kNframes>(const M_##S&, D_##S&,     \
                                                                             const M_##S::ConfigVector&); \
  template void integrate<S, kNbodies, kNframes>(const M_##S&, const M_##S::ConfigVector&,              \
                                                 const M_##S::TangentVector&, M_##S::ConfigVector&);   \
  template Status check_state<S, kNbodies, kNframes>(const M_##S&, const M_##S::ConfigVector&,          \
                                                     const M_##S::TangentVector&);

COCARRY_MODEL_INSTANTIATE(double)
COCARRY_MODEL_INSTANTIATE(float)

#undef COCARRY_MODEL_INSTANTIATE

}  // namespace cocarry::model
