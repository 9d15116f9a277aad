#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace iinv::cli {

namespace {
constexpr auto quiet_for = std::chrono::seconds(1);  // short claims never show a line
constexpr auto refresh_every = std::chrono::milliseconds(250);
constexpr std::size_t label_width = 48;
}  // namespace

TerminalProgress::TerminalProgress(bool force) : enabled_(force || isatty(STDERR_FILENO) == 1) {}

void TerminalProgress::begin(const std::string& label) {
  label_ = label.size() > label_width ? label.substr(0, label_width - 3) + "..." : label;
  started_ = Clock::now();
  last_ = started_;
  shown_ = false;
}

void TerminalProgress::on_tick(const prover::Budget& budget) {
  if (!enabled_ || label_.empty()) return;  // a search outside begin/end (a caller that names none)
  const Clock::time_point now = Clock::now();
  if (now - started_ < quiet_for || now - last_ < refresh_every) return;
  last_ = now;
  const prover::SearchProgress& p = budget.progress;
  std::string line = fmt::format("iinv: {}: {}, {} nodes", label_, p.phase, budget.nodes_used);
  if (p.incumbent) {
    line += fmt::format(", best found {}, bound {}, gap {}", *p.incumbent, p.bound,
                        *p.incumbent > p.bound ? *p.incumbent - p.bound : 0);
  }
  std::fprintf(stderr, "\r\x1b[K%s", line.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void TerminalProgress::end() {
  if (shown_) std::fprintf(stderr, "\r\x1b[K");
  shown_ = false;
  label_.clear();
}

prover::BudgetObserver* terminal_progress() {
  static TerminalProgress progress;
  return progress.enabled() ? &progress : nullptr;
}

}  // namespace iinv::cli
