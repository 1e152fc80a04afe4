# Every example is built and run under ctest.
file(GLOB TRACTION_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src IN LISTS TRACTION_EXAMPLES)
  get_filename_component(_n ${_src} NAME_WE)
  add_executable(example_${_n} ${_src})
  target_link_libraries(example_${_n} PRIVATE traction::core traction::backends)
  add_test(NAME example.${_n} COMMAND example_${_n})
  set_tests_properties(example.${_n} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
    ENVIRONMENT "TRACTION_MODEL_PATH=${TRACTION_SOURCE_MODELS_DIR}")
endforeach()
