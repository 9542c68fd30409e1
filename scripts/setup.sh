#!/usr/bin/env bash
# Installs what is missing, then builds the wasm core when its sources changed.
# Usage: scripts/setup.sh app   (to run the app: emscripten, Eigen, acorn, npm packages)
#        scripts/setup.sh test  (also chromium, cmake, ninja, g++, GoogleTest for the test suite)
# As root it installs Debian packages itself; otherwise it prints the exact command to run.
set -euo pipefail
cd "$(dirname "$0")/.."
purpose="${1:-app}"

missing=()
need() { # need PACKAGE TEST-COMMAND...
  local package="$1"; shift
  if ! "$@" >/dev/null 2>&1; then missing+=("$package"); fi
}
need emscripten command -v emcc
need libeigen3-dev test -f /usr/include/eigen3/Eigen/Core
need node-acorn test -d /usr/share/nodejs/acorn
if [[ "$purpose" == test ]]; then
  need chromium test -x /usr/bin/chromium
  need cmake command -v cmake
  need ninja-build command -v ninja
  need g++ command -v g++
  need libgtest-dev test -f /usr/include/gtest/gtest.h
  need googletest test -d /usr/src/googletest
fi

if ((${#missing[@]})); then
  command="apt-get update && apt-get install -y ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: missing Debian packages: ${missing[*]}" >&2
    echo "setup: run as root:  $command" >&2
    exit 1
  fi
  if ! command -v apt-get >/dev/null 2>&1; then
    echo "setup: missing ${missing[*]} and no apt-get here; this project expects Debian 12." >&2
    exit 1
  fi
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}" >/dev/null
fi

if ! command -v node >/dev/null 2>&1 || ! node -e 'process.exit(+process.versions.node.split(".")[0] >= 20 ? 0 : 1)'; then
  echo "setup: Node.js 20 or newer is required (found: $(node --version 2>/dev/null || echo none))." >&2
  exit 1
fi

# npm packages exactly as locked; reinstall only when the lock file changed.
if [[ ! -f node_modules/.package-lock.json || package-lock.json -nt node_modules/.package-lock.json ]]; then
  echo "setup: installing npm packages (npm ci)"
  npm ci --no-audit --no-fund --loglevel=error
fi

bash wasm/build.sh
