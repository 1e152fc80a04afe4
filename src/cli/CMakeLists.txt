# The `traction` command: thin, parses arguments and calls the library.
find_package(CLI11 REQUIRED)
file(GLOB TRACTION_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB TRACTION_CLI_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
traction_check_layer_includes(cli "model;mechanics;parse;sim;sweep;analysis;backends;report;studies"
  "${TRACTION_CLI_SOURCES};${TRACTION_CLI_HEADERS}")
add_executable(traction ${TRACTION_CLI_SOURCES})
target_include_directories(traction PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(traction PRIVATE traction::core traction::sweep traction::analysis
  traction::backends traction::report traction::studies CLI11::CLI11)
set_target_properties(traction PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS traction RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
