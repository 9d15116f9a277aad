#pragma once
/// A 64-bit FNV-1a hash of a world's exact state (poses and velocities of every body, bit for bit):
/// the determinism tests compare it across runs and thread counts.
#include <cstdint>

#include "sim/physics/planar_world.hpp"

namespace iinv::sim {

std::uint64_t hash_world_state(const PlanarWorld& world);

}  // namespace iinv::sim
