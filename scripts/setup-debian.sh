#!/usr/bin/env bash
# Installs every package shellmuscle needs on Debian 12 (run as root, or through sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# clang and its sanitizer and libFuzzer runtimes are for the instrumented build
# (scripts/test.sh --fuzz-smoke, --sanitize; scripts/fuzz.sh)
$SUDO apt-get install -y -qq --no-install-recommends \
    build-essential cmake pkg-config git clang-format \
    libeigen3-dev libsimbody-dev libccd-dev libassimp-dev coinor-libipopt-dev \
    libtinyxml2-dev libpng-dev zlib1g-dev nlohmann-json3-dev libcli11-dev \
    libgtest-dev libgmock-dev libbenchmark-dev \
    libplplot-dev plplot-driver-cairo fonts-dejavu-core \
    pybind11-dev python3-dev python3-numpy python3-pytest \
    clang libclang-rt-14-dev
