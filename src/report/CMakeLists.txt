# traction::report: result files, figures and the studies' reports (JSON, CSV,
# SVG, Markdown). Kept out of the core so the core stays Eigen/urdfdom/tinyxml2 only.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB TRACTION_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(traction_report ${TRACTION_REPORT_SOURCES})
add_library(traction::report ALIAS traction_report)
set_target_properties(traction_report PROPERTIES EXPORT_NAME report)
target_include_directories(traction_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(traction_report PUBLIC traction::core traction::analysis nlohmann_json::nlohmann_json)
