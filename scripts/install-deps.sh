#!/usr/bin/env bash
# Installs every Debian package frazil needs to build, test, benchmark and draw figures.
# Idempotent and quiet when everything is present; runs apt-get update only when
# something is missing. Needs root (or sudo) on Debian 12.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config git clang libclang-rt-14-dev clang-format
  # numerics and infrastructure (docs/architecture.md, "Language, build, dependencies")
  libeigen3-dev libnanoflann-dev libtomlplusplus-dev libcli11-dev libspdlog-dev libfmt-dev
  libgmsh-dev libcairo2-dev libmuparser-dev
  # PETSc with hypre (BoomerAMG), MUMPS, PT-Scotch and OpenMPI: the cg_amg / bicgstab_amg solvers
  petsc-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # figures: fonts for cairo text
  fonts-dejavu-core
  # reading our VTK files back with VTK's own reader in tests (/usr/bin/python3)
  python3-vtk9 python3-numpy
  # the clogging report opened in a real browser in a test: headless Chromium (/usr/bin/chromium,
  # run with --no-sandbox as root; tests/regression/app/test_report_in_browser.cpp)
  chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
