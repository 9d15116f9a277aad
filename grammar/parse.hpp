#pragma once
/// The spec grammar's one entry point (Boost.Spirit X3 lives behind it, in parse.cpp).
#include "ast/declarations.hpp"
#include "diag/diagnostics.hpp"

namespace iinv::grammar {

/// Parses one file. Syntax errors go to `diags` (every statement that fails, not only the first);
/// the returned file holds every declaration that parsed.
ast::File parse(const diag::SourceManager& sources, diag::FileId file, diag::Diagnostics& diags);

}  // namespace iinv::grammar
