#pragma once
/// A large generated spec text for the parse+check throughput benchmark.
#include <cstddef>
#include <string>

namespace iinv::bench {

/// A spec of about `target_bytes` bytes: many resources, robots, skills, protocols and claims.
std::string large_spec(std::size_t target_bytes);

/// The same text with every comment and blank line taken out: the same declarations in about half the bytes,
/// the densest a real spec gets (the memory per byte of spec is then at its highest).
std::string without_comments(const std::string& spec);

}  // namespace iinv::bench
