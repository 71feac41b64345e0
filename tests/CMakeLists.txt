include(GoogleTest)
add_library(slidebeam_test_support STATIC
  support/axial_rod_exact.cpp support/elastica.cpp support/finite_difference.cpp
  support/dense_csc.cpp support/model_run.cpp support/random_state.cpp support/scene_fixture.cpp
  extension/ground_spring.cpp support/cli_run.cpp)
target_include_directories(slidebeam_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(slidebeam_test_support PUBLIC SLIDEBEAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SLIDEBEAM_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(slidebeam_test_support PUBLIC slidebeam_cli slidebeam_vtk GTest::gtest)
slidebeam_target_options(slidebeam_test_support)

file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS unit/test_*.cpp)
add_executable(unit_tests ${UNIT_SOURCES})
target_link_libraries(unit_tests PRIVATE slidebeam_test_support GTest::gtest_main)
slidebeam_target_options(unit_tests)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

file(GLOB INTEGRATION_SOURCES CONFIGURE_DEPENDS integration/test_*.cpp)
add_executable(integration_tests ${INTEGRATION_SOURCES})
target_link_libraries(integration_tests PRIVATE slidebeam_test_support slidebeam_examples GTest::gtest_main)
if(MPI_CXX_FOUND)
  target_compile_definitions(integration_tests PRIVATE SLIDEBEAM_TEST_MPI SLIDEBEAM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
slidebeam_target_options(integration_tests)
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 900)

if(SLIDEBEAM_FUZZ)
  add_executable(fuzz_scene_loader fuzz/fuzz_scene_loader.cpp)
  target_link_libraries(fuzz_scene_loader PRIVATE slidebeam_cli)
  slidebeam_target_options(fuzz_scene_loader)
  target_link_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer)
endif()
