#pragma once
/// The processes of one campaign. Started by `mpirun -np N` in a build with Open MPI (IINV_WITH_MPI),
/// there are N ranks: rank k runs shard k/N of the trials and rank 0 gathers every rank's results and
/// merges them (exactly as `iinv sim merge` does). Otherwise, or when not started by mpirun, one process.
#include <string>
#include <vector>

namespace iinv::sim {

class Ranks {
 public:
  /// This process's place; the first call initialises MPI when the process was started by mpirun.
  static const Ranks& world();

  unsigned rank() const { return rank_; }
  unsigned size() const { return size_; }
  bool distributed() const { return size_ > 1; }

  /// Collective: on rank 0 every rank's `text`, by rank; on the others nothing.
  std::vector<std::string> gather(const std::string& text) const;
  /// Collective: rank 0's `code` on every rank (so all ranks exit alike).
  int broadcast(int code) const;

 private:
  unsigned rank_ = 0;
  unsigned size_ = 1;
};

}  // namespace iinv::sim
