#pragma once
/// Deciding a program's claims on several threads, reported in the order they were written: each claim is
/// decided alone (its own budget, its own search), so the results and the report are the same whatever the
/// number of threads (docs/calculus.md, "Threads").
#include <functional>
#include <vector>

#include "elab/model.hpp"
#include "prover/claims.hpp"

namespace iinv::driver {

/// `jobs`, or one per hardware thread when it is 0.
std::size_t resolve_jobs(std::size_t jobs);

/// Decides `claims` (each with both sides in `model`) on `jobs` threads and calls `report` with each result
/// in the order of `claims`, on the calling thread. `options.observer`, if any, is called on the calling thread
/// alone: it is shown the progress of the claim being waited for. Each thread keeps its own cover memo.
void decide_in_parallel(const elab::Model& model, const std::vector<const elab::Claim*>& claims,
                        const prover::ProverOptions& options, std::size_t jobs,
                        const std::function<void(const elab::Claim&, prover::ClaimResult)>& report);

}  // namespace iinv::driver
