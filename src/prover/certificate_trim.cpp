#include "prover/certificate_trim.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <boost/container/flat_set.hpp>

namespace iinv::prover {

namespace {

// Sparse on purpose: a claim reaches a few resources of a file that may declare thousands.
class Reach {
 public:
  Reach(const kernel::Certificate& cert, const calc::ResourceTable& resources, const calc::SkillTable& skills)
      : cert_(cert), resources_(resources), skills_(skills) {}

  void run() {
    for (const calc::Protocol& p : cert_.protocols) {
      for (const calc::Agent& a : p.agents) {
        walk(a.program);
        name_all(a.inventory);
      }
      name_all(p.offboard);
    }
    name_all(cert_.claim.additions);
    // Close under "serves", "provides" and "realizes" with a work list.
    while (!pending_.empty()) {
      const calc::ResourceId r = pending_.back();
      pending_.pop_back();
      for (calc::ResourceId s : resources_.servers_of(r)) keep_resource(s);
      for (calc::ResourceId p : resources_[r].provides) keep_resource(p);
      if (auto realized = resources_[r].realizes) keep_skill(*realized);
    }
  }

  // Sorted vectors, not trees: a claim keeps a dozen ids, and a node per id was a tenth of the trimming.
  boost::container::flat_set<calc::SkillId> skills_kept;
  boost::container::flat_set<calc::ResourceId> resources_kept;

 private:
  void keep_resource(calc::ResourceId r) {
    if (resources_kept.insert(r).second) pending_.push_back(r);
  }

  void name_all(const calc::ResourceCounts& counts) {
    for (const auto& [id, n] : counts) keep_resource(id);
  }

  void keep_skill(calc::SkillId id) {
    if (!skills_kept.insert(id).second) return;
    const calc::Skill& s = skills_[id];
    name_all(s.uses);
    if (s.composite) walk(s.body);
  }

  void walk(const calc::Program& p) {
    if (p.op == calc::Program::Op::skill) keep_skill(p.skill);
    for (const auto& conj : p.condition.any_of_all) {
      for (const calc::Predicate& pr : conj) keep_skill(pr.skill);
    }
    for (const calc::Program& c : p.children) walk(c);
  }

  const kernel::Certificate& cert_;
  const calc::ResourceTable& resources_;
  const calc::SkillTable& skills_;
  std::vector<calc::ResourceId> pending_;
};

// Old id -> new id, keeping the original order: the kept ids, sorted, each renumbered to its position.
// A sorted array searched by halves, not a tree: a serving certificate renumbers every count it holds,
// and the design query builds one per front point and listed tie.
class Numbering {
 public:
  explicit Numbering(const boost::container::flat_set<std::uint32_t>& kept) : kept_(kept.begin(), kept.end()) {}
  std::uint32_t at(std::uint32_t id) const {
    const auto it = std::lower_bound(kept_.begin(), kept_.end(), id);
    if (it == kept_.end() || *it != id) throw std::out_of_range("an id the reach did not keep");
    return static_cast<std::uint32_t>(it - kept_.begin());
  }

 private:
  std::vector<std::uint32_t> kept_;
};

// The numbering keeps the order, so the renumbered entries come out sorted: each goes at the end.
calc::ResourceCounts renumber(const calc::ResourceCounts& c, const Numbering& map) {
  calc::ResourceCounts out;
  out.reserve(c.size());
  for (const auto& [id, n] : c) out.emplace_hint(out.end(), map.at(id), n);
  return out;
}

void renumber(calc::Program& p, const Numbering& skill_map) {
  if (p.op == calc::Program::Op::skill) p.skill = skill_map.at(p.skill);
  for (auto& conj : p.condition.any_of_all) {
    for (calc::Predicate& pr : conj) pr.skill = skill_map.at(pr.skill);
  }
  for (calc::Program& c : p.children) renumber(c, skill_map);
}

void renumber(calc::BoundNode& n, const Numbering& resource_map) {
  n.prices = renumber(n.prices, resource_map);
  for (calc::BoundChild& c : n.children) renumber(c.node, resource_map);
}

void renumber(kernel::TreeEvidence& t, const Numbering& resource_map) {
  t.measure.extra = renumber(t.measure.extra, resource_map);
  t.left_out.prices = renumber(t.left_out.prices, resource_map);
  for (calc::ResourceCounts& g : t.left_out.shares) g = renumber(g, resource_map);
  renumber(t.tree, resource_map);
}

}  // namespace

void trim_to_reach(kernel::Certificate& cert, const calc::ResourceTable& full_resources,
                   const calc::SkillTable& full_skills) {
  Reach reach(cert, full_resources, full_skills);
  reach.run();
  const Numbering rmap(reach.resources_kept);
  const Numbering smap(reach.skills_kept);

  calc::ResourceTable resources;
  for (calc::ResourceId r : reach.resources_kept) {
    calc::Resource res = full_resources[r];
    std::vector<calc::ResourceId> provides;
    for (calc::ResourceId p : res.provides) provides.push_back(rmap.at(p));
    res.provides = std::move(provides);
    if (res.realizes) res.realizes = smap.at(*res.realizes);
    resources.add(std::move(res));
  }
  resources.close();
  calc::SkillTable skills;
  for (calc::SkillId s : reach.skills_kept) {
    calc::Skill skill = full_skills[s];
    skill.uses = renumber(skill.uses, rmap);
    renumber(skill.body, smap);
    skills.add(std::move(skill));
  }
  for (calc::Protocol& p : cert.protocols) {
    for (calc::Agent& a : p.agents) {
      a.inventory = renumber(a.inventory, rmap);
      renumber(a.program, smap);
    }
    p.offboard = renumber(p.offboard, rmap);
  }
  cert.claim.additions = renumber(cert.claim.additions, rmap);
  for (kernel::DirectionEvidence& d : cert.directions) {
    d.extra = renumber(d.extra, rmap);
    for (kernel::StatedGroup& g : d.groups) {
      g.demand = renumber(g.demand, rmap);
      for (calc::Cover& c : g.covers) c = renumber(c, rmap);
    }
    for (std::optional<kernel::TreeEvidence>* t : {&d.infeasible, &d.no_cheaper}) {
      if (*t) renumber(**t, rmap);
    }
    for (kernel::TreeEvidence& t : d.no_smaller) renumber(t, rmap);
  }
  cert.resources = std::move(resources);
  cert.skills = std::move(skills);
}

}  // namespace iinv::prover
