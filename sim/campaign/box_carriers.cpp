#include "sim/campaign/box_carriers.hpp"

#include <unistd.h>

#include <iostream>

#include "sim/campaign/named_inputs.hpp"

namespace iinv::sim {

std::optional<BoxCarriers> load_box_carriers(const std::string& command, const std::string& file,
                                             const std::string& protocol_name) {
  BoxCarriers carriers;
  carriers.spec = load_spec(file);
  LoadedSpec& spec = *carriers.spec;
  const bool colour = isatty(STDERR_FILENO) != 0;
  if (!spec.ok) {
    diag::print_all(std::cerr, *spec.sources, spec.diags, colour);
    return std::nullopt;
  }
  const diag::Span named = command_line_spans(spec, {"iinv", "sim", command, "-f", file, protocol_name}).back();
  diag::Diagnostics diags;
  const calc::Protocol* protocol = find_protocol(spec, protocol_name, named, diags);
  std::optional<ProtocolBinding> binding;
  if (protocol)
    binding = bind_protocol(*protocol, spec.model.skills, spec.model.resources, standard_behaviours(), diags, named,
                            spec.model.skill_spans);
  if (!binding) {
    diag::print_all(std::cerr, *spec.sources, diags, colour);
    return std::nullopt;
  }
  if (protocol->agents.size() != 2 || binding->body_count != 2) {
    std::cerr << "error: protocol '" << protocol_name
              << "' must have exactly two agents with bodies to carry a box (agent 0 behind, agent 1 in front)\n";
    return std::nullopt;
  }
  carriers.binding = *binding;
  carriers.signature = calc::signature(spec.model.resources, spec.model.skills, *protocol);
  return std::optional<BoxCarriers>(std::move(carriers));
}

}  // namespace iinv::sim
