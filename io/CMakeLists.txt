# io: the one I/O layer (YAML reader, scenario and calibration files, HDF5, snapshot datasets,
# checkpoint folders, plots, progress, interrupts, command-line helpers). The physics modules
# (cfd, vehicle, rom, exchange) may not link it: they never see YAML or HDF5.
overtake_module(io
  SOURCES
    src/calibration_io.cpp
    src/car_series_io.cpp
    src/checkpoint_folder.cpp
    src/command.cpp
    src/output_claim.cpp
    src/hdf5.cpp
    src/interrupt.cpp
    src/plot.cpp
    src/progress.cpp
    src/scenario_io.cpp
    src/scenario_inputs_io.cpp
    src/snapshots.cpp
    src/text_file.cpp
    src/yaml_reader.cpp
  DEPENDS base
  LIBRARIES
    CLI11::CLI11
    hdf5::hdf5
    yaml-cpp
  PRIVATE_LIBRARIES
    PkgConfig::PLPLOT)
