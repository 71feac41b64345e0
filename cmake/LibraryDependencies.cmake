# The libraries slidebeam's own libraries link to (Debian 12 packages). Used by the
# build and installed with the package, where slidebeamConfig.cmake includes it so that
# a consumer gets the same imported targets.
# Inside slidebeamConfig.cmake a missing dependency makes find_package(slidebeam) fail
# with a message; in the build itself it is an error.
include(CMakeFindDependencyMacro)
macro(slidebeam_dependency)
  if(CMAKE_FIND_PACKAGE_NAME STREQUAL "slidebeam")
    find_dependency(${ARGV})
  else()
    find_package(${ARGV} REQUIRED)
  endif()
endmacro()
slidebeam_dependency(Eigen3 3.4 NO_MODULE)
slidebeam_dependency(tinyxml2)
slidebeam_dependency(PkgConfig)
if(NOT TARGET PkgConfig::MUPARSER)
  pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET GLOBAL muparser)
endif()

# SuiteSparse 5.12 ships no CMake config: locate the libraries directly.
if(NOT TARGET SuiteSparse::solvers)
  find_path(SUITESPARSE_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
  set(_ss_libs)
  foreach(lib klu btf amd colamd umfpack suitesparseconfig)
    find_library(SUITESPARSE_${lib}_LIBRARY NAMES ${lib} REQUIRED)
    list(APPEND _ss_libs ${SUITESPARSE_${lib}_LIBRARY})
  endforeach()
  add_library(SuiteSparse::solvers INTERFACE IMPORTED GLOBAL)
  set_target_properties(SuiteSparse::solvers PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${SUITESPARSE_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${_ss_libs}")
endif()

# OpenMP (GCC's libgomp) parallelizes element loops of large meshes; optional.
if(NOT DEFINED SLIDEBEAM_OPENMP)
  set(SLIDEBEAM_OPENMP ON)
endif()
if(SLIDEBEAM_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
endif()
