// `overtake verify`: a ROM run cross-checked against a full-order run of the same scenario.
#pragma once

#include "overtake/io/command.hpp"

namespace overtake::verify {

io::Command add_verify_command(CLI::App& parent);

}  // namespace overtake::verify
