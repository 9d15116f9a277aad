#include "report/output.hpp"

#include <fstream>

#include <unistd.h>

namespace iinv::report {

namespace fs = std::filesystem;

std::string write_atomically(const fs::path& path, const std::string& content) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  const fs::path temp = path.string() + ".tmp." + std::to_string(getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot write '" + temp.string() + "'";
    out << content;
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temp, ec);
      return "error while writing '" + temp.string() + "'";
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;  // the rename's error is the one to report, not the cleanup's
    fs::remove(temp, ignored);
    return "cannot move the result into '" + path.string() + "': " + ec.message();
  }
  return {};
}

}  // namespace iinv::report
