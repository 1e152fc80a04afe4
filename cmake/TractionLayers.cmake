# traction_add_layer: one library per layer folder, linked one way.
#
#   traction_add_layer(<name> DIRS <src sub-folders>
#                      [LAYERS <lower traction layers it may use>]
#                      [PUBLIC_DEPS <targets>] [PRIVATE_DEPS <targets>]
#                      [INTERNAL] )
#
# Builds traction_<name> (alias traction::<name>) from every .cpp in the listed
# folders of src/ (no hand-kept source lists). LAYERS are linked PUBLIC and are
# the only traction layers the layer's sources and public headers
# (include/traction/<dir>/) may include: an #include "traction/<layer>/..." or
# "<layer>/..." of any other layer stops the configure step with the file and
# line, so the dependency direction is checked on every build (docs/architecture.md).
# INTERNAL layers (reports, studies) are not exported (with shared libraries
# their .so is installed for the `traction` command); the others are exported
# in the traction CMake package.
set(TRACTION_LAYER_NAMES "" CACHE INTERNAL "")

function(traction_add_layer name)
  cmake_parse_arguments(L "INTERNAL" "" "DIRS;LAYERS;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(_sources)
  set(_checked)
  foreach(_d IN LISTS L_DIRS)
    file(GLOB _s CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${_d}/*.cpp)
    file(GLOB _h CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${_d}/*.hpp
                                   ${PROJECT_SOURCE_DIR}/include/traction/${_d}/*.hpp)
    list(APPEND _sources ${_s})
    list(APPEND _checked ${_s} ${_h})
  endforeach()
  if(NOT _sources)
    message(FATAL_ERROR "traction layer '${name}': no sources in ${L_DIRS}")
  endif()
  traction_check_layer_includes(${name} "${L_LAYERS}" "${_checked}")

  add_library(traction_${name} ${_sources})
  add_library(traction::${name} ALIAS traction_${name})
  set_target_properties(traction_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME traction_${name}
    VERSION ${PROJECT_VERSION} SOVERSION ${TRACTION_SOVERSION})
  target_compile_features(traction_${name} PUBLIC cxx_std_20)
  target_include_directories(traction_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(L_INTERNAL)
    # Internal layers' headers live next to their sources: "report/svg_plot.hpp".
    target_include_directories(traction_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  endif()
  foreach(_l IN LISTS L_LAYERS)
    target_link_libraries(traction_${name} PUBLIC traction::${_l})
  endforeach()
  target_link_libraries(traction_${name} PUBLIC ${L_PUBLIC_DEPS} PRIVATE ${L_PRIVATE_DEPS})
  if(NOT L_INTERNAL)
    install(TARGETS traction_${name} EXPORT tractionTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  elseif(BUILD_SHARED_LIBS)
    # Not part of the package, but the installed `traction` loads it.
    install(TARGETS traction_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
  set(TRACTION_LAYER_NAMES ${TRACTION_LAYER_NAMES} ${name} CACHE INTERNAL "")
endfunction()

# Every quoted include that names a layer must name this layer or one of
# `allowed`. A layer is the first folder of the include path, after
# "traction/" for the public headers.
function(traction_check_layer_includes name allowed files)
  set(_all_layers model mechanics parse sim sweep analysis mpi backends report studies cli)
  set(_ok ${name} ${allowed})
  foreach(_f IN LISTS files)
    file(STRINGS ${_f} _lines)
    set(_n 0)
    foreach(_line IN LISTS _lines)
      math(EXPR _n "${_n} + 1")
      if(_line MATCHES "^[ \t]*#[ \t]*include[ \t]+\"(traction/)?([a-z_]+)/")
        set(_layer ${CMAKE_MATCH_2})
        if(_layer IN_LIST _all_layers AND NOT _layer IN_LIST _ok)
          file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR} ${_f})
          message(FATAL_ERROR "${_rel}:${_n}: layer '${name}' includes layer '${_layer}', "
                              "which it does not link (it may use: ${_ok}; docs/architecture.md)")
        endif()
      endif()
    endforeach()
  endforeach()
endfunction()
