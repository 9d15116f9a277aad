#include "sim/physics/planar_world.hpp"

#include <cmath>
#include <stdexcept>

namespace iinv::sim {

namespace {

btTransform planar_transform(Pose2 pose, double z) {
  btTransform transform;
  transform.setIdentity();
  transform.setOrigin(btVector3(pose.x, pose.y, z));
  transform.setRotation(btQuaternion(btVector3(0, 0, 1), pose.theta));
  return transform;
}

// Locks z, roll and pitch, and keeps the body awake: a sleeping body would ignore our friction impulses.
void make_planar(btRigidBody& body) {
  body.setLinearFactor(btVector3(1, 1, 0));
  body.setAngularFactor(btVector3(0, 0, 1));
  body.setActivationState(DISABLE_DEACTIVATION);
  body.setDamping(0.0, 0.0);
  body.setRestitution(0.0);
}

}  // namespace

Pose2 planar_pose(const btRigidBody& body) {
  const btTransform& transform = body.getWorldTransform();
  const btMatrix3x3& basis = transform.getBasis();
  return {transform.getOrigin().x(), transform.getOrigin().y(), std::atan2(basis[1][0], basis[0][0])};
}

Twist2 planar_twist(const btRigidBody& body) {
  return {body.getLinearVelocity().x(), body.getLinearVelocity().y(), body.getAngularVelocity().z()};
}

// Bullet's world with two hooks for floor friction (FootprintFriction): before the contact and wheel solve
// and between it and the integration of positions.
class PlanarWorld::Dynamics : public btDiscreteDynamicsWorld {
 public:
  Dynamics(PlanarWorld& owner, btDispatcher* dispatcher, btBroadphaseInterface* broadphase, btConstraintSolver* solver,
           btCollisionConfiguration* configuration)
      : btDiscreteDynamicsWorld(dispatcher, broadphase, solver, configuration), owner_(owner) {}

 protected:
  void predictUnconstraintMotion(btScalar time_step) override {
    btDiscreteDynamicsWorld::predictUnconstraintMotion(time_step);
    for (auto& object : owner_.objects_) object.friction->begin_step(time_step);
  }
  void integrateTransforms(btScalar time_step) override {
    for (auto& object : owner_.objects_) object.friction->finish_step(time_step);
    btDiscreteDynamicsWorld::integrateTransforms(time_step);
  }

 private:
  PlanarWorld& owner_;
};

PlanarWorld::PlanarWorld(double time_step, int solver_iterations) : time_step_(time_step) {
  if (!(time_step > 0.0)) throw std::invalid_argument("PlanarWorld: the time step must be positive");
  configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  dynamics_ =
      std::make_unique<Dynamics>(*this, dispatcher_.get(), broadphase_.get(), solver_.get(), configuration_.get());
  dynamics_->setGravity(btVector3(0, 0, 0));  // the floor is ours: weight only enters as normal load
  dynamics_->getSolverInfo().m_numIterations = solver_iterations;
}

PlanarWorld::~PlanarWorld() {
  for (auto& robot : robots_) dynamics_->removeConstraint(robot.wheels.get());
  for (auto& robot : robots_) dynamics_->removeRigidBody(robot.body.get());
  for (auto& object : objects_) dynamics_->removeRigidBody(object.body.get());
  for (auto& wall : walls_) dynamics_->removeRigidBody(wall.body.get());
}

ObjectId PlanarWorld::add_box(const BoxSpec& spec, Pose2 pose) {
  if (!(spec.mass > 0.0) || !(spec.width > 0.0) || !(spec.length > 0.0))
    throw std::invalid_argument("add_box: mass and sizes must be positive");
  Object object;
  object.spec = spec;
  object.shape = std::make_unique<btBoxShape>(btVector3(spec.width / 2.0, spec.length / 2.0, spec.height / 2.0));
  btVector3 inertia(0, 0, 0);
  object.shape->calculateLocalInertia(spec.mass, inertia);  // I_z = m (w^2 + l^2) / 12
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass, nullptr, object.shape.get(), inertia);
  info.m_startWorldTransform = planar_transform(pose, spec.height / 2.0);
  object.body = std::make_unique<btRigidBody>(info);
  make_planar(*object.body);
  object.body->setFriction(spec.contact_friction);  // robots and walls have friction 1: products give mu
  object.friction = std::make_unique<FootprintFriction>(
      object.body.get(), spec.floor_friction, standard_gravity,
      uniform_rectangle_pressure(spec.width, spec.length, spec.footprint_samples_x, spec.footprint_samples_y));
  dynamics_->addRigidBody(object.body.get());
  objects_.push_back(std::move(object));
  return objects_.size() - 1;
}

RobotId PlanarWorld::add_robot(const RobotSpec& spec, Pose2 pose) {
  if (!(spec.mass > 0.0) || !(spec.radius > 0.0))
    throw std::invalid_argument("add_robot: mass and radius must be positive");
  Robot robot;
  robot.spec = spec;
  // The round base as a sphere at mid-height (z = height / 2, where boxes of the same height have theirs and
  // walls span it): with z locked, its contacts with vertical faces, edges and other robots lie where the
  // upright cylinder's would, in the plane, but Bullet finds them analytically (sphere-box, sphere-sphere)
  // rather than by GJK, one point per planar contact (tests/sim/physics_test.cpp, Contacts).
  auto base = std::make_unique<btSphereShape>(spec.radius);
  btCollisionShape* shape = base.get();
  robot.shapes.push_back(std::move(base));
  if (spec.bumper == BumperShape::flat) {
    // A plate across the full diameter whose front face is a line at x = radius + thickness/2.
    auto plate =
        std::make_unique<btBoxShape>(btVector3(spec.flat_bumper_thickness / 2.0, spec.radius, spec.height / 2.0));
    auto compound = std::make_unique<btCompoundShape>();
    btTransform identity;
    identity.setIdentity();
    compound->addChildShape(identity, robot.shapes.front().get());
    btTransform plate_offset;
    plate_offset.setIdentity();
    plate_offset.setOrigin(btVector3(spec.radius, 0, 0));
    compound->addChildShape(plate_offset, plate.get());
    robot.shapes.push_back(std::move(plate));
    shape = compound.get();
    robot.shapes.push_back(std::move(compound));
  }
  // A uniform disc, I_z = m r^2 / 2 (a compound's own estimate would use its bounding box).
  const btVector3 inertia(spec.mass * spec.radius * spec.radius / 2.0, spec.mass * spec.radius * spec.radius / 2.0,
                          spec.mass * spec.radius * spec.radius / 2.0);
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass, nullptr, shape, inertia);
  info.m_startWorldTransform = planar_transform(pose, spec.height / 2.0);
  robot.body = std::make_unique<btRigidBody>(info);
  make_planar(*robot.body);
  robot.body->setFriction(1.0);
  robot.wheels = std::make_unique<SynchroDriveConstraint>(*robot.body, spec);
  dynamics_->addRigidBody(robot.body.get());
  dynamics_->addConstraint(robot.wheels.get());
  robots_.push_back(std::move(robot));
  return robots_.size() - 1;
}

void PlanarWorld::add_wall(Vec2 a, Vec2 b, double thickness, double friction) {
  Wall wall;
  const Vec2 along = b - a;
  const double length = norm(along);
  wall.shape = std::make_unique<btBoxShape>(btVector3(length / 2.0, thickness / 2.0, 0.5));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, wall.shape.get());
  info.m_startWorldTransform =
      planar_transform({(a.x + b.x) / 2.0, (a.y + b.y) / 2.0, std::atan2(along.y, along.x)}, 0.5);
  wall.body = std::make_unique<btRigidBody>(info);
  wall.body->setFriction(friction);
  wall.body->setRestitution(0.0);
  dynamics_->addRigidBody(wall.body.get());
  walls_.push_back(std::move(wall));
}

void PlanarWorld::step() {
  dynamics_->stepSimulation(time_step_, 0);
  time_ += time_step_;
  ++step_count_;
}

double PlanarWorld::robot_wheel_speed(RobotId id) const {
  const Pose2 pose = robot_pose(id);
  const Twist2 twist = planar_twist(robot_body(id));
  return twist.vx * std::cos(pose.theta) + twist.vy * std::sin(pose.theta);
}

bool PlanarWorld::is_object(const btCollisionObject* body, ObjectId* id) const {
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].body.get() == body) {
      if (id) *id = i;
      return true;
    }
  return false;
}

bool PlanarWorld::is_robot(const btCollisionObject* body, RobotId* id) const {
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (robots_[i].body.get() == body) {
      if (id) *id = i;
      return true;
    }
  return false;
}

}  // namespace iinv::sim
