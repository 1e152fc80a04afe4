# Two engine-free libraries from this directory:
# - traction::core: the model, force laws, sensors, devices, trial runner,
#   batches, sweeps and file I/O. Depends on Eigen, urdfdom and tinyxml2 only.
# - traction::analysis: calibration, the candidate effects, the discrepancy
#   workflow and synthetic data, on top of the core; adds NLopt (calibration's
#   and the fits' optimiser).
set(TRACTION_ANALYSIS_SOURCES calibration.cpp calibration_parameters.cpp discrepancy.cpp discrepancy_ceiling.cpp
    discrepancy_fit.cpp discrepancy_naming.cpp discrepancy_stats.cpp effects.cpp synth.cpp)
list(TRANSFORM TRACTION_ANALYSIS_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
file(GLOB TRACTION_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM TRACTION_CORE_SOURCES ${TRACTION_ANALYSIS_SOURCES})
add_library(traction_core ${TRACTION_CORE_SOURCES})
add_library(traction::core ALIAS traction_core)
target_compile_features(traction_core PUBLIC cxx_std_20)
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

add_library(traction_analysis ${TRACTION_ANALYSIS_SOURCES})
add_library(traction::analysis ALIAS traction_analysis)
set_target_properties(traction_analysis PROPERTIES EXPORT_NAME analysis OUTPUT_NAME traction_analysis)
find_package(NLopt REQUIRED)
target_link_libraries(traction_analysis PUBLIC traction::core PRIVATE NLopt::nlopt)
install(TARGETS traction_analysis EXPORT tractionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
