#pragma once
/// W0614 (`iinv check --pedantic`): a reduction that holds with more additions than it needs. It reads the
/// least additions R* that the claim's own search found, so it runs after the claims are decided.
#include "driver/check.hpp"

namespace iinv::driver {

/// Adds W0614 to `diags` when `claim`, of `program`, holds as written as `A <=k B + R` (not `minimal`, not
/// negated) where R costs more than the least additions R*, proved least within the claim's budget. The
/// claim must have been decided with `LeastAdditions::always`, and its evidence not yet released.
void lint_additions(const CheckedProgram& program, const CheckedClaim& claim, diag::Diagnostics& diags);

}  // namespace iinv::driver
