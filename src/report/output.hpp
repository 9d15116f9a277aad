#pragma once
/// Writing results: to a temporary file beside the target, renamed into place, so no partial file remains.
#include <filesystem>
#include <fstream>
#include <string>

namespace iinv::report {

/// A file written piece by piece under a temporary name beside its target, and renamed into place by
/// commit(). Until then the target is untouched; a file never committed (an error, an exception) is removed.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  /// Empty when the temporary file is open, else what went wrong (for a diagnostic).
  const std::string& error() const { return error_; }
  std::ostream& stream() { return out_; }
  /// Flushes and renames into place; returns an empty string on success, else what went wrong.
  std::string commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  std::string error_;
  bool committed_ = false;
};

/// Returns an empty string on success, else what went wrong (for a diagnostic).
std::string write_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace iinv::report
