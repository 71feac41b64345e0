# Google Benchmark programs: built, never run by the tests (bench/run.sh runs them).
add_library(slidebeam_bench_support STATIC bench_support.cpp)
target_include_directories(slidebeam_bench_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(slidebeam_bench_support PUBLIC SLIDEBEAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(slidebeam_bench_support PUBLIC slidebeam_cli benchmark::benchmark)
foreach(b bench_kernels bench_newton bench_runs)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE slidebeam_bench_support benchmark::benchmark_main)
endforeach()
