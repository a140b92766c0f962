# Targets: strahl_core (geometry, scene, rendering; links neither OpenImageIO nor GLFW),
# strahl_io (image files through OpenImageIO), and the strahl executable.

add_library(strahl_core STATIC
    accel/bvh.cpp
    core/diag.cpp
    core/file_output.cpp
    core/memory_budget.cpp
    core/quartic.cpp
    core/parallel.cpp
    core/worker_pool.cpp
    core/zeroed_pages.cpp
    explain/explanation.cpp
    explain/piece_category.cpp
    explain/pixel_ray.cpp
    explain/probe.cpp
    explain/ray_figure.cpp
    explain/ray_path.cpp
    geometry/box.cpp
    geometry/cone.cpp
    geometry/csg.cpp
    geometry/cylinder.cpp
    geometry/plane.cpp
    geometry/polygon.cpp
    geometry/shape.cpp
    geometry/sphere.cpp
    geometry/support.cpp
    geometry/torus.cpp
    geometry/transformed.cpp
    geometry/triangle.cpp
    geometry/triangle_mesh.cpp
    mesh/face_builder.cpp
    mesh/generate.cpp
    mesh/mesh_analysis.cpp
    mesh/obj_reader.cpp
    mesh/off_reader.cpp
    mesh/ply_reader.cpp
    mesh/read_mesh.cpp
    mesh/stl_reader.cpp
    mesh/text_scanner.cpp
    mesh/weld.cpp
    mesh/write_mesh.cpp
    scene/block_reader.cpp
    scene/builder.cpp
    scene/lexer.cpp
    scene/load.cpp
    scene/nff_reader.cpp
    scene/parser.cpp
    scene/scene.cpp
    scene/schema.cpp
    scene/mesh_import.cpp
    scene/shape_reader.cpp
    scene/suggest.cpp
    render/aov.cpp
    render/camera.cpp
    render/intersect.cpp
    render/optics.cpp
    render/render.cpp
    render/sampling.cpp
    render/surface.cpp
    render/whitted.cpp
    volume/estimate.cpp
    volume/exact_volume.cpp
    volume/groups.cpp
    volume/map_image.cpp
    volume/measure.cpp
    volume/segments.cpp
    volume/solids.cpp
    volume/thickness_map.cpp
    volume/view.cpp
)
target_include_directories(strahl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strahl_core PUBLIC glm::glm Threads::Threads
    PRIVATE fmt::fmt tinyobjloader::tinyobjloader_double strahl_options)
target_compile_features(strahl_core PUBLIC cxx_std_20)

# The output formats and the sRGB curve need no image library.
add_library(strahl_image_formats STATIC io/image_formats.cpp)
target_link_libraries(strahl_image_formats PUBLIC strahl_core PRIVATE strahl_options)

# Image files through OpenImageIO, linked directly (tests, tools) ...
add_library(strahl_io STATIC io/image_io.cpp)
target_link_libraries(strahl_io PUBLIC strahl_core strahl_image_formats
    PRIVATE OpenImageIO::OpenImageIO fmt::fmt strahl_options)
set_target_properties(strahl_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(strahl_core strahl_image_formats PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ... or as a module the executable loads in the background (io/image_module.h), so loading
# OpenImageIO's libraries does not hold up parsing and rendering.
add_library(strahl_io_module MODULE io/image_module_entry.cpp)
target_link_libraries(strahl_io_module PRIVATE strahl_io strahl_options)
set_target_properties(strahl_io_module PROPERTIES OUTPUT_NAME strahl-io PREFIX lib
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
# Beside it, the libraries it loads, in the order the loader opens them (libstrahl-io.so.deps).
add_custom_command(TARGET strahl_io_module POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DMODULE=$<TARGET_FILE:strahl_io_module>
        -DOUTPUT=$<TARGET_FILE:strahl_io_module>.deps
        -P ${CMAKE_CURRENT_SOURCE_DIR}/io/list_dependencies.cmake
    VERBATIM)

add_executable(strahl
    app/interrupt.cpp
    app/main.cpp
    app/progress.cpp
    app/ray_command.cpp
    app/render_command.cpp
    app/view_command.cpp
    app/volume_command.cpp
    io/image_module.cpp
    preview/camera_controls.cpp
    preview/camera_statement.cpp
    preview/passes.cpp
    preview/progressive.cpp
    preview/thickness_view.cpp
    preview/viewer.cpp
    preview/window_module.cpp
)
set_source_files_properties(app/interrupt.cpp app/main.cpp app/progress.cpp app/ray_command.cpp
    app/render_command.cpp app/view_command.cpp app/volume_command.cpp
    PROPERTIES COMPILE_OPTIONS "${strahl_front_end_options}")
target_link_libraries(strahl PRIVATE strahl_core strahl_image_formats CLI11::CLI11 fmt::fmt
    nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} strahl_options)
add_dependencies(strahl strahl_io_module)
# Bind every symbol at start-up: while the image module loads, the dynamic loader holds its
# lock, and a worker thread's first call through a lazily bound PLT entry (libm's pow, say)
# would wait for the whole load.
target_link_options(strahl PRIVATE -Wl,-z,now)
target_compile_definitions(strahl PRIVATE STRAHL_VERSION="${PROJECT_VERSION}")
# build/<preset>/strahl, where the README and the tools/ scripts expect it.
set_target_properties(strahl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The window of `strahl view` (GLFW, OpenGL), a module only that command loads
# (preview/window_module.h), so no other command pays for loading them.
if(STRAHL_BUILD_PREVIEW)
    add_library(strahl_preview_module MODULE preview/glfw_window.cpp)
    target_include_directories(strahl_preview_module PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(strahl_preview_module PRIVATE glfw OpenGL::GL strahl_options)
    set_target_properties(strahl_preview_module PROPERTIES OUTPUT_NAME strahl-preview PREFIX lib
        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
    add_dependencies(strahl strahl_preview_module)
endif()
