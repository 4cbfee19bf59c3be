# design: space-filling designs of training campaigns (`overtake campaign design`).
overtake_module(design
  SOURCES
    src/command.cpp
    src/design_file.cpp
    src/sampling.cpp
  DEPENDS base io)
