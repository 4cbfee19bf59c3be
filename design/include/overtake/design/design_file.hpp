// `kind: design` files and the campaign files they expand into (docs/campaigns.md).
//
//   kind: design
//   name: sedan_2d                 # the campaign's name; its runs are <name>_d001, _d002, ...
//   base: paper_overtaking.yaml    # the scenario every run starts from (relative to this file)
//   runs: 60
//   seed: 1                        # the same seed, the same design
//   candidates: 200                # random Latin hypercubes tried for the maximin one
//   parallel: 1
//   set: {cfd.grid: medium}        # copied into the campaign: every run's common overrides
//   keys:                          # the design keys: any scenario key path, a range or a choice
//     wind.speed: [4.0, 16.0]
//     wind.blows_toward_deg: {values: [90, -90]}
//     cars[0].speed: [20.0, 35.0]
//     closing_speed: [5.0, 15.0]   # cars[1].speed = cars[0].speed + closing_speed
//     gust_at_x_over_L: [-3, 1]    # wind.profile.start: when car 2 is at that X/L (a gust in set)
//   duration: {to_x_over_L: 2.0}   # each run lasts until car 2 reaches X/L = 2 at its closing speed
//   extra_runs:                    # copied after the designed runs (forced, uncoupled, ...)
//     - {name: forced_sway, set: {...}}
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "overtake/design/sampling.hpp"

namespace overtake::design {

/// One design key: a continuous range or a choice among values.
struct DesignKey {
  std::string path;                 ///< scenario key path, or "closing_speed" or "gust_at_x_over_L"
  double lo = 0.0, hi = 0.0;        ///< range [lo, hi]
  std::vector<std::string> values;  ///< a choice (YAML text of each value); empty for a range
};

struct DesignResult {
  std::filesystem::path campaign;   ///< the campaign file written
  int runs = 0;
  std::vector<DesignKey> keys;
  Points unit;                      ///< the design in the unit cube
  double min_distance = 0.0, random_min_distance = 0.0;  ///< the design's, and the mean of 20 random draws'
  double discrepancy = 0.0, random_discrepancy = 0.0;    ///< centred L2, likewise
};

/// Reads `design_file`, draws the design, checks every run as a scenario (the base with the
/// common overrides and the run's values) and writes the campaign file `campaign_file`
/// (refused when it exists, unless `overwrite`).
DesignResult write_campaign_design(const std::filesystem::path& design_file, const std::filesystem::path& campaign_file,
                                   bool overwrite);

/// Writes a campaign file's `text` under a temporary name beside `campaign_file`, reads it back as
/// `overtake campaign` reads it (names, runs), and only then gives it its name; refused when the
/// file exists, unless `overwrite`.
void write_campaign_file(const std::filesystem::path& campaign_file, const std::string& text, bool overwrite);

}  // namespace overtake::design
