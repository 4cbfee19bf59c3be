# design: space-filling designs of training campaigns (`overtake campaign design`).
overtake_module(design
  SOURCES
    src/command.cpp
    src/design_file.cpp
    src/sampling.cpp
    src/suggest.cpp
  DEPENDS base io rom rom_io)
