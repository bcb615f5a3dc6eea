#!/usr/bin/env bash
# The page's tests: its pure modules under node's test runner, then the browser test:
# builds the release binary, serves it on two free loopback ports (a library without
# tokens, and one holding a write and a read token for the token flow), drives the
# page in headless Debian chromium with playwright-core, saves screenshots in
# ci-artifacts/. STEPS=regex runs only the steps whose names match.
# Installs chromium (apt), playwright-core and esbuild (npm ci) when missing.
# Exits non-zero on any failure; always stops the servers it started.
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

if [ ! -d node_modules/playwright-core ] || [ ! -d node_modules/esbuild ]; then
  echo "== npm ci (playwright-core, no browser download; esbuild, to check the page's bundle)"
  npm ci --no-audit --no-fund
fi

echo "== the page's modules and their bundle (node --test)"
node --test tests/browser/modules.test.mjs

echo "== cargo build --release"
cargo build --release --quiet
binary="$TARGET/release/gripmap"

# The set-up library in a throw-away directory, never the user's data directory.
library_dir=$(mktemp -d)
servers=()
trap 'for pid in "${servers[@]}"; do kill "$pid" 2> /dev/null || true; wait "$pid" 2> /dev/null || true; done; rm -rf "$library_dir"' EXIT

# Serves $binary with the library $1 on a free loopback port, its log in $2; sets
# $url to the address it bound (it prints it; port 0: a free one) once it answers.
serve() {
  GRIPMAP_DB="$1" "$binary" --addr 127.0.0.1:0 > "$2" 2>&1 &
  local pid=$!
  servers+=("$pid")
  url=""
  for _ in $(seq 1 100); do
    url=$(sed -n 's/^gripmap listening on \(http:\/\/[0-9.:]*\).*/\1/p' "$2" | head -n 1)
    if [ -n "$url" ] && node -e 'fetch(process.argv[1]).then((r) => process.exit(r.ok ? 0 : 1), () => process.exit(1))' "$url/healthz"; then return 0; fi
    if ! kill -0 "$pid" 2> /dev/null; then
      echo "the server exited:"; cat "$2"; exit 1
    fi
    url=""
    sleep 0.1
  done
  echo "the server did not start:"; cat "$2"; exit 1
}

# The page's server: a library without tokens (open on loopback).
serve "$library_dir/library.sqlite3" "$ARTIFACTS/server.log"
open_url=$url
# A second server whose library holds tokens, made as a team makes them (`token
# add` prints each once): the Library panel's token flow and computing a saved
# version with a token. The tokens stay in this script's variables, never in a log.
tokens_db="$library_dir/tokens.sqlite3"
write_token=$("$binary" token add browser-write --role write --db "$tokens_db")
read_token=$("$binary" token add browser-read --role read --db "$tokens_db")
serve "$tokens_db" "$ARTIFACTS/server-tokens.log"
tokens_url=$url
url=$open_url

echo "== browser test against $url"
# 30 steps took 165 to 247 s on this 2-core machine (idle, the same code): a bound
# twice the slowest, so a slow machine does not fail a landing, a hung browser does.
GRIPMAP_URL="$url" GRIPMAP_TOKENS_URL="$tokens_url" GRIPMAP_WRITE_TOKEN="$write_token" GRIPMAP_READ_TOKEN="$read_token" \
  ARTIFACTS="$ARTIFACTS" CHROMIUM="$CHROMIUM" \
  timeout 600 node tests/browser/page.test.mjs
echo "screenshots: $ARTIFACTS/"
