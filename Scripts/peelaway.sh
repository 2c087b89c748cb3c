#!/usr/bin/env bash
# Sets up, builds and runs PeelAway on Debian bookworm.
#
#   Scripts/peelaway.sh demo    install packages, build, render the default
#                               phantom to build/peelaway.png
#   Scripts/peelaway.sh test    install packages, build, run the test suite,
#                               then the sanitizer tests, the fuzzer and the
#                               ParaView plugin's tests (below)
#   Scripts/peelaway.sh build   install packages and build only
#   Scripts/peelaway.sh sanitize  install packages, then only the sanitizer
#                               tests and the fuzzer of `test`
#   Scripts/peelaway.sh plugin  install packages, build, then build and test
#                               the ParaView plugin (in $BUILD_DIR-paraview)
#   Scripts/peelaway.sh vtk92   install packages, then build and run the suite
#                               against ParaView 5.11's VTK 9.2 (below)
#
# Packages are installed with apt-get when the script runs as root (as on a
# fresh machine or CI); otherwise it uses sudo if the packages are missing.
# Environment: BUILD_DIR (default build), JOBS (default 2), FUZZ_SECONDS
# (default 60).
#
# After the suite, `test` builds the libraries and their C++ tests with
# AddressSanitizer + UndefinedBehaviorSanitizer (gcc, PEELAWAY_SANITIZE) in
# $BUILD_DIR-asan and runs them (the GL tests under Xvfb), then builds the
# libFuzzer target (clang, PEELAWAY_FUZZ) in $BUILD_DIR-fuzz and fuzzes for FUZZ_SECONDS from a copy
# of Testing/Fuzz/corpus, and the math target for half as long. Any
# sanitizer report fails the script. Then it builds the ParaView plugin
# against Debian's ParaView 5.11, unpacked (not installed) into
# $BUILD_DIR-paraview/root, and runs its tests with ctest: pvpython, pvbatch
# (2 MPI ranks) and a smoke test of its box widget in the paraview GUI.
# Then the whole suite once more against that ParaView's VTK 9.2, in
# $BUILD_DIR-vtk92 (run_vtk92_tests says what it leaves out).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
build_dir="${BUILD_DIR:-build}"
jobs="${JOBS:-2}"
python=/usr/bin/python3
# -noreset: Xvfb otherwise resets when its last client leaves, and a window
# opened during the reset fails with "bad X server connection".
xvfb=(xvfb-run -a -s "-screen 0 1280x1024x24 -noreset")

packages=(
  build-essential cmake git pkg-config
  libvtk9-dev python3-vtk9 vtk9 libglm-dev
  python3-dev python3-numpy
  xvfb xauth libgl1-mesa-dri mesa-utils
  clang-14 libclang-rt-14-dev valgrind
  mricron-data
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

# ctest in a build folder (default $BUILD_DIR) under Xvfb; further
# arguments go to ctest.
run_tests() {
  local dir="${1:-$build_dir}"
  [ $# -eq 0 ] || shift
  "${xvfb[@]}" ctest --test-dir "$dir" --output-on-failure -j "$jobs" "$@" && return 0
  # A test that could not open the display (VTK's "bad X server connection"
  # from Xvfb, seen now and then on loaded machines) says nothing about
  # PeelAway: when every failure is one of those, they run once more, on a
  # new Xvfb; any other failure, or a second display failure, fails the run.
  local rerun
  rerun="$("$python" Scripts/display_failures.py "$dir")"
  [ -n "$rerun" ] || return 1
  echo "== could not open the display, running again: $(echo "$rerun" | tr '\n' ' ')"
  "${xvfb[@]}" ctest --test-dir "$dir" --output-on-failure \
    -R "^($(echo "$rerun" | sed 's/[][\.*^$+?(){}|]/\\&/g' | paste -sd '|'))\$"
}

# Reports are fatal and come with a stack; only the suppressions in
# Testing/Sanitizers (each says why) are accepted.
sanitizer_env=(
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  LSAN_OPTIONS="suppressions=$here/Testing/Sanitizers/lsan.supp:print_suppressions=0"
)

# PeelAway's C++ tests under ASan + UBSan in $BUILD_DIR-asan: the Filters
# tests, then the GL tests (run_sanitizer_gl_tests).
run_sanitizer_tests() {
  local dir="$build_dir-asan"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPEELAWAY_SANITIZE=ON \
    -DPEELAWAY_WRAP_PYTHON=OFF -DPEELAWAY_BUILD_EXAMPLES=OFF -DPEELAWAY_BUILD_BENCHMARKS=OFF
  cmake --build "$dir" -j "$jobs" \
    --target PeelAwayFiltersCxxTests PeelAwayRenderingCxxTests PeelAwayInteractionCxxTests
  env "${sanitizer_env[@]}" ctest --test-dir "$dir" --output-on-failure -j "$jobs" \
    -L '^PeelAwayFilters$' --no-tests=error
  run_sanitizer_gl_tests "$dir"
}

# The GL tests that the ASan run leaves out, each with the reason:
# - label PeelAwayLarge (TestPeelVolumeMapperExtremeLarge: a 512^3 volume
#   and template, about 3 GiB): the main suite runs it; under ASan it adds
#   time and memory and checks no code that the 48^3 extreme cases do not.
sanitizer_gl_exclude_labels='^PeelAwayLarge$'

# The Rendering and Interaction C++ tests under ASan + UBSan, under Xvfb
# with Mesa's llvmpipe (neither VTK nor Mesa is instrumented; the test
# executables link -fsanitize=address, so libasan comes first).
# Leak detection stays on. Mesa's DRI driver (swrast_dri.so, llvmpipe) is
# dlopen'd by libGL and dlclose'd when the display closes, before LSan looks:
# what it still holds then (two 56-byte blocks per context, allocated by
# code unloaded with it) is referenced only from the unloaded driver's data,
# so LSan reports it as leaked, from a frame with no module that no
# suppression can name.
# Preloading the driver keeps it mapped to the end: LSan then finds those
# blocks reachable and reports nothing, with no suppression. LD_PRELOAD is
# given to ctest (and so to the tests), not to xvfb-run and the X server;
# libasan is preloaded first because ASan must be the first DSO.
# Xvfb's -noreset (in xvfb) matters most here: with the driver preloaded a
# test's next window often met the server's reset.
run_sanitizer_gl_tests() {
  local dir="$1"
  local asan driver
  asan="$(ldd "$dir/bin/PeelAwayRenderingCxxTests" | awk '$1 ~ /^libasan\.so/ { print $3 }')"
  driver="/usr/lib/$(gcc -dumpmachine)/dri/swrast_dri.so"
  if [ ! -f "$asan" ] || [ ! -f "$driver" ]; then
    echo "== sanitizer GL tests: libasan ($asan) or Mesa's driver ($driver) not found" >&2
    return 1
  fi
  "${xvfb[@]}" env "${sanitizer_env[@]}" LD_PRELOAD="$asan $driver" \
    ctest --test-dir "$dir" --output-on-failure -j "$jobs" \
    -L '^PeelAway(Rendering|Interaction)$' -LE "$sanitizer_gl_exclude_labels" --no-tests=error
}

# libFuzzer (Testing/Fuzz): PeelFuzz on the Filters for FUZZ_SECONDS, then
# PeelMathFuzz on the VTK-free math for half as long, each from a copy of
# its seed corpus so that the source tree is not written.
run_fuzzer() {
  local dir="$build_dir-fuzz"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPEELAWAY_FUZZ=ON \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DPEELAWAY_WRAP_PYTHON=OFF -DPEELAWAY_BUILD_EXAMPLES=OFF -DPEELAWAY_BUILD_BENCHMARKS=OFF \
    -DBUILD_TESTING=OFF
  cmake --build "$dir" -j "$jobs" --target PeelFuzz PeelMathFuzz
  local artifacts
  artifacts="$(cd "$dir" && pwd)/fuzz-artifacts"
  mkdir -p "$artifacts"
  local seconds="${FUZZ_SECONDS:-60}"
  local target time corpus rc
  for target in PeelFuzz:"$seconds" PeelMathFuzz:"$(( (seconds + 1) / 2 ))"; do
    time="${target#*:}"
    target="${target%%:*}"
    corpus="$(mktemp -d)"
    cp Testing/Fuzz/corpus/"$target"/* "$corpus/"
    rc=0
    env "${sanitizer_env[@]}" "$dir/bin/$target" -max_total_time="$time" \
      -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/" \
      "$corpus" || rc=$?
    rm -rf "$corpus"
    if [ "$rc" -ne 0 ]; then
      echo "== $target failed (exit $rc); the input is in $artifacts" >&2
      return "$rc"
    fi
  done
}

# The ParaView plugin, in $BUILD_DIR-paraview: Debian's paraview,
# paraview-dev and python3-paraview unpacked with dpkg -x into root/ (never
# installed: python3-paraview conflicts with python3-vtk9), the plugin
# project (Module/ParaView) configured and built against them in build/,
# and its tests run by that build's ctest (Module/ParaView/Plugin/Testing):
# pvpython against the VTK build's results, 2 MPI ranks of pvbatch, and the
# Qt GUI (paraview). Their logs and outputs are in build/Testing/Temporary.
plugin_packages=(
  openmpi-bin python3-mpi4py python3-six libavcodec59 libavformat59 libavutil57
  libswscale6 libdouble-conversion3 libgdal32 libgl2ps1.4 libglew2.2 libhdf5-openmpi-103-1
  libnetcdf19 libtheora0 libogg0 libopengl0 libxcursor1 libpython3.11
)
# What the unpacked paraview (the Qt GUI) needs beyond those: Qt 5 (Core,
# Gui, Widgets, Network also come with libvtk9-dev; Help and OpenGL do not),
# x11-apps for xwd, its screen capture, and xdotool for the mouse and key
# input its test gives through the X server.
plugin_gui_packages=(libqt5core5a libqt5gui5 libqt5widgets5 libqt5network5 libqt5help5
  libqt5opengl5 x11-apps xdotool)
# What the plugin's Qt part (its panel widget) is built with: Qt 5's
# development files for the components ParaView's Qt modules use (OpenGL, Network,
# Widgets, Svg, Help).
plugin_qt_dev_packages=(qtbase5-dev libqt5opengl5-dev libqt5svg5-dev qttools5-dev)
# Debian's paraview, paraview-dev and python3-paraview, unpacked (not
# installed) into $BUILD_DIR-paraview/root, with the packages their
# libraries need; paraview_root is set to that folder.
unpack_paraview() {
  packages=("${plugin_packages[@]}" "${plugin_gui_packages[@]}" "${plugin_qt_dev_packages[@]}")
  install_packages
  local dir="$build_dir-paraview"
  mkdir -p "$dir"
  dir="$(cd "$dir" && pwd)"
  paraview_root="$dir/root"
  if [ ! -x "$paraview_root/usr/bin/pvbatch" ]; then
    mkdir -p "$dir/debs"
    (cd "$dir/debs" && apt-get download paraview paraview-dev python3-paraview)
    local deb
    for deb in "$dir"/debs/*.deb; do dpkg -x "$deb" "$paraview_root"; done
  fi
}

run_plugin() {
  unpack_paraview
  local dir="$build_dir-paraview"
  dir="$(cd "$dir" && pwd)"
  local root="$paraview_root"
  cmake -S Module/ParaView -B "$dir/build" -DCMAKE_BUILD_TYPE=Release \
    -DParaView_DIR="$root/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11" \
    -DPython3_EXECUTABLE="$python" -DPEELAWAY_REFERENCE_PYTHON="$python" \
    -DPEELAWAY_PYTHONPATH="$(cd "$build_dir" && pwd)/lib/python3/dist-packages"
  cmake --build "$dir/build" -j "$jobs"
  # One at a time: the pvbatch and GUI tests each start an Xvfb of their own.
  ctest --test-dir "$dir/build" --output-on-failure --no-tests=error
}

# The suite again against ParaView 5.11's VTK 9.2, in $BUILD_DIR-vtk92:
# PeelAway built on the unpacked ParaView's VTK (its headers, CMake files
# and Python wrapping tools), every C++ test, and the Python tests under
# ParaView's pvpython, which imports that build's package. Left out, with
# the reason:
# - PeelAway-ExampleRenderPeelValgrind: pvpython loads Debian's libhwy (for
#   ParaView's image codecs), whose initializer runs an instruction that
#   Debian's valgrind does not know ("Unrecognised instruction" in
#   hwy::platform::TimerResolution): memcheck stops with SIGILL before the
#   example starts. The Debian build's run checks PeelAway's code under
#   memcheck.
vtk92_exclude='^PeelAway-ExampleRenderPeelValgrind$'
run_vtk92_tests() {
  unpack_paraview
  local dir="$build_dir-vtk92"
  local lib="$paraview_root/usr/lib/x86_64-linux-gnu"
  # ParaView's libraries (and its wrapping tools, run during the build) are
  # found through LD_LIBRARY_PATH, since nothing is installed.
  local LD_LIBRARY_PATH="$lib:$lib/paraview-5.11${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  export LD_LIBRARY_PATH
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release \
    -DVTK_DIR="$lib/cmake/paraview-5.11/vtk" -DPEELAWAY_WRAP_PYTHON=ON \
    -DPEELAWAY_BUILD_EXAMPLES=ON -DPEELAWAY_BUILD_BENCHMARKS=OFF \
    -DPython3_EXECUTABLE="$python" -DPEELAWAY_PYTHON_EXECUTABLE="$paraview_root/usr/bin/pvpython"
  cmake --build "$dir" -j "$jobs"
  echo "== the suite against VTK 9.2 (ParaView 5.11)"
  run_tests "$dir" -E "$vtk92_exclude"
}

# The API-sequence fuzzer (Testing/ApiFuzz, docs/RELIABILITY.md) for
# API_FUZZ_SECONDS (default 120). Its seed is fixed by default, so that the
# test command is a reproducible gate (the corpus replay in ctest holds the
# sequences that once failed); API_FUZZ_SEED=time draws a new one.
run_api_fuzz() {
  local seed="${API_FUZZ_SEED:-1797599402}"
  [ "$seed" != time ] || seed="$(date +%s)"
  echo "== PeelApiFuzz --seed $seed"
  "${xvfb[@]}" "$build_dir/bin/PeelApiFuzz" --seconds "${API_FUZZ_SECONDS:-120}" \
    --seed "$seed" --known Testing/ApiFuzz/corpus --out "$build_dir/api-fuzz"
}

case "${1:-}" in
  demo) install_packages; build; demo ;;
  test) install_packages; build; run_tests; run_api_fuzz; run_sanitizer_tests; run_fuzzer; run_plugin
    run_vtk92_tests ;;
  vtk92) install_packages; run_vtk92_tests ;;
  plugin) install_packages; build; run_plugin ;;
  build) install_packages; build ;;
  sanitize) install_packages; run_sanitizer_tests; run_fuzzer ;;
  *) echo "usage: $0 demo|test|build|sanitize|plugin|vtk92" >&2; exit 2 ;;
esac
