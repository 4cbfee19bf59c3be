// `overtake fom` (one full-order run) and `overtake campaign` (many).
#pragma once

#include "overtake/io/command.hpp"

namespace overtake::coupled {

io::Command add_fom_command(CLI::App& parent);
io::Command add_campaign_command(CLI::App& parent);

}  // namespace overtake::coupled
