#include "index/name_uses.hpp"

namespace iinv::index {

namespace {

class Counter : public NameVisitor {
 public:
  explicit Counter(std::map<NameUses::ScopedName, NameUses::Uses>& names) : names_(names) {}

  void occurrence(const ast::Name& n, std::string_view scope, bool definition, SymbolKind kind) override {
    NameUses::Uses& u = names_[{scope, n.text}];
    if (u.occurrences++ == 0) {
      u.first = n.span;
      u.first_is_definition = definition;
      u.first_kind = kind;
    }
    if (definition && !u.declared_at) u.declared_at = n.span;
  }

 private:
  std::map<NameUses::ScopedName, NameUses::Uses>& names_;
};

}  // namespace

NameUses::NameUses(const std::vector<std::shared_ptr<const ast::File>>& files) : files_(files) {
  Counter counter(names_);
  for (const auto& file : files) walk_names(*file, counter);
}

}  // namespace iinv::index
