#include "codec/certificate_digest.hpp"

#include <openssl/evp.h>

#include <array>
#include <memory>

#include <fmt/format.h>

namespace iinv::codec {

std::string sha256_digest(std::string_view text) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int length = 0;
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  const bool ok = ctx && EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) == 1 &&
                  EVP_DigestUpdate(ctx.get(), text.data(), text.size()) == 1 &&
                  EVP_DigestFinal_ex(ctx.get(), md.data(), &length) == 1;
  if (!ok) return "sha256:unavailable";
  std::string out = "sha256:";
  for (unsigned int i = 0; i < length; ++i) out += fmt::format("{:02x}", md[i]);
  return out;
}

nlohmann::json problem_part(const nlohmann::json& certificate) {
  nlohmann::json out = nlohmann::json::object();
  for (const char* key : {"claim", "resources", "skills", "protocols"}) {
    out[key] = certificate.is_object() && certificate.contains(key) ? certificate.at(key) : nlohmann::json(nullptr);
  }
  return out;
}

std::string problem_digest(const nlohmann::json& certificate) {
  return sha256_digest(problem_part(certificate).dump());
}

}  // namespace iinv::codec
