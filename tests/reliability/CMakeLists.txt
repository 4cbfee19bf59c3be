overtake_test(reliability
  SOURCES
    test_reliability.cpp
    test_corpus.cpp
  LIBRARIES overtake_training overtake_rom_io overtake_io)
