#!/usr/bin/env bash
# The main job: installs packages, builds, and runs passid's current end-to-end job.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${PASSID_BUILD_DIR:-$root/build}
bash "$root/services/setup.sh"
bash "$root/services/build.sh"
"$build_dir/services/passid" model inspect "$root/config/robots/talos/talos.urdf"
