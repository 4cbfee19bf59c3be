# training: offline ROM building from snapshot datasets (POD, DMD, DMDc, Ceres-fitted maps).
overtake_module(training
  SOURCES
    src/command.cpp
    src/dmd.cpp
    src/pod.cpp
    src/quasi_steady_fit.cpp
    src/fidelity_correction.cpp
    src/synthetic.cpp
    src/trainer.cpp
  DEPENDS base io rom rom_io
  PRIVATE_LIBRARIES Ceres::ceres)
