# The library's layers, lowest first. Each folder (or folder group) is one
# target; a layer links, and may include, only the layers named after LAYERS
# (checked at configure time, cmake/TractionLayers.cmake). docs/architecture.md
# draws the graph.

# -- the engine-free core: model -> mechanics -> sim, and parse beside them --
# model: the compiled model, its parameters and validation, the force laws,
# units, diagnostics and the device geometry.
traction_add_layer(model DIRS model PUBLIC_DEPS Eigen3::Eigen)
# mechanics: kinematics, sensors and the loads (halter, contacts, gravity).
traction_add_layer(mechanics DIRS mechanics LAYERS model)
# parse: model files (URDF + traction elements), devices, the search path and
# the measured-data CSV.
traction_add_layer(parse DIRS parse LAYERS model
  PRIVATE_DEPS urdfdom::urdfdom_model tinyxml2::tinyxml2)
target_compile_definitions(traction_parse PRIVATE
  TRACTION_SOURCE_MODELS_DIR="${TRACTION_SOURCE_MODELS_DIR}"
  TRACTION_INSTALL_MODELS_DIR="${TRACTION_INSTALL_MODELS_DIR}")
# sim: the trial runner, protocols, batches, the backend registry and the
# engine comparison.
find_package(Threads REQUIRED)
traction_add_layer(sim DIRS sim LAYERS model mechanics PUBLIC_DEPS Threads::Threads)

# traction::core: the four layers above, as one name for users.
add_library(traction_core INTERFACE)
add_library(traction::core ALIAS traction_core)
set_target_properties(traction_core PROPERTIES EXPORT_NAME core)
target_link_libraries(traction_core INTERFACE traction::model traction::mechanics traction::parse traction::sim)
install(TARGETS traction_core EXPORT tractionTargets)

# -- on top of the core --
# sweep: grids of trials (and the grid JSON file), their keys and records,
# durable resumable runs. nlohmann-json reads the grid file (private).
find_package(nlohmann_json 3 REQUIRED)
traction_add_layer(sweep DIRS sweep LAYERS model mechanics parse sim PRIVATE_DEPS nlohmann_json::nlohmann_json)
# analysis: calibration, the candidate effects, synthetic data and the
# discrepancy workflow (analysis/discovery/); NLopt is its optimiser.
find_package(NLopt REQUIRED)
traction_add_layer(analysis DIRS analysis analysis/discovery LAYERS model mechanics parse sim
  PRIVATE_DEPS NLopt::nlopt)

# mpi (optional): the MPI runner that spreads sweeps and the batches of trials
# (calibration, the discrepancy workflow) over the ranks of an MPI job
# (docs/cluster.md). MPI stays private: its headers do not include mpi.h.
if(TRACTION_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  traction_add_layer(mpi DIRS mpi LAYERS model mechanics parse sim sweep PRIVATE_DEPS MPI::MPI_CXX)
endif()

# backends: the physics engines (each its own target) and traction::backends.
add_subdirectory(backends)

# report: result files, figures (SVG) and the calibration/discovery reports.
find_package(nlohmann_json 3 REQUIRED)
traction_add_layer(report DIRS report LAYERS model mechanics parse sim sweep analysis INTERNAL
  PUBLIC_DEPS nlohmann_json::nlohmann_json)
# The provenance of every output (version, commit, build type, engines).
set_source_files_properties(report/provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "TRACTION_VERSION_STRING=\"${PROJECT_VERSION}\";TRACTION_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";TRACTION_BULLET_VERSION=\"${TRACTION_BULLET_VERSION}\";TRACTION_ODE_VERSION=\"${TRACTION_ODE_VERSION}\";TRACTION_SIMBODY_VERSION=\"${TRACTION_SIMBODY_VERSION}\"")
# The commit, from the header regenerated at every build (top-level CMakeLists).
add_dependencies(traction_report traction_git_commit)
target_include_directories(traction_report PRIVATE ${CMAKE_BINARY_DIR}/generated)
# studies: the seed's studies as programs that write their reports.
traction_add_layer(studies DIRS studies LAYERS model mechanics parse sim sweep analysis report INTERNAL)

# cli: the `traction` command (thin: parses arguments, calls the library).
add_subdirectory(cli)
