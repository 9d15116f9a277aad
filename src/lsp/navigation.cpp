#include "lsp/navigation.hpp"

#include <map>
#include <set>
#include <string_view>
#include <tuple>

#include "grammar/lexical.hpp"

namespace iinv::lsp {

namespace fs = std::filesystem;

namespace {

// LSP SymbolKind values.
int lsp_symbol_kind(SymbolKind k) {
  switch (k) {
    case SymbolKind::resource: return 14;  // Constant
    case SymbolKind::robot: return 23;     // Struct
    case SymbolKind::skill: return 12;     // Function
    case SymbolKind::protocol: return 5;   // Class
    case SymbolKind::part: return 19;      // Object
    case SymbolKind::scenario: return 2;   // Module
    case SymbolKind::agent: return 8;      // Field
    case SymbolKind::catalogue: return 2;  // Module
  }
  return 13;
}
constexpr int symbol_event = 24;  // claims

bool same_target(const Analysis& a, const Occurrence& o, const Target& t) {
  if (o.name != t.name || o.scope != t.scope) return false;
  const Occurrence* def = a.index->definition_of(o);
  return def && def->span.begin == t.begin && a.paths.at(def->span.file) == t.path;
}

/// Visits each occurrence of `t` once, by place, across the programs.
template <typename F>
void each_reference(const Programs& programs, const Target& t, F&& f) {
  std::set<std::pair<fs::path, std::uint32_t>> seen;
  for (const auto& a : programs) {
    for (const Occurrence& o : a->index->occurrences()) {
      if (!same_target(*a, o, t)) continue;
      if (!seen.emplace(a->paths.at(o.span.file), o.span.begin).second) continue;
      f(*a, o);
    }
  }
}

json symbol(const Analysis& a, const DeclaredSymbol& s, PositionEncoding encoding) {
  json j = {{"name", s.name},
            {"detail", symbol_kind_name(s.kind)},
            {"kind", lsp_symbol_kind(s.kind)},
            {"range", a.range(s.span, encoding)},
            {"selectionRange", a.range(s.name_span, encoding)}};
  if (!s.children.empty()) {
    json children = json::array();
    for (const DeclaredSymbol& c : s.children) children.push_back(symbol(a, c, encoding));
    j["children"] = std::move(children);
  }
  return j;
}

bool subsequence(const std::string& query, std::string_view name) {
  auto low = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
  std::size_t i = 0;
  for (char c : name) {
    if (i < query.size() && low(c) == low(query[i])) ++i;
  }
  return i == query.size();
}

}  // namespace

std::optional<Target> target_of(const Analysis& a, const Occurrence& o) {
  const Occurrence* def = a.index->definition_of(o);
  if (!def) return std::nullopt;
  return Target{a.paths.at(def->span.file), def->span.begin, std::string(def->name), std::string(def->scope),
                def->kind};
}

json find_references(const Programs& programs, const Target& t, bool include_declaration, PositionEncoding encoding) {
  std::vector<std::tuple<fs::path, std::uint32_t, json>> found;
  each_reference(programs, t, [&](const Analysis& a, const Occurrence& o) {
    if (o.definition && !include_declaration) return;
    found.emplace_back(a.paths.at(o.span.file), o.span.begin, a.location(o.span, encoding));
  });
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) {
    return std::tie(std::get<0>(x), std::get<1>(x)) < std::tie(std::get<0>(y), std::get<1>(y));
  });
  json out = json::array();
  for (auto& f : found) out.push_back(std::move(std::get<2>(f)));
  return out;
}

std::string rename_problem(const Programs& programs, const Target& t, const std::string& new_name) {
  const char* b = new_name.data();
  const char* e = b + new_name.size();
  if (new_name.empty() || !grammar::lex::is_name_start(*b) || grammar::lex::scan_identifier(b, e) != e) {
    return "'" + new_name +
           "' is not a name: a letter, then letters, digits, '_' or '-' between them, and an optional final '?'";
  }
  if (grammar::lex::is_keyword(new_name)) return "'" + new_name + "' is a reserved word";
  if (new_name == t.name) return "";
  for (const auto& a : programs) {
    bool reads_target = false;
    for (const Occurrence& o : a->index->occurrences()) {
      if (same_target(*a, o, t)) {
        reads_target = true;
        break;
      }
    }
    if (reads_target && a->index->declares(t.scope, new_name)) {
      return "'" + new_name + "' is already declared" + (t.scope.empty() ? "" : " in protocol " + t.scope) +
             "; renaming would make two declarations of one name";
    }
  }
  return "";
}

json rename_edit(const Programs& programs, const Target& t, const std::string& new_name, PositionEncoding encoding) {
  std::map<std::string, json> changes;
  each_reference(programs, t, [&](const Analysis& a, const Occurrence& o) {
    changes[a.uri(o.span.file)].push_back({{"range", a.range(o.span, encoding)}, {"newText", new_name}});
  });
  json edit = json::object();
  for (auto& [uri, edits] : changes) edit[uri] = std::move(edits);
  return {{"changes", std::move(edit)}};
}

json document_symbols(const Analysis& a, PositionEncoding encoding) {
  json out = json::array();
  for (const DeclaredSymbol& s : a.index->symbols(a.root_file)) out.push_back(symbol(a, s, encoding));
  for (const ClaimSite& c : a.index->claims(a.root_file)) {
    out.push_back({{"name", c.text},
                   {"kind", symbol_event},
                   {"range", a.range(c.span, encoding)},
                   {"selectionRange", a.range(c.span, encoding)}});
  }
  return out;
}

json workspace_symbols(const Programs& programs, const std::string& query, PositionEncoding encoding) {
  json out = json::array();
  std::set<std::pair<fs::path, std::uint32_t>> seen;
  for (const auto& a : programs) {
    for (const Occurrence& o : a->index->occurrences()) {
      if (!o.definition || !o.kind || !subsequence(query, o.name)) continue;
      if (!seen.emplace(a->paths.at(o.span.file), o.span.begin).second) continue;
      json s = {{"name", o.name}, {"kind", lsp_symbol_kind(*o.kind)}, {"location", a->location(o.span, encoding)}};
      if (!o.scope.empty()) s["containerName"] = o.scope;
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace iinv::lsp
