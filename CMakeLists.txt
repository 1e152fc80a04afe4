cmake_minimum_required(VERSION 3.22)
project(traction VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Multibody simulation of cervical traction therapy")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRACTION_WITH_BULLET "Build the Bullet backend" ON)
option(TRACTION_WITH_ODE "Build the ODE backend" ON)
option(TRACTION_WITH_SIMBODY "Build the Simbody backend (error-controlled reference)" ON)
option(TRACTION_BUILD_TESTS "Build the tests" ON)
option(TRACTION_BUILD_EXAMPLES "Build the examples" ON)
option(TRACTION_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark; run by scripts/bench.sh, not by ctest)" ON)
option(TRACTION_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(TRACTION_WITH_MPI "Build the MPI runner (traction::mpi, the traction-mpi command; docs/cluster.md)" OFF)
option(TRACTION_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(TRACTION_FUZZ "Build the libFuzzer targets in fuzz/ (clang only, with ASan/UBSan; scripts/fuzz.sh)" OFF)
# Python bindings (docs/python.md): ON when pybind11 is found. Built for the
# interpreter given by -DPython_EXECUTABLE, else Debian's /usr/bin/python3
# (the one Debian's pybind11, numpy and pytest are for; an interpreter first
# on PATH, e.g. pyenv's, may lack them).
if(DEFINED Python_EXECUTABLE AND NOT DEFINED PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE FILEPATH "Python interpreter of the bindings")
elseif(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the bindings")
endif()
set(_traction_python_default OFF)
if(NOT DEFINED TRACTION_WITH_PYTHON OR TRACTION_WITH_PYTHON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND NOT TRACTION_SANITIZE)
    set(_traction_python_default ON)  # a sanitized module would need the runtime preloaded into python
  endif()
endif()
option(TRACTION_WITH_PYTHON "Build the Python bindings (pybind11, numpy)" ${_traction_python_default})
option(TRACTION_SHARED_LIBS "Build the libraries as shared libraries (with a SOVERSION)" OFF)
set(BUILD_SHARED_LIBS ${TRACTION_SHARED_LIBS})
# The ABI changes with the minor version while the major is 0 (the CMake
# package is SameMinorVersion-compatible too).
set(TRACTION_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

if(TRACTION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TRACTION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TRACTION_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage for the fuzzer and the sanitizers in every library the targets link.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# An installed tree is relocatable: the programs find their libraries and
# models relative to their own location. (After GNUInstallDirs: before it,
# CMAKE_INSTALL_LIBDIR is empty on a first configure and the RPATH misses lib/.)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(PkgConfig REQUIRED)

# Where the shipped models live in the source tree and once installed; the
# library searches both (see model_search_path()).
set(TRACTION_SOURCE_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")
set(TRACTION_INSTALL_MODELS_DIR "${CMAKE_INSTALL_FULL_DATADIR}/traction/models")

add_compile_options(-Wall -Wextra -Wshadow)
if(TRACTION_WERROR)
  add_compile_options(-Werror)
endif()

# Provenance recorded in every output (src/report/provenance.cpp): the git
# commit the binary was built from, when it is a checkout. The header is
# regenerated at every build (cmake/GitCommit.cmake; rewritten only when the
# commit or its dirty flag changes), so a build directory configured at an
# older commit still reports the right one.
find_package(Git QUIET)
set(TRACTION_GIT_COMMIT_HEADER ${CMAKE_BINARY_DIR}/generated/traction_git_commit.h)
set(_git_commit_args -DGIT=${GIT_EXECUTABLE} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
  -DOUT=${TRACTION_GIT_COMMIT_HEADER} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GitCommit.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_git_commit_args})  # present before the first build
add_custom_target(traction_git_commit COMMAND ${CMAKE_COMMAND} ${_git_commit_args}
  BYPRODUCTS ${TRACTION_GIT_COMMIT_HEADER} COMMENT "" VERBATIM)

include(cmake/TractionLayers.cmake)
add_subdirectory(src)

if(TRACTION_BUILD_EXAMPLES OR TRACTION_BUILD_TESTS)
  enable_testing()
endif()
if(TRACTION_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(TRACTION_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TRACTION_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(TRACTION_FUZZ)
  add_subdirectory(fuzz)
endif()
if(TRACTION_WITH_PYTHON)
  add_subdirectory(python)
endif()

# ---- install and the exported package -------------------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/traction DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/traction/models)
install(EXPORT tractionTargets NAMESPACE traction::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/traction)
configure_package_config_file(cmake/tractionConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tractionConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/traction)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tractionConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
# pkg-config (the core libraries; prefix-relative, so it moves with the prefix).
configure_file(cmake/traction.pc.in ${CMAKE_CURRENT_BINARY_DIR}/traction.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/traction.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# The man page, made from the command's help texts (scripts/make-manpage.sh).
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/traction.1
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/make-manpage.sh $<TARGET_FILE:traction> ${PROJECT_VERSION}
          ${CMAKE_CURRENT_BINARY_DIR}/traction.1
  DEPENDS traction ${CMAKE_CURRENT_SOURCE_DIR}/scripts/make-manpage.sh
  COMMENT "man page traction.1 from the help texts")
add_custom_target(traction_manpage ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/traction.1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/traction.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 OPTIONAL)
install(FILES LICENSE CITATION.cff DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/traction)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tractionConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tractionConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/traction)
