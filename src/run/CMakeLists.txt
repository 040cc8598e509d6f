find_package(OpenMP REQUIRED)
# MPI (Debian's openmpi-bin and libopenmpi-dev): on where found; without it every run is
# one process and mpirun is refused.
option(STOKESLUX_MPI "Share histories between MPI ranks (mpirun)" ON)
if(STOKESLUX_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
set(STOKESLUX_HAVE_MPI ${MPI_CXX_FOUND} PARENT_SCOPE)
if(STOKESLUX_MPI AND MPI_CXX_FOUND)
  set(team_source mpi_team.cpp)
else()
  set(team_source no_mpi_team.cpp)
endif()
add_library(stokeslux_run STATIC runner.cpp thread_start.cpp progress_reporter.cpp camera_render.cpp team.cpp chunk_merger.cpp estimator_choice.cpp
                                ${team_source} run_state.cpp checkpoint.cpp)
target_link_libraries(stokeslux_run PUBLIC stokeslux_transport stokeslux_io fmt::fmt OpenMP::OpenMP_CXX)
target_compile_definitions(stokeslux_run PRIVATE STOKESLUX_VERSION="${PROJECT_VERSION}")
if(STOKESLUX_MPI AND MPI_CXX_FOUND)
  target_link_libraries(stokeslux_run PRIVATE MPI::MPI_CXX)
endif()

stokeslux_layer_tests(run_tests SOURCES runner_test.cpp stopping_test.cpp grid_test.cpp
                      checks_test.cpp checkpoint_test.cpp estimator_choice_test.cpp
                      LIBS stokeslux_run stokeslux_io)
