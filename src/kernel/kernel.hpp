#pragma once
/// The checking kernel: recomputes demands, signatures and counts, and accepts a certificate only when
/// its evidence proves its verdict. One way in; failures are typed, the front end words them.
#include <string>

#include "kernel/certificate.hpp"

namespace iinv::kernel {

enum class Rejection {
  none,
  malformed,             // the JSON does not describe a certificate
  unknown_name,          // a name the certificate does not declare
  cyclic_skill,          // a composite skill that refers back to itself
  demand_mismatch,       // a stated group or demand differs from the recomputed one
  installation_invalid,  // wrong shape or counts that do not add up
  demand_unserved,       // the installation leaves a unit of demand without an instance
  channel_invalid,       // a channel matching that does not fit
  bound_false,           // a leaf's bound is not what counting gives
  bound_too_low,         // a leaf's bound does not exceed what the claim allows
  tree_incomplete,       // a split whose children miss or overlap cases
  tree_too_large,
  evidence_missing,   // no evidence for a part of the verdict
  verdict_wrong,      // the evidence proves the other verdict
  covers_incomplete,  // a tree over a problem whose cover enumeration was capped
};

const char* rejection_name(Rejection r);

struct KernelResult {
  Rejection rejection = Rejection::none;
  std::string detail;  // which group, node or channel
  bool accepted() const { return rejection == Rejection::none; }
};

/// Re-checks every part of a certificate against the calculus.
KernelResult check_certificate(const Certificate& cert);

/// Checks a lower-bound tree alone.
KernelResult check_tree(const calc::DenseCovering& dense, const calc::BoundNode& root, std::uint64_t threshold,
                        std::size_t node_cap = 1'000'000);

}  // namespace iinv::kernel
