#include "index/name_uses.hpp"

namespace iinv::index {

namespace {

class Counter : public NameVisitor {
 public:
  Counter(std::map<NameUses::ScopedName, NameUses::Uses>& names, NameUses::Scopes scopes)
      : names_(names), agents_(scopes == NameUses::Scopes::with_agents) {}

  void occurrence(const ast::Name& n, std::string_view scope, bool definition, SymbolKind kind) override {
    if (!scope.empty() && !agents_) return;
    NameUses::Uses& u = names_[{std::string(scope), n.text}];
    ++u.occurrences;
    if (definition && !u.declared_at) {
      u.declared_at = n.span;
      u.declared_kind = kind;
    }
  }

 private:
  std::map<NameUses::ScopedName, NameUses::Uses>& names_;
  bool agents_;
};

}  // namespace

NameUses::NameUses(const std::vector<std::shared_ptr<const ast::File>>& files, Scopes scopes) {
  Counter counter(names_, scopes);
  for (const auto& file : files) walk_names(*file, counter);
}

}  // namespace iinv::index
