# The tests' main (tests/common/test_main.cpp): a scratch folder per test process, removed when
# its tests pass.
add_library(overtake_test_main STATIC common/test_main.cpp)
target_link_libraries(overtake_test_main PUBLIC GTest::gtest)
overtake_warnings(overtake_test_main)

# One GoogleTest executable per module, each test labelled with its module for `ctest -L`.
function(overtake_test module)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(test_${module} ${ARG_SOURCES})
  target_link_libraries(test_${module} PRIVATE ${ARG_LIBRARIES} overtake_test_main)
  target_include_directories(test_${module} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(test_${module} PRIVATE
    OVERTAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OVERTAKE_BINARY="$<TARGET_FILE:overtake>")
  overtake_warnings(test_${module})
  # One OpenMP thread per test process unless a test asks for more (FlowOptions::threads, the
  # 1-against-2-thread checks): ctest runs one test per core, and two spinning OpenMP teams on two
  # cores slowed a 14 s test to 219 s when the box was shared.
  gtest_discover_tests(test_${module} PROPERTIES LABELS ${module} ENVIRONMENT "OMP_NUM_THREADS=1" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(foundation)
add_subdirectory(vehicle)
add_subdirectory(cfd)
add_subdirectory(exchange)
add_subdirectory(rom)
add_subdirectory(training)
add_subdirectory(coupled)
add_subdirectory(runtime)
add_subdirectory(verification)
add_subdirectory(reliability)
add_subdirectory(design)
add_subdirectory(serve)
if(OVERTAKE_MPI)
  add_subdirectory(parallel)
endif()

# The Python module's tests (pytest), label python.
if(OVERTAKE_PYTHON)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OVERTAKE_SOURCE_DIR=${PROJECT_SOURCE_DIR};OVERTAKE_BINARY=$<TARGET_FILE:overtake>;OMP_NUM_THREADS=1")
endif()
