add_library(stokeslux_optics STATIC fresnel.cpp polarizers.cpp interaction.cpp material.cpp
                                    dielectric_lobe.cpp thin_dielectric_lobe.cpp sheet_lobe.cpp
                                    ggx_lobe.cpp coated_base_lobe.cpp metals.cpp)
target_link_libraries(stokeslux_optics PUBLIC stokeslux_core)

stokeslux_layer_tests(optics_tests
  SOURCES fresnel_test.cpp polarizers_test.cpp interaction_test.cpp material_test.cpp
          two_mirror_test.cpp realizability_test.cpp jones_oracle_test.cpp
          adjoint_test.cpp transmission_oracle_test.cpp lobes_test.cpp
  LIBS stokeslux_optics)
