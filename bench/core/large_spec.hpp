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

/// The shape of the issue that asked for wide specs: 600 resource kinds (200 with `provides`), 200 robots, 200
/// skills, then pairs of two-agent protocols with a link each and two claims per protocol (each pair's four
/// hold: the pair is one protocol with its agents swapped), no comments. About 218 bytes a protocol: 48,000
/// protocols and 96,000 claims in 10 MB.
std::string issue_shaped_spec(std::size_t target_bytes);

}  // namespace iinv::bench
