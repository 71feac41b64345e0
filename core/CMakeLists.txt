add_library(slidebeam_core
  autodiff.h component.h errors.h state.h sensor.h energy_sensor.h
  csv_writer.cpp dof_map.cpp drawing.cpp energy_account.cpp expression.cpp output.cpp
  sparse_assembler.cpp system.cpp time_function.cpp vtk_series_writer.cpp
  scene/core_tags.cpp scene/loader.cpp scene/tag.cpp)
target_include_directories(slidebeam_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slidebeam_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::MUPARSER tinyxml2::tinyxml2)

# VTK (its XML readers, for tests and checks) is confined to this one translation unit.
add_library(slidebeam_vtk vtk_reader.cpp)
target_include_directories(slidebeam_vtk PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slidebeam_vtk PRIVATE VTK::IOXML VTK::CommonDataModel)
