#include "driver/check.hpp"

#include <algorithm>

#include "codec/certificate_digest.hpp"
#include "elab/elaborate.hpp"
#include "elab/loader.hpp"
#include "lint/lint.hpp"
#include "scenario/scenario.hpp"

namespace iinv::driver {

namespace fs = std::filesystem;

namespace {

// Every scenario's keys, units and ranges, and every simulation claim's overrides, as `iinv sim` will read
// them: a broken scenario fails `iinv check` even where the simulator is not built.
void check_scenarios(CheckedProgram& p) {
  for (const elab::Scenario& s : p.model.scenarios) {
    sim::ScenarioSettings settings;
    sim::apply_scenario_entries(settings, s.entries, p.diags);
  }
  for (const elab::SimulationClaim& c : p.model.simulation_claims) {
    sim::ScenarioSettings settings;
    sim::apply_scenario_entries(settings, c.overrides, p.diags);
  }
}

}  // namespace

// Elaboration and the scenarios' settings, then the lints (only of a program that elaborates: they are about
// style, not meaning), then the `# iinv: allow(CODE)` comments.
void elaborate_and_lint(CheckedProgram& p, const elab::LoadedProgram& loaded, const lint::LintOptions& lints) {
  p.model = elab::elaborate(loaded, p.diags);
  check_scenarios(p);
  if (!p.diags.has_errors()) lint::lint_program(*p.sources, loaded, p.model, p.diags, lints);
  lint::apply_suppressions(*p.sources, p.diags);
  p.diags.sort_and_unique();
}

CheckedProgram load(const fs::path& root, const lint::LintOptions& lints) {
  CheckedProgram p;
  p.root = root;
  elaborate_and_lint(p, elab::load_program(root, *p.sources, p.diags), lints);
  return p;
}

CheckedProgram load_text(const std::string& name, const std::string& text, const lint::LintOptions& lints) {
  CheckedProgram p;
  p.root = name;
  elaborate_and_lint(p, elab::load_text(name, text, fs::current_path(), *p.sources, p.diags), lints);
  return p;
}

std::vector<kernel::SourceDigest> source_digests(const diag::SourceManager& sources) {
  std::vector<kernel::SourceDigest> out;
  for (diag::FileId f = 0; f < sources.size(); ++f) {
    const diag::SourceFile& file = sources.file(f);
    out.push_back({file.name(), codec::sha256_digest(file.text())});
  }
  return out;
}

void decide_all(CheckedProgram& program, const prover::ProverOptions& options, const ClaimDecided& decided) {
  if (program.input_errors()) return;
  const elab::Model& m = program.model;
  program.claims.reserve(m.claims.size());
  // Once per program: hashing every file again for each claim made a wide spec's check quadratic in its size.
  const std::vector<kernel::SourceDigest> digests =
      m.claims.empty() ? std::vector<kernel::SourceDigest>{} : source_digests(*program.sources);
  for (const elab::Claim& c : m.claims) {
    auto lhs = m.side(c.lhs);
    auto rhs = m.side(c.rhs);
    if (!lhs || !rhs) continue;  // reported by elab
    if (options.observer) options.observer->begin("claim " + c.text);
    program.claims.push_back(
        {&c, prover::decide_claim(m.resources, m.skills, c, std::move(*lhs), std::move(*rhs), options)});
    if (options.observer) options.observer->end();
    if (auto& cert = program.claims.back().result.certificate) cert->sources = digests;
    if (decided) decided(program, program.claims.back());
  }
}

int exit_code(const std::vector<CheckedProgram>& programs) {
  bool errors = false, failed = false, unknown = false;
  for (const CheckedProgram& p : programs) {
    errors = errors || p.input_errors();
    for (const CheckedClaim& c : p.claims) {
      if (!c.result.kernel.accepted()) failed = true;
      else if (c.result.verdict == prover::Verdict::unknown) unknown = true;
      else if (!c.result.as_written) failed = true;
    }
  }
  if (errors) return 2;
  if (failed) return 1;
  if (unknown) return 3;
  return 0;
}

std::vector<fs::path> expand_inputs(const std::vector<std::string>& inputs) {
  std::vector<fs::path> out;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::recursive_directory_iterator(in, ec)) {
        if (e.is_regular_file() && e.path().extension() == ".iinv") found.push_back(e.path());
      }
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else {
      out.emplace_back(in);
    }
  }
  return out;
}

}  // namespace iinv::driver
