#!/usr/bin/env bash
# The installation works from its prefix: `cmake --install` into a fresh temporary folder, then
# the installed strahl renders a scene (to PNG by itself, to EXR through the image module found
# in lib/strahl/ from bin/; the same bytes as the build tree's strahl), measures a volume,
# explains a ray, and `man` finds its page under share/man.  Usage: test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
prefix=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT
fail() { echo "test_install: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in bin/strahl lib/strahl/libstrahl-io.so \
         share/man/man1/strahl.1.gz share/doc/strahl/README.md share/doc/strahl/copyright \
         share/doc/strahl/docs/scene-format.md; do
    [[ -e $prefix/$f ]] || fail "the installation lacks $f"
done
[[ ! -e $prefix/bin/libstrahl-io.so ]] || fail "a module was installed beside the executable"

cp "$source/scenes/whitted.scene" "$source/scenes/volume/sphere.scene" "$work/"
cd "$work"
"$prefix/bin/strahl" render whitted.scene --width 64 --height 48 -q -o installed.png
"$build/strahl" render whitted.scene --width 64 --height 48 -q -o built.png
cmp installed.png built.png || fail "the installed strahl rendered other bytes than the build's"
"$prefix/bin/strahl" render whitted.scene --width 64 --height 48 -q -o installed.exr
"$build/strahl" render whitted.scene --width 64 --height 48 -q -o built.exr
# (EXR files carry the time they were written: the pixels are compared.)
idiff installed.exr built.exr > /dev/null || fail "the installed strahl wrote another EXR than the build's"
"$prefix/bin/strahl" volume sphere.scene --json > volume.json
grep -q '"volume"' volume.json || fail "strahl volume printed no volume: $(cat volume.json)"
"$prefix/bin/strahl" ray whitted.scene --pixel 32 24 > ray.txt
[[ -s ray.txt ]] || fail "strahl ray printed nothing"

# With the module gone from the prefix, an EXR cannot be written (the executable used the
# installed module, not the build tree's) and a PNG still can (it needs no module).
mv "$prefix/lib/strahl/libstrahl-io.so" "$work/moved.so"
if "$prefix/bin/strahl" render whitted.scene --width 8 --height 6 -q -o none.exr 2> err.txt; then
    fail "strahl rendered EXR without its installed image module"
fi
grep -q "$prefix/lib/strahl/libstrahl-io.so" err.txt || fail "the error names no module path: $(cat err.txt)"
"$prefix/bin/strahl" render whitted.scene --width 8 --height 6 -q -o alone.png ||
    fail "strahl could not render PNG without the image module"
mv "$work/moved.so" "$prefix/lib/strahl/libstrahl-io.so"

if command -v man > /dev/null; then
    MANPATH="$prefix/share/man" MANWIDTH=100 man strahl 2> /dev/null > man.txt || fail "man strahl failed"
    for command in render volume ray view; do
        grep -q "strahl $command" man.txt || fail "the manual page has no strahl $command"
    done
    grep -q -- "--max-depth" man.txt || fail "the manual page lacks render's options"
fi
echo "test_install: installed to a temporary prefix; render, volume, ray and man work from there"
