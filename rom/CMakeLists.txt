# rom: the reduced-order aerodynamic model, its file format and its fast evaluation.
overtake_module(rom
  SOURCES
    src/model.cpp
    src/model_file.cpp
    src/remainder_library.cpp
  DEPENDS base)
