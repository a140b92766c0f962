# strahl: an educational Whitted raytracer with a volume-by-ray-casting mode.
cmake_minimum_required(VERSION 3.25)
project(strahl VERSION 0.1.0 DESCRIPTION "educational Whitted raytracer" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRAHL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(STRAHL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STRAHL_BUILD_TESTS "Build the test suite" ON)
option(STRAHL_BUILD_PREVIEW "Build the window of strahl view (GLFW, OpenGL)" ON)
option(STRAHL_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; implies sanitizers)" OFF)

# Warnings and sanitizers travel as an INTERFACE target, linked by every target of ours.
add_library(strahl_options INTERFACE)
# No fused multiply-adds behind our back: the SIMD walks (built for AVX2 and AVX-512, which
# have FMA) must round exactly as the portable code does, so answers do not depend on the CPU.
target_compile_options(strahl_options INTERFACE -Wall -Wextra -Wshadow -Wconversion
    -ffp-contract=off $<$<BOOL:${STRAHL_WARNINGS_AS_ERRORS}>:-Werror>)
if(STRAHL_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "STRAHL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
    endif()
    # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer's main.
    set(STRAHL_SANITIZE ON)
    target_compile_options(strahl_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(STRAHL_SANITIZE)
    target_compile_options(strahl_options INTERFACE -fsanitize=address,undefined
        -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(strahl_options INTERFACE -fsanitize=address,undefined)
endif()
# Under the sanitizers the command line's files, Catch2's main and the command-line tests build
# at -O0: the suite spends its time in the core, which keeps -O1, while those files spend theirs
# compiling CLI11 and Catch2 (-O0 builds them 2-3x faster). Only files that do not link the
# core, or that no other file shares inline functions with, may: the linker keeps one copy of
# each inline function, and a -O0 copy of one the core calls (first_hit, say) slows the core.
set(strahl_front_end_options "")
if(STRAHL_SANITIZE AND NOT STRAHL_FUZZ)
    set(strahl_front_end_options -O0)
endif()

find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
if(STRAHL_BUILD_PREVIEW)
    find_package(glfw3 3.3 CONFIG REQUIRED)
    find_package(OpenGL REQUIRED)
endif()
# Debian's OpenImageIO target names /usr/include/opencv4, which does not exist without OpenCV.
foreach(oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
    get_target_property(oiio_includes ${oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
    list(FILTER oiio_includes EXCLUDE REGEX "opencv4")
    set_target_properties(${oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${oiio_includes}")
endforeach()

add_subdirectory(src)

# A Debian package of the installation: cpack --config build/<preset>/CPackConfig.cmake, or
# tools/check-deb, which also installs it with apt and runs it. Its dependencies are those of
# the libraries the executable and its modules link (dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME strahl)
set(CPACK_PACKAGE_VENDOR "strahl")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "educational Whitted raytracer with a volume-by-ray-casting mode")
set(CPACK_PACKAGE_DESCRIPTION "strahl renders scenes (its own format, SPD's NFF files, triangle
meshes) with Whitted ray tracing, measures the volume of their solids by casting rays through
them, and explains single rays: their crossings, pieces and shading.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "strahl developers")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)

if(STRAHL_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(STRAHL_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
