#!/usr/bin/env bash
# ctest fuzz_bounded: tools/fuzz.sh for a bounded time (default 60 s; enough to catch shallow crashes, such as the
# deep-nesting stack overflow) in BUILD_DIR, seeded with tests/fuzz/seeds and the whole malformed-scene corpus.
# Exits 77 (ctest SKIP_RETURN_CODE) when clang-14 or its libFuzzer runtime is missing, so a machine without them
# reports the test as skipped rather than passed.
#
#   fuzz_bounded.sh SOURCE_DIR BUILD_DIR [SECONDS]
set -u
src=$1
build=$2
seconds=${3:-60}
for tool in clang-14 clang++-14; do
  command -v "$tool" >/dev/null || { echo "fuzz_bounded: SKIP: $tool not found (tools/setup.sh installs it)"; exit 77; }
done
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' >"$probe/p.cpp"
if ! clang++-14 -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" 2>"$probe/err"; then
  echo "fuzz_bounded: SKIP: clang-14 cannot link a libFuzzer target (libclang-rt-14-dev?): $(head -1 "$probe/err")"
  exit 77
fi
start=$(date +%s)
FUZZ_BUILD_DIR=$build "$src/tools/fuzz.sh" "$seconds"
rc=$?
echo "fuzz_bounded: exit $rc after $(( $(date +%s) - start )) s (build + ${seconds} s of fuzzing)"
if [ "$rc" -ne 0 ]; then
  ls "$build/artifacts" 2>/dev/null | sed 's/^/fuzz_bounded: artifact: /'
  [ "$rc" -eq 77 ] && rc=1  # a fuzzer exit code must never read as "skipped"
fi
exit "$rc"
