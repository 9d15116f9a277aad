#pragma once
/// Runs trials 0..n-1 (or one shard k/N of them: the indices i with i % N == k) on a pool of threads.
/// Each trial's result is stored at its index and depends only on (base seed, index), so the result is
/// the same for any thread count, and merging the shards' results by index gives the single run's.
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace iinv::sim {

struct Shard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
  bool owns(std::uint64_t trial) const { return trial % count == index; }
};

template <class Result>
std::vector<std::pair<std::uint64_t, Result>> run_trials(std::uint64_t trial_count, unsigned threads, Shard shard,
                                                         const std::function<Result(std::uint64_t)>& trial,
                                                         const std::function<void(std::uint64_t)>& on_done = {}) {
  std::vector<std::uint64_t> mine;
  for (std::uint64_t i = 0; i < trial_count; ++i)
    if (shard.owns(i)) mine.push_back(i);
  std::vector<std::pair<std::uint64_t, Result>> results(mine.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::uint64_t> done{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < mine.size(); k = next++) {
      results[k] = {mine[k], trial(mine[k])};
      const std::uint64_t finished = ++done;
      if (on_done) on_done(finished);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::max(1U, threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
  return results;
}

}  // namespace iinv::sim
