# verify: reruns the full-order model on a scenario and reports how far the ROM is.
overtake_module(verify
  SOURCES
    src/command.cpp
    src/verify.cpp
  DEPENDS base io rom_io runtime)
