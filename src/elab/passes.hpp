#pragma once
/// The elaboration passes and the context they share (internal to elab).
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "calculus/cover_memo.hpp"
#include "diag/diagnostics.hpp"
#include "elab/loader.hpp"
#include "elab/model.hpp"

namespace iinv::elab {

enum class DeclKind { resource, robot, skill, protocol, part, scenario, catalogue };
const char* decl_kind_name(DeclKind k);

struct Declared {
  DeclKind kind;
  diag::Span span;
  const void* node;     // the AST declaration (compared by owns_its_name); null for a broken one
  bool broken = false;  // dropped by the parser after its name (ast::BrokenDecl): declared, not elaborated
};

struct Context {
  const LoadedProgram& program;
  diag::Diagnostics& diags;
  Model model;
  /// Views of the names in the syntax trees, which outlive the context: a copy of each name was a tenth of
  /// a wide spec's peak memory where names are long.
  std::map<std::string_view, Declared, std::less<>> names;
  /// Uses of names declared but not elaborated (broken, or failed with an error of their own) that were
  /// passed over in silence (note_passed_over). Read through PassedOverWatch, never directly.
  std::size_t passed_over = 0;
  /// Names (and `PROTOCOL/AGENT` keys) elaborated with a part missing for such a reason: checks that need
  /// the whole (an agent's demand against its robot) are skipped, as their errors would be follow-ons.
  std::set<std::string> incomplete;
  /// Per protocol (and re-binding), agents whose items the parser dropped after their names.
  std::map<std::string, std::set<std::string>> broken_agents;
  /// Agents' covers, computed once per demand and robot (a wide spec has a few of each and many agents);
  /// made when the resource table is complete.
  std::optional<calc::CoverMemo> covers;
  /// Whether the protocols' items may be released once elaborated (elaborate_releasing).
  bool release_items = false;
};

/// True when `name` was elaborated without some part (see Context::incomplete).
bool is_incomplete(const Context& ctx, const std::string& name);

/// Records that a use of a declared but unelaborated name was passed over (its one error is reported where
/// it is declared), so that the declaration being elaborated comes out incomplete.
inline void note_passed_over(Context& ctx) { ++ctx.passed_over; }

/// Watches the elaboration of one declaration: `saw_passed_over()` is true once some use inside it was
/// passed over since the watch began. The passes mark such a declaration incomplete.
class PassedOverWatch {
 public:
  explicit PassedOverWatch(const Context& ctx) : ctx_(ctx), start_(ctx.passed_over) {}
  bool saw_passed_over() const { return ctx_.passed_over != start_; }

 private:
  const Context& ctx_;
  std::size_t start_;
};

/// True when `decl` is the declaration that owns its name: a duplicate (reported by collect_names) is not,
/// and the passes skip it.
template <typename Decl>
bool owns_its_name(const Context& ctx, const Decl& decl) {
  return ctx.names.at(decl.name.text).node == &decl;
}

/// All names of one kind, for "did you mean".
std::vector<std::string> names_of(const Context& ctx, DeclKind kind);
/// Reports an unknown name, with a suggestion among `kind`'s names and a word about other kinds. A name
/// declared as `kind` but not elaborated (broken, or failed with its own error) is passed over silently
/// (and counted in Context::passed_over): its one error has been reported where it is declared.
void unknown_name(Context& ctx, const ast::Name& name, DeclKind kind, const char* code);

void collect_names(Context& ctx);
void elaborate_resources(Context& ctx);
void elaborate_skills(Context& ctx);
void elaborate_robots(Context& ctx);
void elaborate_protocols(Context& ctx);
void elaborate_claims(Context& ctx);
void elaborate_parts_and_scenarios(Context& ctx);
void elaborate_catalogues_and_designs(Context& ctx);

/// Lowers a program; unknown skills are reported and the result is skip where they stood.
calc::Program lower_program(Context& ctx, const ast::Expr& e);

/// Iterates every declaration of a type across the program's files, in file order.
template <typename T, typename F>
void for_each_decl(const Context& ctx, F&& f) {
  for (const auto& file : ctx.program.files) {
    for (const T& t : file->declarations.template of<T>()) f(t);
  }
}

/// How many declarations of a type the program has. The model's lists are reserved with it: a list grown
/// one element at a time holds up to twice what it needs, and a large spec's claims and skills were the
/// largest part of its peak memory but for the syntax trees.
template <typename T>
std::size_t count_decls(const Context& ctx) {
  std::size_t n = 0;
  for (const auto& file : ctx.program.files) n += file->declarations.template of<T>().size();
  return n;
}

}  // namespace iinv::elab
