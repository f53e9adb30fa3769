#!/usr/bin/env bash
# Counts the Cortex-M4 instructions of every control step of the firmware under
# QEMU and prints, per scheme, the mean, least and most per step.
#
#   usage: count-instructions.sh FIRMWARE.elf
#
# How: QEMU translates one guest instruction per block (`-singlestep`) and logs
# every block it executes (`-d exec,nochain`), so the log has one line per
# instruction executed, with its address. The firmware calls empty marker
# functions (src/marker.rs) just before and after each `Simulation::step` and
# `Controller::step`; the instructions from one marker to the next, less those
# of an empty marker pair (the calibration pair the firmware runs first), are
# the step's. QEMU gets `-append count`, on which the image leaves out its
# stack probe and square-root self-check (millions of instructions that would
# only lengthen the log): the image counted is the one `cargo run` runs.
set -euo pipefail

elf=${1:?usage: count-instructions.sh FIRMWARE.elf}
[ -f "$elf" ] || { echo "count-instructions.sh: $elf: no such file" >&2; exit 2; }

addr() {
  local a
  a=$(llvm-nm "$elf" | awk -v s="$1" '$3 == s { print $1 }')
  [ -n "$a" ] || { echo "count-instructions.sh: $elf has no symbol $1 (not the nsb firmware?)" >&2; exit 2; }
  printf '%08x' $((16#$a & ~1))
}
scheme=$(addr nsb_mark_scheme)
sim_begin=$(addr nsb_mark_sim_begin)
sim_end=$(addr nsb_mark_sim_end)
control_begin=$(addr nsb_mark_control_begin)
control_end=$(addr nsb_mark_control_end)

dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# The log goes through a pipe: it is about 120 MB for the three runs.
mkfifo "$dir/log"
awk -v scheme="$scheme" -v sb="$sim_begin" -v se="$sim_end" \
    -v cb="$control_begin" -v ce="$control_end" '
  # A line: "Trace 0: 0x... [cs_base/pc/flags/cflags] symbol"; the pc is field 2 of "/".
  /^Trace / {
    # The scenario itself is under a million; far more means the image did not
    # take the `count` mode, and the log would run to gigabytes.
    if (++n > 20000000) { print "count-instructions.sh: over 20 M instructions: not in count mode?" > "/dev/stderr"; exit 1 }
    split($0, f, "/"); pc = f[2]
    if (pc == scheme) { s++; names[s] = s == 1 ? "lcs" : s == 2 ? "msc" : s == 3 ? "nsb" : "scheme" s }
    else if (pc == sb) start_sim = n
    else if (pc == cb) { start_control = n; in_control = 1 }
    else if (pc == se) add("sim", n - start_sim)
    else if (pc == ce) { add("control", n - start_control); in_control = 0 }
    # Inside a control step, the instructions of Controller::step itself and of
    # what it calls: all but the caller side (main, the wrapper, the marker).
    else if (in_control && s > 0 && $NF !~ /nsb_mark_|control_step|cortex_m_rt_main/) body[s]++
  }
  function add(kind, d) {
    if (s == 0) { cal[kind] = d; return }
    k = kind SUBSEP s
    d -= cal[kind]
    count[k]++; sum[k] += d
    if (!(k in lo) || d < lo[k]) lo[k] = d
    if (!(k in hi) || d > hi[k]) hi[k] = d
  }
  END {
    if (!("sim" in cal) || !("control" in cal) || s == 0) {
      print "count-instructions.sh: no markers in the trace" > "/dev/stderr"; exit 1
    }
    printf "calibration (an empty marker pair, subtracted): %d, %d instructions\n", cal["sim"], cal["control"]
    print "| scheme | steps | Controller::step mean | min | max | of which inside it | Simulation::step mean | min | max |"
    print "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
    for (i = 1; i <= s; i++) {
      c = "control" SUBSEP i; m = "sim" SUBSEP i
      printf "| %s | %d | %.0f | %d | %d | %.0f | %.0f | %d | %d |\n", names[i], count[c],
        sum[c] / count[c], lo[c], hi[c], body[i] / count[c], sum[m] / count[m], lo[m], hi[m]
    }
    print "Simulation::step is called once more than there are steps: the last call only"
    print "finds the goal reached (its min). Both include their call and return; \"of which"
    print "inside it\" leaves out the caller side (argument set-up, the out-of-line wrapper)."
    printf "(%d instructions in the whole run)\n", n
  }' "$dir/log" > "$dir/table" &
reader=$!

# One instruction per block: `-singlestep` until QEMU 8.0, then this accelerator option.
if qemu-system-arm -help | grep -q -- '^-singlestep'; then
  one_insn=(-singlestep)
else
  one_insn=(-accel tcg,one-insn-per-tb=on)
fi
qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -nographic \
  -semihosting-config enable=on,target=native \
  "${one_insn[@]}" -d exec,nochain -D "$dir/log" -kernel "$elf" -append count > "$dir/output" || {
  status=$?
  cat "$dir/output"
  echo "count-instructions.sh: the firmware failed (exit $status)" >&2
  exit 1
}
wait "$reader"
grep -q '^# mode: count' "$dir/output" || {
  echo "count-instructions.sh: $elf did not take the count mode" >&2
  exit 1
}
cat "$dir/output" "$dir/table"
