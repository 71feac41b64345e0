# elements: beams, bodies, loads and force elements (no XML).
slidebeam_layer(elements
  SOURCES beam2d.cpp beam_ge2d.cpp beam_point.cpp beam_section.cpp beam_sensor.cpp body_sensor.cpp
          point_mass2d.cpp rigid_body2d.cpp sliding_beam2d.cpp sliding_beam_topology.cpp sliding_element.cpp stretched_transfer.cpp
          forces/spring_damper.cpp
          loads/body_load.cpp loads/distributed_load.cpp loads/point_load.cpp
  PUBLIC slidebeam_output)
if(OpenMP_CXX_FOUND)
  target_link_libraries(slidebeam_elements PUBLIC OpenMP::OpenMP_CXX)
endif()
