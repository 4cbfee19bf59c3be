# vehicle_io: vehicle spec files, vehicle-only runs and their outputs, `overtake vehicle`. The
# vehicle model itself (fullorder/vehicle) never sees YAML or HDF5.
overtake_module(vehicle_io
  SOURCES
    src/command.cpp
    src/run_io.cpp
    src/spec_io.cpp
  DEPENDS base io vehicle)
