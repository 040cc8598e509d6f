add_library(stokeslux_transport STATIC estimator_factory.cpp local_estimate.cpp)
target_link_libraries(stokeslux_transport PUBLIC stokeslux_scene)

stokeslux_layer_tests(transport_tests SOURCES local_estimate_test.cpp LIBS stokeslux_transport
                      stokeslux_run)
