#!/usr/bin/env bash
# bench-cpu.sh FILTER ROUNDS BIN...: runs one criterion benchmark (FILTER, e.g.
# 'c_reference_map/formula$') from each bench binary BIN in turn, ROUNDS times, and prints
# its wall-clock median and the process CPU time per iteration (perf stat's task-clock,
# both threads, over the iterations criterion's sample.json records plus one warm-up).
# On a shared machine the CPU time is the steadier A/B figure; on an idle one, compare
# the wall-clock medians. Build a commit's binary with `cargo bench --bench solver
# --no-run` and copy the executable it names before building the next.
set -euo pipefail
filter=$1; rounds=$2; shift 2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
for r in $(seq "$rounds"); do
  for bin in "$@"; do
    rm -rf target/criterion
    perf stat -x, -e task-clock -o stat.txt "$bin" --bench "$filter" --warm-up-time 0.001 \
      --measurement-time 1 --nresamples 1000 --noplot > out.txt 2>&1
    wall=$(grep -m1 "time:" out.txt | sed 's/.*time: *\[[^ ]* [^ ]* \([^ ]*\) \([^ ]*\).*/\1 \2/')
    sample=$(find target/criterion -path '*/new/sample.json' | head -1)
    python3 - "$r" "$bin" "$wall" "$sample" <<'PY'
import json, sys
r, b, wall, sample = sys.argv[1:]
n = sum(json.load(open(sample))["iters"]) + 1
t = float(next(l for l in open("stat.txt") if "task-clock" in l).split(",")[0])
print(f"round {r} {b}: cpu {t / n:.1f} ms/iteration ({n:.0f}), wall median {wall}, load {open('/proc/loadavg').read().split()[0]}")
PY
  done
done
