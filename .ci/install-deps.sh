#!/usr/bin/env bash
# Installs the Debian 12 packages hls4pc-sim builds and tests with (docs/dependencies.md).
# Safe to run again: it only calls apt-get when something is missing.
#   bash .ci/install-deps.sh           the build and the test suite
#   bash .ci/install-deps.sh --fuzz    also clang and its runtimes: the sanitizer build and fuzz/run.sh
set -euo pipefail
packages=(cmake g++ make pkg-config libsystemc-dev libeigen3-dev libspdlog-dev catch2 libhdf5-dev
          nlohmann-json3-dev libcli11-dev libyaml-cpp-dev libtinyxml2-dev python3-numpy python3-h5py python3-yaml
          chromium gtkwave verilator iverilog)  # the tests: chromium renders the --html page, gtkwave's vcd2fst/
                                                # fst2vcd read --vcd traces back, verilator and iverilog simulate
                                                # tests/rtl (crosscheck --rtl-vcd)
for arg in "$@"; do
  case "$arg" in
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    *) echo "install-deps.sh: unknown option '$arg' (expected --fuzz)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "installing: ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
