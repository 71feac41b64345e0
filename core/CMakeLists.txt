add_library(slidebeam_core
  autodiff.h component.h errors.h state.h
  dof_map.cpp drawing.cpp expression.cpp sparse_assembler.cpp system.cpp time_function.cpp)
target_include_directories(slidebeam_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slidebeam_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::MUPARSER)
