#include "sim/runner/ranks.hpp"

#include <cstdlib>

#ifdef IINV_WITH_MPI
#include <mpi.h>
#endif

namespace iinv::sim {

#ifdef IINV_WITH_MPI
namespace {

// mpirun (Open MPI, or a PMI/PMIx launcher such as Slurm's srun) announces itself in the environment;
// without it a singleton MPI_Init would only slow a plain `iinv sim` down.
bool started_by_mpirun() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(variable)) return true;
  return false;
}

void finalize() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

}  // namespace
#endif

const Ranks& Ranks::world() {
  static const Ranks ranks = [] {
    Ranks r;
#ifdef IINV_WITH_MPI
    if (started_by_mpirun()) {
      MPI_Init(nullptr, nullptr);
      std::atexit(finalize);
      int rank = 0, size = 1;
      MPI_Comm_rank(MPI_COMM_WORLD, &rank);
      MPI_Comm_size(MPI_COMM_WORLD, &size);
      r.rank_ = static_cast<unsigned>(rank);
      r.size_ = static_cast<unsigned>(size);
    }
#endif
    return r;
  }();
  return ranks;
}

std::vector<std::string> Ranks::gather(const std::string& text) const {
  if (!distributed()) return {text};
#ifdef IINV_WITH_MPI
  int length = static_cast<int>(text.size());
  std::vector<int> lengths(rank_ == 0 ? size_ : 0), offsets(rank_ == 0 ? size_ : 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (rank_ == 0) {
    int total = 0;
    for (unsigned k = 0; k < size_; ++k) {
      offsets[k] = total;
      total += lengths[k];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> texts;
  for (unsigned k = 0; k < lengths.size(); ++k)
    texts.push_back(all.substr(static_cast<std::size_t>(offsets[k]), static_cast<std::size_t>(lengths[k])));
  return texts;
#else
  return {text};
#endif
}

int Ranks::broadcast(int code) const {
#ifdef IINV_WITH_MPI
  if (distributed()) MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
  return code;
}

}  // namespace iinv::sim
