#!/usr/bin/env bash
# Installs the Debian 12 packages rcbf needs, only those missing. Run as root (or with sudo available).
set -euo pipefail
pkgs=(build-essential cmake git pkg-config
      libeigen3-dev libsundials-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
      libgtest-dev libgmock-dev libbenchmark-dev libnlopt-cxx-dev libnlopt-dev
      libmujoco-dev libqhull-dev liburdfdom-dev libalglib-dev pybind11-dev python3-dev python3-numpy python3-matplotlib
      # OpenMPI: `mpirun -np K rcbf campaign` (docs/cluster.md).
      libopenmpi-dev openmpi-bin
      # The viewer (docs/viewer.md): walk.mp4 through ffmpeg; viewer.html / report.html tested in headless Chromium.
      ffmpeg chromium chromium-driver python3-selenium
      # `make fuzz` (docs/reliability.md): clang-14 with libFuzzer and its sanitizer runtimes. `make sanitize` and
      # `make tsan` use GCC's runtimes (libasan8, libubsan1, libtsan2), which build-essential's gcc-12 brings.
      clang-14 libclang-rt-14-dev
      # MuJoCo's CMake config calls find_dependency(OpenGL); --no-install-recommends does not bring these.
      libgl-dev libglx-dev libopengl-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
