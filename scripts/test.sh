#!/usr/bin/env bash
# The whole test suite: type check, Vitest (TS + wasm in Node), GoogleTest (native core),
# then Playwright against the production build in Debian's chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh test

echo "== type check"
npx tsc --noEmit
echo "== web/core without the DOM library (tsconfig.core.json)"
npx tsc --noEmit -p tsconfig.core.json
echo "== import rules (dependency-cruiser, .dependency-cruiser.cjs)"
npx depcruise web
echo "== vitest"
npx vitest run
echo "== native (ctest)"
bash scripts/test-native.sh
echo "== build"
npx vite build --logLevel warn
echo "== playwright"
npx playwright test
