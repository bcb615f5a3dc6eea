#!/usr/bin/env bash
# The page's tests: its pure modules under node's test runner, then the browser test:
# builds the release binary, serves it on a free port, drives the page in headless
# Debian chromium with playwright-core, saves screenshots in ci-artifacts/.
# Installs chromium (apt) and playwright-core (npm ci) when missing.
# Exits non-zero on any failure; always stops the server it started.
set -euo pipefail
cd "$(dirname "$0")/../.."

ARTIFACTS=${ARTIFACTS:-ci-artifacts}
CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
TARGET=${CARGO_TARGET_DIR:-target}
mkdir -p "$ARTIFACTS"

if [ ! -x "$CHROMIUM" ]; then
  echo "== installing chromium (Debian)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium > /dev/null
fi

if [ ! -d node_modules/playwright-core ]; then
  echo "== npm ci (playwright-core; no browser download)"
  npm ci --no-audit --no-fund
fi

echo "== the page's modules (node --test)"
node --test tests/browser/modules.test.mjs

echo "== cargo build --release"
cargo build --release --quiet
binary="$TARGET/release/gripmap"

log="$ARTIFACTS/server.log"
# The set-up library in a throw-away directory, never the user's data directory.
library_dir=$(mktemp -d)
GRIPMAP_DB="$library_dir/library.sqlite3" "$binary" --addr 127.0.0.1:0 > "$log" 2>&1 &
server=$!
trap 'kill "$server" 2> /dev/null || true; wait "$server" 2> /dev/null || true; rm -rf "$library_dir"' EXIT

# The server prints the address it bound (port 0: a free one).
url=""
for _ in $(seq 1 100); do
  url=$(sed -n 's/^gripmap listening on \(http:\/\/[0-9.:]*\).*/\1/p' "$log" | head -n 1)
  if [ -n "$url" ] && node -e 'fetch(process.argv[1]).then((r) => process.exit(r.ok ? 0 : 1), () => process.exit(1))' "$url/healthz"; then break; fi
  if ! kill -0 "$server" 2> /dev/null; then
    echo "the server exited:"; cat "$log"; exit 1
  fi
  url=""
  sleep 0.1
done
if [ -z "$url" ]; then
  echo "the server did not start:"; cat "$log"; exit 1
fi

echo "== browser test against $url"
# 30 steps took 165 to 247 s on this 2-core machine (idle, the same code): a bound
# twice the slowest, so a slow machine does not fail a landing, a hung browser does.
GRIPMAP_URL="$url" ARTIFACTS="$ARTIFACTS" CHROMIUM="$CHROMIUM" \
  timeout 600 node tests/browser/page.test.mjs
echo "screenshots: $ARTIFACTS/"
