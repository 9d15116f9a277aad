// `iinv sim merge`: shards' JSON results put back together into the single run's (sim/campaign/results_merge.hpp).
#include <iostream>
#include <memory>

#include "cli/sim/sim_io.hpp"
#include "sim/campaign/results_merge.hpp"

namespace iinv::cli {

Action register_sim_merge(CLI::App& sim_app, CommonOptions& o) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  CLI::App* merge = sim_app.add_subcommand("merge", "merge the JSON results of shards into the single-run result");
  merge->add_option("inputs", *inputs, "shard result files")->required();
  merge->add_option("-o,--output", o.output, "JSON results file");
  return [&o, inputs] {
    std::vector<sim::ResultsPart> parts;
    for (const auto& path : *inputs) {
      auto json = read_json_file(path);
      if (!json) return 2;
      parts.push_back({path, std::move(*json)});
    }
    const sim::MergedResults merged = sim::merge_results(parts);
    if (!merged.error.empty()) return input_error(merged.error);
    if (!emit_json(merged.json, o.output)) return 2;
    if (!merged.summary.empty()) std::cerr << merged.summary << "\n";
    return merged.exit_code;
  };
}

}  // namespace iinv::cli
