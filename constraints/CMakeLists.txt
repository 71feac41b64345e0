add_library(slidebeam_constraints
  boundary_reaction_term.cpp frame.cpp joint.cpp marker.cpp moving_support.cpp spring_damper.cpp point_on_frame.cpp prescribed_coordinates.cpp prismatic_guide.cpp
  reaction_sensor.cpp scene_tags.cpp)
target_link_libraries(slidebeam_constraints PUBLIC slidebeam_elements)
