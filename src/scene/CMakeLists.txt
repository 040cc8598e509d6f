add_library(stokeslux_scene STATIC shapes.cpp scene.cpp portals.cpp light_tree.cpp luminous_openings.cpp detectors.cpp lights.cpp photometry.cpp
                                  mesh.cpp mesh_accelerator.cpp mirror_plane.cpp
                                  mirror_tree.cpp candidate_grid.cpp
                                  reweighted_model.cpp mirror_model.cpp
                                  light_report.cpp scene_check.cpp glare.cpp
                                  camera.cpp sky.cpp sun_position.cpp specular_chains.cpp)
find_package(embree 3 REQUIRED)
target_link_libraries(stokeslux_scene PUBLIC stokeslux_optics PRIVATE embree fmt::fmt)

stokeslux_layer_tests(scene_tests SOURCES shapes_test.cpp scene_test.cpp light_tree_test.cpp sky_test.cpp portals_test.cpp
                      sun_position_test.cpp LIBS stokeslux_scene)
