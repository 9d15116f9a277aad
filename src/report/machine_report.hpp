#pragma once
/// JSON and SARIF reports written claim by claim (schemas/report.schema.json, SARIF 2.1.0), so that a front
/// end can release each claim's evidence once it is written: a check's memory then does not grow with its
/// number of claims, and the report starts before the last claim is decided.
#include <cstddef>
#include <optional>
#include <ostream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "driver/check.hpp"

namespace iinv::report {

enum class MachineFormat { json, sarif };

/// `json` or `sarif`; nothing for any other format name.
std::optional<MachineFormat> machine_format(std::string_view name);

/// Writes one report to `out` as it is fed: for each program begin_file, its claims as they are decided, then
/// end_file; finish closes the report. The text is what nlohmann::json's dump(2) gives for the same values,
/// members in the order written here.
class MachineReportWriter {
 public:
  MachineReportWriter(std::ostream& out, MachineFormat format);

  /// Opens a program's entry; SARIF results for the diagnostics it has so far (loading's) are written here.
  void begin_file(const driver::CheckedProgram& p);
  /// One decided claim, while it still holds its evidence.
  void claim(const driver::CheckedProgram& p, const driver::CheckedClaim& c);
  /// Closes the program's entry with its diagnostics (in SARIF, those added since begin_file), then
  /// `members` (an object: more members of the JSON entry) or `sarif_results` (more results).
  void end_file(const driver::CheckedProgram& p, const nlohmann::json& members = nlohmann::json::object(),
                const nlohmann::json& sarif_results = nlohmann::json::array());
  /// Closes the report with its exit code (JSON) or the rules its results name, `more_rules` after the claims'.
  void finish(int exit_code, const nlohmann::json& more_rules = nlohmann::json::array());

 private:
  // One element of the array open at `depth` (its elements are written at depth + 1).
  void element(const nlohmann::json& value, int depth);
  void open_array(std::string_view key, int depth);
  void close_array(int depth);
  void member(std::string_view key, const nlohmann::json& value, int depth);

  std::ostream& out_;
  MachineFormat format_;
  std::size_t files_ = 0;        // JSON: entries written to `files`
  std::size_t elements_ = 0;     // elements written to the array open now
  std::size_t diagnostics_ = 0;  // SARIF: the current program's diagnostics already written
};

}  // namespace iinv::report
