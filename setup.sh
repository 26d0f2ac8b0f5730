#!/usr/bin/env bash
# SonicVolume set-up, the one script that installs anything. On a fresh Debian bookworm (ParaView
# 5.11, Qt 5) or trixie (ParaView 5.13, Qt 6); the release is read from /etc/os-release:
#   bash setup.sh demo   install packages, build, run the demo (out/: .vti files, pictures,
#                        sounds, and three videos with sound after the paper's Figs. 5-7)
#   bash setup.sh test   install packages, build, run the whole test suite with ctest, then
#                        the server-only build and its checks (as `server`)
#   bash setup.sh build  install packages and build only
#   bash setup.sh deps   install packages only
#   bash setup.sh sanitize  install packages, build the core, the Filters module and their tests
#                        with AddressSanitizer + UndefinedBehaviorSanitizer in build-sanitize/
#                        and run them with ctest (any sanitizer report fails)
#   bash setup.sh server install packages, build the server-only plugin (-DSONICVOLUME_BUILD_GUI=OFF:
#                        no Qt, no OpenAL) in build-server/ and check it (ldd, a ray in pvbatch)
#   bash setup.sh root-deps  install only what .ci/run needs to make Debian roots of other
#                        releases (debootstrap), not the project's packages
# Environment: BUILD_DIR (default ./build), OUT_DIR (default ./out), JOBS (default nproc),
# SANITIZE_BUILD_DIR (default ./build-sanitize), SERVER_BUILD_DIR (default ./build-server).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"
ACTION="${1:-build}"
case "$ACTION" in
  deps|build|demo|test|sanitize|server|root-deps) ;;
  *) echo "usage: bash setup.sh [deps|build|demo|test|sanitize|server|root-deps]" >&2; exit 2 ;;
esac

if [ "$ACTION" = root-deps ]; then
  if ! command -v debootstrap >/dev/null; then
    [ "$(id -u)" -eq 0 ] || { echo "setup.sh root-deps: making Debian roots needs root" >&2; exit 1; }
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y debootstrap
  fi
  exit 0
fi
BUILD_DIR="${BUILD_DIR:-$PWD/build}"
OUT_DIR="${OUT_DIR:-$PWD/out}"
JOBS="${JOBS:-$(nproc)}"

# The Debian release decides the package names (Qt 5 and ParaView 5.11 on bookworm, Qt 6 and
# ParaView 5.13 on trixie); everything else is the same list on both.
. /etc/os-release
RELEASE="${VERSION_CODENAME:-unknown}"
# sid (and testing) call themselves after the next release; /etc/debian_version says sid.
case "$(cat /etc/debian_version 2>/dev/null)" in */sid) RELEASE=sid ;; esac
case "$RELEASE" in
  bookworm)
    RELEASE_PACKAGES=(
      # ParaView 5.11 is built with Qt 5
      qtbase5-dev qttools5-dev qtxmlpatterns5-dev-tools libqt5svg5-dev libqt5opengl5-dev
    ) ;;
  trixie)
    RELEASE_PACKAGES=(
      # ParaView 5.13 is built with Qt 6 (Widgets, Core5Compat, Help, Svg in its CMake config);
      # the plugin's help pages are made with ParaView's own documentation functions, which
      # run Qt 5's xmlpatterns (Plugin/Documentation.cmake)
      qt6-base-dev qt6-tools-dev qt6-svg-dev qt6-5compat-dev qtxmlpatterns5-dev-tools
    ) ;;
  sid)
    echo "setup.sh: Debian sid is not supported: its paraview-dev (6.1) ships no VTK CMake config" >&2
    echo "  (no vtk-config.cmake), so no ParaView plugin can be configured against it as packaged." >&2
    echo "  Build against your own ParaView instead: cmake -S . -B build -DParaView_DIR=..." >&2
    echo "  (README, \"Supported ParaView\")." >&2
    exit 3 ;;
  *)
    echo "setup.sh: Debian $RELEASE is not one this script knows (bookworm, trixie);" >&2
    echo "  see README, \"Supported ParaView\", to build against a ParaView of your own." >&2
    exit 3 ;;
esac

PACKAGES=(
  # Build tools and test frameworks
  build-essential cmake git pkg-config libgtest-dev libgmock-dev libbenchmark-dev
  # ParaView and the development packages its CMake config insists on
  paraview paraview-dev python3-paraview python3-numpy
  "${RELEASE_PACKAGES[@]}"
  libboost-dev libexpat1-dev libavformat-dev libavcodec-dev libavutil-dev libswscale-dev
  libswresample-dev libfreetype-dev libgdal-dev libgl2ps-dev libglew-dev libhdf5-dev libjpeg-dev
  liblz4-dev liblzma-dev libxml2-dev mpi-default-dev libnetcdf-dev libgl-dev libpng-dev
  libtheora-dev libtiff-dev libx11-dev zlib1g-dev libutfcpp-dev libdouble-conversion-dev
  libpugixml-dev libjsoncpp-dev libfmt-dev libogg-dev libproj-dev libsqlite3-dev libprotobuf-dev
  libcgns-dev libtbb-dev libcli11-dev nlohmann-json3-dev libxt-dev python3-dev
  # Audio: HRTF and playback
  libopenal-dev libmysofa-dev libfftw3-dev
  # Audio files: WAV (extensible header), FLAC and Ogg Vorbis read and written by libsndfile
  libsndfile1-dev
  # Headless rendering for screenshots and GUI tests
  xvfb xauth
  # Independent readers of exported audio and MIDI files (used by tests); ffmpeg also encodes
  # the videos with sound (sonicvolume.save_animation: H.264 + AAC or VP9 + Vorbis)
  sox ffmpeg python3-mido
  # The dock's hardware MIDI keyboard input (ALSA through RtMidi)
  librtmidi-dev
  # libFuzzer (clang's runtime, the release's default clang) for the fuzz smoke tests
  clang libclang-rt-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup.sh: installing ${#missing[@]} packages: ${missing[*]}"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y "${missing[@]}"
else
  echo "setup.sh: all packages present"
fi

# Debian trixie's ParaView packaging: VTKPython-targets.cmake and ParaViewPython*-targets.cmake
# name each Python module without its ABI suffix (vtkmodules/vtkCommonCore.so; the file is
# vtkCommonCore.cpython-313-x86_64-linux-gnu.so), and find_package(ParaView) stops on the first
# missing file. Where, and only where, a named file is missing and the suffixed one is beside it,
# a suffix-less symbolic link to it lets the config load. bookworm's files need none.
link_python_modules() {
  local config prefix made=0 missing=0 target
  config=$(dpkg -L paraview-dev 2>/dev/null | grep -m1 '/paraview-config\.cmake$') || return 0
  prefix=/usr
  while read -r target; do
    [ -e "$target" ] && continue
    local suffixed=("${target%.so}".cpython-*.so)
    if [ -e "${suffixed[0]}" ]; then
      ${SUDO} ln -s "$(basename "${suffixed[0]}")" "$target"
      made=$((made + 1))
    else
      missing=$((missing + 1))
      echo "setup.sh: ParaView's CMake config names $target, which is missing" >&2
    fi
  done < <(grep -ho '"${_IMPORT_PREFIX}/lib/python3[^"]*\.so"' \
             "$(dirname "$config")"/*Python*-targets-*.cmake \
             "$(dirname "$config")"/vtk/*Python*-targets-*.cmake 2>/dev/null |
           tr -d '"' | sed "s|\${_IMPORT_PREFIX}|$prefix|" | sort -u)
  if [ "$made" -gt 0 ]; then
    echo "setup.sh: linked $made Python modules of ParaView's CMake config to their ABI-suffixed" \
      "files (Debian $RELEASE packaging: the targets name them without the suffix)"
  fi
}
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
link_python_modules

[ "$ACTION" = deps ] && exit 0

if [ "$ACTION" = sanitize ]; then
  # A separate build folder: -fsanitize=address,undefined on the core, the Filters module and
  # the Core/Filters GoogleTest executables only (ParaView's own libraries are not
  # instrumented, so pvpython and GUI tests cannot run sanitized; the plugin is not built).
  # -O1: the usual sanitizer level, quick to compile, still inlines. The sanitizers' options
  # and the LeakSanitizer suppressions are compiled into the tests (Testing/Sanitize).
  SANITIZE_BUILD_DIR="${SANITIZE_BUILD_DIR:-$PWD/build-sanitize}"
  echo "setup.sh: configuring and building the sanitized tests in $SANITIZE_BUILD_DIR"
  cmake -S . -B "$SANITIZE_BUILD_DIR" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
    -DCMAKE_C_FLAGS_DEBUG="-O1 -g" -DSONICVOLUME_SANITIZE=ON
  cmake --build "$SANITIZE_BUILD_DIR" -j "$JOBS"
  ctest --test-dir "$SANITIZE_BUILD_DIR" --output-on-failure -j "$JOBS"
  exit 0
fi

# The plugin a pvserver loads when the client has its own full build: the filters and their
# proxies only (-DSONICVOLUME_BUILD_GUI=OFF: no Qt, no OpenAL), in its own folder without tests
# (the GoogleTest layers are the full build's), checked with ldd and a ray in pvbatch; with a
# full build beside it, a pvserver with this plugin serves a client with the full one and the
# audio is compared with a builtin session's. Measured from scratch (no compiler cache):
# configure 10 s and build 158 s of CPU, so about 1.5 min on 2 idle cores; `test` runs it too.
server_only() {
  SERVER_BUILD_DIR="${SERVER_BUILD_DIR:-$PWD/build-server}"
  echo "setup.sh: configuring and building the server-only plugin in $SERVER_BUILD_DIR"
  cmake -S . -B "$SERVER_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DSONICVOLUME_BUILD_GUI=OFF \
    -DBUILD_TESTING=OFF
  cmake --build "$SERVER_BUILD_DIR" -j "$JOBS"
  /usr/bin/python3 Testing/Install/check_server_only.py "$SERVER_BUILD_DIR" "$(command -v pvbatch)"
  local full_plugin="$BUILD_DIR/SonicVolume/SonicVolume.so"
  if [ -f "$full_plugin" ]; then
    SONICVOLUME_SERVER_PLUGIN="$SERVER_BUILD_DIR/SonicVolume/SonicVolume.so" \
      /usr/bin/python3 Testing/ClientServer/run_client_server.py "$(command -v pvserver)" \
      "$(command -v pvpython)" "$(command -v mpiexec)" "$full_plugin" \
      "$SERVER_BUILD_DIR/client-server-check" 1
  fi
}

if [ "$ACTION" = server ]; then
  server_only
  exit 0
fi

echo "setup.sh: configuring and building in $BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j "$JOBS"
PLUGIN="$BUILD_DIR/SonicVolume/SonicVolume.so"

case "$ACTION" in
  demo)
    # Rendering needs an X server: Debian's VTK cannot render offscreen without one. The tests'
    # own wrapper lets Xvfb pick a free display (xvfb-run -a guesses from lock files, which a
    # chroot, or another user's server, does not share).
    mkdir -p "$OUT_DIR"
    OUT_DIR=$(cd "$OUT_DIR" && pwd)
    with_xvfb() { bash Testing/run_with_xvfb.sh "$(command -v Xvfb)" "$@"; }
    with_xvfb pvpython Data/demo.py "$OUT_DIR" --plugin "$PLUGIN"
    with_xvfb pvpython Data/vortex_demo.py "$OUT_DIR" --plugin "$PLUGIN"
    # Issue 14: the vortex approaching a ray, one sequence over the time steps, alarm checked.
    pvpython --dr Data/temporal_demo.py "$OUT_DIR" --plugin "$PLUGIN"
    ;;
  test)
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS"
    server_only
    ;;
esac
