#!/usr/bin/env bash
# Flash use of a firmware image: the sections (llvm-size) and the code and
# read-only data per crate, by symbol (llvm-nm).
#
#   usage: flash-size.sh FIRMWARE.elf
#
# With LTO a crate's code can be inlined into another's functions, so the
# split is by where each symbol ended up: the firmware's two out-of-line
# wrappers `sim_step` and `control_step` hold `Simulation::step` inlined and
# are counted as nsb-core's; anonymous constants (`.Lanon.*`: strings, panic
# locations, float tables) cannot be attributed and are listed apart.
set -euo pipefail

elf=${1:?usage: flash-size.sh FIRMWARE.elf}
[ -f "$elf" ] || { echo "flash-size.sh: $elf: no such file" >&2; exit 2; }

llvm-size -A "$elf" | awk 'NR <= 2 || $1 ~ /^\.(vector_table|text|rodata|data|bss)$/'
echo
llvm-nm --print-size --radix=d "$elf" | awk '
  NF == 4 && $3 ~ /^[tTrR]$/ {
    n = $4; sz = $2 + 0
    if (n ~ /nsb_firmware_report/) c = "nsb-firmware-report (line formatting)"
    else if (n ~ /nsb_core/ || n ~ /nsb_firmware.*(sim_step|control_step)/) c = "nsb-core"
    else if (n ~ /nalgebra|simba/) c = "nalgebra, simba"
    else if (n ~ /libm/) c = "libm"
    else if (n ~ /compiler_builtins|__aeabi|__udiv/) c = "compiler-builtins (memcpy, soft f64, u64 division)"
    else if (n ~ /heapless/) c = "heapless"
    else if (n ~ /nsb_firmware/) c = "firmware (main, probes, self-check)"
    else if (n ~ /cortex_m|^Reset$|__INTERRUPTS|__EXCEPTIONS|Handler|HardFault|__pre_init/) c = "cortex-m, cortex-m-rt, cortex-m-semihosting"
    else if (n ~ /^\.Lanon/) c = "anonymous constants (unattributed)"
    else if (n ~ /core/) c = "core (fmt, panics, slices)"
    else c = "other"
    s[c] += sz; total += sz
  }
  END {
    printf "| part | bytes |\n| --- | ---: |\n"
    for (k in s) printf "| %s | %d |\n", k, s[k] | "sort -t\"|\" -k3 -rn"
    close("sort -t\"|\" -k3 -rn")
    printf "| all sized symbols | %d |\n", total
  }'
