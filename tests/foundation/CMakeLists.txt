overtake_test(foundation
  SOURCES
    test_cli.cpp
    test_conventions.cpp
    test_elementary.cpp
    test_hdf5.cpp
    test_plot_progress.cpp
    test_relative_state.cpp
    test_scenario.cpp
    test_scenario_errors.cpp
    test_study.cpp
    test_wind.cpp
  LIBRARIES overtake_base overtake_io)
