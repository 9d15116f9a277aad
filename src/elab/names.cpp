// Pass 1: every declared name, once in the whole program; a repeat shows both places.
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
  }
  return "name";
}

std::vector<std::string> names_of(const Context& ctx, DeclKind kind) {
  std::vector<std::string> out;
  for (const auto& [name, d] : ctx.names) {
    if (d.kind == kind) out.push_back(name);
  }
  return out;
}

void unknown_name(Context& ctx, const ast::Name& name, DeclKind kind, const char* code) {
  auto it = ctx.names.find(name.text);
  if (it != ctx.names.end()) {
    diag::Diagnostic& d = ctx.diags.error(name.span, code,
                                          fmt::format("'{}' is a {}, not a {}", name.text,
                                                      decl_kind_name(it->second.kind), decl_kind_name(kind)));
    d.notes.push_back({it->second.span, fmt::format("'{}' is declared here", name.text)});
    return;
  }
  diag::Diagnostic& d = ctx.diags.error(name.span, code, fmt::format("unknown {} '{}'", decl_kind_name(kind), name.text));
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
  else if constexpr (std::is_same_v<T, ast::ProtocolDecl> || std::is_same_v<T, ast::ProtocolAlias>) return DeclKind::protocol;
  else if constexpr (std::is_same_v<T, ast::PartDecl>) return DeclKind::part;
  else if constexpr (std::is_same_v<T, ast::ScenarioDecl>) return DeclKind::scenario;
  else return std::nullopt;
}

}  // namespace

void collect_names(Context& ctx) {
  // In file order over all kinds, so "first declared" is the earlier one in reading order.
  for (const ast::File& file : ctx.program.files) {
    for (const ast::Declaration& d : file.declarations) {
      std::visit(
          [&](const auto& decl) {
            using T = std::decay_t<decltype(decl)>;
            if constexpr (kind_of<T>().has_value()) {
              auto [it, inserted] = ctx.names.emplace(decl.name.text, Declared{*kind_of<T>(), decl.name.span, &decl});
              if (inserted) return;
              diag::Diagnostic& diag = ctx.diags.error(
                  decl.name.span, "E0201",
                  fmt::format("'{}' is declared twice (first as a {})", decl.name.text, decl_kind_name(it->second.kind)));
              diag.notes.push_back(diag::Note{it->second.span, "first declared here"});
              diag.help = "rename one of them: resources, robots, skills, protocols, parts and scenarios share one namespace";
            }
          },
          d);
    }
  }
}

}  // namespace iinv::elab
