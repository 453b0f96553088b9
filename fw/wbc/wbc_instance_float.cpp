// The firmware robot's controller in float, compiled with the firmware flags (one TU per scalar
// so that the two instantiations build in parallel).
#include "fw/wbc/robot_wbc.hpp"
#include "fw/wbc/whole_body_controller_impl.hpp"

template class cocarry::wbc::WholeBodyController<float, cocarry::model::kNbodies, cocarry::model::kNframes>;
