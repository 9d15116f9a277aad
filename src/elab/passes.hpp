#pragma once
/// The elaboration passes and the context they share (internal to elab).
#include <map>
#include <string>
#include <vector>

#include "diag/diagnostics.hpp"
#include "elab/loader.hpp"
#include "elab/model.hpp"

namespace iinv::elab {

enum class DeclKind { resource, robot, skill, protocol, part, scenario };
const char* decl_kind_name(DeclKind k);

struct Declared {
  DeclKind kind;
  diag::Span span;
  const void* node;  // the AST declaration
};

struct Context {
  const LoadedProgram& program;
  diag::Diagnostics& diags;
  Model model;
  std::map<std::string, Declared> names;
};

/// All names of one kind, for "did you mean".
std::vector<std::string> names_of(const Context& ctx, DeclKind kind);
/// Reports an unknown name, with a suggestion among `kind`'s names and a word about other kinds.
void unknown_name(Context& ctx, const ast::Name& name, DeclKind kind, const char* code);

void collect_names(Context& ctx);
void elaborate_resources(Context& ctx);
void elaborate_skills(Context& ctx);
void elaborate_robots(Context& ctx);
void elaborate_protocols(Context& ctx);
void elaborate_claims(Context& ctx);
void elaborate_parts_and_scenarios(Context& ctx);

/// Lowers a program; unknown skills are reported and the result is skip where they stood.
calc::Program lower_program(Context& ctx, const ast::Expr& e);

/// Iterates every declaration of a type across the program's files, in file order.
template <typename T, typename F>
void for_each_decl(const Context& ctx, F&& f) {
  for (const ast::File& file : ctx.program.files) {
    for (const ast::Declaration& d : file.declarations) {
      if (const T* t = std::get_if<T>(&d)) f(*t);
    }
  }
}

}  // namespace iinv::elab
