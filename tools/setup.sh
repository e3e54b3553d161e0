#!/usr/bin/env bash
# Installs the Debian packages feedsim needs, only those that are missing.
# Idempotent and quiet when everything is present. Usage: tools/setup.sh [--no-viewer] [--fuzz]
# The viewer's packages (GLFW, Dear ImGui, OpenGL, libpng, and Xvfb with Mesa's software OpenGL
# for its tests and screenshots) are installed unless --no-viewer is given; clang and its
# libFuzzer and sanitizer runtimes (make fuzz) with --fuzz.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbullet-dev libeigen3-dev liburdfdom-dev libtinyxml-dev libconsole-bridge-dev
  libassimp-dev liblua5.4-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
viewer=1
for arg in "$@"; do
  case "$arg" in
    --no-viewer) viewer=0 ;;
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    *) echo "setup: unknown option '$arg' (--no-viewer, --fuzz)" >&2; exit 2 ;;
  esac
done
if [[ $viewer -eq 1 ]]; then
  packages+=(libglfw3-dev libimgui-dev libgl-dev libpng-dev xvfb xauth libgl1-mesa-dri)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "setup: installing missing Debian packages: ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "setup: error: not root; install them with: sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
