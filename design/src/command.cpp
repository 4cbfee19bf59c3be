#include "overtake/design/command.hpp"

#include <cstdio>
#include <memory>

#include "overtake/design/design_file.hpp"

namespace overtake::design {

io::Command add_design_command(CLI::App& campaign) {
  auto* cmd = campaign.add_subcommand("design", "Write a campaign file from a space-filling design over scenario keys (kind: design)");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto overwrite = std::make_shared<bool>(false);
  cmd->add_option("design", *file, "Design file (kind design), e.g. data/scenarios/design_sedan_2d.yaml")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "Campaign file to write (kind campaign)")->required();
  cmd->add_flag("--overwrite", *overwrite, "Replace the campaign file if it exists");
  return {cmd, [file, out, overwrite]() -> int {
            const DesignResult r = write_campaign_design(*file, *out, *overwrite);
            std::printf("overtake campaign design: %d runs over %zu keys, a maximin Latin hypercube\n", r.runs, r.keys.size());
            std::printf("  smallest distance between two runs %.4f in the unit cube (random draws: %.4f on average)\n", r.min_distance,
                        r.random_min_distance);
            std::printf("  centred L2 discrepancy %.4f (random draws: %.4f)\n", r.discrepancy, r.random_discrepancy);
            std::printf("  wrote %s: run it with `overtake campaign %s --out DIR`\n", r.campaign.string().c_str(), r.campaign.string().c_str());
            return 0;
          }};
}

}  // namespace overtake::design
