#include <gtest/gtest.h>
#include <chrono>
#include <cstdio>
#include "sim/plant/plant.hpp"
using namespace cocarry::sim;
TEST(Probe, Stand) {
  RobotDescription d; std::string err;
  ASSERT_TRUE(load_robot_description(default_urdf_path(), LoadOptions{}, d, err)) << err;
  printf("bodies %zu mass %f\n", d.bodies.size(), d.total_mass);
  PlantSettings ps;
  auto p = Plant::create(d, ps, err);
  ASSERT_TRUE(p) << err;
  std::vector<double> q(32, 0.0);
  auto set=[&](const char* n, double v){ int b=d.body_of_joint(n); ASSERT_GT(b,0); q[b-1]=v; };
  for (const char* s : {"R_", "L_"}) {
    set((std::string(s)+"HIP_P").c_str(), -0.38); set((std::string(s)+"KNEE").c_str(), 0.72); set((std::string(s)+"ANKLE_P").c_str(), -0.34);
    set((std::string(s)+"ELBOW_P").c_str(), -0.5);
  }
  p->stand(q);
  auto f0 = p->frame_pose("rfsensor").translation();
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 10000; ++i) {
    p->step();
    if (i % 1000 == 999) {
      auto s = p->sensors(); auto b = p->robot().body_pose(0).translation();
      printf("t %.1f base %.4f %.4f %.4f rf %.2f %.2f %.2f lf %.2f imu %.3f\n", s.t, b.x(), b.y(), b.z(), s.ft[0].f.x(), s.ft[0].f.y(), s.ft[0].f.z(), s.ft[1].f.z(), s.accel.z());
    }
  }
  double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / 10000;
  printf("us/step %.1f drift %.3f mm weight %.2f\n", us, (p->frame_pose("rfsensor").translation() - f0).norm()*1e3, d.total_mass*9.81);
}
