# libFuzzer targets (STOKESLUX_FUZZ=ON, clang++ only): each feeds arbitrary bytes to one
# reader of user input. A reader may refuse the bytes with InputError; anything else (a
# crash, a sanitizer report, another exception, a leak of time or memory) is a bug.
# tests/fuzz/run.sh builds them and runs each for a given time.
foreach(target scene obj ies ldt)
  add_executable(fuzz_${target} ${target}_fuzzer.cpp)
  target_link_libraries(fuzz_${target} PRIVATE stokeslux_io)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE
                             STOKESLUX_FUZZ_FILES="${CMAKE_CURRENT_SOURCE_DIR}/files")
endforeach()
