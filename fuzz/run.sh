#!/usr/bin/env bash
# Builds the scene fuzzer with clang (libFuzzer + ASan + UBSan) and runs it.
#
#   bash fuzz/run.sh [seconds]      (default 600)
#
# Environment:
#   IKSPH_FUZZ_BUILD   build folder (default: build/fuzz under the repository)
#   IKSPH_FUZZ_MERGE   1 (default): minimise the corpus afterwards (-merge=1) into fuzz/corpus/;
#                      0: leave fuzz/corpus/ untouched (new inputs stay in the build folder)
#   CXX                clang++ (default clang++; libFuzzer needs clang)
# Seeds: fuzz/corpus/, every shipped scene (scenes/**/*.toml) and every bad scene
# (tests/app/bad/*.toml). Crashes, leaks, timeouts land in fuzz/findings/ (crash-*, leak-*,
# timeout-*, oom-*); the log is <build>/fuzz.log. Exit status: libFuzzer's (0: no finding).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-600}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || (( seconds < 1 )); then
  echo "run.sh: seconds: '$seconds' is not a positive integer" >&2
  exit 2
fi
build="${IKSPH_FUZZ_BUILD:-$root/build/fuzz}"
merge="${IKSPH_FUZZ_MERGE:-1}"
cxx="${CXX:-clang++}"
if ! "$cxx" --version 2>/dev/null | grep -qi clang; then
  echo "run.sh: '$cxx' is not clang; libFuzzer needs clang++ (Debian: clang)" >&2
  exit 2
fi
mkdir -p "$build/obj" "$build/seeds" "$build/corpus" "$root/fuzz/findings" "$root/fuzz/corpus"

# --- Build (objects rebuilt only when a source or header is newer) -----------------------------
flags=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
       -fno-sanitize-recover=undefined -Wall -Wextra -Wpedantic
       -U NDEBUG -include "$root/fuzz/toml_assert.hpp"
       -I"$root/include" -I"$root/app" -isystem /usr/include/eigen3)
compile() {  # compile SOURCE OBJECT
  local src="$1" obj="$2"
  if [[ ! -f "$obj" || "$src" -nt "$obj" || "$root/app/scene.hpp" -nt "$obj" ||
        "$root/app/configurations.hpp" -nt "$obj" ||
        "$root/fuzz/toml_assert.hpp" -nt "$obj" ]]; then
    echo "run.sh: compiling $src"
    "$cxx" "${flags[@]}" -c "$src" -o "$obj"
  fi
}
compile "$root/app/scene.cpp" "$build/obj/scene.o"
compile "$root/fuzz/fuzz_scene.cpp" "$build/obj/fuzz_scene.o"
"$cxx" "${flags[@]}" "$build/obj/fuzz_scene.o" "$build/obj/scene.o" -o "$build/fuzz_scene"

# --- Seeds ----------------------------------------------------------------------------------------
rm -f "$build/seeds/"*
n=0
while IFS= read -r -d '' f; do
  cp "$f" "$build/seeds/seed_$(printf '%03d' $n)_$(basename "$f")"
  n=$((n + 1))
done < <(find "$root/scenes" "$root/tests/app/bad" -name '*.toml' -print0 | sort -z)
echo "run.sh: $n seed scenes"

# --- Run ------------------------------------------------------------------------------------------
export IKSPH_FUZZ_FINDINGS="$root/fuzz/findings"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
opts=(-max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -max_len=8192
      -dict="$root/fuzz/toml.dict" -artifact_prefix="$root/fuzz/findings/"
      -print_final_stats=1)
echo "run.sh: fuzzing for $seconds s: $build/fuzz_scene ${opts[*]} $build/corpus" \
     "$root/fuzz/corpus $build/seeds"
set +e
"$build/fuzz_scene" "${opts[@]}" "$build/corpus" "$root/fuzz/corpus" "$build/seeds" \
  2>&1 | tee "$build/fuzz.log"
status=${PIPESTATUS[0]}
set -e

# --- Minimise the corpus into fuzz/corpus/ --------------------------------------------------------
if [[ "$merge" == 1 ]]; then
  rm -rf "$build/merged"
  mkdir -p "$build/merged"
  # -use_counters=0: keep one input per new coverage edge (not per hit-count bucket): a corpus of
  # a few hundred files instead of over a thousand, with the same edges.
  "$build/fuzz_scene" -merge=1 -use_counters=0 -timeout=5 -rss_limit_mb=2048 -max_len=8192 "$build/merged" \
    "$root/fuzz/corpus" "$build/corpus" "$build/seeds" 2>&1 | tail -n 3
  rm -f "$root/fuzz/corpus/"*
  cp "$build/merged/"* "$root/fuzz/corpus/"
  echo "run.sh: fuzz/corpus/ now holds $(ls "$root/fuzz/corpus" | wc -l) inputs"
fi
exit "$status"
