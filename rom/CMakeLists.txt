# rom: the reduced-order aerodynamic model, and its fast evaluation (the file: rom/io).
overtake_module(rom
  SOURCES
    src/coverage.cpp
    src/model.cpp
    src/remainder_library.cpp
  DEPENDS base)

add_subdirectory(io)
