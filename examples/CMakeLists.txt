# Models written with the C++ API: a library of builders (used by the tests, which
# compare each with its XML scene) and one program per example.
add_library(slidebeam_examples STATIC run_example.cpp sliding_spaghetti.cpp spin_up.cpp vehicle_bridge.cpp)
target_include_directories(slidebeam_examples PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slidebeam_examples PUBLIC slidebeam::slidebeam)
slidebeam_target_options(slidebeam_examples)
foreach(ex sliding_spaghetti spin_up vehicle_bridge)
  add_executable(example_${ex} ${ex}.cpp run_example.cpp)
  target_compile_definitions(example_${ex} PRIVATE SLIDEBEAM_EXAMPLE_MAIN)
  target_include_directories(example_${ex} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(example_${ex} PRIVATE slidebeam::slidebeam)
  slidebeam_target_options(example_${ex})
endforeach()
