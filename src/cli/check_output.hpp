#pragma once
/// Where `iinv check` writes as it goes: the text report in pieces while claims are decided, and a machine
/// report (JSON, SARIF) claim by claim, to stdout or to -o's temporary file.
#include <chrono>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/common.hpp"
#include "prover/search.hpp"
#include "report/machine_report.hpp"
#include "report/output.hpp"

namespace iinv::cli {

/// The text report shown as it grows: in pieces of at least 64 KiB or every 0.2 s, also while a long claim's
/// searches tick (it is the claims' observer, passing everything on to the progress line). A write and a
/// flush per claim were a tenth of a wide spec's check.
class TextShown : public prover::BudgetObserver {
 public:
  TextShown(const CommonOptions& o, std::ostringstream& text, prover::BudgetObserver* inner);
  /// Shows what `text` holds when `now`, or when it is large or old enough.
  void show_so_far(bool now);
  void begin(const std::string& label) override;
  void on_tick(const prover::Budget& budget) override;
  void end() override;

 private:
  using Clock = std::chrono::steady_clock;
  const CommonOptions& o_;
  std::ostringstream& text_;
  prover::BudgetObserver* inner_;
  Clock::time_point shown_at_;
};

/// A machine report's destination: stdout, or a temporary file beside -o's target, renamed into place by
/// close() and removed if the check ends any other way.
class MachineSink {
 public:
  /// Null for a text format, or when -o's temporary file cannot be written (then `error` says why).
  static std::unique_ptr<MachineSink> open(const CommonOptions& o, std::string& error);
  report::MachineReportWriter& writer() { return *writer_; }
  /// Finishes the report and puts it in place; "" or what went wrong.
  std::string close(int exit_code, const nlohmann::json& more_rules);

 private:
  std::unique_ptr<report::AtomicFile> file_;
  std::optional<report::MachineReportWriter> writer_;
};

}  // namespace iinv::cli
