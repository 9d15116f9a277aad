#include "sim/experiments/contact_referee.hpp"

namespace iinv::sim {

bool robot_touches_object(PlanarWorld& world, RobotId robot) {
  const btRigidBody& body = world.robot_body(robot);
  btDispatcher* dispatcher = world.bullet().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getBody0() != &body && manifold->getBody1() != &body) continue;
    const btCollisionObject* other = manifold->getBody0() == &body ? manifold->getBody1() : manifold->getBody0();
    if (!world.is_object(other)) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p)
      if (manifold->getContactPoint(p).getDistance() < 0.005) return true;
  }
  return false;
}

bool ContactReferee::lost(PlanarWorld& world) {
  const double dt = world.time_step();
  first_free_ = robot_touches_object(world, first_) ? 0.0 : first_free_ + dt;
  second_free_ = robot_touches_object(world, second_) ? 0.0 : second_free_ + dt;
  return first_free_ > first_timeout_ || second_free_ > second_timeout_;
}

}  // namespace iinv::sim
