# Google Benchmark executables, one per module; each reports its headline figure as a named user
# counter so `--benchmark_format=json` hands it to scripts. Built with -DBUILD_BENCHMARKS=ON.
function(overtake_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE OVERTAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  overtake_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endfunction()

# One per module; the counter each reports is named after it.
overtake_benchmark(bench_cfd SOURCES bench_cfd.cpp LIBRARIES overtake_cfd overtake_coupled)              # cell_updates_per_s
overtake_benchmark(bench_vehicle SOURCES bench_vehicle.cpp LIBRARIES overtake_vehicle overtake_vehicle_io)  # realtime_factor
overtake_benchmark(bench_training SOURCES bench_training.cpp LIBRARIES overtake_training)  # train_seconds, svd_peak_gib
overtake_benchmark(bench_runtime SOURCES bench_runtime.cpp LIBRARIES overtake_runtime overtake_training)  # realtime_factor, scenarios_per_s
if(OVERTAKE_MPI)
  # The pressure solve and whole flow steps across ranks; a plain executable run under mpiexec
  # (bench_parallel.cpp).
  add_executable(bench_parallel bench_parallel.cpp)
  target_link_libraries(bench_parallel PRIVATE overtake_parallel overtake_mpi overtake_cfd OpenMP::OpenMP_CXX)
  target_compile_definitions(bench_parallel PRIVATE OVERTAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  overtake_warnings(bench_parallel)
  set_target_properties(bench_parallel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
