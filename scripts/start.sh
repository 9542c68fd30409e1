#!/usr/bin/env bash
# Quick start: set up what is missing, then serve the app (Vite) on the built-in sample.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh app
exec npx vite --host "${HOST:-localhost}" --port "${PORT:-5173}" "$@"
