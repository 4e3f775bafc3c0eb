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
              sph/pair_loop_test.cpp)
blastsph_test(physics_tests physics/conservation_test.cpp physics/switch_test.cpp
              physics/multimass_test.cpp)
blastsph_test(materials_tests materials/eos_test.cpp)
blastsph_test(boundaries_tests boundaries/skew_gradient_walls_test.cpp boundaries/obstacle_mirrors_test.cpp)
blastsph_test(diagnostics_tests diagnostics/riemann_exact_test.cpp diagnostics/sedov_exact_test.cpp)
blastsph_test(io_tests io/scene_validation_test.cpp io/cli_test.cpp)
blastsph_test(integration_tests integration/sod_test.cpp integration/determinism_test.cpp integration/guard_test.cpp
              integration/stability_test.cpp integration/interface_test.cpp
              integration/gauge_test.cpp integration/open_boundary_test.cpp integration/trap_test.cpp)
add_dependencies(integration_tests blastsph)

foreach(t sph_tests physics_tests materials_tests boundaries_tests diagnostics_tests io_tests integration_tests)
  target_compile_definitions(${t} PRIVATE BLASTSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          BLASTSPH_BINARY="$<TARGET_FILE:blastsph>")
endforeach()
add_dependencies(io_tests blastsph)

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
                 velocity density pressure material id)
set_tests_properties(paraview_reads_vtp PROPERTIES FIXTURES_REQUIRED readback TIMEOUT 120)
add_subdirectory(geometry)
