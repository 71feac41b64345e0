# core: coordinates, components, state, evaluation types, system, assembly, autodiff,
# markers, time functions, expressions, errors, parallel loops.
slidebeam_layer(core
  SOURCES component.cpp dof_map.cpp expression.cpp marker.cpp sparse_assembler.cpp system.cpp time_function.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::MUPARSER)
