# base: the value types every module shares (scenario options, conventions, relative state and
# features, the wind field, calibration factors, errors, elementary functions, signal processing).
# It reads no file: the I/O layer (io/) fills these values.
configure_file(include/overtake/base/build_info.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/overtake/base/build_info.hpp @ONLY)

overtake_module(base
  SOURCES
    src/calibration.cpp
    src/car_series.cpp
    src/conventions.cpp
    src/error.cpp
    src/input_file.cpp
    src/relative_state.cpp
    src/scenario.cpp
    src/scenario_inputs.cpp
    src/signal.cpp
    src/wind.cpp
  LIBRARIES
    Eigen3::Eigen)
target_include_directories(overtake_base PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
