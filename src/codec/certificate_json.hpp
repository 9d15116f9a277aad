#pragma once
/// Certificates to and from JSON (schemas/certificate.schema.json). Reading never trusts its input: what it
/// builds is only a candidate, which the kernel (src/kernel) then checks. Outside the kernel, so that the
/// trusted checker holds no parsing code.
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "kernel/certificate.hpp"

namespace iinv::codec {

/// The certificate alone (no digests): what the problem digest and the kernel's tests are computed over.
nlohmann::json to_json(const kernel::Certificate& cert);
/// The certificate as saved: with its problem digest and its source files' digests.
nlohmann::json to_json_with_digests(const kernel::Certificate& cert);

/// A certificate, or what is wrong with the JSON (a path and a reason).
std::variant<kernel::Certificate, std::string> certificate_from_json(const nlohmann::json& j);

/// Programs in certificates are JSON trees; these are shared with other JSON outputs.
nlohmann::json program_to_json(const calc::SkillTable& skills, const calc::Program& p);
nlohmann::json counts_to_json(const calc::ResourceTable& resources, const calc::ResourceCounts& counts);

}  // namespace iinv::codec
