#!/usr/bin/env bash
# Builds the libFuzzer scene-loading target with clang-14 (-fsanitize=fuzzer,address,undefined) into build-fuzz/
# (or $FUZZ_BUILD_DIR) and runs it for a bounded time, seeded with the committed seeds (tests/fuzz/seeds/) and a
# fresh copy of the malformed-scene corpus (tests/corpus/make_corpus.py: every case, deep-nesting ones included),
# growing a working corpus in BUILD/corpus/. Crashes, leaks and timeouts are written to BUILD/artifacts/ and make
# this script fail.
#
#   tools/fuzz.sh [SECONDS] [extra libFuzzer flags...]     default 60 s; FUZZ_JOBS=N runs N workers (default 1)
#   tools/fuzz.sh --build-only                            just build (a cheap smoke test of the target)
#
# Reproduce a finding: build-fuzz/tests/fuzz/fcomb_scene_fuzzer build-fuzz/artifacts/crash-...
# CI runs it for 60 s as the ctest fuzz_bounded (tests/fuzz/fuzz_bounded.sh). Needs clang-14 and
# libclang-rt-14-dev (tools/setup.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60
build_only=0
if [ $# -gt 0 ]; then
  case $1 in
    --build-only) build_only=1; shift ;;
    ''|*[!0-9]*) echo "fuzz: error: SECONDS must be a positive integer, not '$1'" >&2; exit 2 ;;
    *) seconds=$1; shift ;;
  esac
fi
for tool in clang-14 clang++-14; do
  command -v "$tool" >/dev/null || { echo "fuzz: error: $tool not found (run tools/setup.sh)" >&2; exit 2; }
done

build=${FUZZ_BUILD_DIR:-build-fuzz}
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
launcher=()
# ccache (when present) makes the CI rebuild cheap; relative paths so two checkouts share the cache.
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DFCOMB_BUILD_FUZZERS=ON >/dev/null
fi
cmake --build "$build" --target fcomb_scene_fuzzer
fuzzer=$build/tests/fuzz/fcomb_scene_fuzzer
[ "$build_only" -eq 1 ] && { echo "fuzz: built $fuzzer"; exit 0; }

mkdir -p "$build/corpus" "$build/artifacts"
# The malformed-scene corpus, generated afresh so every case added there is a seed here (read-only input).
rm -rf "$build/corpus-seeds"
python3 tests/corpus/make_corpus.py "$build/corpus-seeds" >/dev/null
# The target ignores inputs over 1 MiB, and libFuzzer would read the 64 MiB (sparse) size-limit cases whole.
find "$build/corpus-seeds" -type f -size +1M -delete
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0:malloc_limit_mb=2048}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
dict=tests/fuzz/gltf.dict
jobs=${FUZZ_JOBS:-1}
echo "fuzz: running $fuzzer for ${seconds}s ($jobs job(s)), seeds tests/fuzz/seeds and $build/corpus-seeds/scenes," \
  "corpus $build/corpus"
extra=()
[ "$jobs" -gt 1 ] && extra=(-fork="$jobs")
"$fuzzer" "$build/corpus" tests/fuzz/seeds "$build/corpus-seeds/scenes" -dict="$dict" -max_total_time="$seconds" \
  -max_len=65536 -timeout=10 -rss_limit_mb=2560 -artifact_prefix="$build/artifacts/" -print_final_stats=1 \
  "${extra[@]}" "$@"
