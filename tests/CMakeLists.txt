include(GoogleTest)
add_library(slidebeam_test_support STATIC support/finite_difference.cpp support/random_state.cpp)
target_include_directories(slidebeam_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slidebeam_test_support PUBLIC slidebeam_constraints slidebeam_solvers GTest::gtest)

file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS unit/test_*.cpp)
add_executable(unit_tests ${UNIT_SOURCES})
target_link_libraries(unit_tests PRIVATE slidebeam_test_support GTest::gtest_main)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)
