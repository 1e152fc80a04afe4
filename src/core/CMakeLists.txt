# traction::core: the engine-free model, force laws, sensors, devices, trial
# runner and file I/O. Depends on Eigen, urdfdom and tinyxml2 only.
file(GLOB TRACTION_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(traction_core ${TRACTION_CORE_SOURCES})
add_library(traction::core ALIAS traction_core)
set_target_properties(traction_core PROPERTIES EXPORT_NAME core OUTPUT_NAME traction_core)
target_include_directories(traction_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(traction_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2)
target_compile_definitions(traction_core PRIVATE
  TRACTION_SOURCE_MODELS_DIR="${TRACTION_SOURCE_MODELS_DIR}"
  TRACTION_INSTALL_MODELS_DIR="${TRACTION_INSTALL_MODELS_DIR}")
install(TARGETS traction_core EXPORT tractionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
