add_library(stokeslux_cli STATIC interrupt.cpp fresnel_command.cpp light_table.cpp check_command.cpp run_command.cpp sweep_command.cpp
                                 run_options.cpp results_table.cpp python_tool.cpp mpi_job.cpp)
target_link_libraries(stokeslux_cli PUBLIC stokeslux_run stokeslux_io CLI11::CLI11)
target_compile_definitions(stokeslux_cli PRIVATE STOKESLUX_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

add_executable(stokeslux main.cpp)
target_link_libraries(stokeslux PRIVATE stokeslux_cli)
install(TARGETS stokeslux RUNTIME DESTINATION bin)
# The plotting scripts `run --out`, `sweep` and `check` draw their pictures with.
install(FILES ${PROJECT_SOURCE_DIR}/tools/plot_camera.py ${PROJECT_SOURCE_DIR}/tools/plot_grid.py
              ${PROJECT_SOURCE_DIR}/tools/plot_models.py ${PROJECT_SOURCE_DIR}/tools/plot_scene.py
              ${PROJECT_SOURCE_DIR}/tools/plot_sweep.py ${PROJECT_SOURCE_DIR}/tools/atomic_file.py
        DESTINATION share/stokeslux/tools)

stokeslux_layer_tests(cli_tests SOURCES fresnel_command_test.cpp run_command_test.cpp
                      sweep_command_test.cpp regression_test.cpp check_command_test.cpp
                      camera_output_test.cpp interrupt_test.cpp
                      LIBS stokeslux_cli)
if(STOKESLUX_TESTS)
  add_dependencies(cli_tests stokeslux)
  target_compile_definitions(cli_tests PRIVATE STOKESLUX_EXE="$<TARGET_FILE:stokeslux>"
                             STOKESLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
