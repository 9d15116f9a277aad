#include "prover/certificate_trim.hpp"

#include <functional>
#include <limits>

namespace iinv::prover {

namespace {

constexpr std::uint32_t dropped = std::numeric_limits<std::uint32_t>::max();

class Reach {
 public:
  Reach(const kernel::Certificate& cert, const calc::ResourceTable& resources, const calc::SkillTable& skills)
      : cert_(cert), resources_(resources), skills_(skills),
        skill_kept_(skills.size(), false), resource_kept_(resources.size(), false) {}

  void run() {
    for (const calc::Protocol& p : cert_.protocols) {
      for (const calc::Agent& a : p.agents) {
        walk(a.program);
        name_all(a.inventory);
      }
      name_all(p.offboard);
    }
    name_all(cert_.claim.additions);
    // Close under "serves" and "provides" until nothing changes.
    bool changed = true;
    while (changed) {
      changed = false;
      for (calc::ResourceId r = 0; r < resources_.size(); ++r) {
        if (!resource_kept_[r]) continue;
        for (calc::ResourceId s : resources_.servers_of(r)) changed |= keep_resource(s);
        for (calc::ResourceId p : resources_[r].provides) changed |= keep_resource(p);
        if (auto realized = resources_[r].realizes; realized && !skill_kept_[*realized]) {
          keep_skill(*realized);
          changed = true;
        }
      }
    }
  }

  const kernel::Certificate& cert_;
  const calc::ResourceTable& resources_;
  const calc::SkillTable& skills_;
  std::vector<bool> skill_kept_;
  std::vector<bool> resource_kept_;

 private:
  bool keep_resource(calc::ResourceId r) {
    if (resource_kept_[r]) return false;
    resource_kept_[r] = true;
    return true;
  }

  void name_all(const calc::ResourceCounts& counts) {
    for (const auto& [id, n] : counts) keep_resource(id);
  }

  void keep_skill(calc::SkillId id) {
    if (skill_kept_[id]) return;
    skill_kept_[id] = true;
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

};

std::vector<std::uint32_t> numbering(const std::vector<bool>& kept) {
  std::vector<std::uint32_t> out(kept.size(), dropped);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (kept[i]) out[i] = next++;
  }
  return out;
}

calc::ResourceCounts renumber(const calc::ResourceCounts& c, const std::vector<std::uint32_t>& map) {
  calc::ResourceCounts out;
  for (const auto& [id, n] : c) out[map[id]] = n;
  return out;
}

void renumber(calc::Program& p, const std::vector<std::uint32_t>& skill_map) {
  if (p.op == calc::Program::Op::skill) p.skill = skill_map[p.skill];
  for (auto& conj : p.condition.any_of_all) {
    for (calc::Predicate& pr : conj) pr.skill = skill_map[pr.skill];
  }
  for (calc::Program& c : p.children) renumber(c, skill_map);
}

}  // namespace

void trim_to_reach(kernel::Certificate& cert, const calc::ResourceTable& full_resources,
                   const calc::SkillTable& full_skills) {
  Reach reach(cert, full_resources, full_skills);
  reach.run();
  const auto rmap = numbering(reach.resource_kept_);
  const auto smap = numbering(reach.skill_kept_);

  calc::ResourceTable resources;
  for (calc::ResourceId r = 0; r < full_resources.size(); ++r) {
    if (rmap[r] == dropped) continue;
    calc::Resource res = full_resources[r];
    std::vector<calc::ResourceId> provides;
    for (calc::ResourceId p : res.provides) provides.push_back(rmap[p]);
    res.provides = std::move(provides);
    if (res.realizes) res.realizes = smap[*res.realizes];
    resources.add(std::move(res));
  }
  resources.close();
  calc::SkillTable skills;
  for (calc::SkillId s = 0; s < full_skills.size(); ++s) {
    if (smap[s] == dropped) continue;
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
      if (*t) (*t)->measure.extra = renumber((*t)->measure.extra, rmap);
    }
    for (kernel::TreeEvidence& t : d.no_smaller) t.measure.extra = renumber(t.measure.extra, rmap);
  }
  cert.resources = std::move(resources);
  cert.skills = std::move(skills);
}

}  // namespace iinv::prover
