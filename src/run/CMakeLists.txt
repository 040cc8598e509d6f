find_package(OpenMP REQUIRED)
add_library(stokeslux_run STATIC runner.cpp progress_reporter.cpp camera_render.cpp)
target_link_libraries(stokeslux_run PUBLIC stokeslux_transport fmt::fmt OpenMP::OpenMP_CXX)

stokeslux_layer_tests(run_tests SOURCES runner_test.cpp stopping_test.cpp grid_test.cpp
                      checks_test.cpp LIBS stokeslux_run stokeslux_io)
