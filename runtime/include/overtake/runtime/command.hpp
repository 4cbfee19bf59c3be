// `overtake run` (one ROM study) and `overtake sweep` (a grid of what-ifs).
#pragma once

#include "overtake/io/command.hpp"

namespace overtake::runtime {

io::Command add_run_command(CLI::App& parent);
io::Command add_sweep_command(CLI::App& parent);

}  // namespace overtake::runtime
