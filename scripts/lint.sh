#!/usr/bin/env bash
# make lint: Python (ruff), C/C++ (cppcheck, and every C header compiled with warnings as errors for the
# host and the ARM targets), VHDL (GHDL analysis of pl/rtl/ with its warnings as errors).
# The C firmware's own builds use -Wall -Wextra -Werror as well (their Makefiles); this script covers
# what no build compiles on its own.
set -euo pipefail
cd "$(dirname "$0")/.."
fail=0
step() { printf 'lint: %s\n' "$1"; }

step "ruff check host tests"
.venv/bin/ruff check -q host tests || fail=1

step "cppcheck (C and C++ sources)"
mapfile -t csrc < <(git ls-files '*.c' '*.cpp' '*.h' | grep -v '^build/')
if [ "${#csrc[@]}" -gt 0 ]; then
  cppcheck --enable=warning,performance,portability --error-exitcode=1 --inline-suppr -q \
    --suppress=missingIncludeSystem -Ips_baremetal/include -Ips_baremetal/lib/include -Ips_baremetal/app/include \
    -Ips_baremetal/platform/zynq "${csrc[@]}" || fail=1
fi

step "C headers: -std=c11 -Wall -Wextra -Werror (gcc, arm-none-eabi-gcc)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for h in $(git ls-files 'ps_baremetal/*.h' 'linux_driver/*.h'); do
  inc=(-I"$PWD/ps_baremetal/include" -I"$PWD/ps_baremetal/lib/include" -I"$PWD/ps_baremetal/app/include" -I"$PWD/ps_baremetal/platform/zynq")
  printf '#include "%s"\n' "$PWD/$h" > "$tmp/h.c"
  for cc in gcc arm-none-eabi-gcc; do
    command -v "$cc" >/dev/null || { echo "lint: $cc missing (make setup)"; fail=1; continue; }
    "$cc" -std=c11 -Wall -Wextra -Werror -Wpedantic "${inc[@]}" -fsyntax-only "$tmp/h.c" || { echo "lint: $h ($cc)"; fail=1; }
  done
done

step "portable C library and application: host gcc (-fanalyzer) and arm-none-eabi-gcc (Cortex-A9), -Werror"
for c in $(git ls-files 'ps_baremetal/lib/source/*.c' 'ps_baremetal/app/source/*.c'); do
  gcc -std=c11 -Wall -Wextra -Werror -Wpedantic -O2 -fanalyzer -Ips_baremetal/include -Ips_baremetal/lib/include \
    -Ips_baremetal/app/include -c "$c" -o "$tmp/o.o" \
    || { echo "lint: $c (gcc)"; fail=1; }
  arm-none-eabi-gcc -std=c11 -Wall -Wextra -Werror -Wpedantic -O2 -mcpu=cortex-a9 -mfpu=vfpv3 -mfloat-abi=hard \
    -Ips_baremetal/include -Ips_baremetal/lib/include -Ips_baremetal/app/include -c "$c" -o "$tmp/o.o" \
    || { echo "lint: $c (arm-none-eabi-gcc)"; fail=1; }
done

step "GHDL analysis of pl/rtl with warnings as errors"
# -Wunused, -Whide, -Wothers and -Wport are the ones that matter for synthesis; the rest are cheap
warn=(-Wbinding -Wlibrary -Wbody -Wspecs -Wunused -Whide -Wothers -Wport -Wstatic -Wparenthesis
      -Wnested-comment -Wuseless -Wpure -Wanalyze-assert -Wruntime-error -Wshared -Wpragma -Werror)
mapfile -t vhd < <(.venv/bin/python -c 'from blobtrack.rtl.files import ALL_FILES; print(*ALL_FILES, sep=chr(10))')
for f in "${vhd[@]}"; do
  ghdl -a --std=08 "${warn[@]}" --workdir="$tmp" "$f" || { echo "lint: $f"; fail=1; }
done
# every RTL file is analysed (a new file that the list misses would go unchecked)
for f in $(git ls-files 'pl/rtl/*.vhd'); do
  printf '%s\n' "${vhd[@]}" | grep -qx "$f" || { echo "lint: $f is in no file list (blobtrack.rtl.files)"; fail=1; }
done

if [ "$fail" -ne 0 ]; then
  echo "lint: FAILED" >&2
  exit 1
fi
echo "lint: clean"
