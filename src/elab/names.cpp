// Pass 1: every declared name, once in the whole program; a repeat shows both places.
#include <algorithm>

#include <fmt/format.h>

#include "diag/edit_distance.hpp"
#include "elab/passes.hpp"

namespace iinv::elab {

const char* decl_kind_name(DeclKind k) {
  switch (k) {
    case DeclKind::resource: return "resource";
    case DeclKind::robot: return "robot";
    case DeclKind::skill: return "skill";
    case DeclKind::protocol: return "protocol";
    case DeclKind::part: return "part";
    case DeclKind::scenario: return "scenario";
    case DeclKind::catalogue: return "catalogue";
  }
  return "name";
}

std::vector<std::string> names_of(const Context& ctx, DeclKind kind) {
  std::vector<std::string> out;
  for (const auto& [name, d] : ctx.names) {
    if (d.kind == kind) out.emplace_back(name);
  }
  return out;
}

bool is_incomplete(const Context& ctx, const std::string& name) { return ctx.incomplete.count(name) > 0; }

void unknown_name(Context& ctx, const ast::Name& name, DeclKind kind, const char* code) {
  auto it = ctx.names.find(name.text);
  if (it != ctx.names.end() && it->second.kind == kind) {
    // Declared as what is wanted but not elaborated: broken (a syntax error), or a re-binding that failed
    // with an error of its own. Reporting this use again would be a follow-on error.
    note_passed_over(ctx);
    return;
  }
  if (it != ctx.names.end()) {
    diag::Diagnostic& d = ctx.diags.error(
        name.span, code,
        fmt::format("'{}' is a {}, not a {}", name.text, decl_kind_name(it->second.kind), decl_kind_name(kind)));
    d.notes.push_back({it->second.span, fmt::format("'{}' is declared here", name.text)});
    return;
  }
  if (!ctx.program.missing.empty()) {
    // An import could not be read (E0101): the name may be one it declares, so reporting it would be a
    // follow-on error. Counted as passed over, so that checks needing the whole declaration are skipped.
    note_passed_over(ctx);
    return;
  }
  diag::Diagnostic& d =
      ctx.diags.error(name.span, code, fmt::format("unknown {} '{}'", decl_kind_name(kind), name.text));
  if (auto s = diag::closest_name(name.text, names_of(ctx, kind))) {
    d.message += fmt::format("; did you mean '{}'?", *s);
    d.help = fmt::format("replace '{}' with '{}', or declare it", name.text, *s);
  } else {
    d.help = fmt::format("declare it: `{} {} ...;`", decl_kind_name(kind), name.text);
  }
}

namespace {

template <typename T>
constexpr std::optional<DeclKind> kind_of() {
  if constexpr (std::is_same_v<T, ast::ResourceDecl>) return DeclKind::resource;
  else if constexpr (std::is_same_v<T, ast::RobotDecl>) return DeclKind::robot;
  else if constexpr (std::is_same_v<T, ast::SkillDecl>) return DeclKind::skill;
  else if constexpr (std::is_same_v<T, ast::ProtocolDecl> || std::is_same_v<T, ast::ProtocolAlias>)
    return DeclKind::protocol;
  else if constexpr (std::is_same_v<T, ast::PartDecl>) return DeclKind::part;
  else if constexpr (std::is_same_v<T, ast::ScenarioDecl>) return DeclKind::scenario;
  else if constexpr (std::is_same_v<T, ast::CatalogueDecl>) return DeclKind::catalogue;
  else return std::nullopt;
}

DeclKind kind_of(ast::BrokenDecl::Kind k) {
  switch (k) {
    case ast::BrokenDecl::Kind::resource: return DeclKind::resource;
    case ast::BrokenDecl::Kind::robot: return DeclKind::robot;
    case ast::BrokenDecl::Kind::skill: return DeclKind::skill;
    case ast::BrokenDecl::Kind::protocol: return DeclKind::protocol;
    case ast::BrokenDecl::Kind::part: return DeclKind::part;
    case ast::BrokenDecl::Kind::scenario: return DeclKind::scenario;
    case ast::BrokenDecl::Kind::catalogue: return DeclKind::catalogue;
  }
  return DeclKind::resource;
}

struct Entry {
  const ast::Name* name;
  Declared declared;
};

// A file's declarations and broken declarations, merged in reading order.
std::vector<Entry> entries_of(const ast::File& file) {
  std::vector<Entry> out;
  file.declarations.visit([&](const auto& decl) {
    using T = std::decay_t<decltype(decl)>;
    if constexpr (kind_of<T>().has_value()) {
      out.push_back({&decl.name, Declared{*kind_of<T>(), decl.name.span, &decl, false}});
    }
  });
  for (const ast::BrokenDecl& b : file.broken) {
    out.push_back({&b.name, Declared{kind_of(b.kind), b.name.span, nullptr, true}});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Entry& a, const Entry& b) { return a.name->span.begin < b.name->span.begin; });
  return out;
}

}  // namespace

void collect_names(Context& ctx) {
  // In file order over all kinds, so "first declared" is the earlier one in reading order. A broken
  // declaration takes part: its name is declared (its uses are not "unknown"), and a second declaration
  // of it is a mistake of its own, which fixing the syntax error would not fix.
  for (const auto& file : ctx.program.files) {
    for (const Entry& e : entries_of(*file)) {
      auto [it, inserted] = ctx.names.emplace(e.name->text, e.declared);
      if (inserted) continue;
      diag::Diagnostic& diag = ctx.diags.error(
          e.name->span, "E0201",
          fmt::format("'{}' is declared twice (first as a {})", e.name->text, decl_kind_name(it->second.kind)));
      diag.notes.push_back(diag::Note{it->second.span, "first declared here"});
      diag.help = "rename one of them: resources, robots, skills, protocols, parts and scenarios share one namespace";
    }
  }
}

}  // namespace iinv::elab
