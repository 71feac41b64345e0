# Finds every third-party library from Debian 12 packages (see scripts/install-deps.sh).
option(SLIDEBEAM_OPENMP "Parallel element loops with OpenMP when available" ON)
include(LibraryDependencies)
find_package(CLI11 REQUIRED)
# Studies across machines (slidebeam study under mpirun/srun): Open MPI when found.
option(SLIDEBEAM_MPI "Distribute studies over MPI ranks when MPI is found" ON)
if(SLIDEBEAM_MPI)
  find_package(MPI COMPONENTS CXX)
endif()

# VTK: ParaView's own VTK (paraview-dev) so that python3-paraview (pvbatch) can coexist.
# Only the tests read the series back through VTK (one translation unit).
if(SLIDEBEAM_TESTS)
  if(NOT VTK_DIR AND EXISTS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
    set(VTK_DIR /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
  endif()
  find_package(VTK REQUIRED COMPONENTS IOXML CommonDataModel)
  find_package(GTest REQUIRED)
endif()
if(SLIDEBEAM_BENCH)
  find_package(benchmark REQUIRED)
endif()
