#pragma once
/// Certificates carry only the part of the program that their two sides reach, so a claim in a large
/// spec costs the kernel what the claim itself needs, not what the whole file declares.
#include "kernel/certificate.hpp"

namespace iinv::prover {

/// Keeps the skills the sides' programs reach and the resources they name, every resource that can serve
/// one of those (additions may use any), and what those provide; renumbers in the original order, so
/// covers, groups and tie-breaks come out the same and the evidence's indices stay valid.
/// `cert` holds ids of `resources` and `skills` (its own tables are empty); on return it holds the trimmed
/// tables and ids into them.
void trim_to_reach(kernel::Certificate& cert, const calc::ResourceTable& resources, const calc::SkillTable& skills);

}  // namespace iinv::prover
