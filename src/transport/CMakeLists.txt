add_library(stokeslux_transport STATIC estimator_factory.cpp local_estimate.cpp backward_walk.cpp
                                       backward.cpp complete.cpp direct.cpp forward_walk.cpp)
target_link_libraries(stokeslux_transport PUBLIC stokeslux_results)

stokeslux_layer_tests(transport_tests SOURCES local_estimate_test.cpp cross_validation_test.cpp
                      specular_paths_test.cpp direct_test.cpp lights_test.cpp mesh_test.cpp
                      mirror_model_test.cpp materials_scenes_test.cpp
                      examples_test.cpp
                      LIBS stokeslux_transport
                      stokeslux_run stokeslux_io)
if(STOKESLUX_TESTS)
  target_compile_definitions(transport_tests PRIVATE STOKESLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
