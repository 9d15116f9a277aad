// JSON part files (part_io.hpp).
#include "part_io.hpp"

#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace iinv::mems {
namespace {

std::optional<double> unit_scale(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 1e-2;
  if (unit == "mm") return 1e-3;
  if (unit == "um") return 1e-6;
  return std::nullopt;
}

std::optional<PartDescription> parse_part(const nlohmann::json& object, const std::string& where, std::string& error) {
  if (!object.is_object()) {
    error =
        where + " must be an object like {\"name\": \"p\", \"units\": \"mm\", \"polygon\": [[0, 0], [1, 0], [0, 1]]}";
    return std::nullopt;
  }
  PartDescription part;
  part.name = object.value("name", std::string("part"));
  if (object.contains("name") && !object["name"].is_string()) {
    error = where + ".name must be a string";
    return std::nullopt;
  }
  double scale = 1.0;
  if (object.contains("units")) {
    const auto& units = object["units"];
    const auto value = units.is_string() ? unit_scale(units.get<std::string>()) : std::nullopt;
    if (!value) {
      error = where + ".units must be one of \"m\", \"cm\", \"mm\", \"um\"";
      return std::nullopt;
    }
    scale = *value;
  }
  if (!object.contains("polygon") || !object["polygon"].is_array()) {
    error = where + ": missing \"polygon\": give the vertices counter-clockwise as [[x, y], ...]";
    return std::nullopt;
  }
  const auto& polygon = object["polygon"];
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& vertex = polygon[i];
    if (!vertex.is_array() || vertex.size() != 2 || !vertex[0].is_number() || !vertex[1].is_number()) {
      error = where + ".polygon[" + std::to_string(i) + "] must be a pair of numbers [x, y]";
      return std::nullopt;
    }
    part.vertices.emplace_back(vertex[0].get<double>() * scale, vertex[1].get<double>() * scale);
  }
  return part;
}

// "LINE:COL" of a byte offset into `text` (1-based).
std::string location(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

std::optional<std::vector<PartDescription>> parse_parts_json(const std::string& text, std::string& error) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is one past the offending character.
    error = location(text, e.byte > 0 ? e.byte - 1 : 0) +
            ": not valid JSON (check for a missing comma, bracket or quote; NaN and Infinity are not JSON numbers)";
    return std::nullopt;
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double ("number overflow parsing '1e400'"): point at the number.
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    const std::string token = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const std::size_t at = token.empty() ? std::string::npos : text.find(token);
    error = (at == std::string::npos ? std::string("1:1") : location(text, at)) + ": the number " + token +
            " is outside the range of a double (about 1.8e308); use other units";
    return std::nullopt;
  }
  std::vector<PartDescription> parts;
  if (document.is_object() && document.contains("parts")) {
    if (!document["parts"].is_array()) {
      error = "\"parts\" must be an array of part objects";
      return std::nullopt;
    }
    for (std::size_t i = 0; i < document["parts"].size(); ++i) {
      auto part = parse_part(document["parts"][i], "parts[" + std::to_string(i) + "]", error);
      if (!part) return std::nullopt;
      parts.push_back(*part);
    }
  } else {
    auto part = parse_part(document, "the document", error);
    if (!part) return std::nullopt;
    parts.push_back(*part);
  }
  if (parts.empty()) {
    error = "1:1: no parts in the file";
    return std::nullopt;
  }
  // Part i's polygon is the i-th "polygon" key in the text (the order nlohmann keeps for the array of parts).
  std::size_t at = 0;
  for (PartDescription& part : parts) {
    at = text.find("\"polygon\"", at);
    if (at == std::string::npos) break;
    const std::string where = location(text, at);
    part.line = std::stoi(where.substr(0, where.find(':')));
    part.column = std::stoi(where.substr(where.find(':') + 1));
    ++at;
  }
  return parts;
}

std::optional<std::vector<PartDescription>> read_parts_file(const std::string& path, std::string& error) {
  std::ifstream file(path);
  if (!file) {
    error = path + ": cannot open the file";
    return std::nullopt;
  }
  std::stringstream text;
  text << file.rdbuf();
  auto parts = parse_parts_json(text.str(), error);
  // Located errors ("LINE:COL: ...") join the path as "PATH:LINE:COL: ...".
  if (!parts)
    error = path + (!error.empty() && std::isdigit(static_cast<unsigned char>(error[0])) ? ":" : ": ") + error;
  return parts;
}

}  // namespace iinv::mems
