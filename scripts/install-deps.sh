#!/usr/bin/env bash
# Installs the Debian 12 packages shadelab builds and tests with. Idempotent: when everything is
# already installed it only checks (well under a second) and touches nothing.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config ccache
  libglm-dev libfmt-dev nlohmann-json3-dev libcli11-dev
  libtinyobjloader-dev libtinygltf-dev libassimp-dev libstb-dev libtinyexr-dev
  libhwy-dev       # Highway: the SIMD shading core (run-time dispatch AVX-512/AVX2/SSE4/scalar)
  libdeflate-dev   # the PNG encoder's compressor (fast whole-buffer DEFLATE)
  libfreetype-dev fonts-dejavu-core   # labels of plots and sheets in a real font (DejaVu Sans)
  libspng-dev      # tests only: a second PNG decoder that checks the encoder's files
  assimp-testmodels   # a corpus of real model files from many tools, for the loader tests
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev   # the OpenGL reference for the gl model's tests (Mesa's off-screen GL)
  libembree-dev    # Embree, the ray back ends' default accelerator (the build works without it)
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run as root (or with sudo)" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
