overtake_test(design
  SOURCES
    test_design.cpp
    test_suggest.cpp
  LIBRARIES overtake_design overtake_io overtake_rom)
