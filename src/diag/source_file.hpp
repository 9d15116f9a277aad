#pragma once
/// Source files and byte spans into them; line/column are derived on demand.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace iinv::diag {

/// Identifies a file inside a SourceManager.
using FileId = std::uint32_t;

/// A half-open byte range [begin, end) in one source file.
struct Span {
  FileId file = 0;
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
};

/// A 1-based line and column.
struct LineColumn {
  std::uint32_t line = 1;
  std::uint32_t column = 1;
};

/// One file's name (as the user gave it) and its text.
class SourceFile {
 public:
  SourceFile(std::string name, std::string text);
  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  LineColumn line_column(std::uint32_t offset) const;
  /// The text of the 1-based line, without its newline.
  std::string_view line_text(std::uint32_t line) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<std::uint32_t> line_starts_;
};

/// Owns every file of a program (a file and what it imports).
/// Copies share the files (a text is never changed once added), so an editor's workspace can hand each
/// snapshot of a program its own manager cheaply; `release` drops a file the workspace no longer reads.
class SourceManager {
 public:
  FileId add(std::string name, std::string text);
  /// The file `id`; an id never added, or released, is a logic error (std::out_of_range).
  const SourceFile& file(FileId id) const;
  /// True when `id` names a file this manager holds.
  bool contains(FileId id) const { return id < files_.size() && files_[id] != nullptr; }
  /// One past the largest id handed out (released ids included).
  std::size_t size() const { return files_.size(); }
  /// Forgets `id`: later copies do not hold its text; ids are never reused.
  void release(FileId id);

 private:
  std::vector<std::shared_ptr<const SourceFile>> files_;
};

}  // namespace iinv::diag
