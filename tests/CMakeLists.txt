# Tests, all through CTest. Catch2 test cases become CTest entries via catch_discover_tests.
# strahl_tests holds everything that needs no image library (fast to start); strahl_image_tests
# links OpenImageIO for golden images; the CLI tests run the strahl executable.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Tests may include any layer: they see src/ whole.
add_library(strahl_test_main OBJECT main.cpp)
target_include_directories(strahl_test_main PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(strahl_test_main PUBLIC Catch2::Catch2)
# Catch2's runner alone, no core code: at -O1 in every build (at -O3 it took a minute to
# compile, the longest file of the release build, for a runner whose speed does not matter).
target_compile_options(strahl_test_main PRIVATE -O1 ${strahl_front_end_options})

# Meshes the tests make: generated solids of known volume, and mesh files' bytes.
add_library(strahl_test_meshes STATIC generate_mesh.cpp encode_mesh.cpp)
target_include_directories(strahl_test_meshes PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(strahl_test_meshes PUBLIC strahl_mesh PRIVATE fmt::fmt strahl_options)

add_executable(strahl_tests
    test_aov.cpp
    test_box.cpp
    test_bvh.cpp
    test_big_arrays.cpp
    test_bvh_build.cpp
    test_camera.cpp
    test_cone.cpp
    test_csg.cpp
    test_cylinder.cpp
    test_diagnostics.cpp
    test_determinism.cpp
    test_explain.cpp
    test_lexer.cpp
    test_mesh_analysis.cpp
    test_mesh_io.cpp
    test_nff.cpp
    test_optics.cpp
    test_parser.cpp
    test_plane.cpp
    test_polygon.cpp
    test_quartic.cpp
    test_worker_pool.cpp
    test_reintersect.cpp
    test_sampling.cpp
    test_scene_builder.cpp
    test_shading.cpp
    test_spd_counts.cpp
    test_torus.cpp
    test_transform.cpp
    test_triangle.cpp
    test_sphere.cpp
    test_support.cpp
    test_volume.cpp
    test_volume_battery.cpp
    test_volume_solids.cpp
)
target_link_libraries(strahl_tests PRIVATE strahl_explain strahl_volume strahl_test_meshes
    strahl_test_main strahl_options)
target_compile_definitions(strahl_tests PRIVATE
    STRAHL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STRAHL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    $<$<BOOL:${STRAHL_SANITIZE}>:STRAHL_SANITIZED>)
catch_discover_tests(strahl_tests TEST_PREFIX "core: ")

# Golden images and image files: these link OpenImageIO (each process loads ~270 libraries).
add_executable(strahl_image_tests
    test_camera_convention.cpp
    test_golden_images.cpp
    test_image_io.cpp
    test_spd_glass.cpp
)
target_link_libraries(strahl_image_tests PRIVATE strahl_render strahl_image_files OpenImageIO::OpenImageIO
    strahl_test_main strahl_options)
target_compile_definitions(strahl_image_tests PRIVATE STRAHL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(strahl_image_tests TEST_PREFIX "image: ")

# The command line, by running the strahl executable as a user would.
add_executable(strahl_cli_tests test_cli.cpp test_cli_hostile.cpp test_cli_interrupt.cpp
    test_cli_abgabe.cpp test_cli_docs.cpp test_cli_image_module.cpp test_cli_output.cpp
    test_cli_ray.cpp test_cli_spd_generators.cpp test_cli_tiles.cpp test_cli_volume.cpp)
target_link_libraries(strahl_cli_tests PRIVATE strahl_test_main nlohmann_json::nlohmann_json
    strahl_options)
target_compile_options(strahl_cli_tests PRIVATE ${strahl_front_end_options})
target_compile_definitions(strahl_cli_tests PRIVATE STRAHL_EXECUTABLE="$<TARGET_FILE:strahl>"
    STRAHL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(strahl_cli_tests strahl)
if(STRAHL_BUILD_PREVIEW)
    target_sources(strahl_cli_tests PRIVATE test_cli_view.cpp)
endif()
catch_discover_tests(strahl_cli_tests TEST_PREFIX "cli: ")

# No include runs up the layers (docs/architecture.md's table, the build's include folders).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check-layers
    --build-layers ${PROJECT_BINARY_DIR}/layers --compile ${CMAKE_CXX_COMPILER})

# The installation works from its prefix (cmake --install into a temporary folder).
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR})

# The fuzz targets, each replaying its seeds (a libFuzzer build adds them from the top instead).
if(NOT STRAHL_FUZZ)
    add_subdirectory(fuzz)
endif()
