// Pass 8: catalogues (robot types and addable parts, with prices) and the design queries over them.
#include <fmt/format.h>

#include "diag/edit_distance.hpp"
#include "elab/passes.hpp"

namespace iinv::elab {

namespace {

// The one value of an attribute written at most once: a repeat is reported at its second occurrence.
std::optional<std::uint64_t> single(Context& ctx, const std::vector<ast::SpannedCount>& values, const char* what) {
  if (values.empty()) return std::nullopt;
  for (std::size_t i = 1; i < values.size(); ++i) {
    diag::Diagnostic& d = ctx.diags.error(values[i].second, "E0803", fmt::format("'{}' is given twice", what));
    d.notes.push_back({values[0].second, "first given here"});
    d.help = fmt::format("keep one '{}'", what);
  }
  return values[0].first;
}

// `link bits N cost C;`: both attributes required, each kind and size offered once.
void elaborate_channel(Context& ctx, const ast::CatalogueDecl& c, const ast::CatalogueChannelItem& ch, Catalogue& out) {
  const char* kind = ch.broadcast ? "broadcast" : "link";
  const auto bits = single(ctx, ch.bits, "bits");
  const auto cost = single(ctx, ch.cost, "cost");
  const auto limit = single(ctx, ch.limit, "limit");
  if (!bits) {
    diag::Diagnostic& d = ctx.diags.error(ch.span, "E0811", fmt::format("a catalogue {} without `bits`", kind));
    d.help = fmt::format("give the bits of one message it carries: `{} bits N cost C;`", kind);
    return;
  }
  if (!cost) {
    diag::Diagnostic& d = ctx.diags.error(ch.span, "E0804", fmt::format("the {} of {} bits has no cost", kind, *bits));
    d.help = fmt::format("give its price per channel: `{} bits {} cost C;`", kind, *bits);
    return;
  }
  const auto k = ch.broadcast ? calc::Channel::Kind::broadcast : calc::Channel::Kind::link;
  for (const CatalogueChannel& other : out.channels) {
    if (other.kind != k || other.bits != *bits) continue;
    diag::Diagnostic& d = ctx.diags.error(
        ch.span, "E0805", fmt::format("'{} bits {}' is listed twice in catalogue '{}'", kind, *bits, c.name.text));
    d.notes.push_back({other.span, "first listed here"});
    d.help = "offer each kind and size of channel once; a team may buy any number of them, up to its limit";
    return;
  }
  if (limit && *limit == 0) {
    diag::Diagnostic& d = ctx.diags.error(ch.limit[0].second, "E0806", "a limit of 0 channels offers nothing");
    d.help = "remove the entry, or give a limit of at least 1";
    return;
  }
  out.channels.push_back({k, *bits, *cost, ch.span, limit});
}

void elaborate_catalogue(Context& ctx, const ast::CatalogueDecl& c) {
  Catalogue out{c.name.text, {}, {}, {}, c.name.span};
  std::map<std::string, diag::Span> seen;
  auto first_time = [&](const ast::Name& n) {
    auto [it, inserted] = seen.emplace(n.text, n.span);
    if (inserted) return true;
    diag::Diagnostic& d =
        ctx.diags.error(n.span, "E0805", fmt::format("'{}' is listed twice in catalogue '{}'", n.text, c.name.text));
    d.notes.push_back({it->second, "first listed here"});
    d.help = "list each robot and resource once; a limit bounds how many bodies of a robot a team may take";
    return false;
  };
  for (const ast::CatalogueRobotItem& r : c.robots) {
    const auto cost = single(ctx, r.cost, "cost");
    const auto limit = single(ctx, r.limit, "limit");
    if (!ctx.model.robots.count(r.robot.text)) {
      unknown_name(ctx, r.robot, DeclKind::robot, "E0801");
      continue;
    }
    if (!first_time(r.robot)) continue;
    if (!cost) {
      diag::Diagnostic& d = ctx.diags.error(r.span, "E0804", fmt::format("robot '{}' has no cost", r.robot.text));
      d.help = fmt::format("give its price per body: `robot {} cost N;`", r.robot.text);
      continue;
    }
    if (limit && *limit == 0) {
      diag::Diagnostic& d = ctx.diags.error(r.limit[0].second, "E0806", "a limit of 0 bodies offers nothing");
      d.help = "remove the entry, or give a limit of at least 1";
      continue;
    }
    out.robots.push_back({r.robot.text, *cost, limit, r.span});
  }
  for (const ast::CataloguePartItem& p : c.parts) {
    const auto cost = single(ctx, p.cost, "cost");
    const auto id = ctx.model.resources.find(p.resource.text);
    if (!id) {
      unknown_name(ctx, p.resource, DeclKind::resource, "E0802");
      continue;
    }
    if (!first_time(p.resource)) continue;
    if (ctx.model.resources[*id].kind == calc::Kind::mechanics) {
      diag::Diagnostic& d = ctx.diags.warning(p.resource.span, "W0809",
                                              fmt::format("'{}' is mechanics: any installation adds it free, so "
                                                          "offering it changes nothing",
                                                          p.resource.text));
      d.help = "remove the entry";
      continue;
    }
    if (!cost) {
      diag::Diagnostic& d = ctx.diags.error(p.span, "E0804", fmt::format("resource '{}' has no cost", p.resource.text));
      d.help = fmt::format("give its price per instance: `resource {} cost N;`", p.resource.text);
      continue;
    }
    out.parts.push_back({*id, *cost, p.span});
  }
  for (const ast::CatalogueChannelItem& ch : c.channels) elaborate_channel(ctx, c, ch, out);
  ctx.model.catalogues.emplace(out.name, std::move(out));
}

bool task_exists(Context& ctx, const ast::Name& n) {
  if (ctx.model.protocol(n.text) || ctx.model.skills.find(n.text)) return true;
  auto it = ctx.names.find(n.text);
  if (it != ctx.names.end() && (it->second.kind == DeclKind::skill || it->second.kind == DeclKind::protocol)) {
    note_passed_over(ctx);  // declared but broken: its own error has been reported
    return false;
  }
  std::vector<std::string> candidates = names_of(ctx, DeclKind::skill);
  for (const std::string& p : names_of(ctx, DeclKind::protocol)) candidates.push_back(p);
  diag::Diagnostic& d = ctx.diags.error(n.span, "E0808",
                                        fmt::format("unknown task '{}': a design's tasks are "
                                                    "protocols or skills",
                                                    n.text));
  if (auto s = diag::closest_name(n.text, candidates)) d.message += fmt::format("; did you mean '{}'?", *s);
  if (it != ctx.names.end())
    d.notes.push_back({it->second.span, fmt::format("'{}' is a {}", n.text, decl_kind_name(it->second.kind))});
  d.help = "name the protocol the team must run";
  return false;
}

std::string design_text(const ast::DesignDecl& d) {
  std::string out;
  for (std::size_t i = 0; i < d.tasks.size(); ++i) out += (i ? ", " : "") + d.tasks[i].text;
  out += " from " + d.catalogue.text;
  if (!d.max_bodies.empty()) out += fmt::format(" max-bodies {}", d.max_bodies[0].first);
  if (!d.max_bits.empty()) out += fmt::format(" max-bits {}", d.max_bits[0].first);
  switch (d.expect) {
    case ast::DesignDecl::Expect::cost: out += fmt::format(": cost {}", d.least_cost.first); break;
    case ast::DesignDecl::Expect::none: out += ": none"; break;
    case ast::DesignDecl::Expect::front:
      out += ": front ";
      for (std::size_t i = 0; i < d.front.size(); ++i) {
        out += fmt::format("{}({}, {}, {})", i ? ", " : "", d.front[i].cost.first, d.front[i].bits.first,
                           d.front[i].bodies.first);
      }
      break;
  }
  return out;
}

// An expected front is a list of mutually non-dominated points: a dominated one can never be on a front.
bool check_front(Context& ctx, const ast::DesignDecl& d) {
  bool ok = true;
  for (std::size_t i = 0; i < d.front.size(); ++i) {
    for (std::size_t j = 0; j < d.front.size(); ++j) {
      const auto& a = d.front[i];
      const auto& b = d.front[j];
      if (i == j) continue;
      const bool weakly =
          a.cost.first <= b.cost.first && a.bits.first <= b.bits.first && a.bodies.first <= b.bodies.first;
      if (!weakly ||
          (i > j && a.cost.first == b.cost.first && a.bits.first == b.bits.first && a.bodies.first == b.bodies.first)) {
        continue;
      }
      diag::Diagnostic& diag = ctx.diags.error(b.span, "E0810", "this point is dominated by another of the front");
      diag.notes.push_back({a.span, "no worse in cost, bits and bodies"});
      diag.help = "a front lists only points that no other point beats in every measure; remove this one";
      ok = false;
    }
  }
  return ok;
}

void elaborate_design(Context& ctx, const ast::DesignDecl& d) {
  bool ok = true;
  for (const ast::Name& t : d.tasks) ok = task_exists(ctx, t) && ok;
  if (!ctx.model.catalogues.count(d.catalogue.text)) {
    unknown_name(ctx, d.catalogue, DeclKind::catalogue, "E0807");
    ok = false;
  }
  Design out;
  out.text = design_text(d);
  out.span = d.span;
  for (const ast::Name& t : d.tasks) out.tasks.push_back(t.text);
  out.catalogue = d.catalogue.text;
  out.max_bodies = single(ctx, d.max_bodies, "max-bodies");
  out.max_bits = single(ctx, d.max_bits, "max-bits");
  out.least_cost = d.least_cost.first;
  out.expect = static_cast<Design::Expect>(d.expect);
  for (const ast::FrontPointSyntax& p : d.front) out.front.push_back({p.cost.first, p.bits.first, p.bodies.first});
  ok = check_front(ctx, d) && ok;
  if (ok) ctx.model.designs.push_back(std::move(out));
}

}  // namespace

void elaborate_catalogues_and_designs(Context& ctx) {
  for_each_decl<ast::CatalogueDecl>(ctx, [&](const ast::CatalogueDecl& c) {
    if (owns_its_name(ctx, c)) elaborate_catalogue(ctx, c);
  });
  for_each_decl<ast::DesignDecl>(ctx, [&](const ast::DesignDecl& d) { elaborate_design(ctx, d); });
}

}  // namespace iinv::elab
