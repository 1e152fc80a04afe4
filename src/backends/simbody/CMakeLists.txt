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
