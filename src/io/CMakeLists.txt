add_library(stokeslux_io STATIC ior_text.cpp)
target_link_libraries(stokeslux_io PUBLIC stokeslux_optics fmt::fmt)

stokeslux_layer_tests(io_tests SOURCES ior_text_test.cpp LIBS stokeslux_io)
