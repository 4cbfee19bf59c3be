# rom_io: the ROM's model and modes files (HDF5). The model's evaluation (rom/) never sees HDF5.
overtake_module(rom_io
  SOURCES
    src/model_file.cpp
  DEPENDS base io rom)
