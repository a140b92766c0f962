# libFuzzer targets for every reader of untrusted files (docs/hardening.md), built only with
# -DSTRAHL_FUZZ=ON and clang. tools/fuzz builds and runs them; each links strahl_core built
# with coverage instrumentation, AddressSanitizer and UndefinedBehaviorSanitizer.
add_custom_target(strahl_fuzz)

function(strahl_add_fuzzer name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE strahl_core strahl_options)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    add_dependencies(strahl_fuzz ${name})
endfunction()

strahl_add_fuzzer(fuzz_scene fuzz_scene.cpp)
strahl_add_fuzzer(fuzz_nff fuzz_nff.cpp)
# One mesh reader per target, so each gets its own corpus and its own coverage figure.
foreach(format obj stl ply off)
    strahl_add_fuzzer(fuzz_${format} fuzz_mesh_reader.cpp)
    target_compile_definitions(fuzz_${format} PRIVATE STRAHL_FUZZ_MESH_NAME="fuzz.${format}")
endforeach()
