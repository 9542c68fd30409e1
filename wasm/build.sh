#!/usr/bin/env bash
# Compiles the C++ core (wasm/src) and its C ABI (wasm/bindings) to an ES module plus .wasm
# with Debian's emcc, into web/core/generated/. Skips the work when the output is newer than
# every source. Usage: wasm/build.sh [--force]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="$here/../web/core/generated"
mkdir -p "$out"

sources=$(find "$here/src" "$here/bindings" -name '*.cpp' | sort)
if [[ "${1:-}" != "--force" && -f "$out/cagedeform_core.wasm" && -f "$out/cagedeform_core_threads.wasm" ]]; then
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
# Two modules from the same sources: the one-thread core (every worker, Node, pages without
# cross-origin isolation) and the threaded core (-pthread: shared memory, parallel_for.h's
# workers as Emscripten pthreads), which the page loads when it is cross-origin isolated
# (web/core/threaded_core.ts). Both object sets compile in parallel (one job per core), then
# both link at once.
objects="$here/../build/wasm-objects"
rm -rf "$objects"
mkdir -p "$objects/single" "$objects/threads"
compile_flags="-std=c++17 -O3 -msimd128 -DNDEBUG -DEIGEN_NO_DEBUG -I$here/src -I/usr/include/eigen3 -fno-exceptions"
export compile_flags objects
{
  printf 'single %s\n' $sources
  printf 'threads %s\n' $sources
} | xargs -P "$(nproc)" -L 1 sh -c \
  'extra=""; [ "$1" = threads ] && extra=-pthread; emcc $compile_flags $extra -c "$2" -o "$objects/$1/$(echo "$2" | tr / _).o"' _
link_flags="-O3 -msimd128 -fno-exceptions -sMODULARIZE -sEXPORT_ES6 -sEXPORT_NAME=createCoreModule
  -sENVIRONMENT=web,worker -sALLOW_MEMORY_GROWTH -sMAXIMUM_MEMORY=4GB -sTOTAL_STACK=1MB
  -sEXPORTED_RUNTIME_METHODS=HEAPU8,HEAP32,HEAPF32,HEAPF64 -sEXPORTED_FUNCTIONS=_malloc,_free
  -sFILESYSTEM=0 -sASSERTIONS=0"
# shellcheck disable=SC2046,SC2086
emcc $(find "$objects/single" -name '*.o' | sort) $link_flags -o "$out/cagedeform_core.mjs" &
single=$!
# The threaded glue finds its .wasm and pthread worker script through locateFile and the module
# URL the loader passes (USE_ES6_IMPORT_META=0: no import.meta URLs for a bundler to rewrite);
# it starts Module.threadWorkers pthreads while it loads. Memory growth with shared memory is
# the documented slow path for JS heap access only (-Wno-pthreads-mem-growth); the kernels run in wasm.
# shellcheck disable=SC2046,SC2086
emcc $(find "$objects/threads" -name '*.o' | sort) $link_flags -pthread -Wno-pthreads-mem-growth \
  -sUSE_ES6_IMPORT_META=0 '-sPTHREAD_POOL_SIZE=Module.threadWorkers||0' -sDEFAULT_PTHREAD_STACK_SIZE=1MB \
  -o "$out/cagedeform_core_threads.mjs"
wait "$single"
end=$(date +%s%N)
for name in cagedeform_core cagedeform_core_threads; do
  printf 'wasm: built %s (%s bytes)\n' "$out/$name.wasm" "$(stat -c %s "$out/$name.wasm")"
done
printf 'wasm: both modules in %.1f s\n' "$(( (end - start) / 100000000 ))e-1"
