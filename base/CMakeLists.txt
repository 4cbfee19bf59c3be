# base: the small shared foundation every module links (scenario schema and parser, HDF5 layer,
# conventions, relative-state features, wind field, plots, progress, CLI support).
configure_file(include/overtake/base/build_info.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/overtake/base/build_info.hpp @ONLY)

overtake_module(base
  SOURCES
    src/calibration_io.cpp
    src/checkpoint_folder.cpp
    src/command.cpp
    src/conventions.cpp
    src/error.cpp
    src/hdf5.cpp
    src/interrupt.cpp
    src/plot.cpp
    src/progress.cpp
    src/relative_state.cpp
    src/scenario_io.cpp
    src/signal.cpp
    src/text_file.cpp
    src/snapshots.cpp
    src/wind.cpp
    src/yaml_reader.cpp
  LIBRARIES
    CLI11::CLI11
    Eigen3::Eigen
    hdf5::hdf5
    yaml-cpp
  PRIVATE_LIBRARIES
    PkgConfig::PLPLOT)
target_include_directories(overtake_base PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
