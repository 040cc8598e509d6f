# Whole scenes against analytic references and against each other: scenes written in the
# scene format (io), run by the runner (run) through every estimator (transport). These
# tests sit above all three layers; the transport layer's own tests build their scenes in
# code (transport/test_support.h) and pull in neither io nor run.
stokeslux_layer_tests(scenario_tests SOURCES local_estimate_test.cpp cross_validation_test.cpp
                      daylight_test.cpp
                      specular_paths_test.cpp direct_test.cpp lights_test.cpp mesh_test.cpp
                      mirror_model_test.cpp materials_scenes_test.cpp
                      examples_test.cpp glare_test.cpp camera_test.cpp
                      detector_independence_test.cpp rqmc_test.cpp
                      shared_near_field_test.cpp
                      LIBS stokeslux_transport stokeslux_run stokeslux_io)
if(STOKESLUX_TESTS)
  target_compile_definitions(scenario_tests PRIVATE STOKESLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
