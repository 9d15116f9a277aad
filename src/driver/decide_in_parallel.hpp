#pragma once
/// Deciding a program's claims on several threads, reported in the order they were written: each claim is
/// decided alone (its own budget, its own search), so the results and the report are the same whatever the
/// number of threads (docs/calculus.md, "Threads").
#include <chrono>
#include <functional>
#include <vector>

#include "elab/model.hpp"
#include "prover/claims.hpp"

namespace iinv::driver {

/// `jobs`, or one per hardware thread when it is 0.
std::size_t resolve_jobs(std::size_t jobs);

/// Decides `claims` (each with both sides in `model`) on up to `jobs` threads and calls `report` with each
/// result in the order of `claims`, on the calling thread. Claims that take under half a millisecond each
/// are all decided on the calling thread: there, threads cost more than they save (ThreadPolicy). `options.observer`,
/// if any, is called on the calling thread alone: it is shown the progress of the claim being waited for. Each thread
/// keeps its own cover memo. When threads are worth it: the calling thread first decides claims alone for `probe`, and
/// hands the rest to threads only if those took `least_claim` or more each. Tests set both to 0 to take the threads'
/// path whatever the machine's speed.
struct ThreadPolicy {
  std::chrono::milliseconds probe{100};
  std::chrono::microseconds least_claim{500};
};

void decide_in_parallel(const elab::Model& model, const std::vector<const elab::Claim*>& claims,
                        const prover::ProverOptions& options, std::size_t jobs,
                        const std::function<void(const elab::Claim&, prover::ClaimResult)>& report,
                        const ThreadPolicy& policy = {});

}  // namespace iinv::driver
