# The layers of docs/architecture.md, bottom up, each a folder and a library that links only the
# layers below it. A layer's files see only its own folder and those below it: each library's
# include path is a folder of the build tree (layers/<name>/) holding links to exactly those
# source folders, so an include of a higher layer ("render/..." from volume/) does not resolve
# and the file does not compile. Every header of a layer is also compiled on its own path
# (layers/<name>.headers.cpp), which catches a header no file of its own layer includes.
# tools/check-layers (the test "layers") checks the same table from docs/architecture.md.

set(strahl_layers_dir ${PROJECT_BINARY_DIR}/layers)

# strahl_layer_folder(NAME [BELOW layer...]): layers/NAME/, the links to the source folders that
# NAME's files may include: its own, and everything the layers BELOW it see.
function(strahl_layer_folder name)
    cmake_parse_arguments(PARSE_ARGV 1 L "" "" "BELOW")
    set(visible ${name})
    foreach(below IN LISTS L_BELOW)
        if(NOT DEFINED strahl_layer_sees_${below})
            message(FATAL_ERROR "layer ${name} stands on ${below}, which is not defined below it")
        endif()
        list(APPEND visible ${strahl_layer_sees_${below}})
    endforeach()
    list(REMOVE_DUPLICATES visible)
    set(strahl_layer_sees_${name} ${visible} PARENT_SCOPE)
    set(dir ${strahl_layers_dir}/${name})
    file(REMOVE_RECURSE ${dir})
    file(MAKE_DIRECTORY ${dir})
    foreach(folder IN LISTS visible)
        file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${dir}/${folder} SYMBOLIC)
    endforeach()
endfunction()

# strahl_layer(NAME SOURCES file... [BELOW layer...] [PUBLIC_LINK target...] [PRIVATE_LINK ...])
# Makes the static library strahl_NAME from NAME/'s files, compiled with layers/NAME/ as their
# only path into src/, and linking only the libraries of the layers BELOW it.
macro(strahl_layer name)
    cmake_parse_arguments(L "" "" "SOURCES;BELOW;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
    strahl_layer_folder(${name} BELOW ${L_BELOW})
    strahl_layer_library(${name} SOURCES ${L_SOURCES} BELOW ${L_BELOW}
        PUBLIC_LINK ${L_PUBLIC_LINK} PRIVATE_LINK ${L_PRIVATE_LINK})
endmacro()

function(strahl_layer_library name)
    cmake_parse_arguments(PARSE_ARGV 1 L "" "" "SOURCES;BELOW;PUBLIC_LINK;PRIVATE_LINK")
    set(dir ${strahl_layers_dir}/${name})
    list(TRANSFORM L_SOURCES PREPEND ${name}/)
    list(TRANSFORM L_BELOW PREPEND strahl_ OUTPUT_VARIABLE below_targets)
    add_library(strahl_${name} STATIC ${L_SOURCES})
    target_include_directories(strahl_${name} PRIVATE ${dir})
    target_link_libraries(strahl_${name} PUBLIC ${below_targets} ${L_PUBLIC_LINK}
        PRIVATE ${L_PRIVATE_LINK} strahl_options)
    set_target_properties(strahl_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)

    file(GLOB headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
        ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.h)
    set(text "// Every header of ${name}/, compiled with only the layers ${name} may see.\n")
    foreach(header IN LISTS headers)
        string(APPEND text "#include \"${header}\"\n")
    endforeach()
    file(CONFIGURE OUTPUT ${strahl_layers_dir}/${name}.headers.cpp CONTENT "${text}")
    add_library(strahl_${name}_headers OBJECT ${strahl_layers_dir}/${name}.headers.cpp)
    target_include_directories(strahl_${name}_headers PRIVATE ${dir})
    target_link_libraries(strahl_${name}_headers PRIVATE ${below_targets} ${L_PUBLIC_LINK}
        ${L_PRIVATE_LINK} strahl_options)
endfunction()

# Values, boxes, limits, diagnostics, threads, file output: the standard library, GLM and fmt.
strahl_layer(core
    SOURCES diag.cpp file_output.cpp memory_budget.cpp module_file.cpp parallel.cpp quartic.cpp
        read_file.cpp worker_pool.cpp zeroed_pages.cpp
    PUBLIC_LINK glm::glm Threads::Threads
    PRIVATE_LINK fmt::fmt)
target_compile_features(strahl_core PUBLIC cxx_std_20)

# A bounding volume hierarchy over bare boxes and its SIMD walks: knows no shape.
strahl_layer(accel SOURCES bvh_tree.cpp BELOW core)

# The shapes and their two questions, first_hit and crossings.
strahl_layer(geometry
    SOURCES box.cpp cone.cpp csg.cpp cylinder.cpp plane.cpp polygon.cpp shape.cpp sphere.cpp
        support.cpp torus.cpp transformed.cpp triangle.cpp triangle_mesh.cpp
    BELOW accel
    PRIVATE_LINK fmt::fmt)

# Plain triangle meshes: the readers, welding, topology and the divergence volume.
strahl_layer(mesh
    SOURCES face_builder.cpp mesh_analysis.cpp obj_reader.cpp off_reader.cpp ply_reader.cpp
        read_mesh.cpp stl_reader.cpp text_scanner.cpp weld.cpp
    BELOW geometry
    PRIVATE_LINK fmt::fmt tinyobjloader::tinyobjloader_double)

# The plain Scene, its file formats and its camera's rays.
strahl_layer(scene
    SOURCES block_reader.cpp builder.cpp camera_rig.cpp lexer.cpp load.cpp mesh_import.cpp
        nff_reader.cpp parser.cpp scene.cpp schema.cpp shape_reader.cpp suggest.cpp
    BELOW mesh
    PRIVATE_LINK fmt::fmt)

# The intersection core: the scene's BVH and the queries over it (nearest hit, shadow
# transmission, every crossing), the shading record of the winning hit, and the inside
# segments of a line.
strahl_layer(intersect
    SOURCES pieces.cpp queries.cpp scene_bvh.cpp segments.cpp surface.cpp
    BELOW scene)

# Pictures: camera samples, the Whitted shader, tiles on threads, debug images.
strahl_layer(render
    SOURCES aov.cpp optics.cpp render.cpp sampling.cpp whitted.cpp
    BELOW intersect
    PRIVATE_LINK fmt::fmt)

# Volumes from crossings: solids, lattices, views, estimates, thickness maps.
strahl_layer(volume
    SOURCES estimate.cpp exact_volume.cpp groups.cpp map_image.cpp measure.cpp solids.cpp
        thickness_map.cpp view.cpp
    BELOW intersect
    PRIVATE_LINK fmt::fmt)

# strahl ray: one ray's crossings, pieces and shading, as text and as a figure.
strahl_layer(explain
    SOURCES explanation.cpp piece_category.cpp pixel_ray.cpp probe.cpp ray_figure.cpp
        ray_path.cpp
    BELOW render
    PRIVATE_LINK fmt::fmt)

# Image files: the formats and the sRGB encoding, strahl's own encoders (PNG through libpng,
# PPM and PFM by hand), and the loader of the module that writes the others through OpenImageIO.
strahl_layer(io
    SOURCES image_formats.cpp image_module.cpp own_formats.cpp png_encoder.cpp pnm_encoder.cpp
        save_image.cpp
    BELOW core
    PRIVATE_LINK fmt::fmt PNG::PNG ${CMAKE_DL_LIBS})

# The files themselves through OpenImageIO, linked directly (tests, tools) ...
add_library(strahl_image_files STATIC io/image_io.cpp)
target_include_directories(strahl_image_files PRIVATE ${strahl_layers_dir}/io)
target_link_libraries(strahl_image_files PUBLIC strahl_io
    PRIVATE OpenImageIO::OpenImageIO fmt::fmt strahl_options)
set_target_properties(strahl_image_files PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ... or as a module the executable loads for the formats it does not encode itself
# (io/image_module.h), so that no other command loads OpenImageIO's libraries.
add_library(strahl_io_module MODULE io/image_module_entry.cpp)
target_include_directories(strahl_io_module PRIVATE ${strahl_layers_dir}/io)
target_link_libraries(strahl_io_module PRIVATE strahl_image_files strahl_options)
set_target_properties(strahl_io_module PROPERTIES OUTPUT_NAME strahl-io PREFIX lib
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)

# strahl view: the progressive render, the thickness view, camera controls, and the loader of
# the window module.
strahl_layer(preview
    SOURCES camera_controls.cpp camera_statement.cpp passes.cpp progressive.cpp
        thickness_view.cpp viewer.cpp window_module.cpp
    BELOW explain volume io
    PRIVATE_LINK fmt::fmt ${CMAKE_DL_LIBS})

# The window of `strahl view` (GLFW, OpenGL), a module only that command loads
# (preview/window_module.h), so no other command pays for loading them. It knows nothing of
# strahl but its interface, preview/window_api.h.
if(STRAHL_BUILD_PREVIEW)
    add_library(strahl_preview_module MODULE preview/glfw_window.cpp)
    target_include_directories(strahl_preview_module PRIVATE ${strahl_layers_dir}/preview)
    target_link_libraries(strahl_preview_module PRIVATE glfw OpenGL::GL strahl_options)
    set_target_properties(strahl_preview_module PROPERTIES OUTPUT_NAME strahl-preview PREFIX lib
        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
endif()

# The command line: it sees every layer.
set(app_sources app/interrupt.cpp app/main.cpp app/progress.cpp app/ray_command.cpp
    app/render_command.cpp app/view_command.cpp app/volume_command.cpp)
strahl_layer_folder(app BELOW preview)
add_executable(strahl ${app_sources})
target_include_directories(strahl PRIVATE ${strahl_layers_dir}/app)
set_source_files_properties(${app_sources} PROPERTIES COMPILE_OPTIONS "${strahl_front_end_options}")
target_link_libraries(strahl PRIVATE strahl_preview CLI11::CLI11 fmt::fmt
    nlohmann_json::nlohmann_json strahl_options)
add_dependencies(strahl strahl_io_module)
if(STRAHL_BUILD_PREVIEW)
    add_dependencies(strahl strahl_preview_module)
endif()
# Bind every symbol at start-up: while the image module loads beside a render (for the formats
# strahl does not encode itself), the dynamic loader holds its lock, and a worker thread's first
# call through a lazily bound PLT entry (libm's pow, say) would wait for the whole load.
target_link_options(strahl PRIVATE -Wl,-z,now)
target_compile_definitions(strahl PRIVATE STRAHL_VERSION="${PROJECT_VERSION}")
# build/<preset>/strahl, where the README and the tools/ scripts expect it.
set_target_properties(strahl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The manual page, from the commands' own help (tools/make-manpage), gzipped as Debian keeps them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/strahl.1 ${PROJECT_BINARY_DIR}/strahl.1.gz
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
        $<TARGET_FILE:Python3::Interpreter> ${PROJECT_SOURCE_DIR}/tools/make-manpage
        $<TARGET_FILE:strahl> ${PROJECT_BINARY_DIR}/strahl.1
    COMMAND gzip -9 -n -f -k ${PROJECT_BINARY_DIR}/strahl.1
    DEPENDS strahl ${PROJECT_SOURCE_DIR}/tools/make-manpage
    COMMENT "Writing the manual page strahl.1 from strahl's help"
    VERBATIM)
add_custom_target(strahl_manpage ALL DEPENDS ${PROJECT_BINARY_DIR}/strahl.1.gz)

# The installation: bin/strahl, its modules in lib/strahl/ (core/module_file.h finds them there
# from the executable), the manual page and the documents.
include(GNUInstallDirs)
set(strahl_module_install_dir lib/strahl)  # core/module_file.h: kInstalledModuleDir, from bin/
install(TARGETS strahl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS strahl_io_module LIBRARY DESTINATION ${strahl_module_install_dir})
if(STRAHL_BUILD_PREVIEW)
    install(TARGETS strahl_preview_module LIBRARY DESTINATION ${strahl_module_install_dir})
endif()
install(FILES ${PROJECT_BINARY_DIR}/strahl.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME copyright)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
