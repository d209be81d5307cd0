#!/usr/bin/env bash
# cmake --install and the .deb of a built tree (argument: the build folder), checked from the
# installed paths: the files are where they belong, `passid --version` and `passid model inspect`
# (its default model: the installed config/) run. Nothing is installed on the machine itself.
set -euo pipefail
build=$(cd "$1" && pwd)
scratch=$(mktemp -d /tmp/passid-package.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "package test: $*" >&2; exit 1; }

check_tree() {  # <root of a prefix>
  local p=$1
  for exe in passid passid-sim passid-controller passid-planner passid-monitor; do
    [ -x "$p/bin/$exe" ] || fail "$p/bin/$exe is missing"
  done
  for f in share/passid/config/scenarios/force_contact.yaml share/passid/config/dds/passid_profiles.xml \
           share/passid/config/robots/talos/talos.urdf share/passid/plot/plot_run.py \
           share/passid/systemd/example.env lib/systemd/system/passid@.target \
           lib/systemd/system/passid-controller@.service share/passid/view/index.html \
           share/passid/view/view.js share/passid/view/view.css; do
    [ -f "$p/$f" ] || fail "$p/$f is missing"
  done
  grep -q "ExecStart=$2/bin/passid-controller " "$p/lib/systemd/system/passid-controller@.service" ||
    fail "the controller unit does not start $2/bin/passid-controller"
  local version inspect
  version=$("$p/bin/passid" --version) || fail "passid --version failed"
  [[ $version == passid\ * ]] || fail "passid --version printed '$version'"
  inspect=$("$p/bin/passid" model inspect) || fail "passid model inspect failed"
  grep -q "configuration nq = 39" <<<"$inspect" || fail "passid model inspect: $inspect"
  grep -q "$p/share/passid/config/robots/talos/talos.urdf" <<<"$inspect" ||
    fail "passid model inspect did not read the installed model: $(head -1 <<<"$inspect")"
  local view_help
  view_help=$("$p/bin/passid" view --help) || fail "passid view --help failed"
  grep -q "default: $p/share/passid/view" <<<"$view_help" ||
    fail "an installed passid view does not serve the installed page: $(grep web-dir <<<"$view_help")"
  echo "package test: $p: $version; $(head -1 <<<"$inspect")"
}

# 1. cmake --install into a scratch prefix
cmake --install "$build" --prefix "$scratch/prefix" >"$scratch/install.log" ||
  { cat "$scratch/install.log"; fail "cmake --install failed"; }
check_tree "$scratch/prefix" "$scratch/prefix"

# 2. the .deb: its file list and Depends, then its files extracted into a scratch root
(cd "$scratch" && cpack --config "$build/CPackConfig.cmake" -B "$scratch/pkg" >"$scratch/cpack.log") ||
  { cat "$scratch/cpack.log"; fail "cpack failed"; }
deb=$(ls "$scratch"/pkg/passid_*.deb) || fail "no passid_*.deb made"
listing=$(dpkg-deb -c "$deb")  # (not piped into grep -q: pipefail and SIGPIPE)
grep -q '\./usr/bin/passid-controller$' <<<"$listing" || fail "$deb has no /usr/bin/passid-controller"
grep -q '\./usr/lib/systemd/system/passid@.target$' <<<"$listing" || fail "$deb has no unit files"
depends=$(dpkg-deb -f "$deb" Depends)
grep -q 'libfastrtps' <<<"$depends" || fail "$deb Depends lacks the Fast DDS library: $depends"
dpkg-deb -x "$deb" "$scratch/root"
check_tree "$scratch/root/usr" "/usr"
echo "package test: $(basename "$deb") ok (Depends: $depends)"
