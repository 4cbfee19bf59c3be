overtake_test(design
  SOURCES
    test_design.cpp
  LIBRARIES overtake_design overtake_io)
