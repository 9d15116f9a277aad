#pragma once
/// Tables and plots of the Pusher/Steerer experiments from their JSON results: the arc-endurance table
/// (box x radius, the five runs' degrees, mean) and the S-curve table (modes, completions, radius).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace iinv::sim {

/// Rows of the arc-endurance table (first row = header) from `iinv sim arc` JSON.
std::vector<std::vector<std::string>> arc_table(const nlohmann::json& results);
/// Rows of the S-curve table (first row = header) from `iinv sim scurve` JSON.
std::vector<std::vector<std::string>> scurve_table(const nlohmann::json& results);
/// The rows as aligned text, one line per row.
std::string format_table(const std::vector<std::vector<std::string>>& rows);
/// The arc table as a picture: the table itself and mean degrees against radius per box (.svg/.png).
/// False (with `error` set) when the build has no plotting or the file cannot be written.
bool write_arc_plot(const nlohmann::json& results, const std::filesystem::path& path, std::string& error);

}  // namespace iinv::sim
