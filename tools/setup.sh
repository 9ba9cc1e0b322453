#!/usr/bin/env bash
# One-time (idempotent) set-up of a Debian 12 machine for fcomb: system packages and the Python venv.
# Run as root or with sudo available. Safe to run again: it installs only what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git
  libvulkan-dev mesa-vulkan-drivers vulkan-tools vulkan-validationlayers
  glslang-tools glslc spirv-tools spirv-cross spirv-headers
  libglm-dev libtinygltf-dev libopenimageio-dev openimageio-tools libglfw3-dev
  libpng-dev  # host/scene/texture_decode.cpp reads palette PNGs' indices with libpng (OpenImageIO's own PNG library)
  fonts-dejavu-core  # the label font (DejaVu Sans Mono) OpenImageIO's render_text draws with (host/image/text.hpp)
  libgtest-dev libgmock-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  python3 python3-venv
  zstd  # tools/lavapipe_jit.py reads lavapipe's JIT code from Mesa's zstd-compressed disk cache
  clang-14 libclang-rt-14-dev  # the libFuzzer target (tools/fuzz.sh)
  clang-format-14  # tools/format.sh (the committed .clang-format, checked in CI)
  xvfb xauth x11-apps x11-utils xdotool  # fcomb view tests: Xvfb server, xwd, xwininfo, X input (tests/view)
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: error: need root or sudo to install packages" >&2; exit 2; }
  sudo_cmd=(sudo)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Python tools (figures, report) run from .venv with numpy and matplotlib from PyPI.
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import numpy, matplotlib" 2>/dev/null; then
  echo "setup: creating .venv"
  /usr/bin/python3 -m venv .venv
  .venv/bin/pip install --quiet --disable-pip-version-check -r tools/requirements.txt
fi
# The Khronos glTF-Validator, the oracle of ctest validator_oracle (tests/corpus/validator_oracle.py): one pinned
# version in a project-local, git-ignored folder; the test reads it from there (no network at test time) and is
# skipped where node or the package is missing.
validator_version=2.0.0-dev.3.10
if command -v npm >/dev/null && command -v node >/dev/null; then
  installed=$(node -p "require('./.cache/gltf-validator/node_modules/gltf-validator/package.json').version" 2>/dev/null || true)
  if [ "$installed" != "$validator_version" ]; then
    echo "setup: installing gltf-validator $validator_version into .cache/gltf-validator"
    npm install --prefix .cache/gltf-validator --no-audit --no-fund --silent "gltf-validator@$validator_version"
  fi
else
  echo "setup: no node/npm: ctest validator_oracle will be skipped"
fi
echo "setup: ok"
