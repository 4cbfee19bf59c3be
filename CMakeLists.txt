# overtake: coupled URANS + multibody simulation of overtaking cars in crosswind, and its
# reduced-order model. See README.md for the two quick-start commands.
cmake_minimum_required(VERSION 3.25)
project(overtake VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BUILD_TESTING "Build the GoogleTest suites" ON)
option(BUILD_BENCHMARKS "Build the Google Benchmark executables in bench/" OFF)
option(OVERTAKE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(OVERTAKE_PYTHON "Build the Python module (import overtake; pybind11)" ON)
# The release build of scripts/run-study and the benchmarks turn this on: AVX2 and the rest of
# the building CPU's instruction set make the two-car runtime step 13-25 % faster here
# (docs/benchmarks.md). Off by default: such binaries run only on CPUs like the one that built
# them (a cluster's login node may not be one), and the test build stays portable.
option(OVERTAKE_NATIVE "Compile for the building machine's CPU (-march=native)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# --- Dependencies: all Debian packages, all through imported targets -------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)          # Eigen3::Eigen
find_package(SUNDIALS 6 REQUIRED)                     # SUNDIALS::cvode_shared, ida_shared, sunlinsolklu_shared
find_package(SuiteSparse REQUIRED COMPONENTS CHOLMOD KLU)   # SuiteSparse::CHOLMOD, SuiteSparse::KLU
find_package(Ceres 2 REQUIRED)                        # Ceres::ceres
find_package(HDF5 REQUIRED COMPONENTS C)              # hdf5::hdf5
find_package(yaml-cpp REQUIRED)                       # yaml-cpp
find_package(CLI11 REQUIRED)                          # CLI11::CLI11
find_package(OpenMP REQUIRED COMPONENTS CXX)          # OpenMP::OpenMP_CXX
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)               # nlohmann_json::nlohmann_json (overtake serve)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)   # PkgConfig::HTTPLIB (overtake serve; Debian builds it as a library)
# Debian's plplot CMake export references Tcl libraries it does not install: use pkg-config.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)   # PkgConfig::PLPLOT
# The full order across MPI ranks (fullorder/parallel): PETSc and MPI, Debian's petsc-dev and
# libopenmpi-dev (libsundials-dev depends on both). Without them the module is not built.
option(OVERTAKE_MPI "Build the MPI module (fullorder/parallel) and its 2-rank tests when PETSc and MPI are found" ON)
if(OVERTAKE_MPI)
  find_package(MPI COMPONENTS CXX)                    # MPI::MPI_CXX
  pkg_check_modules(PETSC IMPORTED_TARGET petsc)      # PkgConfig::PETSC
  if(NOT MPI_FOUND OR NOT PETSC_FOUND)
    message(STATUS "OVERTAKE_MPI: PETSc or MPI not found (scripts/setup installs them): fullorder/parallel is not built")
    set(OVERTAKE_MPI OFF)
  endif()
endif()
if(OVERTAKE_PYTHON)
  # Debian's interpreter, whose numpy and pytest scripts/setup installs, before any other on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG)                       # pybind11::headers, pybind11_add_module
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "The Python module needs pybind11 (Debian's pybind11-dev: scripts/setup installs it), "
                        "or configure with -DOVERTAKE_PYTHON=OFF")
  endif()
  # The module is a shared library built from the static module libraries.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

if(OVERTAKE_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native OVERTAKE_HAS_MARCH_NATIVE)
  if(NOT OVERTAKE_HAS_MARCH_NATIVE)
    message(FATAL_ERROR "OVERTAKE_NATIVE=ON: the compiler ${CMAKE_CXX_COMPILER} does not accept -march=native")
  endif()
  add_compile_options(-march=native)   # our targets only: the dependencies are Debian's builds
endif()

include(OvertakeModule)
include(OvertakeVersion)

# --- The allowed dependency graph --------------------------------------------------------------
# Each module is one folder, one library target (overtake_<name>) and one namespace
# (overtake::<name>). A module may link only the modules listed here; overtake_module() refuses
# any other link at configure time, so the graph below is enforced, not just documented.
#
#   base        <- every module: value types (scenario options, conventions, relative state and
#                  features, wind, calibration factors, errors)
#   io          -> base          the one I/O layer: YAML, scenario and calibration files, HDF5,
#                                snapshot datasets, checkpoint folders, plots, progress, CLI helpers
#   vehicle     -> base          (fullorder/vehicle: the multibody model, never YAML or HDF5)
#   vehicle_io  -> base, io, vehicle           (fullorder/vehicle/io: spec files, vehicle-only runs)
#   cfd         -> base          (fullorder/cfd: the flow, never YAML or HDF5)
#   exchange    -> base, vehicle (the one car-exchange loop, any aerodynamic model)
#   coupled     -> base, io, vehicle, vehicle_io, cfd, exchange   (fullorder/coupled)
#   rom         -> base          (the model's evaluation, never HDF5)
#   rom_io      -> base, io, rom             (rom/io: the model and modes files)
#   training    -> base, io, rom, rom_io
#   runtime     -> base, io, rom, rom_io, vehicle, vehicle_io, exchange   (never the CFD)
#   verify      -> base, io, rom_io, runtime   (reads datasets; the executable hands it the full-order driver)
#   design      -> base, io, rom, rom_io   (campaign designs and suggestions: `overtake campaign design | suggest`)
#   python      -> base, io, rom, rom_io, runtime, vehicle_io, verify   (the `overtake` Python module; never the CFD)
#   serve       -> base, io, rom, rom_io, runtime   (`overtake serve`: the live page and its HTTP/JSON API; never the CFD)
#   mpi         -> base, cfd     (fullorder/mpi: the flow solver's communicator on MPI, without PETSc)
#   parallel    -> base, cfd     (fullorder/parallel: the full order across MPI ranks on PETSc; never
#                                HDF5's serial build, which cannot share a process with PETSc's)
#   overtake (executable) -> all
overtake_allow(base)
overtake_allow(io         base)
overtake_allow(vehicle    base)
overtake_allow(vehicle_io base io vehicle)
overtake_allow(cfd        base)
overtake_allow(exchange   base vehicle)
overtake_allow(coupled    base io vehicle vehicle_io cfd exchange)
overtake_allow(rom        base)
overtake_allow(rom_io     base io rom)
overtake_allow(training   base io rom rom_io)
overtake_allow(runtime    base io rom rom_io vehicle vehicle_io exchange)
overtake_allow(verify     base io rom_io runtime)
overtake_allow(design     base io rom rom_io)
overtake_allow(python     base io rom rom_io runtime vehicle_io verify)
overtake_allow(serve      base io rom rom_io runtime)
overtake_allow(mpi        base cfd)
overtake_allow(parallel   base cfd)

add_subdirectory(base)
add_subdirectory(io)
add_subdirectory(fullorder/vehicle)
add_subdirectory(fullorder/cfd)
if(OVERTAKE_MPI)
  add_subdirectory(fullorder/mpi)
  add_subdirectory(fullorder/parallel)
endif()
add_subdirectory(exchange)
add_subdirectory(fullorder/coupled)
add_subdirectory(rom)
add_subdirectory(training)
add_subdirectory(runtime)
add_subdirectory(verification)
add_subdirectory(design)
add_subdirectory(serve)
add_subdirectory(app)
if(OVERTAKE_PYTHON)
  add_subdirectory(python)
endif()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
