#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and builds the project: installs the Debian packages the build
# needs, makes sure LCM's multicast has a route, configures and builds into build/.
# Usage: tools/setup.sh [--sanitize | --fuzz | --java]   (as root, or with sudo available)
#   --sanitize: the `asan` preset (clang, ASan + UBSan) into build-asan/: the unit and process
#               test programs and the libFuzzer programs (build-asan/fuzz/)
#   --fuzz:     the same configuration, the libFuzzer programs and their replay test only
#   --java:     also installs liblcm-java and a JDK and builds build/lcmtypes_java/pe_lcmtypes.jar,
#               so that lcm-spy decodes the project's channels
set -euo pipefail
cd "$(dirname "$0")/.."

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

PACKAGES=(build-essential cmake pkg-config git
  liblcm-dev liblcm-bin libglib2.0-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-highgui-dev
  libopencv-videoio-dev libpng-dev libjpeg-dev zlib1g-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev iproute2
  clang libclang-rt-14-dev parallel)
if [ "${1:-}" = "--java" ]; then PACKAGES+=(liblcm-java default-jdk-headless); fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# LCM multicasts on 239.255.76.67; without a route to it (no default route) every process fails
# to open its socket (docs/DESIGN.md section 8).
if ! ip route get 239.255.76.67 >/dev/null 2>&1; then
  echo "setup: adding a multicast route on lo"
  $SUDO ip link set lo multicast on
  $SUDO ip route add 224.0.0.0/4 dev lo
fi

# The presets are in CMakePresets.json (release -> build/; asan and fuzz -> build-asan/).
case "${1:-}" in
  "") cmake --preset release >/dev/null && cmake --build build -j "$(nproc)" ;;
  --sanitize) cmake --preset asan >/dev/null && cmake --build --preset asan -j "$(nproc)" ;;
  --fuzz) cmake --preset asan >/dev/null && cmake --build --preset fuzz -j "$(nproc)" ;;
  --java)
    cmake --preset release -DPE_LCM_JAVA=ON >/dev/null && cmake --build build -j "$(nproc)"
    echo "setup: CLASSPATH=build/lcmtypes_java/pe_lcmtypes.jar lcm-spy --lcm-url URL" ;;
  *) echo "usage: tools/setup.sh [--sanitize | --fuzz | --java]" >&2; exit 2 ;;
esac
