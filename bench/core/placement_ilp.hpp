#pragma once
/// CBC, in this process, on the integer program of a covering problem written without listing covers: a
/// 0/1 variable per agent and server of its shared demands (which instances its body carries), so demands
/// with more minimal covers than can be listed are still one small model. The baseline of the set-cover and
/// reduction benchmarks.
#include <cstdint>
#include <vector>

#include "calculus/covering.hpp"

namespace iinv::bench {

struct CbcAnswer {
  bool finished = false;    // proved optimal within the time limit
  bool infeasible = false;  // proved to have no solution
  double value = -1;
  double seconds = 0;              // CbcMain0 + CbcMain1 alone
  calc::ResourceCounts additions;  // of the optimum found
};

/// The least cost of what `problem` lacks (groups of more than one agent get one set of variables per
/// agent). `excluded` are additions to cut off ("not >= R" for each R), for listing every least R*.
CbcAnswer cbc_least_additions(const calc::ResourceTable& resources, const calc::CoveringProblem& problem, int seconds,
                              const std::vector<calc::ResourceCounts>& excluded = {});

/// Every least addition by re-solving with each one found cut off, until the cost rises (at most `cap`).
struct CbcAll {
  bool finished = false;
  double value = -1;
  double seconds = 0;
  std::vector<calc::ResourceCounts> least;
};
CbcAll cbc_every_least_addition(const calc::ResourceTable& resources, const calc::CoveringProblem& problem, int seconds,
                                std::size_t cap = 16);

}  // namespace iinv::bench
