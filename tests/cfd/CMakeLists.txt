overtake_test(cfd
  SOURCES
    test_ambient_wind.cpp
    test_body_motion_3d.cpp
    test_checkpoint.cpp
    test_communicator.cpp
    test_grid_outline.cpp
    test_taylor_green.cpp
    test_three_d.cpp
    test_immersed_body.cpp
    test_row_product.cpp
    test_surface.cpp
    test_turbulence.cpp
  LIBRARIES overtake_cfd)
