add_library(slidebeam_constraints
  moving_support.cpp point_on_frame.cpp prescribed_coordinates.cpp prismatic_guide.cpp
  reaction_sensor.cpp scene_tags.cpp)
target_link_libraries(slidebeam_constraints PUBLIC slidebeam_elements)
