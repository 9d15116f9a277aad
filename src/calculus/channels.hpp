#pragma once
/// Matching A's channels one-to-one to B's (same kind, at least as many bits); the rest is added communication.
#include <cstdint>
#include <vector>

#include "calculus/protocol.hpp"

namespace iinv::calc {

/// `count` channels of A's statement `a` carried by channels of B's statement `b`.
struct ChannelAssignment {
  std::size_t a = 0;
  std::size_t b = 0;
  std::uint64_t count = 0;
};

struct ChannelMatching {
  std::vector<ChannelAssignment> assignments;
  std::uint64_t unmatched_bits = 0;
};

/// The matching that leaves the fewest bits unmatched. Greedy is exact here: a channel of more bits can use
/// only a subset of the channels a smaller one can, so the matchable sets form a matroid over nested
/// neighbourhoods; taking A's channels by decreasing bits, each on the smallest sufficient free channel, is optimal.
ChannelMatching match_channels(const std::vector<Channel>& a, const std::vector<Channel>& b);

/// Unmatched bits of a given matching, or nullopt when it is invalid (wrong kind, too few bits, over capacity).
std::optional<std::uint64_t> check_matching(const std::vector<Channel>& a, const std::vector<Channel>& b,
                                            const std::vector<ChannelAssignment>& assignments);

}  // namespace iinv::calc
