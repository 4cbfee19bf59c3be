# vehicle: the multibody vehicle model (chassis, suspensions, steering, Magic Formula tires,
# driver), shared by the full-order coupled runs and the ROM runtime.
overtake_module(vehicle
  SOURCES
    src/driver/driver.cpp
    src/dynamics/integrator.cpp
    src/dynamics/model.cpp
    src/dynamics/vehicle.cpp
    src/spec.cpp
    src/suspension/kinematics.cpp
    src/tire/magic_formula.cpp
    src/tire/tir_file.cpp
  DEPENDS base
  PRIVATE_LIBRARIES
    SUNDIALS::arkode_shared
    SUNDIALS::nvecserial_shared)
target_include_directories(overtake_vehicle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

add_subdirectory(io)
