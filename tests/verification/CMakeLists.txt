overtake_test(verify
  SOURCES
    test_verify.cpp
  LIBRARIES overtake_verify overtake_training overtake_coupled)
