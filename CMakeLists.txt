cmake_minimum_required(VERSION 3.25)
project(stokeslux VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(STOKESLUX_WERROR "Treat compiler warnings as errors" ON)
option(STOKESLUX_TESTS "Build the test suite" ON)
option(STOKESLUX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STOKESLUX_FUZZ "Build the libFuzzer targets of tests/fuzz (clang++, with ASan and UBSan)" OFF)
option(STOKESLUX_PYTHON "Build the Python module (import stokeslux; pybind11)" ON)
# The Python module is a shared library made of the layers' static libraries. Not in the
# sanitizer and fuzzing builds: an instrumented module needs the sanitizer runtime loaded
# before the interpreter starts.
if(STOKESLUX_SANITIZE OR STOKESLUX_FUZZ)
  set(STOKESLUX_PYTHON OFF)
endif()
if(STOKESLUX_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Position-independent code lets g++ assume that any global function may be replaced at
  # load time, so it stops inlining them across a file: 3.5 % of the backward estimator's
  # speed in the office. Nothing is ever interposed here, so say so.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

add_compile_options(-Wall -Wextra)
if(STOKESLUX_WERROR)
  add_compile_options(-Werror)
endif()
if(STOKESLUX_SANITIZE)
  # Every undefined behaviour the sanitizer finds stops the test that met it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STOKESLUX_FUZZ)
  # Coverage for libFuzzer in every library; only the fuzz targets link its main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

if(STOKESLUX_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

# Adds a GoogleTest executable for one layer; its tests sit beside the sources they test.
function(stokeslux_layer_tests name)
  if(STOKESLUX_TESTS)
    cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
    if(STOKESLUX_SANITIZE)
      target_compile_definitions(${name} PRIVATE STOKESLUX_SANITIZED_TESTS)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# One static library per layer (docs/development.md); each links only the layers above it.
add_subdirectory(src/core)
add_subdirectory(src/optics)
add_subdirectory(src/scene)
add_subdirectory(src/results)
add_subdirectory(src/io)
add_subdirectory(src/transport)
add_subdirectory(src/run)
add_subdirectory(src/cli)
add_subdirectory(src/scenarios)
if(STOKESLUX_PYTHON)
  add_subdirectory(src/python)
endif()

# Formatting is part of the suite, so CI fails on unformatted code.
find_program(CLANG_FORMAT clang-format)
if(STOKESLUX_TESTS AND CLANG_FORMAT)
  file(GLOB_RECURSE STOKESLUX_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp
       ${PROJECT_SOURCE_DIR}/src/*.h ${PROJECT_SOURCE_DIR}/bench/*.cpp
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h)
  add_test(NAME clang_format COMMAND ${CLANG_FORMAT} --dry-run -Werror ${STOKESLUX_SOURCES})
endif()
if(STOKESLUX_TESTS)
  # summary.md's conclusions follow from its numbers (tools/paper_summary.py).
  add_test(NAME paper_summary COMMAND /usr/bin/python3
           ${PROJECT_SOURCE_DIR}/tools/paper_summary_test.py)
  # The plotting tools' files are replaced safely (tools/atomic_file.py).
  add_test(NAME tools_atomic_file COMMAND /usr/bin/python3
           ${PROJECT_SOURCE_DIR}/tools/atomic_file_test.py)
  # Every file of tests/bad_inputs is refused with its message, exit 2 and no output, in
  # bounded memory and time.
  add_test(NAME bad_inputs COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/bad_inputs/run.py
           $<TARGET_FILE:stokeslux> $<$<BOOL:${STOKESLUX_SANITIZE}>:--sanitized>)
endif()
# Under mpirun (tests/mpi/mpi_test.py): ranks and threads give the same numbers, a sweep,
# SIGTERM to every rank and to one, errors. Not in the sanitizer build: OpenMPI's own allocations
# would be reported as leaks.
find_program(MPIRUN mpirun)
if(STOKESLUX_TESTS AND STOKESLUX_HAVE_MPI AND MPIRUN AND NOT STOKESLUX_SANITIZE)
  foreach(case ranks sweep sigterm sigterm_one errors)
    add_test(NAME mpi_${case} COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/mpi/mpi_test.py
             $<TARGET_FILE:stokeslux> ${PROJECT_SOURCE_DIR} ${case})
    # Each starts several ranks on the CI's two cores.
    set_tests_properties(mpi_${case} PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
  endforeach()
endif()
if(STOKESLUX_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(bench)
endif()
