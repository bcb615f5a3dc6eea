#!/usr/bin/env bash
# Load test of the release binary on loopback (issue 8, "load test in CI"): is the
# service still useful under overload?
#
# Server `--threads 2`; wrk with one thread POSTs /v1/solve (solve.lua).
#   peak     = best successful throughput of 1, 2 and 4 connections, 10 s each
#   overload = 64 connections for 10 s, /healthz sampled alongside (one curl every
#              50 ms, a fresh connection each, as a probe would)
# Each figure is the median of 3 repeats. Printed: throughput, p50/p99, 503 share,
# /healthz p99 under overload, peak server memory (VmHWM).
# Goals: /healthz p99 under overload <= 50 ms; successful throughput under overload
# >= 70 % of the peak. Fails only beyond 100 ms or below 50 %, so a noisy run does
# not block a landing. About 2.5 minutes.
set -euo pipefail
cd "$(dirname "$0")/../.."

missing=""
command -v wrk >/dev/null 2>&1 || missing="$missing wrk"
command -v curl >/dev/null 2>&1 || missing="$missing curl"
if [ -n "$missing" ]; then
  echo "installing Debian's$missing"
  apt-get update -qq && apt-get install -y -qq $missing >/dev/null
fi

cargo build --release --locked --quiet --bin gripmap
work=$(mktemp -d)
server_pid=""
cleanup() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# Port 0: the kernel picks a free port; the binary prints it. Request logs go to a
# file (info level, one line a request, as deployed).
target/release/gripmap --addr 127.0.0.1:0 --threads 2 --db "$work/library.sqlite3" >"$work/stdout" 2>"$work/server.log" &
server_pid=$!
for _ in $(seq 100); do
  grep -q listening "$work/stdout" 2>/dev/null && break
  sleep 0.1
done
base=$(sed -n 's/^gripmap listening on //p' "$work/stdout")
[ -n "$base" ] || { echo "the server did not start"; cat "$work/server.log"; exit 1; }
echo "server $base (pid $server_pid)"

# One wrk run: prints its FIGURES line; fails if the server is gone.
run_wrk() { # connections seconds
  wrk -t1 -c"$1" -d"$2"s --timeout 5s -s tests/load/solve.lua "$base/v1/solve" | grep '^FIGURES'
  if ! kill -0 "$server_pid" 2>/dev/null; then
    echo "FAIL: the server died under load; its last log lines:" >&2
    tail -n 20 "$work/server.log" >&2
    exit 1
  fi
}
field() { # line name
  sed -n "s/.*[ ]$2=\([^ ]*\).*/\1/p" <<<"$1"
}
median() { # numbers...
  printf '%s\n' "$@" | sort -g | sed -n "$(( ($# + 1) / 2 ))p"
}

# /healthz latency, ms, one sample every 50 ms for $1 seconds, into $2.
sample_health() {
  local end=$((SECONDS + $1))
  while [ "$SECONDS" -lt "$end" ]; do
    curl -s -o /dev/null -w '%{time_total}\n' "$base/healthz" >>"$2" || echo 9.999 >>"$2"
    sleep 0.05
  done
}
p99_ms() { # file
  sort -g "$1" | awk '{ v[NR] = $1 } END { k = int(NR * 0.99 + 0.999); if (k < 1) k = 1; printf "%.1f", v[k] * 1000 }'
}

run_wrk 2 2 >/dev/null # warm-up

peaks=(); ok_over=(); p50_over=(); p99_over=(); share_over=(); health_p99=()
for repeat in 1 2 3; do
  best=0
  for c in 1 2 4; do
    line=$(run_wrk "$c" 10)
    rate=$(field "$line" ok_per_s)
    echo "repeat $repeat, $c connection(s): $line"
    best=$(awk -v a="$best" -v b="$rate" 'BEGIN { print (b > a ? b : a) }')
  done
  peaks+=("$best")
  : >"$work/health"
  sample_health 10 "$work/health" &
  sampler=$!
  line=$(run_wrk 64 10)
  wait "$sampler"
  echo "repeat $repeat, 64 connections: $line; /healthz p99 $(p99_ms "$work/health") ms over $(wc -l <"$work/health") samples"
  ok_over+=("$(field "$line" ok_per_s)")
  p50_over+=("$(field "$line" p50_ms)")
  p99_over+=("$(field "$line" p99_ms)")
  share_over+=("$(field "$line" rejected_share)")
  health_p99+=("$(p99_ms "$work/health")")
done

peak=$(median "${peaks[@]}")
ok=$(median "${ok_over[@]}")
health=$(median "${health_p99[@]}")
hwm=$(awk '/VmHWM/ { print $2, $3 }' "/proc/$server_pid/status")
ratio=$(awk -v o="$ok" -v p="$peak" 'BEGIN { printf "%.0f", 100 * o / p }')

echo
echo "== load test figures (median of 3; server --threads 2, wrk -t1, loopback)"
echo "unsaturated peak (best of 1/2/4 connections): $peak successful solves/s"
echo "overload, 64 connections: $ok successful solves/s ($ratio % of peak), p50 $(median "${p50_over[@]}") ms, p99 $(median "${p99_over[@]}") ms, 503 share $(awk -v s="$(median "${share_over[@]}")" 'BEGIN { printf "%.1f", 100 * s }') %"
echo "/healthz p99 under overload: $health ms"
echo "peak server memory (VmHWM): $hwm"

status=0
awk -v h="$health" 'BEGIN { exit !(h > 50) }' && echo "note: /healthz p99 over the 50 ms goal"
awk -v r="$ratio" 'BEGIN { exit !(r < 70) }' && echo "note: overload throughput under the 70 % goal"
if awk -v h="$health" 'BEGIN { exit !(h > 100) }'; then
  echo "FAIL: /healthz p99 under overload $health ms > 100 ms"; status=1
fi
if awk -v r="$ratio" 'BEGIN { exit !(r < 50) }'; then
  echo "FAIL: overload throughput $ratio % of peak < 50 %"; status=1
fi
exit "$status"
