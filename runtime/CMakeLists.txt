# runtime: the ROM coupled to the vehicle models, faster than real time (never links the CFD).
overtake_module(runtime
  SOURCES
    src/command.cpp
    src/model_info.cpp
    src/output.cpp
    src/study.cpp
    src/sweep.cpp
  DEPENDS base io rom rom_io vehicle vehicle_io exchange)
