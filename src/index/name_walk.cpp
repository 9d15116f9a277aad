#include "index/name_walk.hpp"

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

namespace {

// A switch, not a table indexed by the enum: a kind added to one enum is then a compiler warning, not a
// read past the table (as a broken catalogue once was).
SymbolKind kind_of(ast::BrokenDecl::Kind k) {
  switch (k) {
    case ast::BrokenDecl::Kind::resource: return SymbolKind::resource;
    case ast::BrokenDecl::Kind::robot: return SymbolKind::robot;
    case ast::BrokenDecl::Kind::skill: return SymbolKind::skill;
    case ast::BrokenDecl::Kind::protocol: return SymbolKind::protocol;
    case ast::BrokenDecl::Kind::part: return SymbolKind::part;
    case ast::BrokenDecl::Kind::scenario: return SymbolKind::scenario;
    case ast::BrokenDecl::Kind::catalogue: return SymbolKind::catalogue;
  }
  return SymbolKind::resource;
}

class Walker {
 public:
  explicit Walker(NameVisitor& v) : v_(v) {}

  void operator()(const ast::Import& d) { v_.import(d); }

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
    if (d.body) expression(*d.body);
  }

  void operator()(const ast::ProtocolDecl& d) {
    def(d.name, SymbolKind::protocol, d.span);
    const std::string_view scope = d.name.text;
    for (const ast::ProtocolItem& item : d.items) {
      if (const auto* a = std::get_if<ast::AgentItem>(&item)) {
        for (const ast::AgentName& n : a->names) {
          local(scope, n.name, true);
          v_.agent(n.name, a->span);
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
    v_.alias(d.name.text, d.base.text);
    for (const auto& [agent, robot] : d.rebinds) {
      local(d.base.text, agent, false);  // the base declares the agent (through further aliases, maybe)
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
    if (d.scenario) use(*d.scenario, SymbolKind::scenario);
    v_.claim(d);
  }

  void broken(const ast::BrokenDecl& b) { def(b.name, kind_of(b.kind), b.span); }

 private:
  static bool named(const ast::Name& n) { return !n.text.empty() && n.span.end > n.span.begin; }
  // A declaration whose name a recovery left empty is still reported (an outline shows it), without an
  // occurrence.
  void def(const ast::Name& n, SymbolKind kind, diag::Span whole) {
    if (named(n)) v_.occurrence(n, "", true, kind);
    v_.declaration(n, kind, whole);
  }
  void use(const ast::Name& n, SymbolKind expected) {
    if (named(n)) v_.occurrence(n, "", false, expected);
  }
  void local(std::string_view scope, const ast::Name& n, bool definition) {
    if (named(n)) v_.occurrence(n, scope, definition, SymbolKind::agent);
  }

  void expression(const ast::Expr& e) {
    if (e.kind == ast::ExprKind::skill) use(e.name, SymbolKind::skill);
    if (e.condition) {
      for (const auto& all : e.condition->any_of_all) {
        for (const ast::ConditionTerm& t : all) use(t.predicate, SymbolKind::skill);
      }
    }
    for (const ast::Expr& c : e.children) expression(c);
  }

  NameVisitor& v_;
};

}  // namespace

void walk_names(const ast::File& file, NameVisitor& visitor) {
  Walker w(visitor);
  file.declarations.visit(w);
  for (const ast::Import& imp : file.broken_imports) w(imp);
  for (const ast::BrokenDecl& d : file.broken) w.broken(d);
}

}  // namespace iinv::index
