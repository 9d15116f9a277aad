#pragma once
/// Name resolution, the checks after parsing (docs/language.md §3-4), and lowering to the calculus.
#include "elab/loader.hpp"
#include "elab/model.hpp"

namespace iinv::elab {

/// Runs the declared passes in order: collect names, resources, skills, robots, protocols, parts and
/// scenarios (their keys checked and typed), claims, catalogues and designs.
/// Every error goes to `diags`; the model holds what could be elaborated.
Model elaborate(const LoadedProgram& program, diag::Diagnostics& diags);

/// The same for a caller that keeps nothing of the trees but what it took before (the lints' counts): each
/// protocol's items are released as soon as the protocol is elaborated, when the trees are the loader's
/// and this program's alone (a wide spec's items were a sixth of its peak memory). Other trees stay whole.
Model elaborate_releasing(LoadedProgram& program, diag::Diagnostics& diags);

}  // namespace iinv::elab
