#!/usr/bin/env bash
# Compiles the C++ core (wasm/src) and its C ABI (wasm/bindings) to an ES module plus .wasm
# with Debian's emcc, into web/core/generated/. Skips the work when the output is newer than
# every source. Usage: wasm/build.sh [--force]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="$here/../web/core/generated"
mkdir -p "$out"

sources=$(find "$here/src" "$here/bindings" -name '*.cpp' | sort)
if [[ "${1:-}" != "--force" && -f "$out/cagedeform_core.wasm" ]]; then
  # -quit, not `| head -n 1`: under pipefail find's SIGPIPE (several newer files) ended the script with 141.
  newest=$(find "$here/src" "$here/bindings" "$here/build.sh" -newer "$out/cagedeform_core.wasm" -type f -print -quit)
  if [[ -z "$newest" ]]; then
    echo "wasm: up to date ($out/cagedeform_core.wasm)"
    exit 0
  fi
fi

if ! command -v emcc >/dev/null 2>&1; then
  echo "wasm: emcc not found. Install it with: apt-get install -y emscripten libeigen3-dev node-acorn" >&2
  exit 1
fi
if [[ ! -d /usr/include/eigen3 ]]; then
  echo "wasm: Eigen not found. Install it with: apt-get install -y libeigen3-dev" >&2
  exit 1
fi

# Debian's emcc finds acorn (from node-acorn) only through NODE_PATH.
export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"

start=$(date +%s%N)
# Compile the sources in parallel (one job per core), then link once.
objects="$here/../build/wasm-objects"
rm -rf "$objects"
mkdir -p "$objects"
compile_flags="-std=c++17 -O3 -msimd128 -DNDEBUG -DEIGEN_NO_DEBUG -I$here/src -I/usr/include/eigen3 -fno-exceptions"
export compile_flags objects
printf '%s\n' $sources | xargs -P "$(nproc)" -I{} sh -c \
  'emcc $compile_flags -c "$1" -o "$objects/$(echo "$1" | tr / _).o"' _ {}
# shellcheck disable=SC2046
emcc $(find "$objects" -name '*.o' | sort) \
  -O3 -msimd128 -fno-exceptions \
  -sMODULARIZE -sEXPORT_ES6 -sEXPORT_NAME=createCoreModule -sENVIRONMENT=web,worker \
  -sALLOW_MEMORY_GROWTH -sMAXIMUM_MEMORY=4GB -sTOTAL_STACK=1MB \
  -sEXPORTED_RUNTIME_METHODS=HEAPU8,HEAP32,HEAPF32,HEAPF64 \
  -sEXPORTED_FUNCTIONS=_malloc,_free \
  -sFILESYSTEM=0 -sASSERTIONS=0 \
  -o "$out/cagedeform_core.mjs"
end=$(date +%s%N)
printf 'wasm: built %s (%s bytes) in %.1f s\n' "$out/cagedeform_core.wasm" \
  "$(stat -c %s "$out/cagedeform_core.wasm")" "$(( (end - start) / 100000000 ))e-1"
