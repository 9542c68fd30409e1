#!/usr/bin/env bash
# Benchmarks (not tests): native and wasm MVC, interpolation, cage generation, drag frames.
# Prints one JSON object per benchmark, each on its own line, and writes them all to
# bench/results/latest.json. Medians over repetitions; ratios are taken within one run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh test >&2
mkdir -p bench/results
cmake -S wasm -B build/bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DCAGEDEFORM_NATIVE_ARCH=ON >/dev/null
ninja -C build/bench -j2 >&2
out=bench/results/latest.json
: >"$out"
# The JSON a benchmark printed last: its whole output if that is one JSON value (pretty-printed
# native benchmarks), else its last line (scripts that log progress first).
last_json='const t = require("fs").readFileSync(0, "utf8").trim();
let v; try { v = JSON.parse(t); } catch { v = JSON.parse(t.split("\n").pop()); }
console.log(JSON.stringify(v));'
run() { # run NAME COMMAND...: one JSON line {"NAME": result} per benchmark
  local name="$1"; shift
  echo "bench: $name" >&2
  local json
  if json=$("$@" | node -e "$last_json"); then
    echo "{\"$name\": $json}" | tee -a "$out"
  else
    echo "{\"$name\": {\"error\": \"failed\"}}" | tee -a "$out"
  fi
}
for exe in build/bench/bench_*; do
  run "native_${exe##*/bench_}" "$exe"
done
for script in bench/*.bench.ts; do
  name=${script##*/}
  if [[ "$name" == drag_frame* ]]; then npx vite build --logLevel warn >&2; fi
  run "${name%.bench.ts}" npx tsx "$script"
done
echo "bench: results in $out" >&2
