// libFuzzer target for `iinv verify`: any bytes are read as JSON, then as a certificate, then checked by
// the kernel. Malformed input must come back as a reason or a Rejection: never a crash, an exception
// escaping, undefined behaviour or a hang.
#include <cstddef>
#include <cstdint>
#include <variant>

#include <nlohmann/json.hpp>

#include "codec/certificate_json.hpp"
#include "kernel/kernel.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return 0;
  auto read = iinv::codec::certificate_from_json(j);
  if (auto* cert = std::get_if<iinv::kernel::Certificate>(&read)) {
    const iinv::kernel::KernelResult r = iinv::kernel::check_certificate(*cert);
    // An accepted certificate must still be accepted after a round trip through its own JSON.
    if (r.accepted()) {
      auto again = iinv::codec::certificate_from_json(iinv::codec::to_json(*cert));
      if (!std::holds_alternative<iinv::kernel::Certificate>(again)) __builtin_trap();
      if (!iinv::kernel::check_certificate(std::get<iinv::kernel::Certificate>(again)).accepted()) __builtin_trap();
    }
  }
  return 0;
}
