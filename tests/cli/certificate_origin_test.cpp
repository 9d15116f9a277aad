// Certificates bound to their spec: the problem digest, the source digests, and `verify --against SPEC`.
// In process, every leaf of every saved certificate's problem part is mutated in turn; through the binary,
// the user's path (save, edit, verify).
#include <gtest/gtest.h>

#include <functional>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/certificate_origin.hpp"
#include "cli_fixture.hpp"
#include "codec/certificate_json.hpp"
#include "kernel/kernel.hpp"

namespace {

using iinv::test_support::Cli;
using iinv::test_support::slurp;
using nlohmann::json;
namespace fs = std::filesystem;

const char* const spec = iinv::test_support::seer_and_blind;

// Every scalar of `j` under `path`, as JSON pointers.
void leaves(const json& j, const std::string& path, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) leaves(it.value(), path + "/" + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) leaves(j[i], path + "/" + std::to_string(i), out);
  } else {
    out.push_back(path);
  }
}

void mutate(json& leaf) {
  if (leaf.is_number_unsigned()) leaf = leaf.get<std::uint64_t>() + 1;
  else if (leaf.is_boolean()) leaf = !leaf.get<bool>();
  else if (leaf.is_string()) leaf = leaf.get<std::string>() + "x";
  else if (leaf.is_null()) leaf = 1;
}

enum class Verifier { kernel_alone, with_digest, against_spec };

// What `iinv verify` would say of a certificate's JSON: accepted or not.
bool accepted(const json& j, Verifier v, const iinv::driver::CheckedProgram& program) {
  auto read = iinv::codec::certificate_from_json(j);
  if (std::holds_alternative<std::string>(read)) return false;
  const auto& cert = std::get<iinv::kernel::Certificate>(read);
  if (!iinv::kernel::check_certificate(cert).accepted()) return false;
  if (v == Verifier::kernel_alone) return true;
  if (!iinv::cli::check_problem_digest(cert, j).ok) return false;
  return v == Verifier::with_digest || iinv::cli::check_against(cert, j, program).ok;
}

TEST(CertificateOrigin, EveryEditOfTheProblemIsRejectedByTheDigestAndByTheSpec) {
  iinv::driver::CheckedProgram p = iinv::driver::load_text("origin.iinv", spec);
  ASSERT_FALSE(p.input_errors());
  iinv::driver::decide_all(p, iinv::prover::ProverOptions{});
  ASSERT_EQ(p.claims.size(), 3u);
  std::size_t mutants = 0, kernel_rejects = 0, digest_rejects = 0, spec_rejects = 0, spec_rejects_undigested = 0;
  for (const auto& c : p.claims) {
    ASSERT_TRUE(c.result.certificate);
    const json original = iinv::codec::to_json_with_digests(*c.result.certificate);
    ASSERT_TRUE(accepted(original, Verifier::against_spec, p)) << c.source->text;
    std::vector<std::string> paths;
    for (const char* part : {"claim", "resources", "skills", "protocols"})
      leaves(original[part], std::string("/") + part, paths);
    for (const std::string& path : paths) {
      json m = original;
      mutate(m[json::json_pointer(path)]);
      ++mutants;
      kernel_rejects += !accepted(m, Verifier::kernel_alone, p);
      digest_rejects += !accepted(m, Verifier::with_digest, p);
      spec_rejects += !accepted(m, Verifier::against_spec, p);
      // A tamperer who also drops the digests: only the spec can tell.
      m.erase("digests");
      spec_rejects_undigested += !accepted(m, Verifier::against_spec, p);
    }
  }
  std::cout << mutants << " mutants of the problem part: kernel alone rejects " << kernel_rejects
            << ", with the digest " << digest_rejects << ", against the spec " << spec_rejects << " ("
            << spec_rejects_undigested << " with the digests removed)\n";
  EXPECT_GT(mutants, 30u);
  EXPECT_LT(kernel_rejects, mutants);  // the reason for digests: some edits leave a true statement
  EXPECT_EQ(digest_rejects, mutants);
  EXPECT_EQ(spec_rejects, mutants);
  EXPECT_EQ(spec_rejects_undigested, mutants);
}

TEST_F(Cli, VerifyAgainstTheSpecAndNotesChangedSources) {
  write("origin.iinv", spec);
  ASSERT_EQ(iinv("check origin.iinv --cert-dir certs").exit_code, 0);
  const fs::path cert = dir_ / "certs" / "origin-10.cert.json";
  ASSERT_TRUE(fs::exists(cert));
  EXPECT_EQ(iinv("verify --against origin.iinv certs/origin-10.cert.json").exit_code, 0);
  // The spec changes (the eye costs more): the saved certificate still checks, but it is noted as stale, and
  // against the spec as it is now it is rejected at the resource's cost.
  std::string changed = spec;
  const std::string eye = "resource eye : sensor;";
  changed.replace(changed.find(eye), eye.size(), "resource eye : sensor cost 4;");
  write("origin.iinv", changed);
  const auto plain = iinv("verify certs/origin-10.cert.json");
  EXPECT_EQ(plain.exit_code, 0);
  EXPECT_NE(plain.out.find("has changed since"), std::string::npos) << plain.out;
  const auto against = iinv("verify --against origin.iinv certs/origin-10.cert.json");
  EXPECT_EQ(against.exit_code, 1);
  EXPECT_NE(against.out.find("differs from the spec"), std::string::npos) << against.out;
  EXPECT_NE(against.out.find("/resources/"), std::string::npos) << against.out;
  // An inventory count edited inside the certificate (Blind gets two motors: the refutation is still
  // true) is caught by the digest alone.
  json j = json::parse(slurp(cert));
  for (json& proto : j["protocols"]) {
    if (proto["name"] == "blind") proto["agents"][0]["inventory"]["motor"] = 2;
  }
  std::ofstream(cert) << j.dump(1);
  const auto edited = iinv("verify certs/origin-10.cert.json");
  EXPECT_EQ(edited.exit_code, 1);
  EXPECT_NE(edited.out.find("stale digest"), std::string::npos) << edited.out;
}

}  // namespace
