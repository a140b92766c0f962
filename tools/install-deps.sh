#!/usr/bin/env bash
# Installs every Debian 12 package strahl's build, tests and tools need: the one list, kept here.
# Idempotent; run as root (or through sudo). Usage: tools/install-deps.sh
set -euo pipefail

packages=(
    # build: python3 writes the manual page, dpkg-dev's dpkg-shlibdeps the package's dependencies
    build-essential cmake ninja-build pkg-config git clang-format python3 dpkg-dev
    # libraries
    libglm-dev libpng-dev libopenimageio-dev libfmt-dev libcli11-dev nlohmann-json3-dev libtbb-dev
    libtinyobjloader-dev libglfw3-dev libgl-dev
    # tests: Catch2, OpenImageIO's command-line tools (oiiotool, idiff), script (a terminal for
    # the progress-bar test), a virtual display, xdotool (clicks in strahl view), xmllint (the
    # SVG figure is well-formed XML), GNU parallel (tools/render-tiles), man (the installed
    # manual page); python3 (above) runs tools/make-abgabe --check and tools/check-layers
    catch2 openimageio-tools bsdutils xvfb xauth libgl1-mesa-dri libglx-mesa0 xdotool
    libxml2-utils parallel man-db
    # tools/: benchmarks and plots, the reference renderer, fuzzing, the Embree references the
    # benchmarks build for themselves (never linked into strahl)
    libbenchmark-dev povray python3-matplotlib time clang libclang-rt-14-dev libembree-dev
)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
    echo "install-deps: all ${#packages[@]} packages already installed"
    exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
