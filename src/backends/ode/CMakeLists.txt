# traction::ode: the ODE 0.16 adapter (double precision, dWorldStep).
# PkgConfig::ODE is found by the parent (src/backends/CMakeLists.txt).
add_library(traction_ode
  ode_backend.cpp
  ode_library.cpp
  ode_chain.cpp
  ode_realisation.cpp
  ode_simulation.cpp)
add_library(traction::ode ALIAS traction_ode)
set_target_properties(traction_ode PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${TRACTION_SOVERSION})
set_target_properties(traction_ode PROPERTIES EXPORT_NAME ode OUTPUT_NAME traction_ode)
target_link_libraries(traction_ode PUBLIC traction::sim PRIVATE PkgConfig::ODE)
install(TARGETS traction_ode EXPORT tractionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
