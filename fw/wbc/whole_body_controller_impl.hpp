#pragma once
// Definitions of WholeBodyController (included by the explicit instantiations and by tests that
// instantiate other robots), one part per header under fw/wbc/controller/: setup, kinematics,
// objective, constraints, integration and failure policy, and the tick that runs them in order.
#include "fw/wbc/controller/update_impl.hpp"
