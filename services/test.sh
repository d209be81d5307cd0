#!/usr/bin/env bash
# The test command: installs packages, configures, builds and runs every test under ctest.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${PASSID_BUILD_DIR:-$root/build}
bash "$root/services/setup.sh"
bash "$root/services/build.sh"
cd "$build_dir"
ctest --output-on-failure --timeout 600 -j "$(nproc)"
