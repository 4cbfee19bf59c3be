overtake_test(training
  SOURCES
    test_dmd.cpp
    test_pod.cpp
    test_quasi_steady_fit.cpp
    test_snapshots.cpp
    test_multifidelity.cpp
    test_train.cpp
  LIBRARIES overtake_training)
