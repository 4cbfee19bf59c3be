#include "overtake/design/command.hpp"

#include <cstdio>
#include <memory>

#include "overtake/design/design_file.hpp"
#include "overtake/design/suggest.hpp"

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

io::Command add_suggest_command(CLI::App& campaign) {
  auto* cmd = campaign.add_subcommand("suggest", "Write a campaign of the next runs where a model's cross-validated error is largest");
  auto model = std::make_shared<std::string>();
  auto training = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto runs = std::make_shared<int>(4);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto to = std::make_shared<double>(2.0);
  auto overwrite = std::make_shared<bool>(false);
  cmd->add_option("model", *model, "Model file (trained with cross-validation)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--campaign", *training, "The campaign the model was trained on (its base scenario and common settings)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--runs", *runs, "Runs to suggest")->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", *seed, "Seed of the candidate cloud");
  cmd->add_option("--to-x-over-L", *to, "Each run lasts until car 2 reaches this X/L");
  cmd->add_option("--out", *out, "Campaign file to write")->required();
  cmd->add_flag("--overwrite", *overwrite, "Replace the campaign file if it exists");
  return {cmd, [model, training, out, runs, seed, to, overwrite]() -> int {
            const std::vector<Suggestion> s = write_suggested_campaign(*model, *training, *runs, *seed, *to, *out, *overwrite);
            std::printf("overtake campaign suggest: %zu runs where the model's cross-validated error is largest\n", s.size());
            for (std::size_t i = 0; i < s.size(); ++i)
              std::printf("  %zu: refines the cell of training run %zu (error %.1f %%)\n", i + 1, s[i].refines + 1, 100.0 * s[i].error);
            std::printf("  wrote %s: run it with `overtake campaign %s --out DIR`, then train on both campaigns' runs\n", out->c_str(),
                        out->c_str());
            return 0;
          }};
}

}  // namespace overtake::design
