#include "sim/physics/state_hash.hpp"

#include <bit>

namespace iinv::sim {

namespace {

void mix(std::uint64_t& hash, double value) {
  std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
  for (int byte = 0; byte < 8; ++byte) {
    hash ^= (bits >> (8 * byte)) & 0xFFU;
    hash *= 0x100000001B3ULL;
  }
}

void mix_body(std::uint64_t& hash, const btRigidBody& body) {
  const Pose2 pose = planar_pose(body);
  const Twist2 twist = planar_twist(body);
  for (double value : {pose.x, pose.y, pose.theta, twist.vx, twist.vy, twist.omega}) mix(hash, value);
}

}  // namespace

std::uint64_t hash_world_state(const PlanarWorld& world) {
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  for (std::size_t i = 0; i < world.object_count(); ++i) mix_body(hash, world.object_body(i));
  for (std::size_t i = 0; i < world.robot_count(); ++i) mix_body(hash, world.robot_body(i));
  return hash;
}

}  // namespace iinv::sim
