# traction::core: the engine-free model, force laws, sensors, devices, trial
# runner, file I/O and calibration. Depends on Eigen, urdfdom, tinyxml2 and NLopt
# (calibration's optimiser) only.
file(GLOB TRACTION_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(traction_core ${TRACTION_CORE_SOURCES})
add_library(traction::core ALIAS traction_core)
target_compile_features(traction_core PUBLIC cxx_std_20)
set_target_properties(traction_core PROPERTIES EXPORT_NAME core OUTPUT_NAME traction_core)
target_include_directories(traction_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)
target_link_libraries(traction_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 NLopt::nlopt)
target_compile_definitions(traction_core PRIVATE
  TRACTION_SOURCE_MODELS_DIR="${TRACTION_SOURCE_MODELS_DIR}"
  TRACTION_INSTALL_MODELS_DIR="${TRACTION_INSTALL_MODELS_DIR}")
install(TARGETS traction_core EXPORT tractionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
