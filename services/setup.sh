#!/usr/bin/env bash
# Installs every Debian package passid needs to build, test and run (idempotent).
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git clang-format
  libeigen3-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml2-dev
  libbullet-dev libbullet-extras-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools
  liboctomap-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  iproute2 procps openssl
  python3 python3-matplotlib
  libboost-dev chromium
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Socket buffers of 4 MB for the localhost UDP transport (config/dds/passid_profiles.xml): the
# kernel caps a socket's request at these limits. Raised only when lower; a machine that does not
# allow it (a container) keeps its limits and is told so.
for limit in rmem_max wmem_max; do
  file=/proc/sys/net/core/$limit
  if [ -r "$file" ] && [ "$(cat "$file")" -lt 4194304 ]; then
    echo 4194304 | "${sudo_cmd[@]}" tee "$file" >/dev/null 2>&1 ||
      echo "setup: warning: net.core.$limit stays $(cat "$file") (DDS socket buffers capped there)"
  fi
done

# Node.js and npm build `passid view`'s page (services/view/web). Debian's packages when no node
# and npm are there; a machine with another Node.js (e.g. one that bundles npm and conflicts with
# Debian's npm package) keeps its own.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
