// The ROS 2 twins as a ROS 2 node sees them: this process knows only the types written from the
// ROS 2 message definitions (ros2_msgs.idl), not fw/comm's; it subscribes with ROS 2's default
// QoS (reliable, keep last 10) to the topics a ROS 2 node would name /joint_states, /odom,
// /wrench/<sensor>, while a bridge in another process (twin_publisher) publishes a known pattern.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include <dds/dds.h>
#include <gtest/gtest.h>

#include "ros2_msgs.h"
#include "tests/comm/twin_pattern.hpp"

extern char** environ;

using namespace std::chrono_literals;
namespace ct = cocarry::testing;

namespace {

constexpr const char* kLoopbackUri =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

dds_entity_t ros_reader(dds_entity_t pp, const dds_topic_descriptor_t* d, const char* name) {
  dds_qos_t* q = dds_create_qos();  // rclcpp's default: reliable, keep last 10, volatile
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t t = dds_create_topic(pp, d, name, q, nullptr);
  const dds_entity_t r = t < 0 ? t : dds_create_reader(pp, t, q, nullptr);
  dds_delete_qos(q);
  return r;
}

/// Calls f(sample) on the first valid sample within timeout (inside the loan: strings and
/// sequences are valid there). False when nothing came.
template <typename T, typename F>
bool with_sample(dds_entity_t reader, F f, std::chrono::milliseconds timeout = 10000ms) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    void* s[1] = {nullptr};
    dds_sample_info_t info[1];
    const dds_return_t n = dds_take(reader, s, info, 1, 1);
    if (n > 0) {
      const bool valid = info[0].valid_data;
      if (valid) f(*static_cast<const T*>(s[0]));
      dds_return_loan(reader, s, n);
      if (valid) return true;
    }
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

struct Child {
  pid_t pid = -1;
  ~Child() {
    if (pid > 0) {
      int st = 0;
      waitpid(pid, &st, 0);
    }
  }
};

}  // namespace

TEST(CommRos2Twin, TypeNamesAreRos2s) {
  EXPECT_STREQ(sensor_msgs_msg_dds__JointState__desc.m_typename, "sensor_msgs::msg::dds_::JointState_");
  EXPECT_STREQ(nav_msgs_msg_dds__Odometry__desc.m_typename, "nav_msgs::msg::dds_::Odometry_");
  EXPECT_STREQ(geometry_msgs_msg_dds__WrenchStamped__desc.m_typename, "geometry_msgs::msg::dds_::WrenchStamped_");
}

TEST(CommRos2Twin, ARos2SubscriberSeesTheRobot) {
  setenv("CYCLONEDDS_URI", kLoopbackUri, 1);
  const int domain = 120 + static_cast<int>(getpid() % 100);
  setenv("COCARRY_DDS_DOMAIN", std::to_string(domain).c_str(), 1);
  const dds_entity_t pp = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  ASSERT_GT(pp, 0);
  const dds_entity_t js = ros_reader(pp, &sensor_msgs_msg_dds__JointState__desc, "rt/joint_states");
  const dds_entity_t od = ros_reader(pp, &nav_msgs_msg_dds__Odometry__desc, "rt/odom");
  const dds_entity_t lw = ros_reader(pp, &geometry_msgs_msg_dds__WrenchStamped__desc, "rt/wrench/left_wrist");
  const dds_entity_t ra = ros_reader(pp, &geometry_msgs_msg_dds__WrenchStamped__desc, "rt/wrench/right_ankle");
  ASSERT_GT(js, 0);
  ASSERT_GT(od, 0);
  ASSERT_GT(lw, 0);
  ASSERT_GT(ra, 0);

  Child child;
  char arg0[] = "twin_publisher", arg1[] = "8";
  char* argv[] = {arg0, arg1, nullptr};
  ASSERT_EQ(posix_spawn(&child.pid, COCARRY_TWIN_PUBLISHER, nullptr, nullptr, argv, environ), 0);

  bool joints_ok = false;
  ASSERT_TRUE(with_sample<sensor_msgs_msg_dds__JointState_>(js, [&](const sensor_msgs_msg_dds__JointState_& m) {
    ASSERT_EQ(m.name._length, static_cast<std::uint32_t>(ct::kTwinJoints));
    ASSERT_EQ(m.position._length, m.name._length);
    ASSERT_EQ(m.velocity._length, m.name._length);
    ASSERT_EQ(m.effort._length, m.name._length);
    // JVRC-1's URDF joint order: R_HIP_P first, L_WRIST_Y last (the model order).
    EXPECT_STREQ(m.name._buffer[0], "R_HIP_P");
    EXPECT_STREQ(m.name._buffer[ct::kTwinJoints - 1], "L_WRIST_Y");
    for (int j = 0; j < ct::kTwinJoints; ++j) {
      EXPECT_EQ(m.position._buffer[j], ct::twin_q(j));
      EXPECT_EQ(m.velocity._buffer[j], ct::twin_qdot(j));
      EXPECT_EQ(m.effort._buffer[j], ct::twin_tau(j));
    }
    // header.stamp is the tick's stamp: sec + nanosec, nanosec < 1e9.
    EXPECT_LT(m.header.stamp.nanosec, 1'000'000'000u);
    const std::int64_t ns = std::int64_t(m.header.stamp.sec) * 1'000'000'000 + m.header.stamp.nanosec;
    EXPECT_EQ((ns - 1'000'000'007) % 5'000'000, 0) << ns;
    joints_ok = true;
  }));
  EXPECT_TRUE(joints_ok);

  ASSERT_TRUE(with_sample<nav_msgs_msg_dds__Odometry_>(od, [&](const nav_msgs_msg_dds__Odometry_& m) {
    EXPECT_STREQ(m.header.frame_id, "odom");
    EXPECT_STREQ(m.child_frame_id, "base_link");
    EXPECT_EQ(m.pose.pose.position.x, 0.25);
    EXPECT_EQ(m.pose.pose.position.z, 0.8);
    EXPECT_EQ(m.pose.pose.orientation.z, 0.6);
    EXPECT_EQ(m.pose.pose.orientation.w, 0.8);
    EXPECT_EQ(m.twist.twist.linear.x, 0.1);
    EXPECT_EQ(m.twist.twist.angular.z, -0.05);
    EXPECT_EQ(m.pose.covariance[0], -1.0);  // unknown covariance
  }));
  // hal::ForceSensor order: left ankle 0, right ankle 1, left wrist 2, right wrist 3.
  ASSERT_TRUE(with_sample<geometry_msgs_msg_dds__WrenchStamped_>(lw, [&](const geometry_msgs_msg_dds__WrenchStamped_& m) {
    EXPECT_STREQ(m.header.frame_id, "left_wrist_ft");
    EXPECT_EQ(m.wrench.force.x, ct::twin_wrench(2, 0));
    EXPECT_EQ(m.wrench.force.z, ct::twin_wrench(2, 2));
    EXPECT_EQ(m.wrench.torque.z, ct::twin_wrench(2, 5));
  }));
  ASSERT_TRUE(with_sample<geometry_msgs_msg_dds__WrenchStamped_>(ra, [&](const geometry_msgs_msg_dds__WrenchStamped_& m) {
    EXPECT_STREQ(m.header.frame_id, "right_ankle_ft");
    EXPECT_EQ(m.wrench.torque.y, ct::twin_wrench(1, 4));
  }));
  kill(child.pid, SIGTERM);
  dds_delete(pp);
}
