// libFuzzer target for the grammar and the formatter: any bytes must parse to diagnostics, never a crash,
// hang or unbounded recursion; whatever parses must format (the formatter checks that the tokens are kept)
// to a layout that formatting again leaves as it is. Build: clang++ -std=c++20 -fsanitize=fuzzer,address,undefined
// -Igrammar/.. -Isrc
//   tests/fuzz/parse_fuzz.cpp grammar/*.cpp src/diag/*.cpp -lfmt
#include <cstddef>
#include <cstdint>
#include <string>

#include "diag/diagnostics.hpp"
#include "format/format.hpp"
#include "grammar/parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  iinv::diag::SourceManager sources;
  const auto id = sources.add("fuzz.iinv", std::string(reinterpret_cast<const char*>(data), size));
  iinv::diag::Diagnostics diags;
  const iinv::ast::File file = iinv::grammar::parse(sources, id, diags);
  // Every diagnostic must point inside the input, or the caret printer would read past it.
  for (const auto& d : diags.items()) {
    if (d.span.begin > size || d.span.end > size || d.span.begin > d.span.end) __builtin_trap();
  }
  (void)file;
  if (diags.has_errors()) return 0;
  iinv::diag::Diagnostics format_diags;
  const std::optional<std::string> once = iinv::format::format_file(sources, id, format_diags);
  if (!once) __builtin_trap();  // it parsed a moment ago
  const auto again_id = sources.add("fuzz-formatted.iinv", *once);
  const std::optional<std::string> twice = iinv::format::format_file(sources, again_id, format_diags);
  if (!twice || *twice != *once) __builtin_trap();
  return 0;
}
