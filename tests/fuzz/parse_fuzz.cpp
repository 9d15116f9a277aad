// libFuzzer target for the grammar: any bytes must parse to diagnostics, never a crash, hang or unbounded
// recursion. Build: clang++ -std=c++20 -fsanitize=fuzzer,address,undefined -Igrammar/.. -Isrc
//   tests/fuzz/parse_fuzz.cpp grammar/*.cpp src/diag/*.cpp -lfmt
#include <cstddef>
#include <cstdint>
#include <string>

#include "diag/diagnostics.hpp"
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
  return 0;
}
