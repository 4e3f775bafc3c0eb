# blastsph-geometry: obstacles in, wall particles out (docs/geometry.md). Only this tool needs CGAL.
find_package(CGAL REQUIRED)
# IOImage for the --preview PNG (vtkPNGWriter); the same ParaView VTK as the top level.
find_package(VTK REQUIRED CONFIG COMPONENTS CommonCore CommonDataModel IOXML IOImage
             PATHS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk NO_DEFAULT_PATH)

# CGAL is confined to obstacle_set.cpp and wall_placement.cpp (the slow ones to compile);
# the public headers use plain doubles.
add_library(blastsph_geometry STATIC
  lib/geometry_input.cpp
  lib/wedge_array.cpp
  lib/obstacle_set.cpp
  lib/wall_placement.cpp
  lib/lattice_mask.cpp
  lib/build_walls.cpp
  lib/walls_file_writer.cpp
  lib/walls_vtp_writer.cpp
  lib/preview.cpp
  lib/staged_output.cpp
)
target_include_directories(blastsph_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib)
target_link_libraries(blastsph_geometry
  PUBLIC blastsph_toml fmt::fmt
  PRIVATE CGAL::CGAL VTK::IOXML VTK::IOImage VTK::CommonDataModel VTK::CommonCore)

add_executable(blastsph-geometry app/main.cpp)
target_link_libraries(blastsph-geometry PRIVATE blastsph_geometry blastsph_build_info CLI11::CLI11)
