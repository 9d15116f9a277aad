// `iinv signature NAME`, `iinv table P...`, `iinv lattice P...`: what protocols use, side by side and ordered.
#include <iostream>

#include "cli/common.hpp"
#include "cli/output_format.hpp"
#include "report/lattice.hpp"
#include "report/output.hpp"
#include "report/table.hpp"

namespace iinv::cli {

namespace {

std::optional<std::vector<calc::Protocol>> sides(const driver::CheckedProgram& p,
                                                 const std::vector<std::string>& names) {
  std::vector<calc::Protocol> out;
  for (const std::string& n : names) {
    auto s = side_or_error(p, n);
    if (!s) return std::nullopt;
    out.push_back(std::move(*s));
  }
  return out;
}

int run_signature(const std::string& name, const CommonOptions& o) {
  driver::CheckedProgram p = load_merged(o);
  if (p.input_errors()) return 2;
  auto side = side_or_error(p, name);
  if (!side) return 2;
  const calc::Signature sig = calc::signature(p.model.resources, p.model.skills, *side);
  const std::string content = o.format == "json"
                                  ? report::signature_json(p.model.resources, p.model.skills, sig).dump(2) + "\n"
                                  : report::signature_text(p.model.resources, p.model.skills, sig);
  return emit(o, content) ? 0 : 2;
}

int run_table(const std::vector<std::string>& names, const CommonOptions& o) {
  driver::CheckedProgram p = load_merged(o);
  if (p.input_errors()) return 2;
  auto protocols = sides(p, names);
  if (!protocols) return 2;
  std::vector<report::ProtocolSummary> columns;
  for (const calc::Protocol& pr : *protocols) {
    columns.push_back(
        report::summarize(p.model.resources, p.model.skills, calc::signature(p.model.resources, p.model.skills, pr)));
  }
  const std::string content =
      o.format == "json" ? report::table_json(columns).dump(2) + "\n" : report::table_text(columns);
  return emit(o, content) ? 0 : 2;
}

struct LatticeOptions {
  std::vector<std::string> names;
  bool additions = false;
  std::string svg;
};

int run_lattice(const LatticeOptions& lo, const CommonOptions& o) {
  driver::CheckedProgram p = load_merged(o);
  if (p.input_errors()) return 2;
  auto protocols = sides(p, lo.names);
  if (!protocols) return 2;
  const report::Lattice l =
      report::build_lattice(p.model.resources, p.model.skills, *protocols, lo.additions, prover_options(o));
  const std::string dot = report::lattice_dot(l);
  if (!lo.svg.empty()) {
    std::string svg;
    std::string err = report::render_graph(dot, "svg", svg);
    if (err.empty()) err = report::write_atomically(lo.svg, svg);
    if (!err.empty()) {
      std::cerr << "iinv: " << err << "\n";
      return 2;
    }
  }
  std::string content = dot;
  if (o.format != "dot") {
    if (o.format == "png" && o.output.empty()) {
      std::cerr << "iinv lattice: PNG is binary; write it to a file with -o FILE.png\n";
      return 2;
    }
    const std::string err = report::render_graph(dot, o.format, content);
    if (!err.empty()) {
      std::cerr << "iinv: " << err << "\n";
      return 2;
    }
  }
  if (!emit(o, content)) return 2;
  return l.unknown ? 3 : 0;
}

}  // namespace

Action register_signature(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand("signature", "The resources a protocol's or skill's demand actually uses");
  auto name = std::make_shared<std::string>();
  cmd->add_option("name", *name, "A protocol or skill")->required();
  add_common(*cmd, o, true, {"text", "json"});
  return with_formats("signature", o, {"text", "json"}, [name, &o] { return run_signature(*name, o); });
}

Action register_table(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand("table", "Protocols side by side: agents, effectors, sensors, state, channels");
  auto names = std::make_shared<std::vector<std::string>>();
  cmd->add_option("protocols", *names, "Protocols or skills")->required();
  add_common(*cmd, o, true, {"text", "json"});
  return with_formats("table", o, {"text", "json"}, [names, &o] { return run_table(*names, o); });
}

Action register_lattice(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand("lattice", "The reduction preorder as a Hasse diagram (DOT, SVG or PNG)");
  auto lo = std::make_shared<LatticeOptions>();
  cmd->add_option("protocols", lo->names, "Protocols or skills")->required();
  cmd->add_flag("--additions", lo->additions, "Also draw dashed edges, labelled with R*, between the other pairs");
  cmd->add_option("--svg", lo->svg, "Also write the rendered SVG here");
  add_common(*cmd, o, true, {"dot", "svg", "png"});
  return with_formats("lattice", o, {"dot", "svg", "png"}, [lo, &o] { return run_lattice(*lo, o); });
}

}  // namespace iinv::cli
