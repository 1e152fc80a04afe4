# traction::simbody: the Simbody 3.7 adapter (error-controlled Runge-Kutta-Merson).
# Simbody is found by the parent (src/backends/CMakeLists.txt).
add_library(traction_simbody
  simbody_backend.cpp
  simbody_chain.cpp
  simbody_simulation.cpp)
add_library(traction::simbody ALIAS traction_simbody)
set_target_properties(traction_simbody PROPERTIES EXPORT_NAME simbody OUTPUT_NAME traction_simbody)
# Simbody 3.7's headers do not compile as C++20 (its index types' operator==
# become ambiguous with C++20's rewritten comparisons): this target compiles as
# C++17: a source file's options come after the target's, whose cxx_std_20
# (from the layers) gives -std=c++20, and the later -std wins. Nothing of
# Simbody appears in the public header simbody_backend.hpp.
set_source_files_properties(simbody_chain.cpp simbody_simulation.cpp simbody_backend.cpp
                            PROPERTIES COMPILE_OPTIONS -std=c++17)
# Simbody's headers are not warning-clean under -Wshadow -Wextra: SYSTEM.
target_include_directories(traction_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_definitions(traction_simbody PRIVATE TRACTION_SIMBODY_VERSION="${Simbody_VERSION}")
target_link_libraries(traction_simbody PUBLIC traction::sim PRIVATE ${Simbody_LIBRARIES})
install(TARGETS traction_simbody EXPORT tractionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The same backend as a module loaded on demand (simbody_plugin.cpp): the
# registry (builtin_backends.cpp) finds it next to the binary (lib/traction/)
# or in the install's lib/traction/, so nothing else links Simbody. Its copy of
# the core's static libraries is private to it (--exclude-libs, -Bsymbolic).
add_library(traction_simbody_plugin MODULE simbody_plugin.cpp)
set_target_properties(traction_simbody_plugin PROPERTIES
  OUTPUT_NAME traction-simbody PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/traction)
set_source_files_properties(simbody_plugin.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
target_link_libraries(traction_simbody_plugin PRIVATE traction::simbody)
target_link_options(traction_simbody_plugin PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic)
install(TARGETS traction_simbody_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/traction)
