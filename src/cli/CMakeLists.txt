# The `traction` command: thin, parses arguments and calls the library.
# Its commands are one object library, linked whole into `traction` (main.cpp)
# and, with TRACTION_WITH_MPI, into `traction-mpi` (mpi/main.cpp, docs/cluster.md).
find_package(CLI11 REQUIRED)
file(GLOB TRACTION_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB TRACTION_CLI_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
traction_check_layer_includes(cli "model;mechanics;parse;sim;sweep;analysis;backends;report;studies"
  "${TRACTION_CLI_SOURCES};${TRACTION_CLI_HEADERS}")
list(REMOVE_ITEM TRACTION_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(traction_cli_commands OBJECT ${TRACTION_CLI_SOURCES})
target_include_directories(traction_cli_commands PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(traction_cli_commands PUBLIC traction::core traction::sweep traction::analysis
  traction::backends traction::report traction::studies CLI11::CLI11)

add_executable(traction main.cpp)
target_link_libraries(traction PRIVATE traction_cli_commands)
set_target_properties(traction PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS traction RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TRACTION_WITH_MPI)
  traction_check_layer_includes(cli "model;mechanics;parse;sim;sweep;analysis;mpi;backends;report;studies"
    "${CMAKE_CURRENT_SOURCE_DIR}/mpi/main.cpp")
  add_executable(traction-mpi mpi/main.cpp)
  target_link_libraries(traction-mpi PRIVATE traction_cli_commands traction::mpi)
  set_target_properties(traction-mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  install(TARGETS traction-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
