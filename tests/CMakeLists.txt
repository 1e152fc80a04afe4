find_package(GTest REQUIRED)
include(GoogleTest)

# The tests mirror src/: one GoogleTest program per folder, named
# traction_test_<folder>, linking the layer it tests (and the engines where
# the folder runs trials). fixtures/ holds what several folders share: the
# test chains and the short protocols.
#   folder        links                                   runs trials
set(_traction_test_folders
  "model|traction::core"
  "mechanics|traction::core"
  "parse|traction::core"
  "analysis|traction::analysis,traction::backends"
  "physiology|traction::analysis,traction::backends"
  "sim|traction::core,traction::backends"
  "sweep|traction::sweep,traction::backends"
  "backends|traction::core,traction::backends"
  "studies|traction::studies,traction::backends"
  "consistency|traction::core,traction::backends")
foreach(_entry IN LISTS _traction_test_folders)
  string(REPLACE "|" ";" _parts "${_entry}")
  string(REPLACE "," ";" _parts "${_parts}")
  list(GET _parts 0 _folder)
  list(REMOVE_AT _parts 0)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_folder}/*.cpp)
  if(NOT _sources)
    continue()
  endif()
  set(_exe traction_test_${_folder})
  add_executable(${_exe} ${_sources})
  target_include_directories(${_exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${_exe} PRIVATE ${_parts} GTest::gtest_main)
  target_compile_definitions(${_exe} PRIVATE
    TRACTION_SOURCE_MODELS_DIR="${TRACTION_SOURCE_MODELS_DIR}"
    TRACTION_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}/${_folder}"
    TRACTION_CLI="$<TARGET_FILE:traction>")
  gtest_discover_tests(${_exe} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 LABELS ${_folder})
endforeach()

# Command-line and install tests (shell scripts run by ctest).
file(GLOB TRACTION_SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(_t IN LISTS TRACTION_SCRIPT_TESTS)
  get_filename_component(_n ${_t} NAME_WE)
  # shared_libs.sh checks a TRACTION_SHARED_LIBS build (CI stage 30) only.
  if(_n STREQUAL "shared_libs" AND NOT TRACTION_SHARED_LIBS)
    continue()
  endif()
  add_test(NAME cli.${_n} COMMAND bash ${_t} $<TARGET_FILE:traction> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  # 77: a tool it needs is missing (chromium, mpirun, traction-mpi)
  set_tests_properties(cli.${_n} PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
  if(_n STREQUAL "shared_libs")
    set_tests_properties(cli.${_n} PROPERTIES
      ENVIRONMENT "TRACTION_SOVERSION=${TRACTION_SOVERSION};TRACTION_VERSION=${PROJECT_VERSION}")
  endif()
  if(_n MATCHES "^mpi_")
    set_tests_properties(cli.${_n} PROPERTIES LABELS "cli;mpi")
  endif()
endforeach()

# The MPI runner's check of calibration and run_trials (tests/cli/mpi_calibrate.sh).
if(TRACTION_WITH_MPI)
  add_executable(traction_mpi_calibrate_check mpi/mpi_calibrate_check.cpp)
  target_link_libraries(traction_mpi_calibrate_check PRIVATE traction::analysis traction::backends traction::mpi)
  set_target_properties(traction_mpi_calibrate_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mpi)
endif()
