#!/usr/bin/env bash
# Sets up, builds and runs PeelAway on Debian bookworm.
#
#   Scripts/peelaway.sh demo    install packages, build, render the default
#                               phantom to build/peelaway.png
#   Scripts/peelaway.sh test    install packages, build, run the test suite
#   Scripts/peelaway.sh build   install packages and build only
#
# Packages are installed with apt-get when the script runs as root (as on a
# fresh machine or CI); otherwise it uses sudo if the packages are missing.
# Environment: BUILD_DIR (default build), JOBS (default 2).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
build_dir="${BUILD_DIR:-build}"
jobs="${JOBS:-2}"
python=/usr/bin/python3
xvfb=(xvfb-run -a -s "-screen 0 1280x1024x24")

packages=(
  build-essential cmake git pkg-config
  libvtk9-dev python3-vtk9 vtk9 libglm-dev
  python3-dev python3-numpy
  xvfb xauth libgl1-mesa-dri mesa-utils
)

install_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  echo "== installing: ${missing[*]}"
  "${sudo[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
}

build() {
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release \
    -DPEELAWAY_PYTHON_EXECUTABLE="$python" -DPython3_EXECUTABLE="$python"
  cmake --build "$build_dir" -j "$jobs"
}

demo() {
  local out="$here/$build_dir/peelaway.png"
  PYTHONPATH="$here/$build_dir/lib/python3/dist-packages" \
    "${xvfb[@]}" "$python" Examples/Python/RenderPeel.py --output "$out"
}

run_tests() {
  "${xvfb[@]}" ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
}

case "${1:-}" in
  demo) install_packages; build; demo ;;
  test) install_packages; build; run_tests ;;
  build) install_packages; build ;;
  *) echo "usage: $0 demo|test|build" >&2; exit 2 ;;
esac
