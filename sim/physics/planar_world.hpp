#pragma once
/// A planar world of boxes, synchro-drive robots and walls on Bullet (double precision), stepped with a
/// fixed time step. Bullet resolves robot-object, object-object and object-wall contacts; floor friction
/// (FootprintFriction) and wheel traction (SynchroDriveConstraint) are this simulator's own models.
/// Bodies live in the plane: x, y and yaw are free, the other three degrees of freedom are locked.
/// A world is built fresh for every trial and is single-threaded, so a trial repeats bit for bit.
#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "sim/physics/body_specs.hpp"
#include "sim/physics/floor_friction.hpp"
#include "sim/physics/planar_geometry.hpp"
#include "sim/physics/synchro_drive.hpp"

namespace iinv::sim {

using ObjectId = std::size_t;
using RobotId = std::size_t;

/// Pose and velocity of a Bullet body, read in the plane.
Pose2 planar_pose(const btRigidBody& body);
Twist2 planar_twist(const btRigidBody& body);

class PlanarWorld {
 public:
  explicit PlanarWorld(double time_step = 0.002, int solver_iterations = 20);
  ~PlanarWorld();
  PlanarWorld(const PlanarWorld&) = delete;
  PlanarWorld& operator=(const PlanarWorld&) = delete;

  /// Adds a box sliding on the floor with uniform pressure; returns its index among objects.
  ObjectId add_box(const BoxSpec& spec, Pose2 pose);
  /// Adds a round synchro-drive robot; returns its index among robots.
  RobotId add_robot(const RobotSpec& spec, Pose2 pose);
  /// Adds a fixed wall: a segment from a to b with the given thickness (its friction with boxes is `friction`).
  void add_wall(Vec2 a, Vec2 b, double thickness = 0.05, double friction = 0.3);

  /// Advances the world by one fixed time step.
  void step();

  double time_step() const { return time_step_; }
  double time() const { return time_; }
  std::uint64_t step_count() const { return step_count_; }

  std::size_t object_count() const { return objects_.size(); }
  std::size_t robot_count() const { return robots_.size(); }
  btRigidBody& object_body(ObjectId id) { return *objects_.at(id).body; }
  const btRigidBody& object_body(ObjectId id) const { return *objects_.at(id).body; }
  const BoxSpec& object_spec(ObjectId id) const { return objects_.at(id).spec; }
  FootprintFriction& object_friction(ObjectId id) { return *objects_.at(id).friction; }
  btRigidBody& robot_body(RobotId id) { return *robots_.at(id).body; }
  const btRigidBody& robot_body(RobotId id) const { return *robots_.at(id).body; }
  const RobotSpec& robot_spec(RobotId id) const { return robots_.at(id).spec; }
  SynchroDriveConstraint& wheels(RobotId id) { return *robots_.at(id).wheels; }
  const SynchroDriveConstraint& wheels(RobotId id) const { return *robots_.at(id).wheels; }

  Pose2 object_pose(ObjectId id) const { return planar_pose(object_body(id)); }
  Twist2 object_twist(ObjectId id) const { return planar_twist(object_body(id)); }
  Pose2 robot_pose(RobotId id) const { return planar_pose(robot_body(id)); }
  /// Speed along the wheels' heading [m/s] (what a drive-wheel encoder measures).
  double robot_wheel_speed(RobotId id) const;

  btDiscreteDynamicsWorld& bullet() { return *dynamics_; }
  const btDiscreteDynamicsWorld& bullet() const { return *dynamics_; }

  /// True when the body is one of this world's objects (boxes); sets `id`.
  bool is_object(const btCollisionObject* body, ObjectId* id = nullptr) const;
  /// True when the body is one of this world's robots; sets `id`.
  bool is_robot(const btCollisionObject* body, RobotId* id = nullptr) const;

 private:
  class Dynamics;
  struct Object {
    BoxSpec spec;
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btRigidBody> body;
    std::unique_ptr<FootprintFriction> friction;
  };
  struct Robot {
    RobotSpec spec;
    std::vector<std::unique_ptr<btCollisionShape>> shapes;  // the compound's children first
    std::unique_ptr<btRigidBody> body;
    std::unique_ptr<SynchroDriveConstraint> wheels;
  };
  struct Wall {
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btRigidBody> body;
  };

  double time_step_;
  double time_ = 0.0;
  std::uint64_t step_count_ = 0;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;
  std::vector<Object> objects_;
  std::vector<Robot> robots_;
  std::vector<Wall> walls_;
};

}  // namespace iinv::sim
