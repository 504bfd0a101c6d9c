#!/usr/bin/env bash
# The two commands of the README:
#   ./dev.sh run    install what is missing, build, run the main job (scripts/salsa.lua) into out/
#   ./dev.sh test   the same, then every test: the normal build and the sanitizer build
# On a fresh Debian 12 machine this is all the set-up there is. Packages come from Debian only.
set -euo pipefail
cd "$(dirname "$0")"

# Every Debian package the build, the main job and the tests use. Why each is here: README.md,
# "Dependencies".
PACKAGES=(
  build-essential cmake pkg-config git
  liblua5.4-dev libtinyxml2-dev libglm-dev libedit-dev doctest-dev libbenchmark-dev
  libglfw3-dev libgl-dev libgl1-mesa-dri libegl-dev libimgui-dev libstb-dev libpng-dev
  libeigen3-dev libsndfile1-dev libfluidsynth-dev fluidsynth fluid-soundfont-gm
  libtinygltf-dev nlohmann-json3-dev assimp-utils
  ffmpeg xvfb xauth xdotool
  clang libclang-rt-14-dev
)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "dev.sh: installing ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

jobs() { nproc 2>/dev/null || echo 2; }

build() {  # build PRESET
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$(jobs)"
}

run_main_job() {
  mkdir -p out
  ./build/bin/duet scripts/salsa.lua --out out "$@"
}

case "${1:-}" in
  run)
    shift
    install_missing
    build default
    run_main_job "$@"
    ;;
  test)
    install_missing
    build default
    run_main_job
    ctest --preset default -j "$(jobs)" --timeout 900
    build asan
    ctest --preset asan -j "$(jobs)" --timeout 1800 -LE no-sanitizer
    ;;
  *)
    echo "usage: ./dev.sh run [salsa.lua options] | ./dev.sh test" >&2
    exit 2
    ;;
esac
