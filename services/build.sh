#!/usr/bin/env bash
# Configures and builds passid into build/ (Release, Ninja, ccache); used by main.sh and test.sh.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${PASSID_BUILD_DIR:-$root/build}
jobs=${PASSID_JOBS:-$(nproc)}
# ccache hits survive a clone into another folder when paths are taken relative to the root.
export CCACHE_BASEDIR="$root"
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build_dir" --parallel "$jobs"
