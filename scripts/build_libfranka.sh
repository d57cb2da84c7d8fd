#!/usr/bin/env bash
# Builds libfranka from its source (it is not a Debian package) and this project's libfranka backend
# against it. libfranka 0.9-0.13 need only Poco and Eigen (Debian has both); 0.14 and later also need
# pinocchio, which Debian 12 does not package.
#
#   scripts/build_libfranka.sh SRC [PREFIX] [--tests]
#
# SRC: a libfranka checkout with its `common` submodule (git clone --recursive
# https://github.com/frankaemika/libfranka && git -C libfranka checkout 0.13.6 && git -C libfranka
# submodule update). PREFIX: where it is installed (default /opt/libfranka). --tests also builds and runs
# libfranka's own tests (with Debian's googletest instead of its download) and builds ours against its
# mock of the robot's network protocol (HANDOVER_LIBFRANKA_SOURCE_DIR).
# Then: build-franka/bin/handover robot --backend libfranka --robot-ip IP ... (README "On a real Panda").
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
src="${1:?usage: scripts/build_libfranka.sh SRC [PREFIX] [--tests]}"
src="$(cd "$src" && pwd)"
prefix=/opt/libfranka
tests=OFF
for a in "${@:2}"; do
  case "$a" in
    --tests) tests=ON ;;
    *) prefix="$a" ;;
  esac
done
[ -f "$src/CMakeLists.txt" ] && [ -d "$src/common/include" ] || {
  echo "build_libfranka: $src is not a libfranka checkout with its common submodule" >&2; exit 2; }
if grep -q "find_package(pinocchio" "$src/CMakeLists.txt"; then
  echo "build_libfranka: this libfranka needs pinocchio (not in Debian 12); check out 0.13.6" >&2; exit 2
fi

sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
dpkg -s libpoco-dev libeigen3-dev >/dev/null 2>&1 || { $sudo apt-get update && $sudo apt-get install -y libpoco-dev libeigen3-dev; }
if [ "$tests" = ON ]; then
  dpkg -s googletest >/dev/null 2>&1 || $sudo apt-get install -y googletest
  setup="$src/cmake/SetupGoogleTest.cmake"
  if ! grep -q "/usr/src/googletest" "$setup"; then
    cp "$setup" "$setup.orig"  # libfranka downloads googletest 1.8; use Debian's sources instead
    printf 'set(gtest_force_shared_crt ON CACHE BOOL "" FORCE)\nadd_subdirectory(/usr/src/googletest ${GTEST_BINARY_DIR} EXCLUDE_FROM_ALL)\n' > "$setup"
  fi
fi

build="$here/build-libfranka"
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_EXAMPLES=OFF -DBUILD_TESTS="$tests" -DCMAKE_INSTALL_PREFIX="$prefix" >/dev/null
if [ "$tests" = ON ]; then
  cmake --build "$build" -j"$(nproc)" --target franka run_all_tests
  "$build/test/run_all_tests"
else
  cmake --build "$build" -j"$(nproc)" --target franka
fi
$sudo cmake --install "$build" >/dev/null

launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
extra=(); [ "$tests" = ON ] && extra=(-DHANDOVER_LIBFRANKA_SOURCE_DIR="$src")
cmake -S "$here" -B "$here/build-franka" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" "${launcher[@]}" "${extra[@]}" >/dev/null
cmake --build "$here/build-franka" --target handover test_franka_backend
"$here/build-franka/bin/test_franka_backend"
echo "libfranka backend built: $here/build-franka/bin/handover robot --backend libfranka --robot-ip IP ..."
