# apps: the command-line program (run, check) and its run.json and progress bars.
add_library(slidebeam_cli STATIC memory_limit.cpp progress.cpp run.cpp stop_signal.cpp
  study/plan.cpp study/reduction.cpp study/study.cpp study/study_mpi.cpp)
target_include_directories(slidebeam_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slidebeam_cli PUBLIC slidebeam_scene)
slidebeam_target_options(slidebeam_cli)
# Studies across machines: MPI when found (cmake/Dependencies.cmake); locally otherwise.
if(MPI_CXX_FOUND)
  set_source_files_properties(study/study_mpi.cpp PROPERTIES COMPILE_DEFINITIONS SLIDEBEAM_WITH_MPI)
  target_link_libraries(slidebeam_cli PUBLIC MPI::MPI_CXX)
endif()

add_executable(slidebeam main.cpp)
target_link_libraries(slidebeam PRIVATE slidebeam_cli CLI11::CLI11)
slidebeam_target_options(slidebeam)
# The build produces build/slidebeam (the interface other tools rely on).
set_target_properties(slidebeam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
