overtake_test(coupled
  SOURCES
    test_calibrate.cpp
    test_campaign.cpp
    test_checkpoint.cpp
    test_coupled_run.cpp
    test_geometry.cpp
    test_overtaking_3d.cpp
    test_single_body.cpp
  LIBRARIES overtake_coupled overtake_training overtake_runtime overtake_verify)
