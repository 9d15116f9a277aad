#include "check_spec.hpp"

#include <benchmark/benchmark.h>

#include <fstream>
#include <optional>

#include "driver/check.hpp"
#include "report/machine_report.hpp"

namespace iinv::bench {

std::string check_spec_file(const std::filesystem::path& file, std::size_t& claims, Report report, std::size_t jobs) {
  driver::CheckedProgram p = driver::load(file);
  if (p.input_errors()) {
    for (const diag::Diagnostic& d : p.diags.items()) {
      if (d.severity == diag::Severity::error) return "the spec has input errors: " + d.message;
    }
  }
  std::ofstream sink;
  std::optional<report::MachineReportWriter> writer;
  if (report == Report::json) {
    sink.open("/dev/null");
    writer.emplace(sink, report::MachineFormat::json);
    writer->begin_file(p);
  }
  driver::decide_all(
      p, prover::ProverOptions{},
      [&](const driver::CheckedProgram& program, driver::CheckedClaim& c) {
        if (writer) writer->claim(program, c);
        driver::release_evidence(c);
      },
      jobs);
  if (writer) {
    writer->end_file(p);
    writer->finish(0);  // the report's exit code is not what is measured
  }
  claims = p.claims.size();
  // Every claim of the generator comes out as written (large_spec.cpp), and every certificate passes
  // the kernel: anything else means the check did other work than `iinv check` would.
  for (const driver::CheckedClaim& c : p.claims) {
    if (!c.result.kernel.accepted()) return "kernel rejected: " + c.source->text;
    if (!c.result.as_written) return "not as written: " + c.source->text;
  }
  benchmark::DoNotOptimize(p);
  return {};
}

}  // namespace iinv::bench
