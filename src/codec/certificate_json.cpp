#include "codec/certificate_json.hpp"

#include "codec/certificate_digest.hpp"

#include <functional>
#include <stdexcept>

#include <fmt/format.h>

namespace iinv::codec {

using kernel::Certificate;
using kernel::DirectionEvidence;
using kernel::SourceDigest;
using kernel::StatedGroup;
using kernel::TreeEvidence;
using nlohmann::json;

namespace {

// Untrusted input: every read is checked, and failures carry the JSON path.
struct ReadError {
  std::string message;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw ReadError{where + ": " + what}; }

const json& field(const json& j, const char* key, const std::string& where) {
  if (!j.is_object()) fail(where, "expected an object");
  auto it = j.find(key);
  if (it == j.end()) fail(where, std::string("missing \"") + key + "\"");
  return *it;
}

// Counts, costs and bits above this are refused: the kernel's arithmetic on them must not overflow.
constexpr std::uint64_t largest_number = std::uint64_t{1} << 40;

std::uint64_t read_uint(const json& j, const std::string& where) {
  if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0)) {
    fail(where, "expected a non-negative integer");
  }
  const auto value = j.get<std::uint64_t>();
  if (value > largest_number) fail(where, "number too large (at most 2^40)");
  return value;
}

std::string read_string(const json& j, const std::string& where) {
  if (!j.is_string()) fail(where, "expected a string");
  return j.get<std::string>();
}

bool read_bool(const json& j, const std::string& where) {
  if (!j.is_boolean()) fail(where, "expected true or false");
  return j.get<bool>();
}

const json& read_array(const json& j, const std::string& where) {
  if (!j.is_array()) fail(where, "expected an array");
  return j;
}

const char* op_name(calc::Program::Op op) {
  switch (op) {
    case calc::Program::Op::skill: return "skill";
    case calc::Program::Op::skip: return "skip";
    case calc::Program::Op::sequence: return "sequence";
    case calc::Program::Op::parallel: return "parallel";
    case calc::Program::Op::until: return "until";
    case calc::Program::Op::repeat: return "repeat";
    case calc::Program::Op::if_then_else: return "if";
  }
  return "skip";
}

json condition_to_json(const calc::SkillTable& skills, const calc::Condition& c) {
  json any = json::array();
  for (const auto& conj : c.any_of_all) {
    json all = json::array();
    for (const calc::Predicate& p : conj) all.push_back(json{{"not", p.negated}, {"skill", skills[p.skill].name}});
    any.push_back(std::move(all));
  }
  return any;
}

json tree_to_json(const calc::ResourceTable& r, const calc::BoundNode& n) {
  if (n.leaf) {
    json leaf{{"bound", n.bound}};
    if (!n.prices.empty()) leaf["prices"] = counts_to_json(r, n.prices);
    return leaf;
  }
  json children = json::array();
  for (const auto& c : n.children) {
    children.push_back(json{{"lo", c.range.lo}, {"hi", c.range.hi}, {"node", tree_to_json(r, c.node)}});
  }
  return {{"group", n.group}, {"cover", n.cover}, {"children", std::move(children)}};
}

json tree_evidence_to_json(const calc::ResourceTable& r, const TreeEvidence& t) {
  json out = {{"measure",
               {{"extra", counts_to_json(r, t.measure.extra)}, {"weights", t.measure.unit_weights ? "unit" : "cost"}}},
              {"threshold", t.threshold},
              {"tree", tree_to_json(r, t.tree)}};
  if (!t.left_out.empty()) {
    json shares = json::array();
    for (const calc::ResourceCounts& g : t.left_out.shares) shares.push_back(counts_to_json(r, g));
    out["left_out"] = {{"prices", counts_to_json(r, t.left_out.prices)}, {"shares", std::move(shares)}};
  }
  return out;
}

json assignment_to_json(const calc::Assignment& x) { return x; }

class Reader {
 public:
  Certificate read(const json& j) {
    if (read_string(field(j, "format", "$"), "$.format") != "iinv-certificate")
      fail("$.format", "not an iinv certificate");
    const std::uint64_t version = read_uint(field(j, "version", "$"), "$.version");
    // Version 1 leaves have no prices; they are checked by counting alone.
    if (version < 1 || version > static_cast<std::uint64_t>(kernel::certificate_version)) {
      fail("$.version", fmt::format("unsupported version (this kernel reads 1 to {})", kernel::certificate_version));
    }
    read_resources(read_array(field(j, "resources", "$"), "$.resources"));
    read_skills(read_array(field(j, "skills", "$"), "$.skills"));
    for (const json& p : read_array(field(j, "protocols", "$"), "$.protocols"))
      cert_.protocols.push_back(read_protocol(p));
    read_claim(field(j, "claim", "$"));
    cert_.verdict = read_string(field(j, "verdict", "$"), "$.verdict");
    std::size_t i = 0;
    for (const json& d : read_array(field(j, "directions", "$"), "$.directions")) {
      cert_.directions.push_back(read_direction(d, "$.directions[" + std::to_string(i++) + "]"));
    }
    if (j.contains("digests")) read_digests(j.at("digests"));
    return std::move(cert_);
  }

 private:
  void read_digests(const json& d) {
    if (!d.is_object()) fail("$.digests", "expected an object");
    cert_.stated_problem_digest = read_string(field(d, "problem", "$.digests"), "$.digests.problem");
    std::size_t i = 0;
    for (const json& s : read_array(field(d, "sources", "$.digests"), "$.digests.sources")) {
      const std::string where = "$.digests.sources[" + std::to_string(i++) + "]";
      cert_.sources.push_back({read_string(field(s, "path", where), where + ".path"),
                               read_string(field(s, "digest", where), where + ".digest")});
    }
  }

  calc::ResourceId resource(const std::string& name, const std::string& where) {
    auto id = cert_.resources.find(name);
    if (!id) fail(where, "unknown resource \"" + name + "\"");
    return *id;
  }

  calc::SkillId skill(const std::string& name, const std::string& where) {
    auto id = cert_.skills.find(name);
    if (!id) fail(where, "unknown skill \"" + name + "\"");
    return *id;
  }

  calc::ResourceCounts counts(const json& j, const std::string& where) {
    if (!j.is_object()) fail(where, "expected an object of resource counts");
    calc::ResourceCounts out;
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::uint64_t n = read_uint(it.value(), where + "." + it.key());
      if (n > 0) out[resource(it.key(), where)] = n;
    }
    return out;
  }

  void read_resources(const json& list) {
    std::vector<std::vector<std::string>> provides;
    std::vector<std::string> realizes;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string w = "$.resources[" + std::to_string(i) + "]";
      calc::Resource r;
      r.name = read_string(field(list[i], "name", w), w + ".name");
      if (cert_.resources.find(r.name)) fail(w, "resource declared twice");
      auto kind = calc::kind_from_name(read_string(field(list[i], "kind", w), w + ".kind"));
      if (!kind) fail(w + ".kind", "unknown kind");
      r.kind = *kind;
      r.exclusive = read_bool(field(list[i], "exclusive", w), w + ".exclusive");
      r.cost = read_uint(field(list[i], "cost", w), w + ".cost");
      r.bits = read_uint(field(list[i], "bits", w), w + ".bits");
      std::vector<std::string> names;
      for (const json& p : read_array(field(list[i], "provides", w), w + ".provides"))
        names.push_back(read_string(p, w));
      provides.push_back(std::move(names));
      const json& re = field(list[i], "realizes", w);
      realizes.push_back(re.is_null() ? "" : read_string(re, w + ".realizes"));
      cert_.resources.add(std::move(r));
    }
    // The table is built before names are resolved, so `provides` may point forward.
    calc::ResourceTable table;
    for (std::size_t i = 0; i < list.size(); ++i) {
      calc::Resource r = cert_.resources[static_cast<calc::ResourceId>(i)];
      for (const std::string& p : provides[i]) r.provides.push_back(resource(p, "$.resources.provides"));
      table.add(std::move(r));
    }
    cert_.resources = std::move(table);
    pending_realizes_ = std::move(realizes);
  }

  void read_skills(const json& list) {
    std::vector<const json*> bodies;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string w = "$.skills[" + std::to_string(i) + "]";
      calc::Skill s;
      s.name = read_string(field(list[i], "name", w), w + ".name");
      if (cert_.skills.find(s.name)) fail(w, "skill declared twice");
      if (list[i].contains("parameter")) s.parameter = read_string(list[i]["parameter"], w + ".parameter");
      s.composite = list[i].contains("body");
      if (!s.composite) s.uses = counts(field(list[i], "uses", w), w + ".uses");
      bodies.push_back(s.composite ? &list[i]["body"] : nullptr);
      cert_.skills.add(std::move(s));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (bodies[i]) cert_.skills.at(static_cast<calc::SkillId>(i)).body = program(*bodies[i], "$.skills.body", 0);
    }
    // Resolve `realizes` now that skills exist: rebuild the table once more with the skill ids.
    calc::ResourceTable table;
    for (std::size_t i = 0; i < cert_.resources.size(); ++i) {
      calc::Resource r = cert_.resources[static_cast<calc::ResourceId>(i)];
      if (!pending_realizes_[i].empty()) r.realizes = skill(pending_realizes_[i], "$.resources.realizes");
      table.add(std::move(r));
    }
    table.close();
    cert_.resources = std::move(table);
  }

  calc::Condition condition(const json& j, const std::string& where) {
    calc::Condition c;
    for (const json& conj : read_array(j, where)) {
      std::vector<calc::Predicate> all;
      for (const json& p : read_array(conj, where)) {
        all.push_back(
            {read_bool(field(p, "not", where), where), skill(read_string(field(p, "skill", where), where), where)});
      }
      if (all.empty()) fail(where, "empty conjunction");
      c.any_of_all.push_back(std::move(all));
    }
    if (c.any_of_all.empty()) fail(where, "empty condition");
    return c;
  }

  calc::Program program(const json& j, const std::string& where, int depth) {
    if (depth > 256) fail(where, "program nested too deeply");
    calc::Program p;
    const std::string op = read_string(field(j, "op", where), where + ".op");
    using Op = calc::Program::Op;
    std::size_t min_children = 0, max_children = 0;
    if (op == "skill") {
      p.op = Op::skill;
      p.skill = skill(read_string(field(j, "skill", where), where), where);
      if (j.contains("label")) p.label = read_string(j["label"], where + ".label");
    } else if (op == "skip") {
      p.op = Op::skip;
    } else if (op == "sequence" || op == "parallel") {
      p.op = op == "sequence" ? Op::sequence : Op::parallel;
      min_children = 1;
      max_children = SIZE_MAX;
    } else if (op == "until" || op == "repeat") {
      p.op = op == "until" ? Op::until : Op::repeat;
      min_children = max_children = 1;
    } else if (op == "if") {
      p.op = Op::if_then_else;
      min_children = 1;
      max_children = 2;
    } else {
      fail(where + ".op", "unknown operator \"" + op + "\"");
    }
    if (max_children > 0) {
      const json& children = read_array(field(j, "children", where), where + ".children");
      if (children.size() < min_children || children.size() > max_children) fail(where, "wrong number of children");
      for (const json& c : children) p.children.push_back(program(c, where + ".children", depth + 1));
    }
    if (p.op == Op::until || p.op == Op::if_then_else)
      p.condition = condition(field(j, "condition", where), where + ".condition");
    return p;
  }

  calc::Protocol read_protocol(const json& j) {
    const std::string w = "$.protocols";
    calc::Protocol p;
    p.name = read_string(field(j, "name", w), w + ".name");
    p.is_skill = read_bool(field(j, "is_skill", w), w + ".is_skill");
    for (const json& a : read_array(field(j, "agents", w), w + ".agents")) {
      calc::Agent agent;
      agent.name = read_string(field(a, "name", w), w + ".agents.name");
      agent.count = read_uint(field(a, "count", w), w + ".agents.count");
      if (agent.count == 0) fail(w + ".agents.count", "an agent count must be at least 1");
      agent.is_array = read_bool(field(a, "is_array", w), w + ".agents.is_array");
      agent.robot = read_string(field(a, "robot", w), w + ".agents.robot");
      agent.inventory = counts(field(a, "inventory", w), w + ".agents.inventory");
      agent.program = program(field(a, "program", w), w + ".agents.program", 0);
      p.agents.push_back(std::move(agent));
    }
    p.offboard = counts(field(j, "offboard", w), w + ".offboard");
    for (const json& c : read_array(field(j, "channels", w), w + ".channels")) {
      calc::Channel ch;
      const std::string kind = read_string(field(c, "kind", w), w + ".channels.kind");
      if (kind != "link" && kind != "broadcast") fail(w + ".channels.kind", "link or broadcast");
      ch.kind = kind == "link" ? calc::Channel::Kind::link : calc::Channel::Kind::broadcast;
      ch.bits = read_uint(field(c, "bits", w), w + ".channels.bits");
      ch.multiplicity = read_uint(field(c, "multiplicity", w), w + ".channels.multiplicity");
      if (c.contains("label")) ch.label = read_string(c["label"], w + ".channels.label");
      p.channels.push_back(std::move(ch));
    }
    return p;
  }

  void read_claim(const json& j) {
    const std::string w = "$.claim";
    calc::ClaimStatement& c = cert_.claim;
    c.text = read_string(field(j, "text", w), w + ".text");
    c.negated = read_bool(field(j, "negated", w), w + ".negated");
    const std::string rel = read_string(field(j, "relation", w), w + ".relation");
    if (rel == "<=") c.relation = calc::Relation::reduces;
    else if (rel == "=") c.relation = calc::Relation::equivalent;
    else if (rel == ">=") c.relation = calc::Relation::reduced_by;
    else fail(w + ".relation", "one of <=, =, >=");
    const json& bits = field(j, "bits", w);
    if (!bits.is_null()) c.bits = read_uint(bits, w + ".bits");
    c.lhs = read_string(field(j, "lhs", w), w + ".lhs");
    c.rhs = read_string(field(j, "rhs", w), w + ".rhs");
    c.additions = counts(field(j, "additions", w), w + ".additions");
    c.minimal = read_bool(field(j, "minimal", w), w + ".minimal");
  }

  calc::BoundNode tree(const json& j, const std::string& where, int depth) {
    if (depth > 4096) fail(where, "tree nested too deeply");
    calc::BoundNode n;
    if (j.is_object() && j.contains("bound")) {
      n.bound = read_uint(j["bound"], where + ".bound");
      if (j.contains("prices")) n.prices = counts(j["prices"], where + ".prices");
      return n;
    }
    n.leaf = false;
    n.group = read_uint(field(j, "group", where), where + ".group");
    n.cover = read_uint(field(j, "cover", where), where + ".cover");
    for (const json& c : read_array(field(j, "children", where), where + ".children")) {
      calc::BoundChild child;
      child.range.lo = read_uint(field(c, "lo", where), where + ".lo");
      child.range.hi = read_uint(field(c, "hi", where), where + ".hi");
      child.node = tree(field(c, "node", where), where + ".node", depth + 1);
      n.children.push_back(std::move(child));
    }
    return n;
  }

  TreeEvidence tree_evidence(const json& j, const std::string& where) {
    TreeEvidence t;
    const json& m = field(j, "measure", where);
    t.measure.extra = counts(field(m, "extra", where), where + ".measure.extra");
    const std::string weights = read_string(field(m, "weights", where), where + ".measure.weights");
    if (weights != "unit" && weights != "cost") fail(where + ".measure.weights", "unit or cost");
    t.measure.unit_weights = weights == "unit";
    t.threshold = read_uint(field(j, "threshold", where), where + ".threshold");
    t.tree = tree(field(j, "tree", where), where + ".tree", 0);
    if (j.contains("left_out")) {
      const json& l = j["left_out"];
      const std::string w = where + ".left_out";
      t.left_out.prices = counts(field(l, "prices", w), w + ".prices");
      for (const json& g : read_array(field(l, "shares", w), w + ".shares"))
        t.left_out.shares.push_back(counts(g, w + ".shares"));
    }
    return t;
  }

  calc::Assignment assignment(const json& j, const std::string& where) {
    calc::Assignment x;
    for (const json& g : read_array(j, where)) {
      std::vector<std::uint64_t> counts_of_group;
      for (const json& v : read_array(g, where)) counts_of_group.push_back(read_uint(v, where));
      x.push_back(std::move(counts_of_group));
    }
    return x;
  }

  DirectionEvidence read_direction(const json& j, const std::string& w) {
    DirectionEvidence d;
    d.from = read_string(field(j, "from", w), w + ".from");
    d.to = read_string(field(j, "to", w), w + ".to");
    d.extra = counts(field(j, "extra", w), w + ".extra");
    for (const json& g : read_array(field(j, "groups", w), w + ".groups")) {
      StatedGroup sg;
      sg.count = read_uint(field(g, "count", w), w + ".groups.count");
      sg.demand = counts(field(g, "demand", w), w + ".groups.demand");
      for (const json& c : read_array(field(g, "covers", w), w + ".groups.covers"))
        sg.covers.push_back(counts(c, w + ".groups.covers"));
      d.groups.push_back(std::move(sg));
    }
    if (j.contains("installation")) d.installation = assignment(j["installation"], w + ".installation");
    if (j.contains("infeasible")) d.infeasible = tree_evidence(j["infeasible"], w + ".infeasible");
    const json& ch = field(j, "channels", w);
    for (const json& m : read_array(field(ch, "matching", w), w + ".channels.matching")) {
      d.channel_matching.push_back(
          {read_uint(field(m, "a", w), w), read_uint(field(m, "b", w), w), read_uint(field(m, "count", w), w)});
    }
    d.unmatched_bits = read_uint(field(ch, "unmatched_bits", w), w + ".channels.unmatched_bits");
    if (j.contains("no_cheaper")) d.no_cheaper = tree_evidence(j["no_cheaper"], w + ".no_cheaper");
    if (j.contains("no_smaller")) {
      for (const json& t : read_array(j["no_smaller"], w + ".no_smaller"))
        d.no_smaller.push_back(tree_evidence(t, w + ".no_smaller"));
    }
    if (j.contains("better")) d.better = assignment(j["better"], w + ".better");
    return d;
  }

  Certificate cert_;
  std::vector<std::string> pending_realizes_;
};

}  // namespace

json counts_to_json(const calc::ResourceTable& resources, const calc::ResourceCounts& counts) {
  json out = json::object();
  for (const auto& [id, n] : counts) out[resources[id].name] = n;
  return out;
}

json program_to_json(const calc::SkillTable& skills, const calc::Program& p) {
  json out = {{"op", op_name(p.op)}};
  if (p.op == calc::Program::Op::skill) {
    out["skill"] = skills[p.skill].name;
    if (!p.label.empty()) out["label"] = p.label;
  }
  if (!p.children.empty()) {
    json children = json::array();
    for (const calc::Program& c : p.children) children.push_back(program_to_json(skills, c));
    out["children"] = std::move(children);
  }
  if (p.op == calc::Program::Op::until || p.op == calc::Program::Op::if_then_else) {
    out["condition"] = condition_to_json(skills, p.condition);
  }
  return out;
}

json to_json(const Certificate& cert) {
  const calc::ResourceTable& r = cert.resources;
  json resources = json::array();
  for (const calc::Resource& res : r.all()) {
    json provides = json::array();
    for (calc::ResourceId p : res.provides) provides.push_back(r[p].name);
    resources.push_back(json{{"name", res.name},
                             {"kind", calc::kind_name(res.kind)},
                             {"exclusive", res.exclusive},
                             {"cost", res.cost},
                             {"bits", res.bits},
                             {"provides", std::move(provides)},
                             {"realizes", res.realizes ? json(cert.skills[*res.realizes].name) : json(nullptr)}});
  }
  json skills = json::array();
  for (const calc::Skill& s : cert.skills.all()) {
    json entry = {{"name", s.name}};
    if (!s.parameter.empty()) entry["parameter"] = s.parameter;
    if (s.composite) entry["body"] = program_to_json(cert.skills, s.body);
    else entry["uses"] = counts_to_json(r, s.uses);
    skills.push_back(std::move(entry));
  }
  json protocols = json::array();
  for (const calc::Protocol& p : cert.protocols) {
    json agents = json::array();
    for (const calc::Agent& a : p.agents) {
      agents.push_back(json{{"name", a.name},
                            {"count", a.count},
                            {"is_array", a.is_array},
                            {"robot", a.robot},
                            {"inventory", counts_to_json(r, a.inventory)},
                            {"program", program_to_json(cert.skills, a.program)}});
    }
    json channels = json::array();
    for (const calc::Channel& c : p.channels) {
      channels.push_back(json{{"kind", c.kind == calc::Channel::Kind::link ? "link" : "broadcast"},
                              {"bits", c.bits},
                              {"multiplicity", c.multiplicity},
                              {"label", c.label}});
    }
    protocols.push_back(json{{"name", p.name},
                             {"is_skill", p.is_skill},
                             {"agents", std::move(agents)},
                             {"offboard", counts_to_json(r, p.offboard)},
                             {"channels", std::move(channels)}});
  }
  const calc::ClaimStatement& c = cert.claim;
  json claim = {{"text", c.text},
                {"negated", c.negated},
                {"relation", calc::relation_symbol(c.relation)},
                {"bits", c.bits ? json(*c.bits) : json(nullptr)},
                {"lhs", c.lhs},
                {"rhs", c.rhs},
                {"additions", counts_to_json(r, c.additions)},
                {"minimal", c.minimal}};
  json directions = json::array();
  for (const DirectionEvidence& d : cert.directions) {
    json groups = json::array();
    for (const StatedGroup& g : d.groups) {
      json covers = json::array();
      for (const calc::Cover& cv : g.covers) covers.push_back(counts_to_json(r, cv));
      groups.push_back(
          json{{"count", g.count}, {"demand", counts_to_json(r, g.demand)}, {"covers", std::move(covers)}});
    }
    json matching = json::array();
    for (const calc::ChannelAssignment& m : d.channel_matching)
      matching.push_back(json{{"a", m.a}, {"b", m.b}, {"count", m.count}});
    json out = {{"from", d.from},
                {"to", d.to},
                {"extra", counts_to_json(r, d.extra)},
                {"groups", std::move(groups)},
                {"channels", {{"matching", std::move(matching)}, {"unmatched_bits", d.unmatched_bits}}}};
    if (d.installation) out["installation"] = assignment_to_json(*d.installation);
    if (d.infeasible) out["infeasible"] = tree_evidence_to_json(r, *d.infeasible);
    if (d.no_cheaper) out["no_cheaper"] = tree_evidence_to_json(r, *d.no_cheaper);
    if (!d.no_smaller.empty()) {
      json list = json::array();
      for (const TreeEvidence& t : d.no_smaller) list.push_back(tree_evidence_to_json(r, t));
      out["no_smaller"] = std::move(list);
    }
    if (d.better) out["better"] = assignment_to_json(*d.better);
    directions.push_back(std::move(out));
  }
  json out = {{"format", "iinv-certificate"}, {"version", kernel::certificate_version},
              {"claim", std::move(claim)},    {"resources", std::move(resources)},
              {"skills", std::move(skills)},  {"protocols", std::move(protocols)},
              {"verdict", cert.verdict},      {"directions", std::move(directions)}};
  return out;
}

json to_json_with_digests(const Certificate& cert) {
  json out = to_json(cert);
  json sources = json::array();
  for (const SourceDigest& s : cert.sources) sources.push_back({{"path", s.path}, {"digest", s.digest}});
  const std::string problem = problem_digest(out);
  out["digests"] = {{"problem", problem}, {"sources", std::move(sources)}};
  return out;
}

std::variant<Certificate, std::string> certificate_from_json(const json& j) {
  try {
    return Reader().read(j);
  } catch (const ReadError& e) {
    return e.message;
  } catch (const json::exception& e) {
    return std::string("malformed JSON value: ") + e.what();
  }
}

}  // namespace iinv::codec
