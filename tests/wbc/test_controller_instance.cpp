// The test robot's controller, instantiated once for every test executable.
#include "fw/wbc/whole_body_controller_impl.hpp"
#include "tests/wbc/test_robot.hpp"

template class cocarry::wbc::WholeBodyController<double, cocarry::wbc::testing::kBodies,
                                                 cocarry::wbc::testing::kFrames>;
