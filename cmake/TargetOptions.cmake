# Compile and link options of slidebeam's own targets, set per target (nothing global,
# nothing exported: a consumer of the installed package gets none of them).
function(slidebeam_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wno-unused-parameter)
  if(SLIDEBEAM_NATIVE AND SLIDEBEAM_HAS_MARCH_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
  if(SLIDEBEAM_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(SLIDEBEAM_ASAN)
    target_compile_options(${target} PRIVATE -fsanitize=address -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address)
  endif()
  if(SLIDEBEAM_UBSAN)
    target_compile_options(${target} PRIVATE -fsanitize=undefined -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=undefined)
  endif()
endfunction()

# A library of one layer: sources, its own folder as include directory while building
# and include/slidebeam once installed, and the alias slidebeam::<name>.
function(slidebeam_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(slidebeam_${name} STATIC ${L_SOURCES})
  add_library(slidebeam::${name} ALIAS slidebeam_${name})
  set_target_properties(slidebeam_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  # Each layer publishes only its own folder: build/layers/<name>/<name> links to it.
  # A layer therefore sees its own headers and those of the layers it links, and an
  # include that runs upwards does not compile (tools/check_layers.sh says why).
  set(_dir ${PROJECT_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${_dir})
  if(NOT EXISTS ${_dir}/${name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${name} ${_dir}/${name} SYMBOLIC)
  endif()
  target_include_directories(slidebeam_${name} PUBLIC
    $<BUILD_INTERFACE:${_dir}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slidebeam>)
  target_compile_features(slidebeam_${name} PUBLIC cxx_std_20)
  target_link_libraries(slidebeam_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
  slidebeam_target_options(slidebeam_${name})
  set_property(GLOBAL APPEND PROPERTY SLIDEBEAM_LAYERS slidebeam_${name})
endfunction()
