add_library(slidebeam_cli progress.cpp register_all.cpp run.cpp)
target_link_libraries(slidebeam_cli PUBLIC slidebeam_constraints slidebeam_solvers)

add_executable(slidebeam main.cpp)
target_link_libraries(slidebeam PRIVATE slidebeam_cli CLI11::CLI11)
# design.md: the build produces build/slidebeam
set_target_properties(slidebeam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
