#include "cli/certificate_origin.hpp"

#include "codec/certificate_digest.hpp"
#include "codec/certificate_json.hpp"
#include "elab/loader.hpp"
#include "prover/certificate_trim.hpp"

namespace iinv::cli {

OriginCheck check_problem_digest(const kernel::Certificate& cert, const nlohmann::json& read_from) {
  if (cert.stated_problem_digest.empty()) return {};
  if (cert.stated_problem_digest == codec::problem_digest(read_from)) return {};
  return {false, "stale problem digest: its claim, resources, skills or protocols were edited after it was written"};
}

std::vector<std::string> stale_sources(const kernel::Certificate& cert) {
  std::vector<std::string> out;
  for (const kernel::SourceDigest& s : cert.sources) {
    std::string text;
    if (!elab::read_source_file(s.path, text)) continue;  // not here: nothing to compare with
    if (codec::sha256_digest(text) != s.digest) out.push_back(s.path);
  }
  return out;
}

OriginCheck check_against(const kernel::Certificate& cert, const nlohmann::json& read_from,
                          const driver::CheckedProgram& spec) {
  const elab::Model& m = spec.model;
  const elab::Claim* claim = nullptr;
  for (const elab::Claim& c : m.claims) {
    if (c.text == cert.claim.text) claim = &c;
  }
  if (!claim) return {false, "the spec has no claim `" + cert.claim.text + "`"};
  auto lhs = m.side(claim->lhs);
  auto rhs = m.side(claim->rhs);
  if (!lhs || !rhs) return {false, "the spec's claim names a side it does not declare"};
  // The problem as the prover would state it from this spec: the sides, trimmed to what they reach.
  kernel::Certificate now;
  now.claim = *claim;
  now.protocols.push_back(*lhs);
  if (rhs->name != lhs->name) now.protocols.push_back(*rhs);
  prover::trim_to_reach(now, m.resources, m.skills);
  const nlohmann::json stated = codec::problem_part(read_from);
  const nlohmann::json derived = codec::problem_part(codec::to_json(now));
  if (stated == derived) return {};
  const nlohmann::json patch = nlohmann::json::diff(derived, stated);
  std::string where = patch.empty() ? "" : patch.front().value("path", "");
  return {false, "its problem differs from what the spec elaborates to, first at " + (where.empty() ? "/" : where)};
}

}  // namespace iinv::cli
