add_library(stokeslux_core STATIC frame.cpp mueller.cpp stokes.cpp)
target_include_directories(stokeslux_core PUBLIC ${PROJECT_SOURCE_DIR}/src)

stokeslux_layer_tests(core_tests
  SOURCES frame_test.cpp mueller_test.cpp stokes_test.cpp rng_test.cpp sampling_test.cpp
          rotation_test.cpp sobol_test.cpp
  LIBS stokeslux_core)
