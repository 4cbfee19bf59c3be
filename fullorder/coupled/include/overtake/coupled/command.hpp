// `overtake fom` (one full-order run) and `overtake campaign` (many).
#pragma once

#include "overtake/io/command.hpp"

namespace overtake::coupled {

io::Command add_fom_command(CLI::App& parent);
io::Command add_campaign_command(CLI::App& parent);

/// What `overtake fom` checks of `scenario` before it builds anything, for `overtake check`: the
/// exchange step against the grid's Courant limit. Throws InputError (or NotAvailable).
void check_full_order(const base::Scenario& scenario);

}  // namespace overtake::coupled
