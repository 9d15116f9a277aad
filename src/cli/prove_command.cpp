// `iinv prove 'CLAIM'` decides one claim against the specs; `iinv reduce A B` prints R*, k* both ways.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "cli/common.hpp"
#include "cli/output_format.hpp"
#include "codec/certificate_json.hpp"
#include "report/json_report.hpp"
#include "report/output.hpp"
#include "report/proof_text.hpp"

namespace iinv::cli {

namespace {

int run_prove(const std::string& claim_text, const CommonOptions& o) {
  // The claim is parsed by the spec grammar itself, as the last line of a program importing the specs.
  driver::CheckedProgram p = load_merged(o, "claim " + claim_text + ";\n");
  if (p.input_errors()) return 2;
  // Only the claim given here: the imported specs' own claims are not this command's business.
  auto& claims = p.model.claims;
  claims.erase(std::remove_if(claims.begin(), claims.end(), [](const elab::Claim& c) { return c.span.file != 0; }),
               claims.end());
  driver::decide_all(p, prover_options(o));
  if (p.claims.empty()) {
    std::cerr << "iinv: error: no claim to prove in '" << claim_text << "'\n";
    return 2;
  }
  std::vector<driver::CheckedProgram> programs;
  programs.push_back(std::move(p));
  const driver::CheckedProgram& checked = programs.front();
  if (!o.cert_dir.empty() && checked.claims.front().result.certificate) {
    const std::string err =
        report::write_atomically(std::filesystem::path(o.cert_dir) / "claim.cert.json",
                                 codec::to_json_with_digests(*checked.claims.front().result.certificate).dump(1));
    if (!err.empty()) std::cerr << "iinv: " << err << "\n";
  }
  std::string content = report::render_machine_report(o.format, programs);
  if (o.format == "text") {
    std::ostringstream text;
    report::print_claim(text, checked, checked.claims.front(), text_style(o), true);
    content = text.str();
  }
  if (!(o.format == "text" ? emit_text(o, content) : emit(o, content))) return 2;
  return driver::exit_code(programs);
}

int run_reduce(const std::string& a, const std::string& b, const CommonOptions& o) {
  driver::CheckedProgram p = load_merged(o);
  if (p.input_errors()) return 2;
  auto pa = side_or_error(p, a);
  auto pb = side_or_error(p, b);
  if (!pa || !pb) return 2;
  const prover::ProverOptions popts = prover_options(o);
  const calc::ResourceTable& r = p.model.resources;
  auto least = [&](const calc::Protocol& from, const calc::Protocol& to) {
    if (popts.observer) popts.observer->begin(from.name + " <= " + to.name);
    prover::DirectionResult d = prover::least_reduction(r, p.model.skills, from, to, popts);
    if (popts.observer) popts.observer->end();
    return d;
  };
  const auto ab = least(*pa, *pb);
  const auto ba = least(*pb, *pa);
  std::string content;
  if (o.format == "json") {
    nlohmann::json j = {{"format", "iinv-reduce"},
                        {"version", report::report_version},
                        {"directions", {report::direction_json(r, ab), report::direction_json(r, ba)}}};
    content = j.dump(2) + "\n";
  } else {
    std::ostringstream text;
    const report::Style style = text_style(o);
    for (const auto* d : {&ab, &ba}) {
      text << style.bold(d->from->name + " <= " + d->to->name) << ": R* = " << report::format_least(r, d->least)
           << ", k* = " << d->channels.unmatched_bits << " bits\n";
      if (o.verbose) report::print_direction(text, r, p.model.skills, *d, std::nullopt, false, style, 2);
    }
    content = text.str();
  }
  if (!(o.format == "text" ? emit_text(o, content) : emit(o, content))) return 2;
  return ab.unknown || ba.unknown ? 3 : 0;
}

}  // namespace

Action register_prove(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand("prove", "Decide one claim, e.g. iinv prove 'push-track =0 Pusher'");
  auto text = std::make_shared<std::string>();
  cmd->add_option("claim", *text, "The claim, in the spec syntax (without `claim` and `;`)")->required();
  add_common(*cmd, o, true, {"text", "json", "sarif"});
  return with_formats("prove", o, {"text", "json", "sarif"}, [text, &o] { return run_prove(*text, o); });
}

Action register_reduce(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand("reduce", "Least additions R* and least added communication k*, both ways");
  auto names = std::make_shared<std::vector<std::string>>();
  cmd->add_option("sides", *names, "Two protocols or skills")->required()->expected(2);
  add_common(*cmd, o, true, {"text", "json"});
  return with_formats("reduce", o, {"text", "json"}, [names, &o] { return run_reduce(names->at(0), names->at(1), o); });
}

}  // namespace iinv::cli
