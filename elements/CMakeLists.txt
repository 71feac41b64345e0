add_library(slidebeam_elements
  beam2d.cpp beam_ge2d.cpp beam_point.cpp beam_section.cpp beam_sensor.cpp body_sensor.cpp point_mass2d.cpp rigid_body2d.cpp
  scene_helpers.cpp scene_tags.cpp sliding_beam2d.cpp sliding_element.cpp
  loads/body_load.cpp loads/distributed_load.cpp loads/point_load.cpp)
target_link_libraries(slidebeam_elements PUBLIC slidebeam_core)
if(OpenMP_CXX_FOUND)
  target_link_libraries(slidebeam_elements PUBLIC OpenMP::OpenMP_CXX)
endif()
