#!/usr/bin/env bash
# Builds the C++ core natively and runs its GoogleTest suites through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S wasm -B build/native -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
ninja -C build/native -j2
ctest --test-dir build/native --output-on-failure -j2
