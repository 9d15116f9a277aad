#pragma once
/// A large generated spec text for the parse+check throughput benchmark.
#include <cstddef>
#include <string>

namespace iinv::bench {

/// A spec of about `target_bytes` bytes: many resources, robots, skills, protocols and claims.
std::string large_spec(std::size_t target_bytes);

}  // namespace iinv::bench
