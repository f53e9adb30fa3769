#!/usr/bin/env bash
# The share of a sweep's CPU time spent inside `Simulation::step`, from a
# sampling profile (BENCHMARKS.md, "Monte-Carlo sweeps"): runs the
# throughput example under `perf record` and, for each thread, counts the
# samples whose call stack holds a `Simulation::step`. The `--jobs 1`
# sweep's thread is the one of each round's three that ran alone (about
# as many samples as the two `--jobs 2` threads together); the main thread
# reads the scenarios and times the steps apart.
#
#   crates/nsb-sweep/examples/step-share.sh [WORLDS]   (default 3000)
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
worlds=${1:-3000}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cargo build --release -q -p nsb-sweep --example throughput --manifest-path "$root/Cargo.toml"
perf record -q -F 499 --call-graph dwarf,16384 -o "$out/perf.data" \
    "$root/target/release/examples/throughput" "$root/scenarios/sweep-paper.toml" "$worlds"
perf script -i "$out/perf.data" -F tid,ip,sym 2>/dev/null | python3 -c '
import collections, sys
total, in_step = collections.Counter(), collections.Counter()
tid, seen = None, False
def done():
    if tid is not None:
        total[tid] += 1
        in_step[tid] += seen
for line in sys.stdin:
    if not line.strip():
        continue
    if not line[0].isspace():
        done()
        tid, seen = line.split()[0], False
    elif "Simulation<T,K,R,_,_>::step" in line:
        seen = True
done()
print("thread  samples  in Simulation::step")
for t in sorted(total, key=lambda t: -total[t]):
    print(f"{t:>6} {total[t]:>8} {100 * in_step[t] / total[t]:6.1f} %")
'
