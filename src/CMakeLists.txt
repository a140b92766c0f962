# Targets: strahl_core (geometry, scene, rendering; links neither OpenImageIO nor GLFW),
# strahl_io (image files through OpenImageIO), and the strahl executable.

add_library(strahl_core STATIC
    accel/bvh.cpp
    core/diag.cpp
    geometry/cone.cpp
    geometry/cylinder.cpp
    geometry/plane.cpp
    geometry/polygon.cpp
    geometry/shape.cpp
    geometry/sphere.cpp
    geometry/triangle.cpp
    scene/block_reader.cpp
    scene/builder.cpp
    scene/lexer.cpp
    scene/load.cpp
    scene/nff_reader.cpp
    scene/parser.cpp
    scene/scene.cpp
    scene/schema.cpp
    scene/suggest.cpp
    render/camera.cpp
    render/intersect.cpp
    render/optics.cpp
    render/render.cpp
    render/sampling.cpp
    render/surface.cpp
    render/whitted.cpp
)
target_include_directories(strahl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strahl_core PUBLIC glm::glm Threads::Threads PRIVATE strahl_options)
target_compile_features(strahl_core PUBLIC cxx_std_20)

add_library(strahl_io STATIC
    io/image_io.cpp
)
target_link_libraries(strahl_io PUBLIC strahl_core PRIVATE OpenImageIO::OpenImageIO fmt::fmt strahl_options)

add_executable(strahl
    app/main.cpp
    app/progress.cpp
    app/render_command.cpp
)
target_link_libraries(strahl PRIVATE strahl_core strahl_io CLI11::CLI11 fmt::fmt strahl_options)
target_compile_definitions(strahl PRIVATE STRAHL_VERSION="${PROJECT_VERSION}")
# build/<preset>/strahl, where the README and the tools/ scripts expect it.
set_target_properties(strahl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
