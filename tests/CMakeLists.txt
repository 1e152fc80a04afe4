find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the engine-free core.
file(GLOB TRACTION_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(traction_unit_tests ${TRACTION_UNIT_TESTS})
target_link_libraries(traction_unit_tests PRIVATE traction::core traction::analysis GTest::gtest_main)
target_compile_definitions(traction_unit_tests PRIVATE
  TRACTION_SOURCE_MODELS_DIR="${TRACTION_SOURCE_MODELS_DIR}"
  TRACTION_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  TRACTION_CLI="$<TARGET_FILE:traction>")
gtest_discover_tests(traction_unit_tests DISCOVERY_TIMEOUT 60)

# Backend tests: closed-form cases on every built engine.
file(GLOB TRACTION_BACKEND_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/backends/*.cpp)
if(TRACTION_BACKEND_TESTS)
  add_executable(traction_backend_tests ${TRACTION_BACKEND_TESTS})
  # traction::report: the studies run at a reduced size (test_studies_small.cpp).
  target_link_libraries(traction_backend_tests PRIVATE traction::core traction::backends traction::report GTest::gtest_main)
  target_compile_definitions(traction_backend_tests PRIVATE
    TRACTION_SOURCE_MODELS_DIR="${TRACTION_SOURCE_MODELS_DIR}")
  gtest_discover_tests(traction_backend_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# Cross-engine consistency.
file(GLOB TRACTION_CONSISTENCY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/consistency/*.cpp)
if(TRACTION_CONSISTENCY_TESTS)
  add_executable(traction_consistency_tests ${TRACTION_CONSISTENCY_TESTS})
  target_link_libraries(traction_consistency_tests PRIVATE traction::core traction::backends GTest::gtest_main)
  gtest_discover_tests(traction_consistency_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 LABELS consistency)
endif()

# Command-line and install tests (shell scripts run by ctest).
file(GLOB TRACTION_SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(_t IN LISTS TRACTION_SCRIPT_TESTS)
  get_filename_component(_n ${_t} NAME_WE)
  add_test(NAME cli.${_n} COMMAND bash ${_t} $<TARGET_FILE:traction> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
