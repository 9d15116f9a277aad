// `iinv verify CERT.json...`: the kernel alone on saved certificates (untrusted input). Every file is checked
// and reported, whatever became of the ones before it; with --against SPEC, each certificate's problem is also
// compared with what the spec states now. Exit: 2 when some file is not a certificate (an input error), else 1
// when some certificate is rejected, else 0.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/certificate_origin.hpp"
#include "cli/common.hpp"
#include "cli/output_format.hpp"
#include "codec/certificate_json.hpp"
#include "kernel/kernel.hpp"

namespace iinv::cli {

namespace {

struct VerifyOptions {
  std::vector<std::string> files;
  std::string against;
};

// One file's outcome: unreadable (exit 2; `reason` is the code, `help` says what to do), rejected (exit 1)
// or accepted, with notes either way.
struct FileOutcome {
  enum class Status { accepted, rejected, unreadable } status = Status::accepted;
  std::string claim, verdict, reason, detail, help;
  std::vector<std::string> stale;
};

constexpr const char* written_by = "certificates are written by `iinv check --cert-dir DIR`";

FileOutcome verify_file(const std::string& file, const driver::CheckedProgram* spec) {
  FileOutcome out;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    return {FileOutcome::Status::unreadable,      "", "", "E1001", "cannot read the certificate",
            "check the path and its permissions", {}};
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(buffer.str(), nullptr, false);
  if (j.is_discarded()) {
    // Locate the JSON error for the user: parse again with exceptions to learn the byte.
    std::string where;
    try {
      const nlohmann::json unused = nlohmann::json::parse(buffer.str());
      (void)unused;
    } catch (const nlohmann::json::parse_error& e) {
      where = " at byte " + std::to_string(e.byte);
    }
    return {FileOutcome::Status::unreadable, "", "", "E1002", "not valid JSON" + where, written_by, {}};
  }
  auto cert = codec::certificate_from_json(j);
  if (auto* err = std::get_if<std::string>(&cert)) {
    return {FileOutcome::Status::unreadable, "", "", "E1003", "not a certificate: " + *err, written_by, {}};
  }
  const kernel::Certificate& c = std::get<kernel::Certificate>(cert);
  out.claim = c.claim.text;
  out.verdict = c.verdict;
  const kernel::KernelResult r = kernel::check_certificate(c);
  out.reason = kernel::rejection_name(r.rejection);
  out.detail = r.detail;
  if (!r.accepted()) {
    out.status = FileOutcome::Status::rejected;
    return out;
  }
  OriginCheck origin = check_problem_digest(c, j);
  if (origin.ok && spec) origin = check_against(c, j, *spec);
  if (!origin.ok) {
    out.status = FileOutcome::Status::rejected;
    out.reason = spec ? "differs from the spec" : "stale digest";
    out.detail = origin.detail;
    return out;
  }
  out.stale = stale_sources(c);
  return out;
}

int run_verify(const VerifyOptions& vo, const CommonOptions& o) {
  std::optional<driver::CheckedProgram> spec;
  if (!vo.against.empty()) {
    spec = driver::load(vo.against);
    print_diagnostics(*spec);
    if (spec->input_errors()) return 2;
  }
  bool rejected = false, unreadable = false;
  nlohmann::json results = nlohmann::json::array();
  std::ostringstream text;
  for (const std::string& file : vo.files) {
    const FileOutcome f = verify_file(file, spec ? &*spec : nullptr);
    using S = FileOutcome::Status;
    rejected = rejected || f.status == S::rejected;
    unreadable = unreadable || f.status == S::unreadable;
    if (f.status == S::unreadable)
      std::cerr << file << ": error: " << f.detail << " [" << f.reason << "]\n  = help: " << f.help << "\n";
    if (o.format == "json") {
      nlohmann::json entry = {{"file", file}, {"accepted", f.status == S::accepted}, {"detail", f.detail}};
      if (f.status == S::unreadable) {
        entry["error"] = f.reason;
      } else {
        entry.update({{"claim", f.claim}, {"verdict", f.verdict}, {"reason", f.reason}, {"stale_sources", f.stale}});
      }
      results.push_back(std::move(entry));
    } else if (f.status == S::unreadable) {
      continue;
    } else if (f.status == S::accepted) {
      text << file << ": accepted: claim " << f.claim << " " << f.verdict << "\n";
      for (const std::string& s : f.stale) {
        text << "  note: " << s << " has changed since this certificate was written; "
             << "`iinv verify --against " << s << "` compares it with the spec as it is now\n";
      }
    } else {
      text << file << ": REJECTED: " << f.reason << ": " << f.detail << "\n";
    }
  }
  const std::string content =
      o.format == "json"
          ? nlohmann::json{{"format", "iinv-verify"}, {"version", 1}, {"results", results}}.dump(2) + "\n"
          : text.str();
  if (!emit(o, content)) return 2;
  return unreadable ? 2 : rejected ? 1 : 0;
}

}  // namespace

Action register_verify(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand("verify", "Re-check saved certificates with the kernel alone");
  auto vo = std::make_shared<VerifyOptions>();
  cmd->add_option("certificates", vo->files, "Certificate files (JSON)")->required();
  cmd->add_option("--against", vo->against,
                  "Also require each certificate's problem to be what this spec file elaborates to now");
  cmd->add_option("--format", o.format, "Output format: text|json (default: -o's extension, else text)");
  cmd->add_option("-o,--output", o.output, "Write the result to this file (atomically)");
  return with_formats("verify", o, {"text", "json"}, [vo, &o] { return run_verify(*vo, o); });
}

}  // namespace iinv::cli
