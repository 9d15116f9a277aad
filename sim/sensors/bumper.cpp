#include "sim/sensors/bumper.hpp"

#include <bit>
#include <cmath>

namespace iinv::sim {

std::uint8_t bumper_buttons_for_angle(double angle) {
  const double degrees_from_right = degrees(wrap_angle(angle)) + 90.0;
  if (degrees_from_right < 0.0 || degrees_from_right > 180.0) return 0;
  const double button_width = 180.0 / bumper_button_count;
  const double margin = bumper_pair_zone_degrees / 2.0;
  std::uint8_t buttons = 0;
  for (int k = 0; k < bumper_button_count; ++k) {
    const double low = k * button_width - margin, high = (k + 1) * button_width + margin;
    if (degrees_from_right >= low && degrees_from_right <= high) buttons |= static_cast<std::uint8_t>(1U << k);
  }
  return buttons;
}

int bumper_mode_for_buttons(std::uint8_t buttons) {
  if (buttons == 0) return 0;
  const int count = std::popcount(static_cast<unsigned>(buttons));
  const int lowest = std::countr_zero(static_cast<unsigned>(buttons));  // 0-based button index
  if (count == 1) return 2 * lowest + 1;
  if (count == 2 && (buttons >> lowest) == 0b11U) return 2 * lowest + 2;
  double sum = 0.0;
  for (int k = 0; k < bumper_button_count; ++k)
    if (buttons & (1U << k)) sum += 2 * k + 1;
  return static_cast<int>(std::lround(sum / count));
}

double bumper_mode_angle(int mode) { return radians(-90.0 + 11.25 * mode); }

BumperReading read_bumper(const PlanarWorld& world, RobotId robot) {
  BumperReading reading;
  const btRigidBody& body = world.robot_body(robot);
  const Pose2 pose = planar_pose(body);
  const btDispatcher* dispatcher = world.bullet().getDispatcher();
  double best_depth = 1e9;
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = const_cast<btDispatcher*>(dispatcher)->getManifoldByIndexInternal(m);
    const bool robot_is_first = manifold->getBody0() == &body;
    if (!robot_is_first && manifold->getBody1() != &body) continue;
    const btCollisionObject* other = robot_is_first ? manifold->getBody1() : manifold->getBody0();
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (point.getDistance() > 0.002) continue;
      const btVector3 on_robot = robot_is_first ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
      const double angle = std::atan2(on_robot.y() - pose.y, on_robot.x() - pose.x) - pose.theta;
      const std::uint8_t pressed = bumper_buttons_for_angle(angle);
      if (pressed == 0) continue;
      reading.buttons |= pressed;
      ObjectId id = 0;
      if (world.is_object(other, &id) && point.getDistance() < best_depth) {
        best_depth = point.getDistance();
        reading.touching_object = true;
        reading.object = id;
        // Relative velocity of the object's material point at the contact, tangential component.
        const btRigidBody* object_body = btRigidBody::upcast(other);
        const btVector3 object_velocity =
            object_body->getVelocityInLocalPoint(on_robot - object_body->getCenterOfMassPosition());
        const btVector3 robot_velocity = body.getVelocityInLocalPoint(on_robot - body.getCenterOfMassPosition());
        btVector3 normal = point.m_normalWorldOnB;
        btVector3 relative = object_velocity - robot_velocity;
        relative -= normal * relative.dot(normal);
        reading.contact_slip_speed = std::hypot(relative.x(), relative.y());
      }
    }
  }
  reading.mode = bumper_mode_for_buttons(reading.buttons);
  return reading;
}

}  // namespace iinv::sim
