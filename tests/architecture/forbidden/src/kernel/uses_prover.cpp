// A fixture for the module-boundary check (tests/architecture): the kernel, which may use the calculus
// alone, including a prover header. The check must refuse it; nothing compiles this file.
#include "prover/search.hpp"
