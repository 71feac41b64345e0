# model: the C++ model-building API (Model: components, sensors, analyses, run).
slidebeam_layer(model
  SOURCES model.cpp
  PUBLIC slidebeam_constraints slidebeam_solvers)

# slidebeam::slidebeam: everything a program needs to build and run models in C++.
add_library(slidebeam_all INTERFACE)
add_library(slidebeam::slidebeam ALIAS slidebeam_all)
set_target_properties(slidebeam_all PROPERTIES EXPORT_NAME slidebeam)
target_link_libraries(slidebeam_all INTERFACE slidebeam_model)
