# Finds every third-party library from Debian 12 packages (see scripts/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

# SuiteSparse 5.12 ships no CMake config: locate the libraries directly.
find_path(SUITESPARSE_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
set(_ss_libs)
foreach(lib klu btf amd colamd umfpack suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY NAMES ${lib} REQUIRED)
  list(APPEND _ss_libs ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
add_library(SuiteSparse::solvers INTERFACE IMPORTED)
set_target_properties(SuiteSparse::solvers PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${SUITESPARSE_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${_ss_libs}")

# VTK: ParaView's own VTK (paraview-dev) so that python3-paraview (pvbatch) can coexist.
if(NOT VTK_DIR AND EXISTS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
  set(VTK_DIR /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
endif()
find_package(VTK REQUIRED COMPONENTS IOXML CommonDataModel)

if(SLIDEBEAM_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SLIDEBEAM_BENCH)
  find_package(benchmark REQUIRED)
endif()

# OpenMP (GCC's libgomp) parallelizes element loops of large meshes; optional.
option(SLIDEBEAM_OPENMP "Parallel element loops with OpenMP when available" ON)
if(SLIDEBEAM_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
endif()
