#pragma once
// The Bullet SIL plant: world (double precision, 1 kHz), ground plane, the humanoid multibody,
// its servos, and its sensors (encoders, 4 F/T, pelvis IMU). Carried objects and the human
// partner plug in through pre-step hooks and grasp attachments.
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "boards/hal/sensors.hpp"

#include "sim/plant/ft_sensors.hpp"
#include "sim/plant/multibody_builder.hpp"
#include "sim/plant/robot_description.hpp"
#include "sim/plant/servo_bank.hpp"

namespace cocarry::sim {

/// The plant's F/T sites in the firmware's slot order (hal::ForceSensor: ankles, wrists, [left, right]).
enum FtSite : int {
  kFtLeftFoot = hal::sensor_index(hal::ForceSensor::kLeftAnkle),
  kFtRightFoot = hal::sensor_index(hal::ForceSensor::kRightAnkle),
  kFtLeftHand = hal::sensor_index(hal::ForceSensor::kLeftWrist),
  kFtRightHand = hal::sensor_index(hal::ForceSensor::kRightWrist),
  kNumFt = hal::kNumForceSensors
};
const char* ft_site_name(int site);

struct NoiseSettings {
  double ft_force_std = 0, ft_torque_std = 0;    ///< [N], [N m] white noise
  double ft_force_bias = 0, ft_torque_bias = 0;  ///< [N], [N m] constant bias on every axis
  double gyro_std = 0, gyro_bias = 0;            ///< [rad/s]
  double accel_std = 0, accel_bias = 0;          ///< [m/s^2]
  std::uint64_t seed = 1;
};

struct PlantSettings {
  double dt = 0.001;                  ///< plant step [s]
  double gravity = 9.81;              ///< [m/s^2] along -z
  int solver_iterations = 10;          ///< with warm starting: creep ~0.1 mm over 10 s (docs/sim.md "Benchmark")
  double residual_threshold = 0;      ///< solver early exit (m_leastSquaresResidualThreshold); 0 = off
  double contact_erp = 0.2;           ///< contact error reduction (0.1-0.2 works for humanoids at 1 ms)
  /// Warm-start multibody contact rows from the previous step (SOLVER_USE_ARTICULATED_WARMSTARTING,
  /// factor 0.85; off in Bullet by default for multibodies): same cost, foot creep at 20 iterations
  /// 0.057 -> 0.010 mm standing, 2.1 -> 0.03 mm bending (docs/sim.md "Benchmark").
  bool articulated_warmstart = true;
  int plane_multipoint_iterations = 3;  ///< setPlaneConvexMultipointIterations (all foot corners at once)
  double ground_friction = 1.0;
  /// Joint limit constraints: < 0 keeps all 32 in the solver every step; >= 0 adds a joint's
  /// btMultiBodyJointLimitConstraint only while it is within this margin [rad] of a limit (same
  /// physics away from the limits, far fewer solver rows).
  double limit_activation_margin = 0.1;
  BuildOptions build = jvrc1_build_options();
  ServoSettings servo;
  NoiseSettings noise;
  /// Sensor frames (URDF link names), FtSite order: left foot, right foot, left hand, right hand; IMU.
  std::array<std::string, kNumFt> ft_frames{"lfsensor", "rfsensor", "lhsensor", "rhsensor"};  ///< FtSite order
  std::string imu_frame = "gyrometer";
};

/// What the plant's sensors report after a step (the SIL board encodes it into bus frames).
struct SensorState {
  double t = 0;                  ///< [s] simulated time
  std::vector<double> q;         ///< [rad] encoder positions, model order
  std::vector<double> qd;        ///< [rad/s] joint velocities
  std::vector<double> tau;       ///< [N m] applied servo torques
  std::array<Wrench, kNumFt> ft; ///< sensor frames, applied by the environment on the robot
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   ///< [rad/s] IMU frame
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  ///< [m/s^2] IMU frame, specific force (+g up at rest)
};

class Plant {
 public:
  /// Returns nullptr and an error message if the robot cannot be built.
  static std::unique_ptr<Plant> create(const RobotDescription& desc, const PlantSettings& settings,
                                       std::string& error);
  ~Plant();

  /// Puts the robot at rest with these joint positions, the soles on z = 0 at (x, y, yaw).
  void stand(const std::vector<double>& joints, double x = 0, double y = 0, double yaw = 0);
  /// Full state: q = [pos, quat xyzw, joints] (URDF root frame).
  void set_state(const Eigen::VectorXd& q);
  /// Applies a command from the controller (one 5 ms tick).
  void command(const JointCommand& cmd) { servos_->command(cmd); }
  /// One plant step of dt: servo torques, pre-step hooks, Bullet step, sensors.
  void step();

  double time() const { return t_; }
  const SensorState& sensors() const { return sensors_; }
  const RobotDescription& description() const { return desc_; }
  const PlantSettings& settings() const { return settings_; }
  MultibodyModel& robot() { return robot_; }
  const MultibodyModel& robot() const { return robot_; }
  btMultiBodyDynamicsWorld& world() { return *world_; }
  ServoBank& servos() { return *servos_; }
  int num_joints() const { return robot_.num_joints(); }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  int ft_body(int site) const { return ft_body_[static_cast<std::size_t>(site)]; }

  /// World pose of a named frame (URDF link name).
  Eigen::Isometry3d frame_pose(const std::string& frame) const;
  /// Ground-truth sensor wrench in the WORLD frame about the sensor origin (no noise).
  Wrench ft_world(int site) const { return ft_world_[static_cast<std::size_t>(site)]; }
  /// Robot centre of mass [m], world.
  Eigen::Vector3d com() const;

  /// Welds robot body `body` to `other` (link `other_link`, -1 = base) in their current relative
  /// pose, with the weld frame at `at_world` (its origin is the pivot). Returns an attachment id.
  /// `weld` = false makes a point grasp (btMultiBodyPoint2Point: force only, 3 solver rows instead
  /// of 6; a second hand on an already welded object needs no more).
  int attach(int body, btMultiBody* other, int other_link, const Eigen::Isometry3d& at_world, bool weld = true);
  void detach(int id);
  bool attached(int id) const;
  /// World position of an attachment's pivot (robot side); zero if `id` is not attached.
  Eigen::Vector3d attachment_point(int id) const;

  /// Called before each Bullet step with the plant (e.g. the human partner's forces).
  void add_pre_step(std::function<void(Plant&)> hook) { hooks_.push_back(std::move(hook)); }

 private:
  Plant() = default;
  void update_sensors();

  RobotDescription desc_;
  PlantSettings settings_;
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  std::unique_ptr<btCollisionShape> ground_shape_;
  std::unique_ptr<btRigidBody> ground_;
  MultibodyModel robot_;
  std::unique_ptr<ServoBank> servos_;
  std::vector<std::string> joint_names_;
  std::array<int, kNumFt> ft_body_{};
  std::array<Eigen::Isometry3d, kNumFt> ft_pose_{};  ///< sensor frame in the body's URDF frame
  std::array<Wrench, kNumFt> ft_world_{};
  std::array<Wrench, kNumFt> ft_bias_{};
  Eigen::Isometry3d imu_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d imu_prev_vel_ = Eigen::Vector3d::Zero();
  bool imu_has_prev_ = false;
  std::mt19937_64 rng_;
  double t_ = 0;
  SensorState sensors_;
  std::vector<double> q_, qd_, tau_;
  std::vector<std::function<void(Plant&)>> hooks_;

  struct Attachment {
    std::unique_ptr<btMultiBodyFixedConstraint> c;
    std::unique_ptr<btMultiBodyPoint2Point> point;
    btMultiBodyConstraint* any() const { return c ? static_cast<btMultiBodyConstraint*>(c.get()) : point.get(); }
    int body = 0;
    Eigen::Isometry3d frame_in_com = Eigen::Isometry3d::Identity();  ///< weld frame in robot link's Bullet frame
  };
  std::vector<Attachment> attachments_;
  std::vector<bool> limit_active_;
  void update_limits();
};

}  // namespace cocarry::sim
