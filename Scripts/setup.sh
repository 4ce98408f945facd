#!/usr/bin/env bash
# GeoSketch on a fresh Debian 12 machine: installs what is missing, builds,
# and then either runs the main job on a bundled sample (`sample`) or runs
# the whole test suite (`test`): every test that draws nothing under
# AddressSanitizer and UndefinedBehaviorSanitizer, the fuzzers on a fixed
# seed and number of inputs, and every unit, pipeline, Python, ParaView and
# rendering test under xvfb-run.
set -euo pipefail

mode="${1:-sample}"
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${GEOSKETCH_JOBS:-2}"

packages=(
  cmake ninja-build g++ pkg-config
  libvtk9-dev python3-vtk9 libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev
  nlohmann-json3-dev libcli11-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  tesseract-ocr libtesseract-dev libleptonica-dev
  qtbase5-dev libvtk9-qt-dev
  clang libclang-rt-14-dev
  xvfb xauth
  paraview paraview-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
if [ "${#missing[@]}" -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

# ParaView's Python modules (python3-paraview) conflict with python3-vtk9:
# unpacked into a folder of the build instead of installed (the plugin's
# build and bin/geosketch-pvbatch use them from there).
pvpython_root="$top/build/python3-paraview"
if [ ! -d "$pvpython_root/usr/lib/python3/dist-packages/paraview" ]; then
  echo "== unpacking python3-paraview into $pvpython_root"
  download="$(mktemp -d)"
  (cd "$download" && { apt-get download python3-paraview || { $sudo apt-get update && apt-get download python3-paraview; }; })
  rm -rf "$pvpython_root.partial"
  mkdir -p "$pvpython_root.partial"
  dpkg-deb -x "$download"/python3-paraview_*.deb "$pvpython_root.partial"
  mv "$pvpython_root.partial" "$pvpython_root"
  rm -rf "$download"
fi

echo "== building GeoSketch"
cmake -S "$top" -B "$top/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DGEOSKETCH_PARAVIEW=ON -DGEOSKETCH_PARAVIEW_PYTHON_ROOT="$pvpython_root"
cmake --build "$top/build" -j "$jobs"

case "$mode" in
  sample)
    echo "== geosketch interpret Data/maps/fig14-complex.json"
    "$top/build/bin/geosketch" interpret "$top/Data/maps/fig14-complex.json"
    echo "== geosketch query Data/maps/fig14-complex.json: the rock every 100 m down at (300, 500)"
    for z in 0 -100 -200 -300 -399; do echo "300 500 $z"; done |
      "$top/build/bin/geosketch" query "$top/Data/maps/fig14-complex.json"
    echo "== geosketch section Data/sections/fig14-illustrative.json: its strokes, and the layer every 100 down x = 600"
    "$top/build/bin/geosketch" section "$top/Data/sections/fig14-illustrative.json" --report
    for y in 450 350 250 150 50; do echo "600 $y"; done |
      "$top/build/bin/geosketch" section "$top/Data/sections/fig14-illustrative.json" --query
    ;;
  test)
    echo "== kernel, VTK adapters and command line with AddressSanitizer and UndefinedBehaviorSanitizer"
    # Everything but the Python wrapping (Debian's python3 is not
    # instrumented), the benchmarks and GeoSketch Studio (its tests all
    # open windows); every test but those labelled
    # `render` (they open a window), with no display. (Line tables only,
    # -g1: enough for the sanitizers' reports, and a third less compile time
    # for the CGAL units, RockVolumes.cxx alone 7 minutes of a core with -g.)
    # A sanitizer's report ends the program with exit code 86, which no
    # command-line test takes for an expected exit code (1 and 2 are).
    cmake -S "$top" -B "$top/build-sanitize" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
      -DGEOSKETCH_KERNEL_ONLY=OFF -DGEOSKETCH_SANITIZE=address,undefined -DGEOSKETCH_WRAP_PYTHON=OFF \
      -DGEOSKETCH_BENCHMARKS=OFF -DGEOSKETCH_STUDIO=OFF
    cmake --build "$top/build-sanitize" -j "$jobs"
    (cd "$top/build-sanitize" &&
      env -u DISPLAY ASAN_OPTIONS=exitcode=86 UBSAN_OPTIONS=exitcode=86:print_stacktrace=1 \
        ctest --output-on-failure -j "$jobs" -LE render)

    echo "== document, interpretation and meshing fuzzers (libFuzzer, a fixed seed and number of inputs)"
    CC=clang CXX=clang++ cmake -S "$top" -B "$top/build-fuzz" -G Ninja \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
      -DGEOSKETCH_FUZZ=ON -DGEOSKETCH_SANITIZE=address,undefined \
      -DGEOSKETCH_FUZZ_SEED=1 -DGEOSKETCH_FUZZ_SECONDS=0 -DGEOSKETCH_FUZZ_RUNS_SCALE=1
    cmake --build "$top/build-fuzz" -j "$jobs" --target geosketch_fuzzers
    (cd "$top/build-fuzz" && ctest --output-on-failure -j "$jobs")

    echo "== the whole suite"
    cd "$top/build"
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j "$jobs"
    ;;
  *)
    echo "usage: $0 sample|test" >&2
    exit 2
    ;;
esac
