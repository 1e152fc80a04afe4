# The physics backends, and traction::backends, which registers those built.
set(_builtin_defs)
if(TRACTION_WITH_BULLET)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
  add_subdirectory(bullet)
  set(TRACTION_BULLET_VERSION "${BULLET_VERSION}" PARENT_SCOPE)  # for the provenance
  list(APPEND _builtin_defs TRACTION_HAVE_BULLET=1)
endif()
if(TRACTION_WITH_ODE)
  pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
  add_subdirectory(ode)
  set(TRACTION_ODE_VERSION "${ODE_VERSION}" PARENT_SCOPE)
  list(APPEND _builtin_defs TRACTION_HAVE_ODE=1)
endif()
if(TRACTION_WITH_SIMBODY)
  find_package(Simbody REQUIRED)
  add_subdirectory(simbody)
  set(TRACTION_SIMBODY_VERSION "${Simbody_VERSION}" PARENT_SCOPE)
  list(APPEND _builtin_defs TRACTION_HAVE_SIMBODY=1)
endif()

add_library(traction_backends builtin_backends.cpp)
add_library(traction::backends ALIAS traction_backends)
set_target_properties(traction_backends PROPERTIES EXPORT_NAME backends
  VERSION ${PROJECT_VERSION} SOVERSION ${TRACTION_SOVERSION})
target_link_libraries(traction_backends PUBLIC traction::sim)
target_compile_definitions(traction_backends PRIVATE ${_builtin_defs})
if(TRACTION_WITH_BULLET)
  target_link_libraries(traction_backends PUBLIC traction::bullet)
endif()
if(TRACTION_WITH_ODE)
  target_link_libraries(traction_backends PUBLIC traction::ode)
endif()
if(TRACTION_WITH_SIMBODY)
  # Not linked: loaded on demand from lib/traction/ (simbody/simbody_plugin.cpp).
  add_dependencies(traction_backends traction_simbody_plugin)
  target_compile_definitions(traction_backends PRIVATE
    TRACTION_SIMBODY_PLUGIN_NAME="$<TARGET_FILE_NAME:traction_simbody_plugin>"
    TRACTION_SIMBODY_PLUGIN_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/traction/$<TARGET_FILE_NAME:traction_simbody_plugin>")
  target_link_libraries(traction_backends PRIVATE ${CMAKE_DL_LIBS})
endif()
install(TARGETS traction_backends EXPORT tractionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The adapters see the core's model, mechanics and sim layers, nothing above.
file(GLOB_RECURSE _backend_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
traction_check_layer_includes(backends "model;mechanics;sim" "${_backend_files}")
