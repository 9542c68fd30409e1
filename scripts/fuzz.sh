#!/usr/bin/env bash
# Native libFuzzer runs over the C++ core (not part of npm test or CI):
#   tests/fuzz/{mvc,green,cage,topology}_fuzz.cpp built with clang, ASan and UBSan into build/fuzz,
#   each run for FUZZ_SECONDS (default 60) on its corpus tests/fuzz/corpus/<target>/, which is
#   then minimized with -merge=1 so it stays small. Crashing inputs go to tests/fuzz/crashes/.
#
#   npm run fuzz                      all targets, 60 s each
#   FUZZ_SECONDS=600 npm run fuzz     longer
#   bash scripts/fuzz.sh mvc          one target
# Reproduce a crash: build/fuzz/<target>_fuzz tests/fuzz/crashes/<file>
# (CD_FUZZ_DUMP=1 prints the decoded mesh or cage).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${FUZZ_SECONDS:-60}"
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=(mvc green cage topology)

# Compiler: clang++-14 (Debian) or any clang++, plus the libFuzzer runtime (libclang-rt-14-dev).
cxx="${CXX_FUZZ:-$(command -v clang++-14 || command -v clang++ || true)}"
runtime_present() {
  [[ -n "$cxx" ]] && echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
    "$cxx" -x c++ -fsanitize=fuzzer - -o /tmp/cd_fuzz_probe.$$ 2>/dev/null
}
if ! runtime_present; then
  packages="clang-14 libclang-rt-14-dev cmake ninja-build libeigen3-dev"
  if [[ $(id -u) -eq 0 ]]; then
    echo "fuzz: installing $packages" >&2
    apt-get install -y --no-install-recommends $packages >&2
    cxx="$(command -v clang++-14 || command -v clang++)"
  else
    echo "fuzz: clang with libFuzzer is missing; as root run: apt-get install $packages" >&2
    exit 1
  fi
fi
rm -f /tmp/cd_fuzz_probe.$$

cmake -S tests/fuzz -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER="$cxx" >/dev/null
ninja -C build/fuzz -j2 $(printf '%s_fuzz ' "${targets[@]}") >&2

mkdir -p tests/fuzz/crashes
for target in "${targets[@]}"; do
  [[ -n "$(ls -A "tests/fuzz/corpus/$target" 2>/dev/null)" ]] || python3 tests/fuzz/make_seeds.py
done

failed=()
for target in "${targets[@]}"; do
  exe="build/fuzz/${target}_fuzz"
  corpus="tests/fuzz/corpus/$target"
  work="build/fuzz/work/$target"
  mkdir -p "$corpus" "$work"
  echo "fuzz: $target for ${seconds} s" >&2
  # New inputs land in $work; the committed corpus is only read here and replaced by the merge.
  set +e
  "$exe" "$work" "$corpus" -max_total_time="$seconds" -max_len=2048 -timeout=30 -rss_limit_mb=2048 \
    -artifact_prefix="tests/fuzz/crashes/${target}-" -print_final_stats=1 2>"build/fuzz/$target.log"
  status=$?
  set -e
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "build/fuzz/$target.log" >&2 || true
  if [[ $status -ne 0 ]]; then
    failed+=("$target")
    grep -E 'fuzz check failed|ERROR: (AddressSanitizer|libFuzzer)|runtime error|Test unit written' "build/fuzz/$target.log" >&2 || true
  fi
  # Minimize: keep only inputs that add coverage, from the old corpus and this run's finds.
  merged="build/fuzz/merged/$target"
  rm -rf "$merged" && mkdir -p "$merged"
  "$exe" -merge=1 -timeout=30 -rss_limit_mb=2048 "$merged" "$corpus" "$work" 2>"build/fuzz/$target.merge.log" || {
    echo "fuzz: merge of $target failed (see build/fuzz/$target.merge.log); corpus left as it was" >&2
    continue
  }
  find "$corpus" -type f -delete
  cp "$merged"/* "$corpus"/ 2>/dev/null || true
  rm -rf "$work"
  echo "fuzz: $target corpus: $(ls "$corpus" | wc -l) inputs, $(cat "$corpus"/* | wc -c) bytes" >&2
done

if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs in tests/fuzz/crashes/, logs in build/fuzz/*.log)" >&2
  exit 1
fi
echo "fuzz: no crash in ${targets[*]} (${seconds} s each)" >&2
