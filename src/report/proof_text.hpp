#pragma once
/// Proofs a person can follow (docs/language.md §7): the verdict first, the proof indented under it.
#include <ostream>

#include "driver/check.hpp"
#include "report/style.hpp"

namespace iinv::report {

/// One claim: location, verdict, then each direction's unfolding, installation, channels and counts.
void print_claim(std::ostream& out, const frontend::Program& program, const driver::CheckedClaim& claim,
                 const Style& style, bool verbose);

/// One direction `from <= to + R` in full (used by `prove` and `reduce` too).
void print_direction(std::ostream& out, const calc::ResourceTable& resources, const calc::SkillTable& skills,
                     const prover::DirectionResult& d, std::optional<std::uint64_t> bits, bool minimal,
                     const Style& style, int indent);

/// `{a, 2 x b} | {c} (cost 2)`, or `{} (cost 0)`.
std::string format_least(const calc::ResourceTable& resources, const prover::Optimum& least);

}  // namespace iinv::report
