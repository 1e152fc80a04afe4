# Python bindings (docs/python.md): the extension traction._core (pybind11)
# and the pure-Python package around it (python/traction/). Built into
# build/python/traction/ so that PYTHONPATH=build/python imports it from the
# build tree; installed into ${TRACTION_PYTHON_INSTALL_DIR} under the prefix.
if(NOT pybind11_FOUND)
  find_package(pybind11 CONFIG REQUIRED)
endif()
file(GLOB _py_bind_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB _py_bind_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)
traction_check_layer_includes(python "model;mechanics;parse;sim;sweep;analysis;backends;report"
  "${_py_bind_sources};${_py_bind_headers}")

# NO_EXTRAS: no LTO (the layers are not LTO objects; it only slows the link).
pybind11_add_module(traction_python MODULE NO_EXTRAS ${_py_bind_sources})
target_link_libraries(traction_python PRIVATE traction::core traction::sweep traction::analysis
  traction::backends traction::report)
set(TRACTION_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR}/traction)
set_target_properties(traction_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${TRACTION_PYTHON_BUILD_DIR})

# The package's Python files, copied next to the extension on every build.
file(GLOB _py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/traction/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/traction/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/traction/py.typed)
set(_py_copied)
foreach(_f IN LISTS _py_files)
  get_filename_component(_n ${_f} NAME)
  add_custom_command(OUTPUT ${TRACTION_PYTHON_BUILD_DIR}/${_n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${TRACTION_PYTHON_BUILD_DIR}/${_n}
    DEPENDS ${_f} COMMENT "python/traction/${_n}" VERBATIM)
  list(APPEND _py_copied ${TRACTION_PYTHON_BUILD_DIR}/${_n})
endforeach()
add_custom_target(traction_python_files ALL DEPENDS ${_py_copied})
add_dependencies(traction_python traction_python_files)

# Debian's convention for a prefix (/usr or /usr/local): lib/python3/dist-packages.
set(TRACTION_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the traction Python package is installed, relative to the prefix")
install(TARGETS traction_python LIBRARY DESTINATION ${TRACTION_PYTHON_INSTALL_DIR}/traction)
install(FILES ${_py_files} DESTINATION ${TRACTION_PYTHON_INSTALL_DIR}/traction)

# pytest under ctest, with the interpreter the module was built for. Exit code
# 5 (no tests collected) fails like any other non-zero code.
if(TRACTION_BUILD_TESTS)
  add_test(NAME python.pytest
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 1200
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};TRACTION_CLI=$<TARGET_FILE:traction>;TRACTION_MODEL_PATH=${TRACTION_SOURCE_MODELS_DIR}")
endif()
