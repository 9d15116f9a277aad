#include "report/output.hpp"

#include <unistd.h>

namespace iinv::report {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  std::error_code ec;
  if (target_.has_parent_path()) fs::create_directories(target_.parent_path(), ec);
  temp_ = target_.string() + ".tmp." + std::to_string(getpid());
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) error_ = "cannot write '" + temp_.string() + "'";
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  fs::remove(temp_, ignored);
}

std::string AtomicFile::commit() {
  if (!error_.empty()) return error_;
  out_.flush();
  if (!out_) return "error while writing '" + temp_.string() + "'";
  out_.close();
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) return "cannot move the result into '" + target_.string() + "': " + ec.message();
  committed_ = true;
  return {};
}

std::string write_atomically(const fs::path& path, const std::string& content) {
  AtomicFile file(path);
  if (!file.error().empty()) return file.error();
  file.stream() << content;
  return file.commit();
}

}  // namespace iinv::report
