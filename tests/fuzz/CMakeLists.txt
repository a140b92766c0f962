# The fuzz targets for every reader of untrusted files (docs/hardening.md). With -DSTRAHL_FUZZ=ON
# and clang they link libFuzzer (tools/fuzz builds and runs them, over the libraries built with
# coverage instrumentation, AddressSanitizer and UndefinedBehaviorSanitizer). In the test suite
# they link replay_main.cpp instead and replay their seeds, the files of their format in scenes/
# and tests/data/, as CTest tests: the targets keep building, and under the sanitize preset the
# seeds are read under its sanitizers.
add_custom_target(strahl_fuzz)

if(STRAHL_FUZZ)
    set(fuzz_output_dir ${PROJECT_BINARY_DIR}/fuzz)
else()
    add_library(strahl_fuzz_replay OBJECT replay_main.cpp)
    target_link_libraries(strahl_fuzz_replay PRIVATE strahl_core strahl_options)
    target_include_directories(strahl_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR}/src)
    set(fuzz_output_dir ${CMAKE_CURRENT_BINARY_DIR})
    # Includes named by a seed resolve against the working folder, kept empty as tools/fuzz
    # keeps it, so every seed is read as the fuzzer reads it.
    set(fuzz_cwd ${CMAKE_CURRENT_BINARY_DIR}/cwd)
    file(MAKE_DIRECTORY ${fuzz_cwd})
endif()

function(strahl_add_fuzzer name source extension)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE strahl_scene strahl_options)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${fuzz_output_dir})
    add_dependencies(strahl_fuzz ${name})
    if(STRAHL_FUZZ)
        target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    else()
        target_link_libraries(${name} PRIVATE strahl_fuzz_replay)
        add_test(NAME seeds.${name}
            COMMAND ${name} ${extension} ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/tests/data
            WORKING_DIRECTORY ${fuzz_cwd})
    endif()
endfunction()

strahl_add_fuzzer(fuzz_scene fuzz_scene.cpp scene)
strahl_add_fuzzer(fuzz_nff fuzz_nff.cpp nff)
# One mesh reader per target, so each gets its own corpus and its own coverage figure.
foreach(format obj stl ply off)
    strahl_add_fuzzer(fuzz_${format} fuzz_mesh_reader.cpp ${format})
    target_compile_definitions(fuzz_${format} PRIVATE STRAHL_FUZZ_MESH_NAME="fuzz.${format}")
endforeach()
