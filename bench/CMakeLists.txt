# Benchmarks: built with the project, never run as tests (bench/run.sh runs them).
add_executable(bench_estimators bench_estimators.cpp)
target_link_libraries(bench_estimators PRIVATE stokeslux_run stokeslux_io CLI11::CLI11)
target_compile_definitions(bench_estimators PRIVATE STOKESLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_reduction bench_reduction.cpp)
target_link_libraries(bench_reduction PRIVATE stokeslux_run stokeslux_io)
target_compile_definitions(bench_reduction PRIVATE STOKESLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
