find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per area keeps link times low and failures easy to place.
function(blastsph_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE blastsph_io GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

blastsph_test(sph_tests sph/kernel_test.cpp sph/neighbour_search_test.cpp sph/density_h_test.cpp
              sph/pair_loop_test.cpp sph/particle_fields_test.cpp sph/timestep_test.cpp
              sph/state_between_steps_test.cpp)
blastsph_test(physics_tests physics/conservation_test.cpp physics/switch_test.cpp
              physics/multimass_test.cpp physics/term_test.cpp physics/programmed_burn_test.cpp
              physics/artificial_conductivity_test.cpp physics/interface_pressure_test.cpp)
blastsph_test(materials_tests materials/eos_test.cpp materials/chapman_jouguet_test.cpp
              physics/programmed_burn_test.cpp)
blastsph_test(boundaries_tests boundaries/skew_gradient_walls_test.cpp boundaries/obstacle_mirrors_test.cpp
              boundaries/image_exchange_return_test.cpp boundaries/boundary_hooks_test.cpp)
blastsph_test(diagnostics_tests diagnostics/riemann_exact_test.cpp diagnostics/sedov_exact_test.cpp
              diagnostics/two_shock_theory_test.cpp diagnostics/stillness_test.cpp
              diagnostics/kingery_bulmash_test.cpp diagnostics/blast_comparison_test.cpp)
blastsph_test(finite_volume_tests finite_volume/muscl_hancock_test.cpp)
blastsph_test(sim_tests sim/jump_smoothing_test.cpp)
blastsph_test(io_tests io/scene_validation_test.cpp io/scene_writer_test.cpp io/scene_fuzz_test.cpp io/cli_test.cpp
              io/output_doc_test.cpp)
blastsph_test(integration_tests integration/sod_test.cpp integration/determinism_test.cpp integration/guard_test.cpp
              integration/stability_test.cpp integration/interface_test.cpp
              integration/gauge_test.cpp integration/open_boundary_test.cpp integration/trap_test.cpp
              integration/individual_steps_test.cpp integration/glass_start_test.cpp
              integration/detonation_test.cpp integration/axisymmetric_test.cpp integration/free_air_test.cpp
              integration/restart_test.cpp)
add_dependencies(integration_tests blastsph)
# Long studies: ctest label "long", left out of CI (scripts/test.sh); README says how to run them.
add_executable(long_tests long/quiescent_trap_long_test.cpp)
target_link_libraries(long_tests PRIVATE blastsph_io GTest::gtest_main)
target_include_directories(long_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(long_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 3600 LABELS long)
add_dependencies(long_tests blastsph)

foreach(t sph_tests physics_tests materials_tests boundaries_tests diagnostics_tests finite_volume_tests io_tests integration_tests long_tests)
  target_compile_definitions(${t} PRIVATE BLASTSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          BLASTSPH_BINARY="$<TARGET_FILE:blastsph>")
endforeach()
add_dependencies(io_tests blastsph)

# cmake --install into a temporary prefix: the installed programs run from there, and a
# CMake project finds the package.
add_test(NAME install_into_a_prefix COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install_into_a_prefix PROPERTIES TIMEOUT 300)

# ParaView reads what the solver writes: a small 2D run, then ParaView's readers on it.
find_program(PVPYTHON pvpython REQUIRED)
set(readback_dir ${CMAKE_CURRENT_BINARY_DIR}/readback_run)
add_test(NAME readback_run
         COMMAND blastsph run ${PROJECT_SOURCE_DIR}/cases/sod_2d.toml --out ${readback_dir} --overwrite --quiet
                 --set resolution.spacing=0.02 --set output.interval=0.1
                 --set output.fields=["velocity","density","pressure","material","id"])
set_tests_properties(readback_run PROPERTIES FIXTURES_SETUP readback)
add_test(NAME paraview_reads_vtp
         COMMAND ${PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/read_back.py ${readback_dir} 250 3
                 velocity density pressure material id kind)
set_tests_properties(paraview_reads_vtp PROPERTIES FIXTURES_REQUIRED readback TIMEOUT 120)
# ParaView post-processing: two tiny runs, then each run's state.py under pvbatch
# (offscreen in xvfb) and every paraview/ script on their output.
find_program(XVFB_RUN xvfb-run REQUIRED)
find_program(PVBATCH pvbatch REQUIRED)
set(pv_dir ${CMAKE_CURRENT_BINARY_DIR}/paraview_runs)
add_test(NAME paraview_run_trap
         COMMAND blastsph run ${PROJECT_SOURCE_DIR}/cases/trap/aqueous_foam_trap.toml --out ${pv_dir}/aqueous_foam_trap
                 --overwrite --quiet --set resolution.spacing=1.2e-2 --set scene.end_time=3e-4
                 --set output.interval=1.5e-4)
add_test(NAME paraview_run_unprotected
         COMMAND blastsph run ${PROJECT_SOURCE_DIR}/cases/planar/unprotected_1d.toml --out ${pv_dir}/unprotected
                 --overwrite --quiet --set resolution.spacing=8e-3)
add_test(NAME paraview_run_unprotected_reference
         COMMAND blastsph reference ${PROJECT_SOURCE_DIR}/cases/planar/unprotected_1d.toml
                 --out ${pv_dir}/unprotected_reference --overwrite --cells 1000)
add_test(NAME paraview_run_blast
         COMMAND blastsph run ${PROJECT_SOURCE_DIR}/cases/explosives/free_air_hemisphere.toml --out ${pv_dir}/free_air
                 --overwrite --quiet --set resolution.spacing=2e-2 --set scene.end_time=1.2e-3 --set output.interval=0)
set_tests_properties(paraview_run_trap paraview_run_unprotected paraview_run_unprotected_reference paraview_run_blast
                     PROPERTIES FIXTURES_SETUP paraview_runs)
add_test(NAME paraview_state_renders
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paraview/state_renders.py ${pv_dir}/aqueous_foam_trap
                 ${pv_dir}/state_png 2)
add_test(NAME paraview_scripts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paraview/scripts_run.py ${PROJECT_SOURCE_DIR}/paraview
                 ${pv_dir}/scripts ${pv_dir}/aqueous_foam_trap ${pv_dir}/unprotected ${pv_dir}/free_air
                 ${pv_dir}/unprotected_reference)
set_tests_properties(paraview_state_renders paraview_scripts PROPERTIES FIXTURES_REQUIRED paraview_runs TIMEOUT 600)

add_subdirectory(geometry)
