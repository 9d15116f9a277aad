#include "lsp/json_rpc.hpp"

#include <charconv>

namespace iinv::lsp {

namespace {

/// One header line without its line end; false at end of stream. Lines longer than a header could
/// reasonably be are cut, so that a stream of garbage cannot grow the buffer without bound.
bool read_header_line(std::istream& in, std::string& line) {
  constexpr std::size_t max_line = 4096;
  line.clear();
  int c = 0;
  while ((c = in.get()) != std::char_traits<char>::eof()) {
    if (c == '\n') {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return true;
    }
    if (line.size() < max_line) line.push_back(static_cast<char>(c));
  }
  return !line.empty();
}

std::string lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

Frame FrameReader::next() {
  std::optional<std::size_t> length;
  std::string problem;
  std::string line;
  bool any_header = false;
  // Headers up to the first empty line. Empty lines before any header are skipped (stray line ends).
  while (true) {
    if (!read_header_line(in_, line)) return {};
    if (line.empty()) {
      if (any_header) break;
      continue;
    }
    any_header = true;
    const auto colon = line.find(':');
    if (colon == std::string::npos) {
      problem = "header line without ':': '" + line.substr(0, 80) + "'";
      continue;
    }
    if (lower(trim(line.substr(0, colon))) != "content-length") continue;  // Content-Type and others
    const std::string value = trim(line.substr(colon + 1));
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || end != value.data() + value.size() || value.empty()) {
      problem = "Content-Length is not a number: '" + value.substr(0, 80) + "'";
    } else {
      length = n;
    }
  }
  if (!length) {
    return {Frame::Status::malformed, {}, problem.empty() ? "message without a Content-Length header" : problem};
  }
  if (*length > max_body_bytes) {
    in_.ignore(static_cast<std::streamsize>(*length));
    if (static_cast<std::size_t>(in_.gcount()) != *length) return {};  // the stream ended inside it
    return {Frame::Status::malformed,
            {},
            "message of " + std::to_string(*length) + " bytes is larger than the limit of " +
                std::to_string(max_body_bytes)};
  }
  std::string body(*length, '\0');
  in_.read(body.data(), static_cast<std::streamsize>(*length));
  if (static_cast<std::size_t>(in_.gcount()) != *length) return {};  // the client went away mid-message
  if (!problem.empty()) return {Frame::Status::malformed, {}, problem};
  std::string error;
  auto parsed = parse_body(body, error);
  if (!parsed) return {Frame::Status::malformed, {}, error};
  return {Frame::Status::message, std::move(*parsed), {}};
}

std::optional<json> parse_body(const std::string& body, std::string& error) {
  json j = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    error = "message body is not valid JSON";
    return std::nullopt;
  }
  return j;
}

void FrameWriter::write(const json& message) {
  // Invalid UTF-8 in a spec (a comment in Latin-1) must not make dump() throw: replace it.
  const std::string body = message.dump(-1, ' ', false, json::error_handler_t::replace);
  std::lock_guard lock(mutex_);
  out_ << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out_.flush();
}

json response(const json& id, json result) { return {{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}}; }

json error_response(const json& id, int code, const std::string& message) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}};
}

json notification(const std::string& method, json params) {
  return {{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}

}  // namespace iinv::lsp
