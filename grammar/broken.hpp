#pragma once
/// What a statement dropped by error recovery had already declared (plain functions on text, no Spirit).
/// The rules are `KEYWORD > NAME > ...`, so when the error lies past the name's token the parser had
/// read that name: recording it lets elab treat later uses as "declared, but broken" instead of unknown.
#include <optional>
#include <string_view>
#include <vector>

#include "ast/declarations.hpp"
#include "grammar/state.hpp"

namespace iinv::grammar {

/// The declaration of the statement at `begin` that failed at `error`, when its keyword declares a name
/// (resource, robot, skill, protocol, part, scenario) and that name was read before the error.
std::optional<ast::BrokenDecl> broken_declaration(const parse_state& state, const char* begin, const char* error,
                                                  const char* end);

/// The statement at `begin` whose keyword is misspelt (`robots Lily has ...;`, `meant` is "robot"): the
/// name after it, declared as broken, so that its uses raise no follow-on "unknown robot" errors.
std::optional<ast::BrokenDecl> misspelt_declaration(const parse_state& state, const char* begin, const char* end,
                                                    std::string_view meant);

/// The `import` at `begin` that failed at `error` after its whole path string was read (`import "a" x;`).
std::optional<ast::Import> broken_import(const parse_state& state, const char* begin, const char* error,
                                         const char* end);

/// The agent names an `agent` item at `begin` read before it failed at `error` (`agent a, b : R runs ;`).
/// Empty for any other item.
std::vector<ast::Name> broken_agents(const parse_state& state, const char* begin, const char* error, const char* end);

}  // namespace iinv::grammar
