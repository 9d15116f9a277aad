#include "driver/decide_in_parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace iinv::driver {

namespace {

using Results = std::vector<prover::ClaimResult>;

// What a worker's searches last reported, for the calling thread to show: every call of the caller's
// observer stays on that thread, so a terminal's progress line and the streamed text need no locks.
class ProgressSlot : public prover::BudgetObserver {
 public:
  void begin(const std::string&) override { set({}); }
  void on_tick(const prover::Budget& budget) override {
    prover::Budget copy;
    copy.nodes_used = budget.nodes_used;
    copy.progress = budget.progress;
    set(copy);
  }
  void end() override {}
  prover::Budget latest() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return latest_;
  }

 private:
  void set(const prover::Budget& b) {
    const std::lock_guard<std::mutex> lock(mutex_);
    latest_ = b;
  }
  mutable std::mutex mutex_;
  prover::Budget latest_;
};

// The claims in runs of consecutive ones (chunks), handed out in order, at most `window` chunks ahead of
// the one reported last: the results waiting to be reported (each holding its evidence) stay few however
// many claims a program has. Many small claims go in long runs, so that handing them out costs little
// beside deciding them; few claims go one by one, so that they spread over the threads.
class Scheduler {
 public:
  Scheduler(std::size_t claims, std::size_t jobs)
      : chunk_(std::clamp<std::size_t>(claims / (64 * jobs), 1, 32)),
        chunks_((claims + chunk_ - 1) / chunk_),
        window_(4 * jobs) {}

  std::size_t chunk_size() const { return chunk_; }
  std::size_t chunks() const { return chunks_; }

  /// The next chunk to decide, waiting for room; none when all are taken. `wait` false: none when there
  /// is no room now.
  std::optional<std::size_t> take(bool wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto room = [&] { return next_ >= chunks_ || next_ < reported_ + window_; };
    if (wait) room_.wait(lock, room);
    if (next_ >= chunks_ || !room()) return std::nullopt;
    return next_++;
  }

  void finish(std::size_t chunk, Results results) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_.emplace(chunk, std::move(results));
    }
    ready_.notify_all();
  }

  void fail(std::size_t chunk, std::exception_ptr error) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      failed_.emplace(chunk, error);
    }
    ready_.notify_all();
  }

  /// `chunk`'s results once decided, or none after `patience` without them.
  std::optional<Results> wait_for(std::size_t chunk, std::chrono::milliseconds patience) {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto settled = [&] { return done_.count(chunk) > 0 || failed_.count(chunk) > 0; };
    if (!ready_.wait_for(lock, patience, settled)) return std::nullopt;
    if (auto f = failed_.find(chunk); f != failed_.end()) std::rethrow_exception(f->second);
    auto d = done_.find(chunk);
    Results r = std::move(d->second);
    done_.erase(d);
    ++reported_;
    lock.unlock();
    room_.notify_all();
    return r;
  }

  /// Stops handing out chunks (the calling thread gave up).
  void close() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      next_ = chunks_;
    }
    room_.notify_all();
  }

 private:
  const std::size_t chunk_, chunks_, window_;
  std::mutex mutex_;
  std::condition_variable room_, ready_;
  std::size_t next_ = 0, reported_ = 0;
  std::map<std::size_t, Results> done_;
  std::map<std::size_t, std::exception_ptr> failed_;
};

using Report = std::function<void(const elab::Claim&, prover::ClaimResult)>;

// One claim, its progress told to `options.observer` if any.
prover::ClaimResult decide_one(const elab::Model& model, const elab::Claim& c, const prover::ProverOptions& options) {
  if (options.observer) options.observer->begin("claim " + c.text);
  prover::ClaimResult r = prover::decide_claim(model.resources, model.skills, c, std::move(*model.side(c.lhs)),
                                               std::move(*model.side(c.rhs)), options);
  if (options.observer) options.observer->end();
  return r;
}

// `mine`: the calling thread's options, with its memo.
void decide_on_threads(const elab::Model& model, const std::vector<const elab::Claim*>& claims,
                       const prover::ProverOptions& options, const prover::ProverOptions& mine, std::size_t jobs,
                       const Report& report) {
  jobs = std::max<std::size_t>(1, std::min(jobs, claims.size()));
  Scheduler scheduler(claims.size(), jobs);
  const std::size_t chunk = scheduler.chunk_size();
  // Which claim each helper thread decides, for the progress line (a stale value shows a neighbour's
  // progress for a quarter of a second at most).
  std::vector<ProgressSlot> slots(jobs - 1);
  std::vector<std::atomic<std::size_t>> running(jobs - 1);
  for (auto& r : running) r = claims.size();
  // Each thread keeps its own memo: it is not thread-safe, and it changes no result (calculus/cover_memo.hpp).
  const auto decide_chunk = [&](std::size_t k, const prover::ProverOptions& with, std::atomic<std::size_t>* at) {
    Results out;
    for (std::size_t i = k * chunk; i < std::min(claims.size(), (k + 1) * chunk); ++i) {
      if (at) *at = i;
      out.push_back(decide_one(model, *claims[i], with));
    }
    return out;
  };
  std::vector<std::thread> helpers;
  helpers.reserve(jobs - 1);
  for (std::size_t w = 0; w + 1 < jobs; ++w) {
    helpers.emplace_back([&, w] {
      calc::CoverMemo memo(model.resources);
      prover::ProverOptions own = options;
      own.covers = &memo;
      own.observer = options.observer ? &slots[w] : nullptr;
      while (const std::optional<std::size_t> k = scheduler.take(true)) {
        try {
          scheduler.finish(*k, decide_chunk(*k, own, &running[w]));
        } catch (...) {
          scheduler.fail(*k, std::current_exception());
        }
      }
    });
  }
  // The calling thread decides chunks too while the next one to report is not there, and reports them in
  // order.
  try {
    for (std::size_t k = 0; k < scheduler.chunks(); ++k) {
      bool shown = false;
      std::optional<Results> results;
      while (!(results = scheduler.wait_for(k, std::chrono::milliseconds(0)))) {
        if (const std::optional<std::size_t> own = scheduler.take(false)) {
          if (shown) options.observer->end();
          shown = false;
          scheduler.finish(*own, decide_chunk(*own, mine, nullptr));
          continue;
        }
        if ((results = scheduler.wait_for(k, std::chrono::milliseconds(250)))) break;
        if (!options.observer) continue;
        // Waiting on a helper: show how the claim it is on fares.
        for (std::size_t w = 0; w + 1 < jobs; ++w) {
          const std::size_t i = running[w];
          if (i / chunk != k) continue;
          if (!shown) options.observer->begin("claim " + claims[i]->text);
          shown = true;
          options.observer->on_tick(slots[w].latest());
        }
      }
      if (shown) options.observer->end();
      for (std::size_t j = 0; j < results->size(); ++j) report(*claims[k * chunk + j], std::move((*results)[j]));
    }
  } catch (...) {
    scheduler.close();
    for (std::thread& t : helpers) t.join();
    throw;
  }
  for (std::thread& t : helpers) t.join();
}

}  // namespace

std::size_t resolve_jobs(std::size_t jobs) {
  if (jobs > 0) return jobs;
  return std::max<std::size_t>(1, std::thread::hardware_concurrency());
}

void decide_in_parallel(const elab::Model& model, const std::vector<const elab::Claim*>& claims,
                        const prover::ProverOptions& options, std::size_t jobs, const Report& report,
                        const ThreadPolicy& policy) {
  // Threads pay for themselves only when claims weigh: a claim decided in tens of microseconds allocates
  // and frees at a rate where the allocator's locks, taken when one thread frees what another allocated
  // (the report releases each claim's evidence), cost more than a second thread saves (a wide spec of
  // 38,700 such claims took 2.6 times as long on two threads). So the first claims are decided here, for
  // up to a tenth of a second, and the rest go to threads only if they took half a millisecond or more each
  // (ThreadPolicy's defaults).
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  calc::CoverMemo memo(model.resources);
  prover::ProverOptions mine = options;
  mine.covers = &memo;
  std::size_t first = 0;
  const auto decide_here = [&](std::size_t i) { report(*claims[i], decide_one(model, *claims[i], mine)); };
  while (first < claims.size() && Clock::now() - start < policy.probe) decide_here(first++);
  if (first == claims.size()) return;
  const auto spent = Clock::now() - start;
  if (spent < policy.least_claim * first) {
    while (first < claims.size()) decide_here(first++);
    return;
  }
  decide_on_threads(model,
                    std::vector<const elab::Claim*>(claims.begin() + static_cast<std::ptrdiff_t>(first), claims.end()),
                    options, mine, jobs, report);
}

}  // namespace iinv::driver
