#!/usr/bin/env bash
# tools/device-check.sh against lavapipe (the CPU device, accepted with --allow-cpu), and fcomb-core's promise of
# running on a bare machine: it links no image, glTF or window library.
# Usage: device_check_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src=$1
build=$2
core=$build/fcomb-core
fails=0
check() {  # check DESCRIPTION COMMAND...: counts a failure when the command fails
  local what=$1
  shift
  if "$@"; then echo "ok: $what"; else echo "FAIL: $what"; fails=$((fails + 1)); fi
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$src" || exit 2

# The lean executable: nothing from OpenImageIO, GLFW or tinygltf in it or below it.
# What a bare machine must have: the Vulkan loader, libfmt (carried along, docs/conformance.md) and the C/C++ runtime.
libs=$(ldd "$core" | awk '{print $1}')
extra=$(grep -Ev '^(linux-vdso\.so\.1|libvulkan\.so\.1|libfmt\.so\.[0-9]+|libstdc\+\+\.so\.6|libm\.so\.6|libgcc_s\.so\.1|libc\.so\.6|/lib64/ld-linux-x86-64\.so\.2)$' <<<"$libs")
echo "fcomb-core's shared libraries: $(tr '\n' ' ' <<<"$libs")"
check "fcomb-core needs only the Vulkan loader, libfmt and the C/C++ runtime (extra: ${extra:-none})" test -z "$extra"
check "fcomb-core holds no tinygltf code" bash -c "! nm -C '$core' | grep -q tinygltf::"
check "fcomb-core has no render subcommand" bash -c "'$core' render x.gltf --out x.png 2>/dev/null; [[ \$? == 2 ]]"

# Bad usage: exit 2 with one line.
tools/device-check.sh --budget soon 2>"$tmp/err"
check "bad --budget is exit 2" test $? -eq 2
check "bad --budget is one line" test "$(wc -l <"$tmp/err")" -eq 1
tools/device-check.sh --build "$tmp/nowhere" 2>"$tmp/err"
check "missing fcomb-core is exit 2" test $? -eq 2
check "missing fcomb-core is named" grep -q "fcomb-core not found" "$tmp/err"

# Without --allow-cpu a CPU-only machine has nothing to check: exit 2, said clearly.
if ! "$core" devices | grep -qv "' cpu,"; then
  tools/device-check.sh --build "$build" --out "$tmp/refused" --quick 2>"$tmp/err"
  check "CPU-only machine without --allow-cpu is exit 2" test $? -eq 2
  check "CPU-only refusal says why" grep -q "no non-CPU Vulkan device" "$tmp/err"
  check "CPU-only refusal writes nothing" test ! -e "$tmp/refused"
fi

# The whole run on the CPU device, smoke-sized.
tools/device-check.sh --build "$build" --out "$tmp/out" --allow-cpu --quick 2>"$tmp/err"
rc=$?
cat "$tmp/err"
check "allow-cpu quick run passes" test $rc -eq 0
dir=$(find "$tmp/out" -mindepth 1 -maxdepth 1 -type d | head -n 1)
check "one folder named after the device" bash -c "[[ '$dir' == *llvmpipe* ]]"
py=.venv/bin/python
for f in devices.json conform.json bench.json report/README.md; do check "$f written" test -s "$dir/$f"; done
check "conformance passed under validation" "$py" -c "
import json, sys
j = json.load(open('$dir/conform.json'))
sys.exit(0 if j['passed'] and j['validation_messages'] == 0 and j['validation'] else 1)"
check "bench has throughput and no fragment section" "$py" -c "
import json, sys
j = json.load(open('$dir/bench.json'))
sys.exit(0 if j['throughput'] and not j.get('fragment') else 1)"

echo "$fails failure(s)"
[[ $fails == 0 ]]
