add_library(stokeslux_transport STATIC estimator_factory.cpp local_estimate.cpp light_vertices.cpp backward_walk.cpp
                                       exact_direct.cpp
                                       backward.cpp complete.cpp direct.cpp forward_walk.cpp)
target_link_libraries(stokeslux_transport PUBLIC stokeslux_results)

# Scenes built in code and histories traced here (test_support.h): neither io nor run.
# Whole scenes from scene files, through the runner, are tested in src/scenarios.
stokeslux_layer_tests(transport_tests SOURCES estimators_test.cpp LIBS stokeslux_transport)
