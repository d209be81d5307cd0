#!/usr/bin/env bash
# The main job: installs packages, builds, and runs the paper's force-contact scenario (Sec. VI-A)
# end to end over DDS, passive and classic, into runs/; prints the summary and where the plots are.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${PASSID_BUILD_DIR:-$root/build}
bash "$root/services/setup.sh"
bash "$root/services/build.sh"
out="$root/runs/force_contact-$(date -u +%Y%m%dT%H%M%SZ)"
"$build_dir/services/passid" run "$root/config/scenarios/force_contact.yaml" --compare --out "$out" "$@"
