#include "cli/check_output.hpp"

#include <iostream>

namespace iinv::cli {

TextShown::TextShown(const CommonOptions& o, std::ostringstream& text, prover::BudgetObserver* inner)
    : o_(o), text_(text), inner_(inner), shown_at_(Clock::now()) {}

void TextShown::show_so_far(bool now) {
  const Clock::time_point at = Clock::now();
  if (!now && text_.tellp() < 65536 && at - shown_at_ < std::chrono::milliseconds(200)) return;
  if (text_.tellp() > 0) {
    emit_text(o_, text_.str());
    std::cout.flush();
    text_.str("");
  }
  shown_at_ = at;
}

void TextShown::begin(const std::string& label) {
  if (inner_) inner_->begin(label);
}

void TextShown::on_tick(const prover::Budget& budget) {
  show_so_far(false);
  if (inner_) inner_->on_tick(budget);
}

void TextShown::end() {
  if (inner_) inner_->end();
}

std::unique_ptr<MachineSink> MachineSink::open(const CommonOptions& o, std::string& error) {
  const std::optional<report::MachineFormat> format = report::machine_format(o.format);
  if (!format) return nullptr;
  auto sink = std::make_unique<MachineSink>();
  std::ostream* out = &std::cout;
  if (!o.output.empty()) {
    sink->file_ = std::make_unique<report::AtomicFile>(o.output);
    if (!sink->file_->error().empty()) {
      error = sink->file_->error();
      return nullptr;
    }
    out = &sink->file_->stream();
  }
  sink->writer_.emplace(*out, *format);
  return sink;
}

std::string MachineSink::close(int exit_code, const nlohmann::json& more_rules) {
  writer_->finish(exit_code, more_rules);
  if (!file_) {
    std::cout.flush();
    return {};
  }
  return file_->commit();
}

}  // namespace iinv::cli
