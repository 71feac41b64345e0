# solvers: linear solvers, Newton, statics, time integration, analyses (no scene, no
# element types: they see a System).
slidebeam_layer(solvers
  SOURCES analysis.cpp block_tridiagonal_lu.cpp bordered_band_solver.cpp eigen_analysis.cpp eigen_solver.cpp initial_conditions.cpp linearization.cpp newton.cpp path_following.cpp sparse_direct_solvers.cpp static_solver.cpp
          step_predictor.cpp time_integrator.cpp
  PUBLIC slidebeam_output
  PRIVATE SuiteSparse::solvers)
# Spectra (libspectra-dev, header-only): the Arnoldi iteration of the eigen analysis,
# private to eigen_solver.cpp, so neither installed headers nor consumers need it.
find_path(SPECTRA_INCLUDE_DIR Spectra/GenEigsSolver.h REQUIRED)
target_include_directories(slidebeam_solvers PRIVATE ${SPECTRA_INCLUDE_DIR})
