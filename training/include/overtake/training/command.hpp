// `overtake train`: builds a ROM from snapshot datasets.
#pragma once

#include "overtake/io/command.hpp"

namespace overtake::training {

io::Command add_train_command(CLI::App& parent);

}  // namespace overtake::training
