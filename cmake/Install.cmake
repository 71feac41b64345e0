# cmake --install: headers under include/slidebeam/<layer>/, the layer libraries, the
# slidebeam program, and slidebeamConfig.cmake with the namespaced targets
# slidebeam::slidebeam (the C++ API), slidebeam::scene (the XML format) and one per
# layer (slidebeam::core, ::output, ::elements, ::constraints, ::solvers, ::model).
include(CMakePackageConfigHelpers)
get_property(_layers GLOBAL PROPERTY SLIDEBEAM_LAYERS)
install(TARGETS ${_layers} slidebeam_all EXPORT slidebeamTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slidebeam)
install(TARGETS slidebeam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer core output elements constraints solvers model scene)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slidebeam/${layer}
    FILES_MATCHING PATTERN "*.h" PATTERN "vtk_reader.h" EXCLUDE)
endforeach()
set(_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/slidebeam)
install(EXPORT slidebeamTargets NAMESPACE slidebeam:: DESTINATION ${_cmakedir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/slidebeamConfig.cmake.in
  ${PROJECT_BINARY_DIR}/slidebeamConfig.cmake INSTALL_DESTINATION ${_cmakedir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/slidebeamConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/slidebeamConfig.cmake ${PROJECT_BINARY_DIR}/slidebeamConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/LibraryDependencies.cmake DESTINATION ${_cmakedir})
