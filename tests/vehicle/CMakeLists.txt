overtake_test(vehicle
  SOURCES
    test_allocation.cpp
    test_magic_formula.cpp
    test_spec_io.cpp
    test_suspension.cpp
    test_handling.cpp
    test_mf6.cpp
    test_tir_file.cpp
    test_vehicle_dynamics.cpp
  LIBRARIES overtake_vehicle overtake_vehicle_io)
