#pragma once
/// "Did you mean" suggestions by edit distance.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace iinv::diag {

/// Damerau-Levenshtein distance (adjacent transpositions count as one edit).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The closest candidate within a distance that grows with the name's length, if any.
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace iinv::diag
