// `iinv verify CERT.json`: the kernel alone on a saved certificate (untrusted input).
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/common.hpp"
#include "kernel/certificate_json.hpp"
#include "kernel/kernel.hpp"

namespace iinv::cli {

namespace {

int run_verify(const std::vector<std::string>& files, const CommonOptions& o) {
  bool rejected = false;
  nlohmann::json results = nlohmann::json::array();
  for (const std::string& file : files) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      std::cerr << file << ": error: cannot read the certificate\n";
      return 2;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    nlohmann::json j = nlohmann::json::parse(buffer.str(), nullptr, false);
    if (j.is_discarded()) {
      // Locate the JSON error for the user: parse again with exceptions to learn the byte.
      try {
        const nlohmann::json unused = nlohmann::json::parse(buffer.str());
        (void)unused;
      } catch (const nlohmann::json::parse_error& e) {
        std::cerr << file << ": error: not valid JSON at byte " << e.byte << " [E0901]\n";
      }
      return 2;
    }
    auto cert = kernel::certificate_from_json(j);
    if (auto* err = std::get_if<std::string>(&cert)) {
      std::cerr << file << ": error: not a certificate: " << *err << " [E0902]\n"
                << "  = help: certificates are written by `iinv check --cert-dir DIR`\n";
      return 2;
    }
    const kernel::Certificate& c = std::get<kernel::Certificate>(cert);
    const kernel::KernelResult r = kernel::check_certificate(c);
    rejected = rejected || !r.accepted();
    if (o.format == "json") {
      results.push_back({{"file", file}, {"claim", c.claim.text}, {"verdict", c.verdict},
                         {"accepted", r.accepted()}, {"reason", kernel::rejection_name(r.rejection)}, {"detail", r.detail}});
    } else if (r.accepted()) {
      std::cout << file << ": accepted: claim " << c.claim.text << " " << c.verdict << "\n";
    } else {
      std::cout << file << ": REJECTED: " << kernel::rejection_name(r.rejection) << ": " << r.detail << "\n";
    }
  }
  if (o.format == "json") emit(o, nlohmann::json{{"format", "iinv-verify"}, {"version", 1}, {"results", results}}.dump(2) + "\n");
  return rejected ? 1 : 0;
}

}  // namespace

Action register_verify(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand("verify", "Re-check saved certificates with the kernel alone");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("certificates", *files, "Certificate files (JSON)")->required();
  cmd->add_option("--format", o.format, "Output format")->check(CLI::IsMember({"text", "json"}));
  cmd->add_option("-o,--output", o.output, "Write the result to this file");
  return [files, &o] { return run_verify(*files, o); };
}

}  // namespace iinv::cli
