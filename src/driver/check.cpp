#include "driver/check.hpp"

#include <algorithm>

#include "codec/certificate_digest.hpp"
#include "driver/decide_in_parallel.hpp"

namespace iinv::driver {

namespace fs = std::filesystem;

CheckedProgram load(const fs::path& root, const lint::LintOptions& lints) {
  return CheckedProgram(frontend::load(root, {lints}));
}

CheckedProgram load_text(const std::string& name, const std::string& text, const lint::LintOptions& lints) {
  return CheckedProgram(frontend::load_text(name, text, fs::current_path(), {lints}));
}

std::vector<kernel::SourceDigest> source_digests(const frontend::Program& program) {
  std::vector<kernel::SourceDigest> out;
  for (const diag::FileId f : program.files) {
    const diag::SourceFile& file = program.sources->file(f);
    out.push_back({file.name(), codec::sha256_digest(file.text())});
  }
  return out;
}

void decide_all(CheckedProgram& program, const prover::ProverOptions& options, const ClaimDecided& decided,
                std::size_t jobs) {
  if (program.input_errors()) return;
  const elab::Model& m = program.model;
  program.claims.reserve(m.claims.size());
  // Once per program: hashing every file again for each claim made a wide spec's check quadratic in its size.
  const std::vector<kernel::SourceDigest> digests =
      m.claims.empty() ? std::vector<kernel::SourceDigest>{} : source_digests(program);
  const auto record = [&](const elab::Claim& c, prover::ClaimResult result) {
    program.claims.push_back({&c, std::move(result)});
    if (auto& cert = program.claims.back().result.certificate) cert->sources = digests;
    if (decided) decided(program, program.claims.back());
  };
  jobs = resolve_jobs(jobs);
  if (jobs > 1 && m.claims.size() > 1) {
    std::vector<const elab::Claim*> decidable;
    decidable.reserve(m.claims.size());
    for (const elab::Claim& c : m.claims) {
      if (m.has_side(c.lhs) && m.has_side(c.rhs)) decidable.push_back(&c);  // the others are reported by elab
    }
    decide_in_parallel(m, decidable, options, jobs, record);
    return;
  }
  // The claims of a wide spec share a few demands and robots: their covers are computed once (the options
  // given may bring a memo of their own, over the same table).
  calc::CoverMemo memo(m.resources);
  prover::ProverOptions with_memo = options;
  if (!with_memo.covers || &with_memo.covers->resources() != &m.resources) with_memo.covers = &memo;
  for (const elab::Claim& c : m.claims) {
    auto lhs = m.side(c.lhs);
    auto rhs = m.side(c.rhs);
    if (!lhs || !rhs) continue;  // reported by elab
    if (options.observer) options.observer->begin("claim " + c.text);
    prover::ClaimResult result =
        prover::decide_claim(m.resources, m.skills, c, std::move(*lhs), std::move(*rhs), with_memo);
    if (options.observer) options.observer->end();
    record(c, std::move(result));
  }
}

void release_evidence(CheckedClaim& claim) {
  prover::ClaimResult& r = claim.result;
  r.lhs.reset();
  r.rhs.reset();
  std::vector<prover::DirectionResult>().swap(r.directions);  // clear() would keep the capacity
  r.certificate.reset();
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
