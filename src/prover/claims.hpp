#pragma once
/// Deciding claims: each direction searched, the evidence gathered as a certificate for the kernel.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calculus/priced_covers.hpp"
#include "calculus/signature.hpp"
#include "kernel/certificate.hpp"
#include "kernel/kernel.hpp"
#include "prover/search.hpp"

namespace iinv::prover {

enum class Verdict { holds, refuted, unknown };
const char* verdict_name(Verdict v);

/// When the least additions R* of a claim's directions are searched for. The verdict never needs them (it
/// needs only "does R suffice?" and, for `minimal`, the no-cheaper tree); they explain a failure.
enum class LeastAdditions { always, when_not_as_written };

struct ProverOptions {
  std::uint64_t budget = default_budget;  // search nodes per claim: its directions, R* and evidence together
  std::optional<double> time_limit;       // seconds per claim, besides the budget (makes results machine-dependent)
  std::size_t alternative_cap = 16;       // least additions listed
  std::size_t lp_from_counts = default_lp_from_counts;  // where least-cost searches switch to the LP
  LeastAdditions least = LeastAdditions::always;
  /// Minimal covers listed per demand before its list is grown by pricing instead (cover_generation.hpp);
  /// tests lower it to take that path on problems brute force can check.
  std::size_t cover_cap = 4096;
  BudgetObserver* observer = nullptr;         // progress of long searches
  const std::atomic<bool>* cancel = nullptr;  // stops the claim's searches when set (docs/editors.md)
  /// An installation the caller already has for the claim's first direction (a design's team search found
  /// it): taken as the witness when it is complete and `to + extra` serves it, searched for otherwise.
  const calc::Assignment* installation_hint = nullptr;
  /// Covers already computed over the same resource table (one program's claims share it): the claim's
  /// signatures and covering problems look them up there. The kernel never does: it recomputes its own.
  calc::CoverMemo* covers = nullptr;
};

/// The search results of `from <= to + extra` (both kept alive by the owning ClaimResult).
struct DirectionResult {
  const calc::Protocol* from = nullptr;
  const calc::Protocol* to = nullptr;
  calc::ResourceCounts extra;
  calc::Signature to_signature;
  calc::CoveringProblem problem;
  Feasibility feasibility;
  Optimum least;                   // R* and its cost (nothing added, weights = cost)
  calc::ChannelMatching channels;  // the matching that leaves the fewest bits: k*
  bool channels_ok = false;
  std::optional<bool> minimal_ok;  // when `minimal` was asked and R works
  std::optional<calc::Assignment> better;
  calc::BoundNode minimal_tree;  // when minimal: no addition cheaper than R serves
  /// When minimal and R holds zero-cost items: for each, R without it, and the tree proving it does not serve.
  std::vector<std::pair<calc::ResourceCounts, calc::BoundNode>> no_smaller;
  /// Over incomplete cover lists (problem.covers_capped), the left-out evidence of each tree above
  /// (calc::covers_left_out): of the infeasibility tree, the no-cheaper tree and each no-smaller tree.
  calc::LeftOutEvidence infeasible_left_out;
  calc::LeftOutEvidence minimal_left_out;
  std::vector<calc::LeftOutEvidence> no_smaller_left_out;

  bool unknown = false;
  std::string unknown_reason;
  std::uint64_t nodes = 0;  // search nodes spent on this direction
};

struct ClaimResult {
  calc::ClaimStatement claim;
  Verdict verdict = Verdict::unknown;  // of the relation without `not`
  bool as_written = false;             // holds, or refuted under `not`
  std::unique_ptr<calc::Protocol> lhs;
  std::unique_ptr<calc::Protocol> rhs;
  std::vector<DirectionResult> directions;
  // Boxed: a claim whose evidence was released (driver::release_evidence) keeps 320 bytes, not 890, and a
  // wide spec keeps every claim's result to the end.
  std::unique_ptr<kernel::Certificate> certificate;
  kernel::KernelResult kernel;  // the kernel's word on the certificate
  std::uint64_t nodes = 0;      // search nodes spent
};

/// Decides one claim between two elaborated sides, builds its certificate and has the kernel check it.
ClaimResult decide_claim(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                         const calc::ClaimStatement& claim, calc::Protocol lhs, calc::Protocol rhs,
                         const ProverOptions& options);

/// R* and k* of `from <= to` with nothing given (for `iinv reduce`); `least.complete` says whether R* is the
/// least or the best found within the budget.
DirectionResult least_reduction(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                                const calc::Protocol& from, const calc::Protocol& to, const ProverOptions& options);

}  // namespace iinv::prover
