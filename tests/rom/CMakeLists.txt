overtake_test(rom
  SOURCES
    test_model_file.cpp
    test_remainder_library.cpp
  LIBRARIES overtake_rom overtake_rom_io)
