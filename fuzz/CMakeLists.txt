# libFuzzer targets (TRACTION_FUZZ=ON, clang only): the model reader, the
# device reader, the sweep grid JSON and the measured-data CSV. Each links only
# the layers it needs. Seed corpora: the shipped files (models/), see
# scripts/fuzz.sh and .ci/stages/40-fuzz.sh.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
check_cxx_source_compiles("
#include <cstddef>
#include <cstdint>
extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }" TRACTION_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT TRACTION_HAVE_LIBFUZZER)
  message(FATAL_ERROR "TRACTION_FUZZ: ${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer "
                      "(Debian: apt-get install clang-14 libfuzzer-14-dev)")
endif()

function(traction_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

traction_fuzz_target(fuzz_model_reader traction::parse traction::model)
traction_fuzz_target(fuzz_device_reader traction::parse traction::model)
traction_fuzz_target(fuzz_measured_csv traction::parse traction::model)
traction_fuzz_target(fuzz_grid_json traction::sweep traction::parse traction::sim)
target_include_directories(fuzz_model_reader PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(fuzz_device_reader PRIVATE ${PROJECT_SOURCE_DIR}/src)
