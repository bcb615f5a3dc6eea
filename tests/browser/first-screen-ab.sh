#!/usr/bin/env bash
# Compares the first screen of two or more builds of gripmap (release binaries, each
# embedding its own page): the browser test's first-screen measure (FIRST_SCREEN_ONLY)
# of each binary in turn, ROUNDS rounds of RUNS fresh browser contexts each, so that a
# change of the machine's load falls on every build alike. Prints per build the
# medians of: the first screen drawn; when the first figure's draw began (the MAP's
# data in the page); the four first-screen figures' draws (first start to last end).
#
#   ROUNDS=3 RUNS=3 bash tests/browser/first-screen-ab.sh /tmp/gripmap-before /tmp/gripmap-after
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${ROUNDS:-3}
RUNS=${RUNS:-3}
CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

measure() { # binary label
  local log="$out/$2.server.log" server url=""
  "$1" --addr 127.0.0.1:0 > "$log" 2>&1 &
  server=$!
  for _ in $(seq 1 100); do
    url=$(sed -n 's/^gripmap listening on \(http:\/\/[0-9.:]*\).*/\1/p' "$log" | head -n 1)
    [ -n "$url" ] && break
    sleep 0.1
  done
  GRIPMAP_URL="$url" ARTIFACTS="$out/art" CHROMIUM="$CHROMIUM" FIRST_SCREEN_ONLY=1 FIRST_SCREEN_RUNS="$RUNS" \
    node tests/browser/page.test.mjs | grep -E '^ +run [0-9]+:' >> "$out/$2.runs" || true
  kill "$server" 2> /dev/null || true
  wait "$server" 2> /dev/null || true
}

for round in $(seq 1 "$ROUNDS"); do
  k=0
  for binary in "$@"; do
    k=$((k + 1))
    measure "$binary" "$k"
  done
done

k=0
for binary in "$@"; do
  k=$((k + 1))
  node -e '
    const lines = require("fs").readFileSync(process.argv[1], "utf8").trim().split("\n");
    const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor(s.length / 2)]; };
    const total = [], data = [], draws = [];
    for (const line of lines) {
      total.push(Number(/run \d+: (\d+) ms/.exec(line)[1]));
      const at = (name) => (new RegExp(`${name} (\\d+)–(\\d+)`).exec(line) || []).slice(1).map(Number);
      const [rho, hand] = [at("rho-delta"), at("handling")];
      if (rho.length && hand.length) { data.push(rho[0]); draws.push(hand[1] - rho[0]); }
    }
    console.log(`${process.argv[2]}: first screen median ${median(total)} ms (${total.length} runs: ${total.join(", ")}); data in the page at ${median(data)} ms; four draws ${median(draws)} ms`);
  ' "$out/$k.runs" "$binary"
done
