#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds and tests with (as root),
# only the ones that are missing.
set -euo pipefail

PKGS=(
  # build tools
  cmake ninja-build g++ pkg-config clang-format
  # ParaView 5.11 with its bundled VTK 9.2, and the -dev packages its CMake config asks for
  paraview paraview-dev python3-paraview python3-numpy
  # plots of the convergence studies (Reference/Testing/Validation/make_convergence_plots.py)
  python3-matplotlib
  qtbase5-dev qttools5-dev qtxmlpatterns5-dev-tools libdouble-conversion-dev liblz4-dev
  libexpat1-dev libpng-dev libjpeg-dev libtiff-dev libxml2-dev libfreetype-dev libglew-dev
  libgl2ps-dev libtheora-dev libutfcpp-dev libpugixml-dev libeigen3-dev libhdf5-openmpi-dev
  libnetcdf-dev libopenmpi-dev libjsoncpp-dev libprotobuf-dev libtbb-dev libx11-dev libgl-dev
  libxt-dev python3-dev libfontconfig-dev libavformat-dev libavcodec-dev libavutil-dev
  libswscale-dev
  # OpenCL: ICD loader, C++ bindings, PoCL CPU device
  ocl-icd-opencl-dev opencl-clhpp-headers pocl-opencl-icd clinfo
  # host math
  libglm-dev
  # headless rendering for tests; screen dumps and window control for the README's
  # GUI screenshot (Documentation/screenshots/make_screenshots.sh)
  xvfb xauth x11-apps xdotool
  # hardening (Documentation/hardening.md): libFuzzer (clang and its runtime),
  # valgrind memcheck; ASan/UBSan for g++ come with libgcc-12-dev
  clang libclang-rt-14-dev valgrind
  # OpenVDB files (IO/): OpenVDB 10 and the -dev packages its headers and FindOpenVDB need
  libopenvdb-dev libboost-iostreams-dev libblosc-dev libtbb-dev
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: run as root (or install them with apt-get)" >&2
  exit 1
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
