// Pass 2: resources — kinds, sharing, attributes at most once, `provides` among shared resources only.
#include <fmt/format.h>

#include "diag/edit_distance.hpp"
#include "elab/passes.hpp"

namespace iinv::elab {

namespace {

template <typename T>
void at_most_once(Context& ctx, const std::vector<T>& occurrences, const char* attribute,
                  diag::Span (*span_of)(const T&)) {
  for (std::size_t i = 1; i < occurrences.size(); ++i) {
    diag::Diagnostic& d =
        ctx.diags.error(span_of(occurrences[i]), "E0302", fmt::format("'{}' is given more than once", attribute));
    d.notes.push_back({span_of(occurrences[0]), "first given here"});
    d.help = "each attribute of a resource may appear at most once";
  }
}

diag::Span name_span(const ast::Name& n) { return n.span; }
diag::Span pair_span(const std::pair<std::uint64_t, diag::Span>& p) { return p.second; }
diag::Span list_span(const std::vector<ast::Name>& l) { return l.empty() ? diag::Span{} : l.front().span; }

const std::vector<std::string> kind_names = {"sensor",        "effector", "state",    "computation",
                                             "communication", "clock",    "mechanics"};

}  // namespace

void elaborate_resources(Context& ctx) {
  calc::ResourceTable& table = ctx.model.resources;
  std::vector<const ast::ResourceDecl*> decls;
  table.reserve(count_decls<ast::ResourceDecl>(ctx));
  for_each_decl<ast::ResourceDecl>(ctx, [&](const ast::ResourceDecl& r) {
    if (!owns_its_name(ctx, r)) return;  // a duplicate, already reported
    decls.push_back(&r);
    calc::Resource res;
    res.name = r.name.text;
    if (auto kind = calc::kind_from_name(r.kind.text)) {
      res.kind = *kind;
    } else {
      diag::Diagnostic& d =
          ctx.diags.error(r.kind.span, "E0301", fmt::format("unknown resource kind '{}'", r.kind.text));
      if (auto s = diag::closest_name(r.kind.text, kind_names)) d.message += fmt::format("; did you mean '{}'?", *s);
      d.help = "a kind is one of sensor, effector, state, computation, communication, clock, mechanics";
    }
    at_most_once<ast::Name>(ctx, r.sharing, "shared/exclusive", name_span);
    at_most_once<std::pair<std::uint64_t, diag::Span>>(ctx, r.bits, "bits", pair_span);
    at_most_once<std::pair<std::uint64_t, diag::Span>>(ctx, r.cost, "cost", pair_span);
    at_most_once<std::vector<ast::Name>>(ctx, r.provides, "provides", list_span);
    at_most_once<ast::Name>(ctx, r.realizes, "realizes", name_span);
    // Effectors are exclusive by default, everything else shared (docs/language.md §3).
    res.exclusive = res.kind == calc::Kind::effector;
    if (!r.sharing.empty()) res.exclusive = r.sharing.front().text == "exclusive";
    if (res.kind == calc::Kind::mechanics) res.exclusive = false;
    if (!r.bits.empty()) {
      res.bits = r.bits.front().first;
      if (res.kind != calc::Kind::state && res.kind != calc::Kind::communication) {
        ctx.diags.warning(r.bits.front().second, "W0303",
                          fmt::format("'bits' sizes state resources; '{}' is a {}", r.name.text, r.kind.text));
      }
    }
    if (!r.cost.empty()) res.cost = r.cost.front().first;
    table.add(std::move(res));
  });

  // `provides` and `realizes` refer to names declared anywhere, so they resolve once all exist.
  calc::ResourceTable resolved;
  resolved.reserve(decls.size());
  for (std::size_t i = 0; i < decls.size(); ++i) {
    const ast::ResourceDecl& r = *decls[i];
    calc::Resource res = table[static_cast<calc::ResourceId>(i)];
    if (!r.provides.empty()) {
      if (res.exclusive) {
        ctx.diags
            .error(r.provides.front().front().span, "E0304",
                   fmt::format("'{}' is exclusive and cannot provide other resources", r.name.text))
            .help = "`provides` joins shared resources only; declare the resource `shared`, or drop `provides`";
      }
      if (res.kind == calc::Kind::mechanics) {
        ctx.diags.error(r.provides.front().front().span, "E0305", "a mechanics resource cannot provide resources")
            .help = "use `realizes SKILL` for what the mechanics does";
      }
      for (const ast::Name& p : r.provides.front()) {
        auto id = table.find(p.text);
        if (!id) {
          const PassedOverWatch watch(ctx);
          unknown_name(ctx, p, DeclKind::resource, "E0306");
          // What it provides is not all known: a robot carrying it may serve more than elab can see.
          if (watch.saw_passed_over()) ctx.incomplete.insert(r.name.text);
          continue;
        }
        const calc::Resource& target = table[*id];
        if (target.exclusive) {
          ctx.diags
              .error(p.span, "E0304",
                     fmt::format("'{}' is exclusive and cannot be provided by another resource", p.text))
              .help = "`provides` joins shared resources only";
        } else if (target.kind == calc::Kind::mechanics) {
          ctx.diags.error(p.span, "E0305", fmt::format("'{}' is mechanics and cannot be provided", p.text));
        } else {
          res.provides.push_back(*id);
        }
      }
    }
    if (!r.realizes.empty() && res.kind != calc::Kind::mechanics) {
      ctx.diags
          .error(r.realizes.front().span, "E0307",
                 fmt::format("'realizes' needs a mechanics resource; '{}' is a {}", r.name.text, r.kind.text))
          .help = "only task mechanics perform a skill with no other resource";
    }
    resolved.add(std::move(res));
  }
  ctx.model.resources = std::move(resolved);
  // `realizes` is resolved in the skills pass (skills do not exist yet); close() happens there too.
}

}  // namespace iinv::elab
