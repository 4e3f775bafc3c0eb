# blastsph-geometry (geometry/): the library in memory, then the executable end to end.
add_executable(geometry_tests geometry_test.cpp)
target_link_libraries(geometry_tests PRIVATE blastsph_geometry GTest::gtest_main)
target_compile_definitions(geometry_tests PRIVATE BSPH_GEOMETRY_BINARY="$<TARGET_FILE:blastsph-geometry>"
                                                  BLASTSPH_VERSION_TEXT="${PROJECT_VERSION}"
                                                  BSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The fuzz corpus (tests/io/scene_fuzz.hpp) and the generator it uses (src/sim/splitmix64.hpp).
target_include_directories(geometry_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
add_dependencies(geometry_tests blastsph-geometry)
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
