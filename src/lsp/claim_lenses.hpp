#pragma once
/// Claim verdicts for code lenses, decided on a thread of their own so that a slow claim never delays
/// diagnostics, hover or completion. A new version of a document cancels the work for the old one: the
/// claim under way finishes within its search budget and its result is dropped, the rest are not started.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "lsp/analysis.hpp"
#include "prover/claims.hpp"

namespace iinv::lsp {

/// What became of one claim: a one-line summary ("holds", "fails: least additions {rotate-motor}",
/// "unknown (budget)") and the proof as `iinv check` prints it.
struct ClaimVerdict {
  std::string summary;
  std::string proof;
};

/// Decides every claim of an analysed program, in the calling thread. `cancelled` is polled between claims.
std::map<std::uint32_t, ClaimVerdict> decide_claims(const Analysis& a, const prover::ProverOptions& options,
                                                    const std::function<bool()>& cancelled);

class ClaimChecker {
 public:
  /// `on_done(uri)` runs on the checker's thread when a document's verdicts are ready.
  ClaimChecker(prover::ProverOptions options, std::function<void(const std::string&)> on_done);
  ~ClaimChecker();
  ClaimChecker(const ClaimChecker&) = delete;
  ClaimChecker& operator=(const ClaimChecker&) = delete;

  /// Queues a document's claims, replacing (and cancelling) whatever was queued or running for it.
  void submit(const std::string& uri, std::shared_ptr<const Analysis> analysis);
  /// Drops a closed document's work and results.
  void forget(const std::string& uri);
  /// The verdicts of exactly this analysis (keyed by the claim's offset in the root file), once decided.
  std::optional<std::map<std::uint32_t, ClaimVerdict>> verdicts(const std::string& uri, const Analysis* analysis) const;

 private:
  struct Job {
    std::string uri;
    std::shared_ptr<const Analysis> analysis;
    std::uint64_t generation = 0;
  };
  struct Done {
    const Analysis* analysis = nullptr;
    std::shared_ptr<const Analysis> keep;  // so the key cannot be reused by a new analysis at the same address
    std::map<std::uint32_t, ClaimVerdict> verdicts;
  };
  void run();
  bool current(const Job& job) const;

  prover::ProverOptions options_;
  std::function<void(const std::string&)> on_done_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> queue_;
  std::map<std::string, std::uint64_t> generation_;
  std::map<std::string, Done> done_;
  bool stopping_ = false;
  std::string running_;                      // the document whose claims are being decided
  std::atomic<bool> cancel_running_{false};  // stops that search at its next budget tick
  std::thread thread_;
};

}  // namespace iinv::lsp
