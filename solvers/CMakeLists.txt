add_library(slidebeam_solvers
  analysis.cpp initial_conditions.cpp newton.cpp sparse_direct_solvers.cpp static_solver.cpp time_integrator.cpp)
target_link_libraries(slidebeam_solvers PUBLIC slidebeam_core PRIVATE SuiteSparse::solvers)
