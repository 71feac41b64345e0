# scene: the XML scene format (tinyxml2 stays private to this layer).
slidebeam_layer(scene
  SOURCES analysis_tags.cpp attributes.cpp beam_tags.cpp body_tags.cpp load_tags.cpp loader.cpp marker_tags.cpp
          output_tags.cpp prescribe_tags.cpp sensor_tags.cpp standard_tags.cpp support_tags.cpp tag.cpp
  PUBLIC slidebeam_model
  PRIVATE tinyxml2::tinyxml2)
