#pragma once
// The joint servo gains the firmware sends with every position command (HRP-4's drivers close a
// PD on (q_ref, qdot_ref) plus the feed-forward torque). Chosen per joint group by name; the legs
// and waist are stiff (they carry the robot), the wrists soft (they meet the object and the
// partner). The feed-forward torque of the QP solution (eq. 33) carries the gravity and contact
// load, so the PD only corrects the tracking error.
#include "fw/model/model_tables.hpp"

namespace cocarry::app {

struct ServoGain {
  const char* pattern;  ///< substring of the URDF joint name ("" matches every joint)
  double kp;            ///< [N m/rad]
  double kd;            ///< [N m s/rad]
};

/// First match wins.
inline constexpr ServoGain kServoGains[] = {
    {"ANKLE", 2000.0, 10.0}, {"HIP", 3000.0, 30.0},     {"KNEE", 3000.0, 30.0},   {"WAIST", 3000.0, 30.0},
    {"NECK", 200.0, 2.0},    {"SHOULDER", 800.0, 8.0},  {"ELBOW_P", 500.0, 5.0},  {"ELBOW_Y", 200.0, 1.0},
    {"WRIST", 100.0, 0.5},   {"", 300.0, 3.0},
};

constexpr bool contains(const char* s, const char* sub) {
  if (*sub == '\0') return true;
  for (; *s != '\0'; ++s) {
    const char* a = s;
    const char* b = sub;
    while (*a != '\0' && *b != '\0' && *a == *b) {
      ++a;
      ++b;
    }
    if (*b == '\0') return true;
  }
  return false;
}

/// The gains of model joint j (0-based, model order).
constexpr ServoGain servo_gain(const model::RobotTables& t, int j) {
  const char* name = t.bodies[j + 1].joint;
  for (const ServoGain& g : kServoGains) {
    if (contains(name, g.pattern)) return g;
  }
  return kServoGains[sizeof(kServoGains) / sizeof(kServoGains[0]) - 1];
}

}  // namespace cocarry::app
