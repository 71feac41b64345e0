# solvers: linear solvers, Newton, statics, time integration, analyses (no scene, no
# element types: they see a System).
slidebeam_layer(solvers
  SOURCES analysis.cpp initial_conditions.cpp newton.cpp sparse_direct_solvers.cpp static_solver.cpp
          time_integrator.cpp
  PUBLIC slidebeam_output
  PRIVATE SuiteSparse::solvers)
