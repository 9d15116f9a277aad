#include "driver/additions_lint.hpp"

#include <fmt/format.h>

#include "calculus/resources.hpp"

namespace iinv::driver {

void lint_additions(const CheckedProgram& program, const CheckedClaim& c, diag::Diagnostics& diags) {
  const calc::ResourceTable& r = program.model.resources;
  const prover::ClaimResult& result = c.result;
  const calc::ClaimStatement& s = result.claim;
  if (s.negated || s.minimal || s.additions.empty() || !result.as_written || result.directions.empty()) return;
  const prover::Optimum& least = result.directions.front().least;
  // Only a least proved so: a best-found R* could still be beaten, and then the warning would not be news.
  if (!least.searched || !least.complete || least.least_additions.empty()) return;
  const std::uint64_t written = calc::total_cost(r, s.additions);
  if (least.value >= written) return;
  // A least R* of cost 0 is the empty addition (or free items): the claim holds with nothing added.
  const bool nothing_needed = least.value == 0;
  std::string alternatives;
  for (const calc::ResourceCounts& a : least.least_additions) {
    alternatives += (alternatives.empty() ? "{" : " | {") + calc::format_counts(r, a) + "}";
  }
  const std::string message =
      nothing_needed
          ? fmt::format("the additions cost {}, but the claim holds with nothing added", written)
          : fmt::format("the additions cost {}, but {} (cost {}) serves too", written, alternatives, least.value);
  diags.warning(c.source->span, "W0614", message).help =
      nothing_needed
          ? "drop the additions, or write `minimal` to have the checker hold the claim to least additions"
          : "add only what R* lists, or write `minimal` to have the checker hold the claim to least additions";
}

}  // namespace iinv::driver
