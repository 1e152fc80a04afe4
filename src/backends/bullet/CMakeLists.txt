# traction::bullet: the Bullet adapter (btMultiBody, double precision).
# Links PkgConfig::BULLET (bullet-float64, found by ../CMakeLists.txt): it
# carries -DBT_USE_DOUBLE_PRECISION and the -float64 libraries together, which
# must never be mixed with the single-precision set (docs/engines.md, "Bullet").
add_library(traction_bullet
  bullet_backend.cpp
  bullet_simulation.cpp
  multibody_builder.cpp
  implicit_step.cpp
  load_application.cpp
  state_readback.cpp
  substep_rule.cpp)
add_library(traction::bullet ALIAS traction_bullet)
set_target_properties(traction_bullet PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${TRACTION_SOVERSION})
set_target_properties(traction_bullet PROPERTIES EXPORT_NAME bullet OUTPUT_NAME traction_bullet)
target_link_libraries(traction_bullet PUBLIC traction::sim PkgConfig::BULLET)
install(TARGETS traction_bullet EXPORT tractionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
