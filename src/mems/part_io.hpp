#pragma once
/// Parts as JSON: {"name": "ratchet", "units": "mm", "polygon": [[x, y], ...]} (units: m, mm, um, cm; default m).
/// A file may also hold {"parts": [ ... ]}. Errors say where and how to fix, never throw.

#include <optional>
#include <string>
#include <vector>

#include "polygon.hpp"

namespace iinv::mems {

/// A named raw polygon in metres, before validation.
struct PartDescription {
  std::string name;
  std::vector<Point> vertices;
  int line = 0;  ///< where its "polygon" key is in the JSON text (1-based; 0 when not from JSON)
  int column = 0;
};

/// Parses JSON text; on failure returns nullopt and sets `error` to "LINE:COL: message" (without the file name).
std::optional<std::vector<PartDescription>> parse_parts_json(const std::string& text, std::string& error);

/// Reads and parses a file; errors are "PATH: message".
std::optional<std::vector<PartDescription>> read_parts_file(const std::string& path, std::string& error);

}  // namespace iinv::mems
