#include "lsp/claim_lenses.hpp"

#include <sstream>

#include <fmt/format.h>

#include "driver/check.hpp"
#include "report/proof_text.hpp"

namespace iinv::lsp {

namespace {

std::string summary_of(const frontend::Program& program, const prover::ClaimResult& r) {
  if (!r.kernel.accepted()) return "fails: the kernel rejected the certificate";
  if (r.verdict == prover::Verdict::unknown) return "unknown (budget)";
  if (r.as_written) return "holds";
  // Not as written: name what would make the reduction hold, where the prover found it.
  for (const prover::DirectionResult& d : r.directions) {
    if (!r.claim.negated && d.least.complete && d.least.value > 0 && !d.least.least_additions.empty()) {
      return "fails: least additions " + report::format_least(program.model.resources, d.least);
    }
  }
  return r.claim.negated ? "fails: the reduction holds" : "fails";
}

}  // namespace

std::map<std::uint32_t, ClaimVerdict> decide_claims(const Analysis& a, const prover::ProverOptions& options,
                                                    const std::function<bool()>& cancelled) {
  std::map<std::uint32_t, ClaimVerdict> out;
  const frontend::Program& program = a.program;
  const elab::Model& m = program.model;
  for (const elab::Claim& c : m.claims) {
    if (cancelled()) return {};
    if (c.span.file != a.root_file) continue;  // an imported file's claims belong to that file's lenses
    if (program.input_errors()) {
      out[c.span.begin] = {"not checked: the spec has errors", ""};
      continue;
    }
    auto lhs = m.side(c.lhs);
    auto rhs = m.side(c.rhs);
    if (!lhs || !rhs) continue;
    driver::CheckedClaim checked{
        &c, prover::decide_claim(m.resources, m.skills, c, std::move(*lhs), std::move(*rhs), options)};
    std::ostringstream proof;
    report::print_claim(proof, program, checked, report::Style{}, /*verbose=*/true);
    out[c.span.begin] = {summary_of(program, checked.result), proof.str()};
  }
  return out;
}

ClaimChecker::ClaimChecker(prover::ProverOptions options, std::function<void(const std::string&)> on_done)
    : options_(options), on_done_(std::move(on_done)), thread_([this] { run(); }) {}

ClaimChecker::~ClaimChecker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
    cancel_running_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void ClaimChecker::submit(const std::string& uri, std::shared_ptr<const Analysis> analysis) {
  {
    std::lock_guard lock(mutex_);
    const std::uint64_t g = ++generation_[uri];
    std::erase_if(queue_, [&](const Job& j) { return j.uri == uri; });
    if (running_ == uri) cancel_running_ = true;
    queue_.push_back({uri, std::move(analysis), g});
  }
  wake_.notify_all();
}

void ClaimChecker::forget(const std::string& uri) {
  std::lock_guard lock(mutex_);
  ++generation_[uri];
  std::erase_if(queue_, [&](const Job& j) { return j.uri == uri; });
  if (running_ == uri) cancel_running_ = true;
  done_.erase(uri);
}

std::optional<std::map<std::uint32_t, ClaimVerdict>> ClaimChecker::verdicts(const std::string& uri,
                                                                            const Analysis* analysis) const {
  std::lock_guard lock(mutex_);
  const auto it = done_.find(uri);
  if (it == done_.end() || it->second.analysis != analysis) return std::nullopt;
  return it->second.verdicts;
}

bool ClaimChecker::current(const Job& job) const {
  std::lock_guard lock(mutex_);
  if (stopping_) return false;
  const auto it = generation_.find(job.uri);
  return it != generation_.end() && it->second == job.generation;
}

void ClaimChecker::run() {
  while (true) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      running_ = job.uri;
      cancel_running_ = false;
    }
    // A newer version of the document stops the claim under way at its next budget tick, not at its end.
    prover::ProverOptions options = options_;
    options.cancel = &cancel_running_;
    auto verdicts = decide_claims(*job.analysis, options, [&] { return !current(job); });
    {
      std::lock_guard lock(mutex_);
      running_.clear();
      if (stopping_) return;
      const auto it = generation_.find(job.uri);
      if (it == generation_.end() || it->second != job.generation) continue;  // cancelled by a newer version
      const Analysis* key = job.analysis.get();
      done_[job.uri] = {key, std::move(job.analysis), std::move(verdicts)};
    }
    on_done_(job.uri);
  }
}

}  // namespace iinv::lsp
