# The numerical core and its pieces: header templates plus the compiled parts.
# The pair terms are instantiated in one file per dimension and kernel (sim/pair_forces.hpp),
# so that a parallel build compiles them side by side.
add_library(blastsph_core STATIC
  boundaries/box_ghosts.cpp
  boundaries/image_exchange_return.cpp
  boundaries/obstacle_mirrors.cpp
  boundaries/obstacle_put_back.cpp
  boundaries/obstacle_shapes.cpp
  boundaries/open_buffers.cpp
  boundaries/skew_gradient_walls.cpp
  materials/chapman_jouguet.cpp
  materials/eos_registry.cpp
  diagnostics/blast_comparison.cpp
  diagnostics/kingery_bulmash.cpp
  diagnostics/riemann_exact.cpp
  diagnostics/sedov_exact.cpp
  diagnostics/two_shock_theory.cpp
  finite_volume/muscl_hancock.cpp
  sph/vector_isa.cpp
  sim/evaluator.cpp
  sim/finite_volume_scene.cpp
  sim/glass_tile.cpp
  sim/initial_conditions.cpp
  sim/jump_smoothing.cpp
  sim/pair_forces_cubic_spline_1d.cpp
  sim/pair_forces_cubic_spline_2d.cpp
  sim/pair_forces_wendland_c6_1d.cpp
  sim/pair_forces_wendland_c6_2d.cpp
  sim/reference.cpp
  sim/reference_errors.cpp
  sim/simulation.cpp
)
# The force loop inlines every term of a pair (and Eigen's small products) into one body.
# GCC limits how much a file may grow by inlining (40 % by default); a file of 27 loops
# reaches that limit and leaves the larger terms as calls (docs/performance.md, "Build"), so
# these files may grow further.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(sim/pair_forces_cubic_spline_1d.cpp sim/pair_forces_cubic_spline_2d.cpp
                              sim/pair_forces_wendland_c6_1d.cpp sim/pair_forces_wendland_c6_2d.cpp
                              PROPERTIES COMPILE_OPTIONS "--param=inline-unit-growth=1000;--param=large-stack-frame-growth=10000")
endif()
target_include_directories(blastsph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# nlohmann_json: the pieces write their own part of summary.json (header-only).
target_link_libraries(blastsph_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt nlohmann_json::nlohmann_json)

# Checked TOML access with file:line issues, shared with the geometry tool (geometry/).
add_library(blastsph_toml STATIC io/toml_reader.cpp)
target_include_directories(blastsph_toml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(blastsph_toml PUBLIC tomlplusplus::tomlplusplus fmt::fmt)

# Scene files, writers and the run directory (VTK, toml++, JSON live here, not in the core).
add_library(blastsph_io STATIC
  io/atomic_file.cpp
  io/checkpoint_file.cpp
  io/diagnostics.cpp
  io/obstacle_loader.cpp
  io/progress_reporter.cpp
  io/provenance.cpp
  io/reference_run.cpp
  io/run_directory.cpp
  io/scene_parser.cpp
  io/scene_writer.cpp
  io/snapshot_fields.cpp
  io/state_script.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/state_template.inc
  io/study.cpp
  io/vtk_series_writer.cpp
  io/wall_file_reader.cpp
)
# The commit the binary is built from, read at every build (io/build_info.hpp).
find_package(Git QUIET)
add_custom_target(blastsph_build_info_generate
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" -DGIT=${GIT_EXECUTABLE}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp
  COMMENT "Reading the source tree's commit"
  VERBATIM)
# Both programs print it (--version); the solver also writes it into every output.
add_library(blastsph_build_info STATIC ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
target_include_directories(blastsph_build_info PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(blastsph_build_info blastsph_build_info_generate)
# The ParaView state every run writes (io/state_script.hpp) carries this template.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/state_template.inc
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/paraview/state_template.py
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/state_template.inc -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/paraview/state_template.py ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding paraview/state_template.py")
target_include_directories(blastsph_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(blastsph_io
  PUBLIC blastsph_core blastsph_toml blastsph_build_info nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog
  PRIVATE VTK::IOXML VTK::CommonDataModel VTK::CommonCore)
target_compile_definitions(blastsph_io PUBLIC BLASTSPH_VERSION="${PROJECT_VERSION}"
                                              BLASTSPH_PARAVIEW_DIR="${PROJECT_SOURCE_DIR}/paraview")

add_executable(blastsph app/main.cpp app/stop_signals.cpp)
target_link_libraries(blastsph PRIVATE blastsph_io CLI11::CLI11)
