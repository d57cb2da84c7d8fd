#!/usr/bin/env bash
# Installs every Debian package the build and tests need (idempotent, non-interactive),
# then configures and builds the project.
#   scripts/setup.sh [--asan] [--no-build]
# --asan builds into build-asan/ with AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build_type=Release
build_dir="$here/build"
extra=()
do_build=1
for arg in "$@"; do
  case "$arg" in
    # The sanitizer build is also the portable one (no -march=native).
    --asan) build_type=Asan; build_dir="$here/build-asan"; extra=(-DHANDOVER_NATIVE=OFF) ;;
    --no-build) do_build=0 ;;
    *) echo "setup.sh: unknown argument '$arg' (expected --asan or --no-build)" >&2; exit 2 ;;
  esac
done

packages=(
  g++ cmake ninja-build ccache pkg-config
  libeigen3-dev liburdfdom-dev libtinyxml2-dev
  # MuJoCo 2.2.2; its CMake target names /usr/include/libqhull_r and calls find_dependency(OpenGL).
  libmujoco-dev libqhull-dev libgl-dev libopengl-dev
  libosmesa6-dev libopencv-dev
  # objects from mesh files: assimp reads them (libqhull-dev, above, builds their convex pieces)
  libassimp-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # scripts/report.py: the figures
  python3-matplotlib
  # scripts/slurm/: sweeps on a cluster, and their test on a one-node cluster
  slurm-wlm munge
  # handover-train (the learned models' trainer) only: libtorch, on OpenMP OpenBLAS (7-10x faster training
  # than the reference BLAS; not the pthread build, which would oversubscribe)
  libtorch-dev libopenblas0-openmp
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "$do_build" -eq 1 ] || exit 0
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "${launcher[@]}" "${extra[@]}" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
