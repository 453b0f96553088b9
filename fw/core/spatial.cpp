// Explicit instantiations of the spatial algebra for the firmware's scalars, compiled with the
// firmware flags.
#include "fw/core/spatial.hpp"

namespace cocarry::core {

#define COCARRY_INSTANTIATE_SPATIAL(S)                                          \
  template struct Motion<S>;                                                    \
  template struct Force<S>;                                                     \
  template struct Transform<S>;                                                 \
  template struct Inertia<S>;                                                   \
  template Matrix3<S> skew<S>(const Vector3<S>&);                               \
  template Vector3<S> unskew<S>(const Matrix3<S>&);                             \
  template Matrix3<S> so3_exp<S>(const Vector3<S>&);                            \
  template Vector3<S> so3_log<S>(const Matrix3<S>&);                            \
  template Matrix3<S> quaternion_to_matrix<S>(const Vector4<S>&);               \
  template Vector4<S> matrix_to_quaternion<S>(const Matrix3<S>&);               \
  template Status normalize_quaternion_checked<S>(Vector4<S>&, S);              \
  template bool is_rotation<S>(const Matrix3<S>&, S);                           \
  template Matrix6<S> motion_cross_matrix<S>(const Motion<S>&);                 \
  template Matrix6<S> force_cross_matrix<S>(const Motion<S>&);

COCARRY_INSTANTIATE_SPATIAL(double)
COCARRY_INSTANTIATE_SPATIAL(float)

#undef COCARRY_INSTANTIATE_SPATIAL

}  // namespace cocarry::core
