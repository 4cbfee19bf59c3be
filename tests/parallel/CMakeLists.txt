# The MPI module's tests: one executable run by ctest on 1, 2 and 3 ranks (mpiexec; as root CI
# needs --allow-run-as-root, and 2 ranks on a 2-core box --oversubscribe for safety), label parallel.
add_executable(test_parallel test_main_mpi.cpp test_distributed_poisson.cpp test_separable_across_ranks.cpp test_flow_across_ranks.cpp)
target_link_libraries(test_parallel PRIVATE overtake_parallel overtake_mpi overtake_cfd GTest::gtest)
overtake_warnings(test_parallel)
set(overtake_mpiexec_flags --oversubscribe)
execute_process(COMMAND id -u OUTPUT_VARIABLE overtake_uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(overtake_uid STREQUAL "0")
  list(APPEND overtake_mpiexec_flags --allow-run-as-root)
endif()
foreach(ranks 1 2 3)  # 3: a middle rank, with a neighbour on each side
  add_test(NAME parallel.ranks${ranks}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${overtake_mpiexec_flags} $<TARGET_FILE:test_parallel>)
  set_tests_properties(parallel.ranks${ranks} PROPERTIES LABELS parallel ENVIRONMENT "OMP_NUM_THREADS=1" PROCESSORS ${ranks} TIMEOUT 300)
endforeach()
