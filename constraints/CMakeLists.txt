# constraints: prescribed motion, supports, guides, joints (no XML).
slidebeam_layer(constraints
  SOURCES boundary_reaction_term.cpp frame.cpp joint.cpp moving_support.cpp point_on_frame.cpp
          prescribed_coordinates.cpp prismatic_guide.cpp prismatic_guide_topology.cpp
  PUBLIC slidebeam_elements)
