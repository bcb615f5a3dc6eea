#!/usr/bin/env bash
# Starts a throw-away PostgreSQL server (Debian's `postgresql`) on 127.0.0.1:$PORT with
# a fresh data directory, as the `postgres` user (initdb refuses root), trusting local
# connections. Prints the URL of its `postgres` database; `stop` as the first argument
# stops the server started with the same PORT and removes its data directory.
#   eval "$(.ci/postgres.sh)"   # sets GRIPMAP_TEST_DATABASE_URL and PGDATA_DIR
set -euo pipefail
PORT="${PORT:-54329}"
BIN="$(ls -d /usr/lib/postgresql/*/bin | sort -V | tail -n 1)"
STATE="/tmp/gripmap-pg-$PORT"
as_postgres() { if [ "$(id -u)" = 0 ]; then su postgres -s /bin/sh -c "$*"; else sh -c "$*"; fi; }

if [ "${1:-}" = stop ]; then
  if [ -d "$STATE/data" ]; then as_postgres "$BIN/pg_ctl -D $STATE/data -m fast -w stop" >/dev/null || true; fi
  rm -rf "$STATE"
  exit 0
fi

rm -rf "$STATE"
mkdir -p "$STATE"
if [ "$(id -u)" = 0 ]; then chown postgres "$STATE"; fi
as_postgres "$BIN/initdb -D $STATE/data -A trust -U postgres --no-sync" >"$STATE/initdb.log" 2>&1 \
  || { cat "$STATE/initdb.log" >&2; exit 1; }
as_postgres "$BIN/pg_ctl -D $STATE/data -l $STATE/server.log -w \
  -o '-p $PORT -k $STATE -c listen_addresses=127.0.0.1 -c fsync=off' start" >/dev/null \
  || { cat "$STATE/server.log" >&2; exit 1; }
echo "export GRIPMAP_TEST_DATABASE_URL=postgres://postgres@127.0.0.1:$PORT/postgres"
