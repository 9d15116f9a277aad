#pragma once
/// Writing results: to a temporary file beside the target, renamed into place, so no partial file remains.
#include <filesystem>
#include <string>

namespace iinv::report {

/// Returns an empty string on success, else what went wrong (for a diagnostic).
std::string write_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace iinv::report
