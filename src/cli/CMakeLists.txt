# The `traction` command: thin, parses arguments and calls the library.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB TRACTION_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(traction ${TRACTION_CLI_SOURCES})
target_link_libraries(traction PRIVATE traction::core traction::backends traction::report CLI11::CLI11)
set_target_properties(traction PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS traction RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
