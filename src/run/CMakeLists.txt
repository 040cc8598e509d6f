find_package(OpenMP REQUIRED)
add_library(stokeslux_run STATIC runner.cpp progress_reporter.cpp checks.cpp)
target_link_libraries(stokeslux_run PUBLIC stokeslux_transport stokeslux_io OpenMP::OpenMP_CXX)

stokeslux_layer_tests(run_tests SOURCES runner_test.cpp stopping_test.cpp grid_test.cpp
                      checks_test.cpp LIBS stokeslux_run)
