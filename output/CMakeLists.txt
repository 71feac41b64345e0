# output: sensors, energy account, sensors.csv and the ParaView series, drawing.
slidebeam_layer(output
  SOURCES csv_reader.cpp csv_writer.cpp drawing.cpp energy_account.cpp output.cpp partial_file.cpp reaction_filter.cpp
          reaction_sensor.cpp sensor_table.cpp vtk_series_writer.cpp
  PUBLIC slidebeam_core)

# VTK's XML readers (tests read every written series back) in exactly one translation
# unit; not installed.
if(SLIDEBEAM_TESTS)
  add_library(slidebeam_vtk STATIC vtk_reader.cpp)
  target_include_directories(slidebeam_vtk PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(slidebeam_vtk PRIVATE VTK::IOXML VTK::CommonDataModel)
  slidebeam_target_options(slidebeam_vtk)
endif()
