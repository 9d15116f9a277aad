// `iinv check [FILES|DIRS...]`: every claim, with its verdict and (for failures or -v) its proof.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "cli/check_output.hpp"
#include "cli/common.hpp"
#include "cli/output_format.hpp"
#include "codec/certificate_json.hpp"
#include "design/design_check.hpp"
#include "driver/additions_lint.hpp"
#include "elab/loader.hpp"
#include "report/output.hpp"
#include "report/proof_text.hpp"
#include "report/style.hpp"

namespace iinv::cli {

namespace fs = std::filesystem;

namespace {

struct CheckOptions {
  std::vector<std::string> inputs;
  std::vector<std::string> affected_by;
  bool pedantic = false;
  bool werror = false;
  bool quiet = false;    // only what needs attention: no claim or design as written, no summary when all pass
  std::size_t jobs = 1;  // threads deciding claims; 0: one per hardware thread
};

// A spec is affected by a change when it is one of the changed files or imports one, directly or not, or
// imports a path that a change deleted or renamed away.
std::vector<fs::path> affected(const std::vector<fs::path>& candidates, const std::vector<std::string>& changed) {
  std::set<fs::path> targets;
  for (const std::string& c : changed) {
    std::error_code ec;
    // Absolute first: weakly_canonical leaves a relative path whose first folder is gone (deleted) relative.
    targets.insert(fs::weakly_canonical(fs::absolute(c, ec), ec));
  }
  std::vector<fs::path> out;
  for (const fs::path& spec : candidates) {
    diag::SourceManager sources;
    diag::Diagnostics diags;
    const elab::LoadedProgram loaded = elab::load_program(spec, sources, diags);
    // A deleted or renamed import is a change too: its importers must now fail (E0101), not be skipped.
    const auto is_target = [&](const fs::path& p) { return targets.count(p) > 0; };
    if (std::any_of(loaded.paths.begin(), loaded.paths.end(), is_target) ||
        std::any_of(loaded.missing.begin(), loaded.missing.end(), is_target)) {
      out.push_back(spec);
    }
  }
  // Changed spec files that are not under the given directories are checked too.
  for (const std::string& c : changed) {
    if (fs::path(c).extension() != ".iinv" || !fs::exists(c)) continue;
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(c, ec);
    bool present = false;
    for (const fs::path& p : out) present = present || fs::weakly_canonical(p, ec) == canon;
    if (!present) out.emplace_back(c);
  }
  return out;
}

// An imported file's claims are decided once, under that file, when it is checked too: a program importing
// it would otherwise decide and print them again. Each file's path is made canonical once: per claim, the
// system calls it takes were a tenth of a wide spec's check.
void drop_claims_checked_elsewhere(driver::CheckedProgram& p, const std::set<fs::path>& checked_roots) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(p.root, ec);
  std::map<diag::FileId, bool> elsewhere;
  const auto checked_elsewhere = [&](diag::FileId file) {
    auto [it, inserted] = elsewhere.emplace(file, false);
    if (inserted && p.sources->contains(file)) {
      const fs::path own = fs::weakly_canonical(fs::absolute(p.sources->file(file).name(), ec), ec);
      it->second = own != root && checked_roots.count(own) > 0;
    }
    return it->second;
  };
  auto& claims = p.model.claims;
  claims.erase(std::remove_if(claims.begin(), claims.end(),
                              [&](const elab::Claim& c) { return checked_elsewhere(c.span.file); }),
               claims.end());
}

// Writes a claim's certificate under --cert-dir as `ROOT-LINE.cert.json`.
void save_certificate(const CommonOptions& o, const driver::CheckedProgram& p, const driver::CheckedClaim& c) {
  const diag::LineColumn lc = p.sources->file(c.source->span.file).line_column(c.source->span.begin);
  const fs::path file = fs::path(o.cert_dir) / fmt::format("{}-{}.cert.json", p.root.stem().string(), lc.line);
  const std::string err =
      report::write_atomically(file, codec::to_json_with_digests(*c.result.certificate).dump(1) + "\n");
  if (!err.empty()) std::cerr << "iinv: " << err << "\n";
}

std::size_t warning_count(const std::vector<driver::CheckedProgram>& programs) {
  std::size_t n = 0;
  for (const driver::CheckedProgram& p : programs) {
    for (const diag::Diagnostic& d : p.diags.items()) n += d.severity == diag::Severity::warning ? 1 : 0;
  }
  return n;
}

// The lints that need verdicts (found claim by claim), printed and counted for --werror like those found
// while loading.
void report_decided_claim_lints(driver::CheckedProgram& p, diag::Diagnostics found) {
  lint::apply_suppressions(*p.sources, found);
  diag::print_all(std::cerr, *p.sources, found, report::terminal_style(2).colour);
  for (const diag::Diagnostic& d : found.items()) p.diags.add(d);
}

int run_check(const CheckOptions& co, const CommonOptions& o) {
  std::vector<std::string> inputs = co.inputs.empty() ? spec_inputs(o) : co.inputs;
  std::vector<fs::path> files = driver::expand_inputs(inputs.empty() ? std::vector<std::string>{"."} : inputs);
  if (!co.affected_by.empty()) files = affected(files, co.affected_by);
  std::vector<driver::CheckedProgram> programs;
  programs.reserve(files.size());  // designs point into the programs
  prover::ProverOptions popts = prover_options(o);
  // W0614 reads the least additions of claims that hold: they are searched only when asked.
  if (co.pedantic) popts.least = prover::LeastAdditions::always;
  const report::Style style = text_style(o);
  std::ostringstream text;
  // To a terminal or a pipe, the claims' text is shown as they are decided, so that a long check shows its
  // progress; to -o, the report is written whole (atomically) at the end. A machine report is written claim
  // by claim either way, to -o's temporary file.
  const bool stream = o.format == "text" && o.output.empty();
  TextShown shown(o, text, popts.observer);
  if (stream) popts.observer = &shown;
  std::string sink_error;
  const std::unique_ptr<MachineSink> machine = MachineSink::open(o, sink_error);
  if (!sink_error.empty()) {
    std::cerr << "iinv: " << sink_error << "\n";
    return 2;
  }
  std::size_t as_written = 0, not_as_written = 0, unknown = 0;
  std::set<fs::path> checked_roots;
  for (const fs::path& f : files) {
    std::error_code ec;
    checked_roots.insert(fs::weakly_canonical(f, ec));
  }
  design::CheckedDesigns designs;
  for (const fs::path& f : files) {
    programs.push_back(driver::load(f, lint::LintOptions{co.pedantic}));
    driver::CheckedProgram& p = programs.back();
    print_diagnostics(p);
    drop_claims_checked_elsewhere(p, checked_roots);
    if (machine) machine->writer().begin_file(p);
    // Claim by claim: each is rendered, linted and its certificate saved (with --cert-dir) as soon as it is
    // decided, then its evidence is released. A spec of many claims would otherwise hold every claim's
    // evidence at once.
    diag::Diagnostics claim_lints;
    driver::decide_all(
        p, popts,
        [&](const driver::CheckedProgram& program, driver::CheckedClaim& c) {
          if (co.pedantic) driver::lint_additions(program, c, claim_lints);
          if (o.format == "text") {
            const std::size_t before = as_written;
            if (!c.result.kernel.accepted() || (c.result.verdict != prover::Verdict::unknown && !c.result.as_written))
              ++not_as_written;
            else if (c.result.verdict == prover::Verdict::unknown) ++unknown;
            else ++as_written;
            if (!co.quiet || as_written == before) report::print_claim(text, program, c, style, o.verbose);
            if (stream) shown.show_so_far(false);
          }
          if (machine) machine->writer().claim(program, c);
          if (c.result.certificate && !o.cert_dir.empty()) save_certificate(o, program, c);
          driver::release_evidence(c);
        },
        co.jobs);
    if (stream) shown.show_so_far(true);  // before this program's claim lints go to stderr
    if (co.pedantic) report_decided_claim_lints(p, std::move(claim_lints));
    // `design` declarations are decided like claims, after the program's claims.
    designs.push_back(design::decide_designs_of(p, checked_roots, popts));
    if (machine) {
      machine->writer().end_file(p, design::report_members(p, designs.back()),
                                 design::sarif_results(p, designs.back()));
    }
  }
  int code = design::exit_code_with_designs(driver::exit_code(programs), designs);
  const std::size_t warnings = warning_count(programs);
  if (co.werror && warnings > 0 && code != 2) {
    std::cerr << "iinv check: " << warnings << " warning(s), and --werror makes them errors\n";
    code = 2;
  }
  if (machine) {
    const std::string err = machine->close(code, design::sarif_rules(designs));
    if (err.empty()) return code;
    std::cerr << "iinv: " << err << "\n";
    return 2;
  }
  for (std::size_t i = 0; i < programs.size(); ++i) {
    design::print_checked_designs(text, programs[i], designs[i], style, o.verbose, co.quiet);
  }
  std::size_t errors = 0, simulation = 0;
  for (const driver::CheckedProgram& p : programs) {
    errors += p.diags.error_count();
    simulation += p.model.simulation_claims.size();
  }
  if (!co.quiet || code != 0)
    text << fmt::format("{} file(s), {} claim(s): {} as written, {} not as written, {} unknown{}{}{}\n", files.size(),
                        as_written + not_as_written + unknown, as_written, not_as_written, unknown,
                        design::designs_summary(designs), errors ? fmt::format("; {} input error(s)", errors) : "",
                        simulation ? fmt::format("; {} simulation claim(s) left to `iinv sim`", simulation) : "");
  if (!emit_text(o, text.str())) return 2;
  return code;
}

}  // namespace

Action register_check(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand("check", "Check every claim of the given specs (files or directories)");
  auto co = std::make_shared<CheckOptions>();
  cmd->add_option("inputs", co->inputs, "Spec files or directories (default: *.iinv here)");
  cmd->add_option("--affected-by", co->affected_by,
                  "Check only the specs that are, or import (directly or not), one of these changed files");
  cmd->add_flag("--pedantic", co->pedantic,
                "Also lint agents whose robots carry resources their programs never use (W0612) and reductions "
                "whose additions cost more than the least (W0614)");
  cmd->add_flag("--werror", co->werror, "Treat warnings as errors (exit 2 when there are any)");
  CLI::Option* quiet = cmd->add_flag("-q,--quiet", co->quiet,
                                     "Print only what needs attention: claims and designs not as written or unknown, "
                                     "diagnostics, and the summary when the exit code is not 0");
  cmd->add_option("-j,--jobs", co->jobs,
                  "Threads deciding claims (0: one per hardware thread); the report is the same whatever the number")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  add_common(*cmd, o, true, {"text", "json", "sarif"});
  quiet->excludes(cmd->get_option("-v"));
  return with_formats("check", o, {"text", "json", "sarif"}, [co, &o] { return run_check(*co, o); });
}

}  // namespace iinv::cli
