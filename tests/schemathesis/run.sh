#!/usr/bin/env bash
# The contract check of issue 8: schemathesis (PyPI, pinned) against the OpenAPI
# document a release server serves on a free loopback port, with a queue large enough
# that it sheds no load. It fails on any 5xx, any answer outside the documented
# statuses, content types, headers or schemas, any schema-valid request rejected, any
# schema-invalid request accepted, and on a compute operation with fewer than 30 % of
# its generated (schema-valid) requests accepted (counted from the server's request
# log). Bounded: a fixed number of examples per operation, a timeout per request and a
# time limit for each run.
#
#   tests/schemathesis/run.sh            what CI runs
#   SCHEMATHESIS_EXAMPLES=100 ...        more examples per operation
#   SCHEMATHESIS_BINARY=target/debug/gripmap ...   another build (not built here)
# Reports, the server log and schemathesis' own cache stay in target/schemathesis/.
set -euo pipefail
cd "$(dirname "$0")/../.."

version=4.32.5
examples=${SCHEMATHESIS_EXAMPLES:-25}
negative_examples=${SCHEMATHESIS_NEGATIVE_EXAMPLES:-10}
goal=30
out=$PWD/target/schemathesis
venv=$out/venv
bin=${SCHEMATHESIS_BINARY:-target/release/gripmap}
mkdir -p "$out"

if [[ "$("$venv/bin/schemathesis" --version 2>/dev/null)" != *"version $version" ]]; then
  if ! python3 -c 'import ensurepip, venv' 2>/dev/null; then
    echo "installing Debian's python3-venv"
    if [[ $(id -u) -eq 0 ]]; then apt-get install -y -qq python3-venv; else sudo apt-get install -y -qq python3-venv; fi
  fi
  rm -rf "$venv"
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check "schemathesis==$version"
fi
if [[ -z "${SCHEMATHESIS_BINARY:-}" ]]; then cargo build --release --locked --quiet --bin gripmap; fi

port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
base="http://127.0.0.1:$port"
log=$out/server.log
# The set-up library in the reports folder, fresh each run (never the user's data
# directory).
rm -f "$out"/library.sqlite3*
"$bin" serve --addr "127.0.0.1:$port" --queue 4096 --max-streams 256 --log-format json \
  --db "$out/library.sqlite3" \
  >"$out/server.stdout" 2>"$log" &
pid=$!
trap 'kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true' EXIT
for _ in $(seq 100); do curl -sf "$base/healthz" >/dev/null && break; sleep 0.1; done
curl -sf "$base/healthz" >/dev/null || { echo "the server did not start"; cat "$log"; exit 1; }
# The saved set-up hooks.py points generated `saved` addresses at (issue 13).
curl -sf -X PUT "$base/v1/setups/schemathesis-seed" -H 'content-type: application/json' \
  --data '{"preset": "formula", "note": "seeded by run.sh"}' >/dev/null \
  || { echo "could not seed the library"; cat "$log"; exit 1; }

export PYTHONPATH="$PWD/tests/schemathesis" SCHEMATHESIS_HOOKS=hooks
common=(--no-color --seed 1 --workers 1 --continue-on-failure --request-timeout 60 --generation-database none
  --phases examples,coverage,fuzzing --suppress-health-check too_slow,filter_too_much)
status=0

echo "-- schema-valid requests: $examples examples per operation"
first=$(wc -l <"$log")
waived=$out/waived.ndjson
: >"$waived"
(cd "$out" && GRIPMAP_WAIVED=$waived timeout 900 "$venv/bin/schemathesis" run "$base/openapi.json" "${common[@]}" --mode positive \
  --max-examples "$examples" --checks all \
  --exclude-checks ignored_auth,use_after_free,ensure_resource_availability,positive_data_acceptance \
  --report junit --report-junit-path "$out/positive.xml") | tee "$out/positive.txt" || true
last=$(wc -l <"$log")
# Every failure fails the run, ST202 (a schema-valid request refused) included. The
# built-in ST202 check is replaced by hooks.py's, which accepts only the refusals the
# contract documents for rules no JSON Schema states (the solve budget, a target beyond
# the limit, telemetry columns of unequal length, a preset's patch); each accepted one
# is in $waived and counted here.
# The summary line is "No issues found in …" or, with warnings only, "1 warning in …".
if grep -q '^Failures:' "$out/positive.txt" || ! grep -Eq '^=+ (No issues found|[0-9]+ warnings?) in ' "$out/positive.txt"; then
  status=1
fi
echo "schema-valid requests refused as documented (accepted by hooks.py, in $waived):"
"$venv/bin/python" - "$waived" <<'PY'
import collections, json, sys
counts = collections.Counter()
for line in open(sys.argv[1]):
    w = json.loads(line)
    counts[(w["category"], w["operation"])] += 1
for (category, operation), n in sorted(counts.items()):
    print(f"  {n:5}  {category:38} {operation}")
print(f"  {sum(counts.values()):5}  in all")
PY

echo "-- schema-invalid requests: $negative_examples examples per operation"
(cd "$out" && timeout 600 "$venv/bin/schemathesis" run "$base/openapi.json" "${common[@]}" --mode negative \
  --max-examples "$negative_examples" \
  --checks not_a_server_error,status_code_conformance,content_type_conformance,response_headers_conformance,response_schema_conformance,negative_data_rejection_but_library_state \
  --report junit --report-junit-path "$out/negative.xml") | tee "$out/negative.txt" || status=1

echo "-- accepted schema-valid compute requests (server log, lines $first to $last)"
head -n "$last" "$log" >"$out/positive.log"
"$venv/bin/python" tests/schemathesis/summary.py "$out/positive.log" "$first" "$goal" || status=1
if [[ $status -ne 0 ]]; then
  echo "schemathesis: FAILED (reports in $out/)"
else
  echo "schemathesis: passed"
fi
exit "$status"
