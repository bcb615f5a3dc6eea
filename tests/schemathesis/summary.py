"""Acceptance share per operation from gripmap's JSON request log (one line per request).

Usage: summary.py LOG FIRST_LINE GOAL_PERCENT
Counts the log lines from FIRST_LINE (0-based) on, that is the positive-data run; a
compute operation whose share of 2xx answers is below GOAL_PERCENT fails (exit 1).
"""
import collections
import json
import sys

COMPUTE = ["/v1/map", "/v1/map/stream", "/v1/compare", "/v1/solve", "/v1/setup/analyze", "/v1/kinematics",
           "/v1/sweep", "/v1/sweep/stream"]

log, first, goal = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
counts = collections.defaultdict(collections.Counter)
with open(log) as f:
    for k, raw in enumerate(f):
        if k < first:
            continue
        try:
            line = json.loads(raw)
        except ValueError:
            continue
        if line.get("message") == "request" and line.get("method") == "POST":
            counts[line["path"]][line["status"]] += 1

failed = False
print(f"{'operation':22} {'requests':>8} {'2xx':>7}  answers by status")
for path in COMPUTE:
    by_status = counts.get(path, collections.Counter())
    total = sum(by_status.values())
    accepted = sum(n for status, n in by_status.items() if 200 <= status < 300)
    share = 100.0 * accepted / total if total else 0.0
    low = share < goal
    failed |= low
    print(f"POST {path:17} {total:8} {share:6.1f}%  {dict(sorted(by_status.items()))}{'  below ' + str(goal) + ' %' if low else ''}")
all_total = sum(sum(counts[p].values()) for p in COMPUTE)
all_accepted = sum(n for p in COMPUTE for s, n in counts[p].items() if 200 <= s < 300)
print(f"all compute requests: {all_accepted} of {all_total} accepted"
      f" ({100.0 * all_accepted / all_total if all_total else 0:.1f} %; goal {goal:.0f} % per operation)")
sys.exit(1 if failed else 0)
