#include "index/symbol_index.hpp"

#include <algorithm>
#include <set>

namespace iinv::index {

const char* symbol_kind_name(SymbolKind k) {
  switch (k) {
    case SymbolKind::resource: return "resource";
    case SymbolKind::robot: return "robot";
    case SymbolKind::skill: return "skill";
    case SymbolKind::protocol: return "protocol";
    case SymbolKind::part: return "part";
    case SymbolKind::scenario: return "scenario";
    case SymbolKind::agent: return "agent";
    case SymbolKind::catalogue: return "catalogue";
  }
  return "name";
}

/// Walks one file's declarations and records what they declare and use.
class IndexBuilder {
 public:
  IndexBuilder(SymbolIndex& index, diag::FileId file, const diag::SourceManager& sources)
      : ix_(index), file_(file), sources_(sources) {}

  void operator()(const ast::Import& d) { ix_.imports_[file_].push_back({d.path, d.path_span}); }

  void operator()(const ast::ResourceDecl& d) {
    def(d.name, SymbolKind::resource, d.span);
    for (const auto& list : d.provides) {
      for (const ast::Name& n : list) use(n, SymbolKind::resource);
    }
    for (const ast::Name& n : d.realizes) use(n, SymbolKind::skill);
  }

  void operator()(const ast::RobotDecl& d) {
    def(d.name, SymbolKind::robot, d.span);
    for (const ast::CountedName& n : d.inventory) use(n.name, SymbolKind::resource);
  }

  void operator()(const ast::SkillDecl& d) {
    def(d.name, SymbolKind::skill, d.span);
    for (const ast::CountedName& n : d.uses) use(n.name, SymbolKind::resource);
    if (d.composite) expression(d.body);
  }

  void operator()(const ast::ProtocolDecl& d) {
    DeclaredSymbol& protocol = def(d.name, SymbolKind::protocol, d.span);
    const std::string_view scope = d.name.text;
    for (const ast::ProtocolItem& item : d.items) {
      if (const auto* a = std::get_if<ast::AgentItem>(&item)) {
        for (const ast::AgentName& n : a->names) {
          local(scope, n.name, true);
          protocol.children.push_back({n.name.text, SymbolKind::agent, a->span, n.name.span, {}});
        }
        use(a->robot, SymbolKind::robot);
        expression(a->program);
      } else if (const auto* u = std::get_if<ast::UsesItem>(&item)) {
        for (const ast::CountedName& n : u->resources) use(n.name, SymbolKind::resource);
      } else if (const auto* l = std::get_if<ast::LinkItem>(&item)) {
        for (const ast::LinkSegment& s : l->segments) {
          local(scope, s.from, false);
          for (const ast::Name& n : s.to) local(scope, n, false);
        }
      } else if (const auto* b = std::get_if<ast::BroadcastItem>(&item)) {
        local(scope, b->from, false);
        for (const ast::Name& n : b->to) local(scope, n, false);
      } else if (const auto* c = std::get_if<ast::CoupleItem>(&item)) {
        for (const ast::Name& n : c->agents) local(scope, n, false);
      }
    }
  }

  void operator()(const ast::ProtocolAlias& d) {
    def(d.name, SymbolKind::protocol, d.span);
    use(d.base, SymbolKind::protocol);
    ix_.alias_base_[d.name.text] = d.base.text;
    for (const auto& [agent, robot] : d.rebinds) {
      local(d.base.text, agent, false);  // re-scoped to the protocol that declares the agent, see finish()
      use(robot, SymbolKind::robot);
    }
  }

  void operator()(const ast::PartDecl& d) { def(d.name, SymbolKind::part, d.span); }

  void operator()(const ast::CatalogueDecl& d) {
    def(d.name, SymbolKind::catalogue, d.span);
    for (const ast::CatalogueRobotItem& r : d.robots) use(r.robot, SymbolKind::robot);
    for (const ast::CataloguePartItem& p : d.parts) use(p.resource, SymbolKind::resource);
  }

  void operator()(const ast::DesignDecl& d) {
    for (const ast::Name& task : d.tasks) use(task, SymbolKind::protocol);
    use(d.catalogue, SymbolKind::catalogue);
  }
  void operator()(const ast::ScenarioDecl& d) { def(d.name, SymbolKind::scenario, d.span); }

  void operator()(const ast::ClaimDecl& d) {
    use(d.lhs, SymbolKind::protocol);
    use(d.rhs, SymbolKind::protocol);
    for (const ast::CountedName& n : d.additions) use(n.name, SymbolKind::resource);
    if (d.by_simulation) use(d.scenario, SymbolKind::scenario);
    const std::string& text = sources_.file(file_).text();
    std::string written;
    if (d.span.end <= text.size() && d.span.begin < d.span.end)
      written = text.substr(d.span.begin, d.span.end - d.span.begin);
    // One line for outlines and lenses: whitespace runs (line breaks too) become one space.
    std::string flat;
    for (char c : written) {
      const bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
      if (space && (flat.empty() || flat.back() == ' ')) continue;
      flat.push_back(space ? ' ' : c);
    }
    while (!flat.empty() && (flat.back() == ' ' || flat.back() == ';')) flat.pop_back();
    ix_.claims_[file_].push_back({d.span, flat});
  }

  void broken(const ast::BrokenDecl& b) {
    static constexpr SymbolKind kinds[] = {SymbolKind::resource, SymbolKind::robot, SymbolKind::skill,
                                           SymbolKind::protocol, SymbolKind::part,  SymbolKind::scenario};
    def(b.name, kinds[static_cast<int>(b.kind)], b.span);
  }

 private:
  DeclaredSymbol& def(const ast::Name& n, SymbolKind kind, diag::Span whole) {
    record(n, "", true, kind);
    auto& list = ix_.symbols_[file_];
    list.push_back({n.text, kind, whole, n.span, {}});
    return list.back();
  }
  void use(const ast::Name& n, SymbolKind expected) { record(n, "", false, expected); }
  void local(std::string_view scope, const ast::Name& n, bool definition) {
    record(n, scope, definition, SymbolKind::agent);
  }
  void record(const ast::Name& n, std::string_view scope, bool definition, SymbolKind kind) {
    if (n.text.empty() || n.span.end <= n.span.begin) return;  // a name error recovery left empty
    ix_.occurrences_.push_back({n.text, scope, n.span, definition, kind});
  }

  void expression(const ast::Expr& e) {
    if (e.kind == ast::ExprKind::skill) use(e.name, SymbolKind::skill);
    for (const auto& all : e.condition.any_of_all) {
      for (const ast::ConditionTerm& t : all) use(t.predicate, SymbolKind::skill);
    }
    for (const ast::Expr& c : e.children) expression(c);
  }

  SymbolIndex& ix_;
  diag::FileId file_;
  const diag::SourceManager& sources_;
};

SymbolIndex::SymbolIndex(const std::vector<std::shared_ptr<const ast::File>>& files, const diag::SourceManager& sources)
    : files_(files) {
  for (const auto& file : files) {
    const ast::File& f = *file;
    IndexBuilder b(*this, f.file, sources);
    for (const ast::Declaration& d : f.declarations) std::visit(b, d);
    for (const ast::Import& imp : f.broken_imports) b(imp);
    for (const ast::BrokenDecl& d : f.broken) b.broken(d);
  }
  // An alias re-binds agents of its base, which may itself be an alias: scope them to the protocol that
  // declares them (the chain is cut at a repeat, so a cyclic alias, already an error, cannot loop).
  for (Occurrence& o : occurrences_) {
    std::set<std::string_view> seen;
    while (!o.scope.empty() && alias_base_.count(o.scope) && seen.insert(o.scope).second)
      o.scope = alias_base_[o.scope];
  }
  // Files are walked in order, so the list is usually sorted already, and a stable sort's buffer (as large
  // as the list) is spared.
  const auto by_place = [](const Occurrence& a, const Occurrence& b) {
    return std::tie(a.span.file, a.span.begin) < std::tie(b.span.file, b.span.begin);
  };
  if (!std::is_sorted(occurrences_.begin(), occurrences_.end(), by_place))
    std::stable_sort(occurrences_.begin(), occurrences_.end(), by_place);
  // The first definition in reading order wins, as elaboration keeps the first and reports the repeat.
  // Files come imports first, so reading order is the order of `files`.
  std::map<diag::FileId, std::size_t> file_order;
  for (std::size_t i = 0; i < files.size(); ++i) file_order[files[i]->file] = i;
  for (std::size_t i = 0; i < occurrences_.size(); ++i) {
    const Occurrence& o = occurrences_[i];
    if (!o.definition) continue;
    auto [it, inserted] = first_definition_.emplace(ScopedName{o.scope, o.name}, i);
    if (!inserted) {
      const Occurrence& old = occurrences_[it->second];
      if (file_order[o.span.file] < file_order[old.span.file]) it->second = i;
    }
  }
  for (auto& [file, list] : symbols_) {
    std::sort(list.begin(), list.end(),
              [](const DeclaredSymbol& a, const DeclaredSymbol& b) { return a.span.begin < b.span.begin; });
  }
}

const Occurrence* SymbolIndex::at(diag::FileId file, std::uint32_t offset) const {
  const auto it = std::lower_bound(occurrences_.begin(), occurrences_.end(), std::pair{file, offset},
                                   [](const Occurrence& o, const std::pair<diag::FileId, std::uint32_t>& p) {
                                     return std::tie(o.span.file, o.span.end) < std::tie(p.first, p.second);
                                   });
  // Spans do not overlap, so the first occurrence ending at or after the offset is the only candidate.
  if (it == occurrences_.end() || it->span.file != file || it->span.begin > offset) return nullptr;
  return &*it;
}

const Occurrence* SymbolIndex::definition_of(const Occurrence& o) const {
  const auto it = first_definition_.find(ScopedName{o.scope, o.name});
  return it == first_definition_.end() ? nullptr : &occurrences_[it->second];
}

std::vector<const Occurrence*> SymbolIndex::references_of(const Occurrence& o) const {
  std::vector<const Occurrence*> out;
  for (const Occurrence& x : occurrences_) {
    if (x.name == o.name && x.scope == o.scope) out.push_back(&x);
  }
  return out;
}

const ImportSite* SymbolIndex::import_at(diag::FileId file, std::uint32_t offset) const {
  const auto it = imports_.find(file);
  if (it == imports_.end()) return nullptr;
  for (const ImportSite& s : it->second) {
    if (s.path_span.begin <= offset && offset <= s.path_span.end) return &s;
  }
  return nullptr;
}

const std::vector<DeclaredSymbol>& SymbolIndex::symbols(diag::FileId file) const {
  static const std::vector<DeclaredSymbol> none;
  const auto it = symbols_.find(file);
  return it == symbols_.end() ? none : it->second;
}

const std::vector<ClaimSite>& SymbolIndex::claims(diag::FileId file) const {
  static const std::vector<ClaimSite> none;
  const auto it = claims_.find(file);
  return it == claims_.end() ? none : it->second;
}

bool SymbolIndex::declares(std::string_view scope, std::string_view name) const {
  return first_definition_.count(ScopedName{scope, name}) > 0;
}

}  // namespace iinv::index
