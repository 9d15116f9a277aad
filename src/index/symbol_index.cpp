#include "index/symbol_index.hpp"

#include <algorithm>
#include <set>

namespace iinv::index {

/// Keeps every place the walk reports, for one file.
class IndexBuilder : public NameVisitor {
 public:
  IndexBuilder(SymbolIndex& index, diag::FileId file, const diag::SourceManager& sources)
      : ix_(index), file_(file), sources_(sources) {}

  void occurrence(const ast::Name& n, std::string_view scope, bool definition, SymbolKind kind) override {
    ix_.occurrences_.push_back({n.text, scope, n.span, definition, kind});
  }
  void declaration(const ast::Name& n, SymbolKind kind, diag::Span whole) override {
    ix_.symbols_[file_].push_back({n.text, kind, whole, n.span, {}});
  }
  void agent(const ast::Name& n, diag::Span item) override {
    auto& list = ix_.symbols_[file_];
    if (!list.empty()) list.back().children.push_back({n.text, SymbolKind::agent, item, n.span, {}});
  }
  void alias(std::string_view alias, std::string_view base) override { ix_.alias_base_[alias] = base; }
  void import(const ast::Import& d) override { ix_.imports_[file_].push_back({d.path, d.path_span}); }

  void claim(const ast::ClaimDecl& d) override {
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

 private:
  SymbolIndex& ix_;
  diag::FileId file_;
  const diag::SourceManager& sources_;
};

SymbolIndex::SymbolIndex(const std::vector<std::shared_ptr<const ast::File>>& files, const diag::SourceManager& sources)
    : files_(files) {
  for (const auto& file : files) {
    IndexBuilder b(*this, file->file, sources);
    walk_names(*file, b);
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
