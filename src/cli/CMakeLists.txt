add_library(stokeslux_cli STATIC fresnel_command.cpp)
target_link_libraries(stokeslux_cli PUBLIC stokeslux_io CLI11::CLI11)

add_executable(stokeslux main.cpp)
target_link_libraries(stokeslux PRIVATE stokeslux_cli)

stokeslux_layer_tests(cli_tests SOURCES fresnel_command_test.cpp LIBS stokeslux_cli)
if(STOKESLUX_TESTS)
  add_dependencies(cli_tests stokeslux)
  target_compile_definitions(cli_tests PRIVATE STOKESLUX_EXE="$<TARGET_FILE:stokeslux>")
endif()
