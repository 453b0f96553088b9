// hal::validate_command: every kind of bad command has its status.
#include <gtest/gtest.h>

#include <cmath>

#include "boards/hal/validate.hpp"

namespace cocarry::hal {
namespace {

CommandFrame two_joints() {
  CommandFrame c;
  c.n_joints = 2;
  for (int i = 0; i < 2; ++i) {
    c.joints[i].q_ref = 0.1;
    c.joints[i].kp = 100.0;
    c.joints[i].kd = 1.0;
    c.joints[i].mode = ControlMode::kPosition;
  }
  return c;
}

TEST(ValidateCommand, AcceptsAGoodFrame) { EXPECT_EQ(validate_command(two_joints(), 2, {}), Status::kOk); }

TEST(ValidateCommand, RejectsWrongJointCount) {
  EXPECT_EQ(validate_command(two_joints(), 3, {}), Status::kCapacityExceeded);
  CommandFrame c = two_joints();
  c.n_joints = kMaxJoints + 1;
  EXPECT_EQ(validate_command(c, kMaxJoints + 1, {}), Status::kCapacityExceeded);
}

TEST(ValidateCommand, RejectsNonFiniteValuesAndNamesTheJoint) {
  double CommandFrame::*unused = nullptr;
  (void)unused;
  for (int field = 0; field < 5; ++field) {
    CommandFrame c = two_joints();
    JointCommand& j = c.joints[1];
    double* f[5] = {&j.q_ref, &j.qdot_ref, &j.tau_ff, &j.kp, &j.kd};
    *f[field] = field % 2 == 0 ? NAN : -INFINITY;
    std::uint16_t bad = 99;
    EXPECT_EQ(validate_command(c, 2, {}, &bad), Status::kInvalidInput) << field;
    EXPECT_EQ(bad, 1);
  }
  CommandFrame c = two_joints();
  c.joints[0].mode = static_cast<ControlMode>(7);
  EXPECT_EQ(validate_command(c, 2, {}), Status::kInvalidInput);
}

TEST(ValidateCommand, RejectsGainsAndEffortsOutOfRange) {
  CommandLimits lim;
  CommandFrame c = two_joints();
  c.joints[0].kp = lim.max_kp * 1.01;
  EXPECT_EQ(validate_command(c, 2, lim), Status::kOutOfRange);
  c = two_joints();
  c.joints[0].kd = -0.1;
  EXPECT_EQ(validate_command(c, 2, lim), Status::kOutOfRange);
  c = two_joints();
  c.joints[1].tau_ff = -lim.max_abs_tau - 1.0;
  EXPECT_EQ(validate_command(c, 2, lim), Status::kOutOfRange);
  c = two_joints();
  c.joints[1].qdot_ref = lim.max_abs_qdot + 1.0;
  EXPECT_EQ(validate_command(c, 2, lim), Status::kOutOfRange);
  c.joints[1].qdot_ref = lim.max_abs_qdot;  // the limit itself is allowed
  EXPECT_EQ(validate_command(c, 2, lim), Status::kOk);
}

}  // namespace
}  // namespace cocarry::hal
