#!/usr/bin/env bash
# Several replicas (issue 13 item 6), for real on loopback: two release gripmap
# processes sharing one PostgreSQL database, Debian's nginx in front of them running
# deploy/nginx.conf (the replicas' addresses and its port swapped in). The library is
# locked down as deployed: a bootstrap admin token from the environment, and a write
# token made with `gripmap token add` against the shared database. check.py then
#   - reads through replica 2 and nginx what replica 1 saved;
#   - races If-Match writers across the replicas (one 201, one 412) and creators
#     (one 201, one 428);
#   - SIGKILLs replica 1 under a writer loop through nginx: every acknowledged write
#     is there, versions consecutive, at most the one in-flight write unacknowledged;
#   - restarts replica 1 and reads and writes through it again;
#   - sends bad tokens through nginx with forged X-Forwarded-For addresses: the
#     replicas (--trust-proxy) still see one client and answer 429 past the limit.
# Uses the PostgreSQL .ci/run started (GRIPMAP_TEST_DATABASE_URL) in a database of its
# own, or starts one (PORT=54330 .ci/postgres.sh) when run alone. Installs nginx (and
# postgresql, when it must start one) with apt-get when missing. Fails on any failed
# check; always stops what it started. About 10 s besides the release build.
set -euo pipefail
cd "$(dirname "$0")/../.."

TARGET=${CARGO_TARGET_DIR:-target}
export DEBIAN_FRONTEND=noninteractive

if ! command -v nginx >/dev/null 2>&1 && [ ! -x /usr/sbin/nginx ]; then
  echo "== installing Debian's nginx"
  apt-get update -qq && apt-get install -y -qq nginx >/dev/null
fi
nginx_bin=$(command -v nginx || echo /usr/sbin/nginx)

echo "== cargo build --release --bin gripmap"
cargo build --release --locked --quiet --bin gripmap
binary="$TARGET/release/gripmap"

work=$(mktemp -d)
own_postgres=""
database=""
admin_url=""
replica_pids=(0 0 0)
nginx_pid=""
# The newest installed PostgreSQL's client, as .ci/postgres.sh picks its server.
psql() { "$(printf '%s\n' /usr/lib/postgresql/*/bin | sort -V | tail -n 1)/psql" "$@"; }
stop() { # pid
  if [ "$1" != 0 ] && [ -n "$1" ]; then
    kill "$1" 2>/dev/null || true
    wait "$1" 2>/dev/null || true
  fi
}
cleanup() {
  local status=$?
  stop "${replica_pids[1]}"
  stop "${replica_pids[2]}"
  stop "$nginx_pid"
  if [ "$status" != 0 ]; then
    for log in "$work"/r1.log "$work"/r2.log "$work"/nginx/error.log; do
      [ -s "$log" ] && { echo "--- last lines of $log"; tail -n 15 "$log"; }
    done
  fi
  if [ -n "$database" ]; then
    psql "$admin_url" -qc "DROP DATABASE IF EXISTS $database" >/dev/null 2>&1 || true
  fi
  if [ -n "$own_postgres" ]; then PORT=54330 .ci/postgres.sh stop; fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT

if [ -z "${GRIPMAP_TEST_DATABASE_URL:-}" ]; then
  echo "== PostgreSQL of its own on 127.0.0.1:54330 (GRIPMAP_TEST_DATABASE_URL is not set)"
  if ! ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1; then
    apt-get update -qq && apt-get install -y -qq postgresql >/dev/null
  fi
  own_postgres=1
  eval "$(PORT=54330 .ci/postgres.sh)"
fi
admin_url=$GRIPMAP_TEST_DATABASE_URL
# A fresh database, apart from cargo test's.
database="gripmap_replicas_$$"
psql "$admin_url" -v ON_ERROR_STOP=1 -qc "CREATE DATABASE $database"
database_url="${admin_url%/*}/$database"

# Tokens live in the environment only (never a file or a command line).
ADMIN_TOKEN="gm_$(python3 -c 'import secrets; print(secrets.token_hex(32))')"
export ADMIN_TOKEN

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# Starts replica $1 on port $2 (0: a free one), sets replica_pids[$1]; the address
# it bound is in $work/r$1.out. Both start on the same fresh database at once, so
# the migrations and the bootstrap token race as they do in a new cluster.
start_replica() {
  # Gone before the start, so the old "listening" line of a restarted replica is
  # never read as the new one's (the background job makes the file when it runs).
  rm -f "$work/r$1.out"
  GRIPMAP_DATABASE_URL="$database_url" GRIPMAP_BOOTSTRAP_ADMIN_TOKEN="$ADMIN_TOKEN" \
    "$binary" serve --addr "127.0.0.1:$2" --threads 1 --trust-proxy \
    --allowed-host 127.0.0.1 --shutdown-grace-ms 2000 \
    >"$work/r$1.out" 2>>"$work/r$1.log" &
  replica_pids[$1]=$!
}
wait_listening() { # replica; prints its base URL
  for _ in $(seq 100); do
    local url
    url=$(sed -n 's/^gripmap listening on \(http:[0-9.:/]*\)$/\1/p' "$work/r$1.out" 2>/dev/null) || true
    if [ -n "$url" ]; then
      echo "$url"
      return
    fi
    if ! kill -0 "${replica_pids[$1]}" 2>/dev/null; then
      echo "replica $1 exited" >&2; return 1
    fi
    sleep 0.1
  done
  echo "replica $1 did not start" >&2; return 1
}

results="$work/results"
echo "== two replicas on one PostgreSQL database ($database)"
start_replica 1 0
start_replica 2 0
R1=$(wait_listening 1)
R2=$(wait_listening 2)
export R1 R2
echo "replica 1 $R1 (pid ${replica_pids[1]}), replica 2 $R2 (pid ${replica_pids[2]})"
# Both raced to hash the bootstrap token into the empty library: exactly one did.
bootstrapped=$(cat "$work"/r1.log "$work"/r2.log | grep -c 'bootstrap admin token added' || true)
[ "$bootstrapped" = 1 ] || { echo "FAIL: $bootstrapped replicas added the bootstrap admin token, not 1"; exit 1; }
echo "PASS exactly one replica added the bootstrap admin token" | tee -a "$work/results"

# A write token, made by the CLI on the shared database; both replicas must know it.
WRITE_TOKEN=$(GRIPMAP_DATABASE_URL="$database_url" "$binary" token add replica-writer --role write)
export WRITE_TOKEN

echo "== nginx ($nginx_bin) running deploy/nginx.conf"
mkdir -p "$work/nginx/tmp"
# nginx's workers run as nobody when it is started as root: let them reach its paths.
chmod 755 "$work" "$work/nginx"
nginx_port=$(free_port)
sed -e "s/server gripmap-1:8080/server ${R1#http://}/" \
  -e "s/server gripmap-2:8080/server ${R2#http://}/" \
  -e "s/listen 80;/listen 127.0.0.1:$nginx_port;/" \
  deploy/nginx.conf >"$work/nginx/gripmap.conf"
# The swaps must all have happened: a reworded deploy/nginx.conf fails here.
if [ "$(grep -c "server 127.0.0.1:" "$work/nginx/gripmap.conf")" != 2 ] \
  || ! grep -q "listen 127.0.0.1:$nginx_port;" "$work/nginx/gripmap.conf"; then
  echo "FAIL: deploy/nginx.conf no longer has 'server gripmap-1:8080', 'server gripmap-2:8080' and 'listen 80;'"
  exit 1
fi
cat >"$work/nginx/nginx.conf" <<EOF
daemon off;
worker_processes 1;
pid $work/nginx/nginx.pid;
error_log $work/nginx/error.log warn;
events { worker_connections 256; }
http {
    log_format replicas 'id=\$request_id method=\$request_method uri=\$uri status=\$status upstream_status=\$upstream_status upstream=\$upstream_addr';
    access_log $work/nginx/access.log replicas;
    client_body_temp_path $work/nginx/tmp/body;
    proxy_temp_path $work/nginx/tmp/proxy;
    fastcgi_temp_path $work/nginx/tmp/fastcgi;
    uwsgi_temp_path $work/nginx/tmp/uwsgi;
    scgi_temp_path $work/nginx/tmp/scgi;
    include $work/nginx/gripmap.conf;
}
EOF
nginx_args=(-p "$work/nginx" -e "$work/nginx/error.log" -c "$work/nginx/nginx.conf")
"$nginx_bin" -t -q "${nginx_args[@]}"
"$nginx_bin" "${nginx_args[@]}" &
nginx_pid=$!
NGINX="http://127.0.0.1:$nginx_port"
export NGINX
for _ in $(seq 50); do
  curl -fsS -o /dev/null "$NGINX/healthz" 2>/dev/null && break
  kill -0 "$nginx_pid" 2>/dev/null || { echo "FAIL: nginx exited"; cat "$work/nginx/error.log"; exit 1; }
  sleep 0.1
done
echo "nginx $NGINX (pid $nginx_pid)"

export ACCESS_LOG="$work/nginx/access.log" STATE="$work/state.json"
echo "== across the replicas"
python3 tests/replicas/check.py across | tee -a "$results"
echo "== SIGKILL of replica 1 under a writer loop through nginx"
R1_PID=${replica_pids[1]} python3 tests/replicas/check.py kill | tee -a "$results"
wait "${replica_pids[1]}" 2>/dev/null || true # reap it: killed, exit status 137
# Whether the kill caught a request on its way ("reset ... while reading response
# header") or the next one found the port closed ("refused ... while connecting").
grep -oE '[a-z]+\(\) failed \([^)]*\) while [a-z ]+ upstream' "$work/nginx/error.log" \
  | sort | uniq -c | sed 's/^ */INFO nginx, times: /' || true
echo "== replica 1 restarted on its port"
start_replica 1 "${R1##*:}"
R1=$(wait_listening 1)
python3 tests/replicas/check.py restarted | tee -a "$results"

echo "replicas: $(grep -c '^PASS' "$results") passed, 0 failed"
