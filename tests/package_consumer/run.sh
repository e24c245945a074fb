#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then configures, builds and runs the consumer against it, with the
# compilers of that build (a sanitized package needs the sanitizer runtime of the compiler that built it; its
# exported targets carry the sanitizer flags themselves).
set -euo pipefail
build_dir=$1 source_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$build_dir/CMakeCache.txt"; }
cmake -S "$source_dir" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_C_COMPILER="$(cache_value CMAKE_C_COMPILER)" -DCMAKE_CXX_COMPILER="$(cache_value CMAKE_CXX_COMPILER)" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
