#pragma once
/// Parses the `# A <= B: R* = {...} | {...} (cost c), k* = n` comments of the conformance cases.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace iinv::conformance {

/// A multiset of resource names, as the comment writes it: `{2 x drive-motor, schedule}`.
using NameCounts = std::map<std::string, std::uint64_t>;

/// One pair's least additions as an independent solver wrote them.
struct LeastComment {
  std::string from;
  std::string to;
  std::vector<NameCounts> alternatives;    // those spelt out
  std::optional<std::size_t> total_count;  // "(N least in all)" when only some are spelt out
  std::uint64_t cost = 0;
  std::uint64_t added_bits = 0;
  int line = 0;
  bool readable = true;
};

/// Every pair comment of a file (a line may carry several, separated by "; ").
std::vector<LeastComment> parse_least_comments(const std::string& text);

/// `{2 x a, b}` to counts; nullopt when the text is not such a set.
std::optional<NameCounts> parse_name_counts(const std::string& text);

}  // namespace iinv::conformance
