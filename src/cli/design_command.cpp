// `iinv design -f FILES A [B...] --from C`: the Pareto front of least teams from a catalogue that run a task
// (docs/design.md); without task names, every `design` declaration of the files, checked like claims.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "cli/common.hpp"
#include "cli/output_format.hpp"
#include "codec/certificate_json.hpp"
#include "design/design_check.hpp"
#include "design/design_output.hpp"
#include "design/team_check.hpp"
#include "report/output.hpp"

namespace iinv::cli {

namespace {

struct DesignOptions {
  std::vector<std::string> tasks;
  std::string catalogue;
  std::optional<std::uint64_t> max_bodies;
  std::optional<std::uint64_t> max_bits;
  std::string picture;
  std::string verify;
};

nlohmann::json sarif(const driver::CheckedProgram& p, const std::vector<design::DesignResult>& results,
                     const std::vector<const elab::Design*>& sources) {
  std::vector<const design::DesignResult*> pointers;
  for (const design::DesignResult& r : results) pointers.push_back(&r);
  nlohmann::json found = design::design_sarif_results(*p.sources, pointers, sources);
  return {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
          {"version", "2.1.0"},
          {"runs", nlohmann::json::array({{{"tool", {{"driver", {{"name", "iinv"}}}}}, {"results", found}}})}};
}

bool save_certificates(const CommonOptions& o, const elab::Model& model,
                       const std::vector<design::DesignResult>& results) {
  bool ok = true;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const design::DesignResult& r = results[i];
    if (r.input_error) continue;
    const std::filesystem::path dir(o.cert_dir);
    nlohmann::json trees = design::team_trees_json(model, r);
    if (r.query.max_bodies) trees["max_bodies_option"] = *r.query.max_bodies;
    std::string err = report::write_atomically(dir / fmt::format("design-{}.trees.json", i + 1), trees.dump(1));
    for (std::size_t j = 0; j < r.front.size() && err.empty(); ++j) {
      const design::FrontPoint& point = r.front[j];
      if (point.serving.certificate) {
        err = report::write_atomically(dir / fmt::format("design-{}-point-{}.cert.json", i + 1, j + 1),
                                       codec::to_json(*point.serving.certificate).dump(1));
      }
      for (std::size_t k = 0; k < point.ties.size() && err.empty(); ++k) {
        if (!point.ties[k].serving.certificate) continue;
        err = report::write_atomically(dir / fmt::format("design-{}-point-{}-tie-{}.cert.json", i + 1, j + 1, k + 1),
                                       codec::to_json(*point.ties[k].serving.certificate).dump(1));
      }
    }
    if (!err.empty()) {
      std::cerr << "iinv: " << err << "\n";
      ok = false;
    }
  }
  return ok;
}

// Re-checks a saved trees file against the specs: each tree by the team checker (and the kernel for its
// fixed teams), at its stated threshold.
int verify_trees(const CommonOptions& o, const elab::Model& model, const std::string& path) {
  std::ifstream in(path);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  auto fail = [&](const std::string& why) {
    std::cout << path << ": rejected: " << why << "\n";
    return 1;
  };
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != "iinv-design-certificate") {
    return fail("not an iinv design certificate");
  }
  auto cat = model.catalogues.find(j.value("catalogue", ""));
  if (cat == model.catalogues.end()) return fail("its catalogue is not declared in the specs");
  std::optional<std::uint64_t> max_bodies;
  if (j.contains("max_bodies_option") && j["max_bodies_option"].is_number_unsigned()) {
    max_bodies = j["max_bodies_option"].get<std::uint64_t>();
  }
  if (!j.contains("tasks") || !j["tasks"].is_array()) return fail("no tasks");
  std::size_t trees = 0;
  for (const nlohmann::json& t : j["tasks"]) {
    const auto side = model.side(t.value("task", ""));
    if (!side) return fail("task '" + t.value("task", "") + "' is not declared in the specs");
    auto made = design::make_team_problem(model, cat->second, *side, max_bodies);
    if (!made.problem) return fail(made.error);
    if (!t.contains("searches") || !t["searches"].is_array()) return fail("a task without searches");
    for (const nlohmann::json& s : t["searches"]) {
      if (!s.contains("max_bodies") || !s["max_bodies"].is_number_unsigned() || !s.contains("threshold") ||
          !s["threshold"].is_number_unsigned() || !s.contains("tree")) {
        return fail("a search needs max_bodies, threshold and tree");
      }
      auto tree = design::team_node_from_json(*made.problem, s["tree"]);
      if (auto* e = std::get_if<std::string>(&tree)) return fail(*e);
      const std::string err =
          design::check_team_tree(*made.problem, s["max_bodies"].get<std::uint64_t>(), std::get<design::TeamNode>(tree),
                                  s["threshold"].get<std::uint64_t>());
      if (!err.empty()) return fail(t.value("task", "") + ": " + err);
      ++trees;
    }
  }
  std::cout << path << ": accepted (" << trees << " team tree" << (trees == 1 ? "" : "s") << ")\n";
  (void)o;
  return 0;
}

int run_design(const DesignOptions& d, const CommonOptions& o) {
  driver::CheckedProgram p = load_merged(o);
  if (p.input_errors()) return 2;
  if (!d.verify.empty()) return verify_trees(o, p.model, d.verify);
  std::vector<design::DesignQuery> queries;
  std::vector<const elab::Design*> sources;
  if (!d.tasks.empty()) {
    if (d.catalogue.empty()) {
      std::cerr << "iinv: error: a design query needs --from CATALOGUE\n";
      return 2;
    }
    for (const std::string& t : d.tasks) {
      if (!side_or_error(p, t)) return 2;
    }
    std::string text;
    for (const std::string& t : d.tasks) text += (text.empty() ? "" : ", ") + t;
    text += " from " + d.catalogue;
    if (d.max_bodies) text += fmt::format(" max-bodies {}", *d.max_bodies);
    if (d.max_bits) text += fmt::format(" max-bits {}", *d.max_bits);
    queries.push_back({text, d.tasks, d.catalogue, d.max_bodies, d.max_bits});
    sources.push_back(nullptr);
  } else {
    for (const elab::Design& decl : p.model.designs) {
      queries.push_back(design::query_of(decl));
      sources.push_back(&decl);
    }
    if (queries.empty()) {
      std::cerr << "iinv: error: no task named and no `design` declaration in the specs\n";
      return 2;
    }
  }
  std::vector<design::DesignResult> results;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    results.push_back(design::run_design(p.model, queries[i], prover_options(o)));
    if (sources[i]) design::judge(results.back(), *sources[i]);
  }
  if (!o.cert_dir.empty() && !save_certificates(o, p.model, results)) return 2;
  if (!d.picture.empty()) {
    const std::string err = design::write_front_picture(results.front(), d.picture);
    if (!err.empty()) std::cerr << "iinv: picture not written: " << err << "\n";
  }
  std::string content;
  if (o.format == "json") {
    nlohmann::json all = nlohmann::json::array();
    for (const design::DesignResult& r : results) all.push_back(design::design_json(p.model, r));
    content = nlohmann::json{{"format", "iinv-design"}, {"version", 1}, {"designs", all}}.dump(2) + "\n";
  } else if (o.format == "sarif") {
    content = sarif(p, results, sources).dump(2) + "\n";
  } else {
    std::ostringstream text;
    const report::Style style = text_style(o);
    for (const design::DesignResult& r : results) design::print_design(text, p.model, r, style, o.verbose);
    content = text.str();
  }
  if (!(o.format == "text" ? emit_text(o, content) : emit(o, content))) return 2;
  return design::exit_code(results);
}

}  // namespace

Action register_design(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "design", "The least teams from a catalogue that run a task: iinv design -f lab.iinv TASK --from CATALOGUE");
  auto d = std::make_shared<DesignOptions>();
  cmd->add_option("tasks", d->tasks, "Task protocols (alternatives); none: check the specs' design declarations");
  cmd->add_option("--from", d->catalogue, "The catalogue of robot types and parts");
  cmd->add_option("--max-bodies", d->max_bodies, "Teams of at most this many bodies");
  cmd->add_option("--max-bits", d->max_bits, "Tasks whose added communication k* is at most this many bits");
  cmd->add_option("--picture", d->picture, "Draw the front (cost against bits, bodies as marks): FILE.svg or FILE.png");
  cmd->add_option("--verify", d->verify, "Re-check a saved design-N.trees.json against the specs");
  add_common(*cmd, o, true, {"text", "json", "sarif"});
  return with_formats("design", o, {"text", "json", "sarif"}, [d, &o] { return run_design(*d, o); });
}

}  // namespace iinv::cli
