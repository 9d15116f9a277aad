#pragma once
/// Digests that bind a certificate to what it was derived from: its stated problem (claim, resources, skills,
/// protocols) and the spec files it came from. A certificate whose problem no longer matches its digest was
/// edited after it was written.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace iinv::codec {

/// "sha256:" and the hex SHA-256 of `text`.
std::string sha256_digest(std::string_view text);

/// The problem part of a certificate's JSON: claim, resources, skills and protocols (what `verify --against`
/// compares with a spec, and what the problem digest covers). Missing parts are null.
nlohmann::json problem_part(const nlohmann::json& certificate);
/// The digest of problem_part, over its compact dump (object keys sorted, so it is canonical). Computed on
/// the JSON as written or read, so a field the reader does not keep is still covered.
std::string problem_digest(const nlohmann::json& certificate);

}  // namespace iinv::codec
