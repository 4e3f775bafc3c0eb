cmake_minimum_required(VERSION 3.25)
# C as well as CXX: VTK's bundled FindHDF5 runs a C try_compile.
project(blastsph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BLASTSPH_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
option(BLASTSPH_TESTS "Build the tests" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
# ParaView ships its own FindEigen3.cmake without an Eigen3::Eigen target: ask for the config.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The VTK inside ParaView: Debian 12's libvtk9-dev needs python3-vtk9, which conflicts with
# python3-paraview (pvpython, pvbatch), so the solver builds against ParaView's own VTK 9.2.
find_package(VTK REQUIRED CONFIG
             COMPONENTS CommonCore CommonDataModel IOXML
             PATHS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk NO_DEFAULT_PATH)

add_compile_options(-Wall -Wextra -Wpedantic)
# The loops over a particle's neighbours (the density solve's kernel sums, the pair loop's
# geometry) vectorise only if std::sqrt need not set errno and if a comparison may be
# evaluated in every lane: nothing here reads errno or traps floating-point exceptions.
# Neither flag changes a computed value (no reassociation, no contraction).
add_compile_options(-fno-math-errno -fno-trapping-math)
if(BLASTSPH_NATIVE)
  add_compile_options(-march=native)
else()
  # The hot loops also run in AVX2 and AVX-512 copies where the CPU has them
  # (sph/vector_isa.hpp): with no multiply and add contracted into an FMA, every copy computes
  # the same bits. A native build has one copy and may contract.
  add_compile_options(-ffp-contract=off)
endif()

add_subdirectory(src)
add_subdirectory(geometry)
# The solver runs the geometry tool for scenes with [obstacles] (io/obstacle_loader): build
# it along, and tell the solver where this build put it.
if(TARGET blastsph-geometry)
  add_dependencies(blastsph blastsph-geometry)
  target_compile_definitions(blastsph_io PRIVATE BLASTSPH_GEOMETRY_TOOL="$<TARGET_FILE:blastsph-geometry>")
else()
  target_compile_definitions(blastsph_io PRIVATE BLASTSPH_GEOMETRY_TOOL="blastsph-geometry")
endif()

# cmake --install build --prefix P: both programs in P/bin, the ParaView scripts and the cases
# in P/share/blastsph, and a package config (find_package(blastsph)) with the programs as
# imported targets. The programs find the scripts and each other relative to themselves.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(BLASTSPH_INSTALL_PARAVIEW ${CMAKE_INSTALL_DATADIR}/blastsph/paraview)
set(BLASTSPH_INSTALL_CASES ${CMAKE_INSTALL_DATADIR}/blastsph/cases)
set(BLASTSPH_INSTALL_CMAKE ${CMAKE_INSTALL_LIBDIR}/cmake/blastsph)
# ParaView's VTK lives outside the loader's default paths: keep the path the build linked.
set_target_properties(blastsph blastsph-geometry PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS blastsph blastsph-geometry EXPORT blastsphTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY paraview/ DESTINATION ${BLASTSPH_INSTALL_PARAVIEW} FILES_MATCHING PATTERN "*.py")
install(DIRECTORY cases/ DESTINATION ${BLASTSPH_INSTALL_CASES})
install(EXPORT blastsphTargets NAMESPACE blastsph:: DESTINATION ${BLASTSPH_INSTALL_CMAKE})
configure_package_config_file(cmake/blastsphConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/blastsphConfig.cmake
                              INSTALL_DESTINATION ${BLASTSPH_INSTALL_CMAKE}
                              PATH_VARS BLASTSPH_INSTALL_PARAVIEW BLASTSPH_INSTALL_CASES)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/blastsphConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/blastsphConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/blastsphConfigVersion.cmake
        DESTINATION ${BLASTSPH_INSTALL_CMAKE})

if(BLASTSPH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
