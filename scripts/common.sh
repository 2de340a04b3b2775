#!/usr/bin/env bash
# Shared set-up of scripts/demo and scripts/test: Debian packages (only when missing), then a
# Release build in build/ with both cores.
set -euo pipefail

FLUMELAB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
FLUMELAB_BUILD="${FLUMELAB_BUILD:-$FLUMELAB_ROOT/build}"

FLUMELAB_PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libvtk9-dev libosmesa6-dev libimgui-dev libglfw3-dev libhdf5-dev
  catch2 libtomlplusplus-dev libcli11-dev libpng-dev
  libopenmpi-dev openmpi-bin
  ffmpeg
  python3-h5py
  xvfb xauth xdotool libgl1-mesa-dri libglx-mesa0
)

install_packages() {
  local missing=()
  for p in "${FLUMELAB_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "flumelab: all Debian packages present"
    return
  fi
  echo "flumelab: installing missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

build_project() {
  cmake -S "$FLUMELAB_ROOT" -B "$FLUMELAB_BUILD" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$FLUMELAB_BUILD" -j 2
}

# The fast tests once more, built with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-sanitize/, -O1 with line tables, -g1: the reports keep files and lines): any report fails the run.
# The sanitizers make the solver's loops 8 times slower (Verlet lists: 0.8 s -> 6.6 s; ASan alone
# 3.6 s, UBSan alone 3.1 s), so five fast tests whose time is many steps of code that other fast
# tests already run under the sanitizers are left out here (343 of the tier's 833 test-seconds at
# stop 37, about 170 s of CI); they still run in the fast tier above:
FLUMELAB_SANITIZE_SKIP=(
  # the window in Xvfb for 2.4 simulated seconds (101 s); the key-press test keeps the window's loop
  "flumelab gui in a virtual display shows the field and the panels and saves frame"
  # four periods of the second mode (94 s); the start-field code runs in the first mode's tests
  "The second sloshing mode: its start field"
  # two runs of a period (67 s); the cspm-gradient exchange test runs the same exchange sums
  "Energy exchange: the plain pair terms trade energy exactly"
  # the hydrostatic cases again with other settings (47 s); "validate --case" runs the same code
  "validate --method paper runs the paper's configuration"
  # five nonlinear solves (34 s); "volume and energy are conserved" runs the same solver
  "Nonlinear tank: the steep wave is spectrally converged"
  # 4.2 s of the 2.2 flume (92 s); the windowed analysis is that of "analyze" (reflection tests) and
  # the run's code is the other runs'
  "analyze --windows separates the waves window by window"
)
FLUMELAB_SANITIZE_BUILD="${FLUMELAB_SANITIZE_BUILD:-$FLUMELAB_ROOT/build-sanitize}"
sanitized_fast_tests() {
  cmake -S "$FLUMELAB_ROOT" -B "$FLUMELAB_SANITIZE_BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -ffp-contract=off" -DFLUMELAB_SANITIZE=ON
  cmake --build "$FLUMELAB_SANITIZE_BUILD" -j 2
  local skip
  skip="$(IFS='|'; echo "${FLUMELAB_SANITIZE_SKIP[*]}")"
  (cd "$FLUMELAB_SANITIZE_BUILD" &&
    ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" \
    LSAN_OPTIONS="suppressions=$FLUMELAB_ROOT/tests/sanitizer-suppressions/lsan.txt" \
    UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    ctest --output-on-failure -j 2 --timeout 1500 -L fast -E "$skip")
}
