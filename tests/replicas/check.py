"""The checks of tests/replicas/run.sh: two gripmap replicas sharing one PostgreSQL,
directly and through nginx (issue 13 item 6). Standard library only.

    python3 check.py across | kill | restarted

Reads R1, R2 and NGINX (base URLs), WRITE_TOKEN, ADMIN_TOKEN, and for `kill` R1_PID
and ACCESS_LOG (nginx's access log: request id, method, URI, status, upstream).
Prints `PASS <check>` per check; raises (exit 1) on the first failure.
"""

import http.client
import json
import os
import random
import re
import signal
import sys
import threading
import time
import urllib.parse

R1, R2, NGINX = os.environ["R1"], os.environ["R2"], os.environ["NGINX"]
WRITE_TOKEN, ADMIN_TOKEN = os.environ["WRITE_TOKEN"], os.environ["ADMIN_TOKEN"]
WRITER = "replica-writer"  # the write token's name: every version's author


class Failed(Exception):
    pass


def check(condition, what, detail=""):
    if not condition:
        raise Failed(f"{what}: {detail}" if detail else what)
    print(f"PASS {what}", flush=True)


def request(base, method, path, token=WRITE_TOKEN, body=None, headers=None, timeout=15):
    """(status, headers with lower-case names, JSON body or None). A connection
    error raises OSError (http.client's errors are OSErrors or HTTPException)."""
    url = urllib.parse.urlsplit(base)
    conn = http.client.HTTPConnection(url.hostname, url.port, timeout=timeout)
    all_headers = dict(headers or {})
    if token:
        all_headers["Authorization"] = f"Bearer {token}"
    data = None
    if body is not None:
        data = json.dumps(body).encode()
        all_headers["Content-Type"] = "application/json"
    try:
        conn.request(method, path, body=data, headers=all_headers)
        response = conn.getresponse()
        raw = response.read()
        got = {k.lower(): v for k, v in response.getheaders()}
    finally:
        conn.close()
    parsed = None
    if raw and got.get("content-type", "").startswith("application/json"):
        parsed = json.loads(raw)
    return response.status, got, parsed


def put(base, name, note, etag=None, token=WRITE_TOKEN):
    headers = {"If-Match": etag} if etag else {}
    body = {"preset": "formula", "note": note, "tags": ["replicas"]}
    return request(base, "PUT", f"/v1/setups/{name}", token=token, body=body, headers=headers)


def versions(base, name):
    status, _, body = request(base, "GET", f"/v1/setups/{name}/versions")
    if status != 200:
        raise Failed(f"GET {base}/v1/setups/{name}/versions: {status} {body}")
    return body["versions"]


def across():
    """A version saved through one replica is read through the other and nginx; an
    If-Match race across replicas has one winner and one 412; so has a create race
    (one 201, one 428)."""
    name = "replicas-across"
    status, headers, saved = put(R1, name, "saved through replica 1")
    check(status == 201, "PUT through replica 1 creates version 1", f"{status} {saved}")
    check(saved["version"] == 1 and headers["etag"] == saved["etag"], "201 names version 1 and its ETag")
    check(saved["author"] == WRITER, "the author is the CLI-made token's name", saved["author"])

    reads = {}
    for label, base in (("replica 1", R1), ("replica 2", R2), ("nginx", NGINX)):
        status, headers, body = request(base, "GET", f"/v1/setups/{name}")
        check(status == 200, f"GET through {label}", f"{status} {body}")
        reads[label] = (headers["etag"], body["version"], json.dumps(body["setup"], sort_keys=True))
    check(len(set(reads.values())) == 1, "replica 2 and nginx read what replica 1 saved (ETag, version, set-up)")

    status, _, body = request(NGINX, "GET", f"/v1/setups/{name}", token=None)
    check(status == 401, "the library is locked without a token, through nginx", f"{status} {body}")
    status, _, body = request(R2, "GET", "/v1/setups", token=ADMIN_TOKEN)
    check(status == 200, "the bootstrap admin token works on the replica that did not insert it", f"{status}")

    # If-Match races: the same ETag to each replica at once, several rounds.
    etag = saved["etag"]
    rounds = 5
    for round_ in range(rounds):
        barrier = threading.Barrier(2)
        results = {}

        def write(label, base):
            barrier.wait()
            results[label] = put(base, name, f"round {round_} via {label}", etag=etag)

        threads = [threading.Thread(target=write, args=a) for a in (("r1", R1), ("r2", R2))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        statuses = sorted(r[0] for r in results.values())
        check(statuses == [201, 412], f"round {round_}: one 201 and one 412 across replicas", statuses)
        winner = next(r for r in results.values() if r[0] == 201)
        loser = next(r for r in results.values() if r[0] == 412)
        check(
            loser[1].get("etag") == winner[2]["etag"],
            f"round {round_}: the 412 names the winner's version",
            f"{loser[1].get('etag')} vs {winner[2]['etag']}",
        )
        etag = winner[2]["etag"]
    listed = [v["version"] for v in versions(R2, name)]
    check(listed == list(range(1, rounds + 2)), "versions are consecutive, one per race", listed)

    # Create races: no If-Match, a fresh name each round.
    for round_ in range(3):
        new = f"replicas-create-{round_}"
        barrier = threading.Barrier(2)
        results = {}

        def create(label, base):
            barrier.wait()
            results[label] = put(base, new, f"created via {label}")

        threads = [threading.Thread(target=create, args=a) for a in (("r1", R1), ("r2", R2))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        statuses = sorted(r[0] for r in results.values())
        check(statuses == [201, 428], f"create race {round_}: one 201 and one 428", statuses)


ACCESS_LINE = re.compile(r"method=(\S+) .* upstream_status=(.*) upstream=(.*)$")


def nginx_upstreams(access_log, method):
    """What nginx logged of the requests of `method`: each one's upstream statuses
    and addresses (`502, 201 | a:1, b:2` for one passed on to a second replica)."""
    found = []
    with open(access_log) as log:
        for line in log:
            match = ACCESS_LINE.search(line.rstrip("\n"))
            if not match:
                raise Failed(f"an access log line not in run.sh's format: {line!r}")
            if match[1] == method:
                found.append(f"{match[2]} | {match[3]}")
    return found


def kill():
    """A writer loop through nginx while replica 1 gets SIGKILL: every write
    acknowledged with 201 is there afterwards, with its note and ETag; versions are
    consecutive; at most one version lacks an acknowledgement (the one request in
    flight when the replica died: its outcome is unknown to the client, so it may
    or may not be there); no write is there twice (nginx may replay a PUT it sent to
    the dead replica, and the replay must get 412, not make a second version)."""
    pid = int(os.environ["R1_PID"])
    access_log = os.environ["ACCESS_LOG"]
    name = "replicas-kill"
    status, _, body = put(NGINX, name, "write 0")
    check(status == 201, "the writer's set-up is created through nginx", f"{status} {body}")
    acked = {1: (body["etag"], "write 0")}
    etag = body["etag"]
    before_kill, after_kill = 10, 15
    refusals = []  # (attempt, status) of every write not acknowledged
    killed_at = None
    deadline = time.monotonic() + 60
    attempt = 0
    acked_after_kill = 0
    r1_port = urllib.parse.urlsplit(R1).port
    while True:
        if time.monotonic() > deadline:
            raise Failed(f"the writer loop ran out of time: {len(acked)} acknowledged")
        attempt += 1
        note = f"write {attempt}"
        if killed_at is None and len(acked) >= before_kill:
            # Both replicas took writes before the kill (round robin).
            ups = nginx_upstreams(access_log, "PUT")
            by_r1 = sum(u.endswith(f":{r1_port}") for u in ups)
            check(0 < by_r1 < len(ups), "nginx sent writes to both replicas before the kill", ups)
            # Kill while the next write is on its way (a few ms into it, at random),
            # so it may be in flight on replica 1.
            delay = random.uniform(0, 0.01)
            killer = threading.Timer(delay, os.kill, args=(pid, signal.SIGKILL))
            killer.start()
            killed_at = attempt
        try:
            status, headers, body = put(NGINX, name, note, etag=etag)
        except OSError as e:
            status, headers, body = f"connection: {e}", {}, None
        if killed_at is not None and killer.is_alive():
            killer.join()
        if status == 201:
            if body["version"] in acked:
                raise Failed(f"version {body['version']} acknowledged twice")
            acked[body["version"]] = (body["etag"], note)
            etag = body["etag"]
            if killed_at is not None:
                acked_after_kill += 1
                if acked_after_kill >= after_kill:
                    break
            continue
        refusals.append((attempt, status))
        # After the kill, 502/504: nginx found no replica for it; 412 only for the
        # write in flight at the kill: nginx replayed on replica 2 a PUT replica 1
        # had committed before dying. Anything else is a failure.
        allowed = (502, 504, 412) if attempt == killed_at else (502, 504)
        if killed_at is None or status not in allowed:
            raise Failed(f"write {attempt}: {status} {body}")
        # Learn the latest version again, as a client would.
        for _ in range(50):
            got, headers, latest = request(NGINX, "GET", f"/v1/setups/{name}")
            if got == 200:
                etag = headers["etag"]
                break
            time.sleep(0.1)
        else:
            raise Failed(f"no GET of {name} through nginx after the kill")

    # Dead, not merely slow: its port refuses connections (the process itself is a
    # zombie until run.sh reaps it).
    try:
        request(R1, "GET", "/healthz", token=None, timeout=2)
        raise Failed("replica 1 still answers after SIGKILL")
    except ConnectionRefusedError:
        print(f"PASS replica 1 (pid {pid}) is gone: its port refuses connections", flush=True)

    stored = versions(R2, name)
    check(stored == versions(NGINX, name), "nginx and replica 2 list the same versions")
    numbers = [v["version"] for v in stored]
    check(numbers == list(range(1, len(stored) + 1)), "versions are consecutive", numbers)
    by_version = {v["version"]: (v["etag"], v.get("note")) for v in stored}
    missing = {n: a for n, a in acked.items() if by_version.get(n) != a}
    check(not missing, f"all {len(acked)} acknowledged writes are there with their note and ETag", missing)
    notes = [v.get("note") for v in stored]
    check(len(set(notes)) == len(notes), "no write is there twice", notes)
    in_doubt = sorted(set(by_version) - set(acked))
    in_flight = f"write {killed_at}"
    check(
        all(by_version[n][1] == in_flight for n in in_doubt),
        "only the write in flight at the kill may be there unacknowledged",
        [(n, by_version[n][1]) for n in in_doubt],
    )
    if (killed_at, 412) in refusals:
        check(in_doubt != [], "the write answered 412 after a replay is there", refusals)
    check(acked_after_kill >= after_kill, f"{acked_after_kill} writes acknowledged through nginx after the kill")
    print(
        f"INFO {len(acked)} writes acknowledged ({len(acked) - acked_after_kill} before the kill), "
        f"not acknowledged: {refusals or 'none'}, versions without acknowledgement: {in_doubt or 'none'}",
        flush=True,
    )
    replayed = [u for u in nginx_upstreams(access_log, "PUT") if "," in u.split(" | ")[1]]
    print(f"INFO PUTs nginx passed to a second replica: {replayed or 'none'}", flush=True)
    with open(os.environ["STATE"], "w") as state:
        json.dump({"name": name, "versions": stored}, state)


def restarted():
    """Replica 1, restarted on the same database, reads every version replica 2 has
    and writes on top of them; then the failed-authentication limit through nginx."""
    with open(os.environ["STATE"]) as state:
        saved = json.load(state)
    name = saved["name"]
    check(versions(R1, name) == saved["versions"], "the restarted replica 1 lists the same versions")
    latest = saved["versions"][-1]
    status, _, body = put(R1, name, "after the restart", etag=latest["etag"])
    check(status == 201 and body["version"] == latest["version"] + 1, "replica 1 writes the next version", status)
    status, headers, body = request(R2, "GET", f"/v1/setups/{name}")
    check(status == 200 and body["version"] == latest["version"] + 1, "replica 2 reads it", status)
    check(request(NGINX, "GET", "/healthz", token=None)[0] == 200, "nginx answers /healthz")
    forged_forwarded_for_is_not_believed()


def forged_forwarded_for_is_not_believed():
    """The replicas run with --trust-proxy and count failed authentications against
    X-Forwarded-For's last address: through nginx (which sets the header) a client
    that forges a new one each time is still one client, and gets 429 once both
    replicas have counted their 10. Last, since it throttles this client for a
    minute."""
    statuses = []
    for i in range(24):
        forged = f"198.51.100.{i + 1}"
        status, _, _ = request(
            NGINX, "GET", "/v1/setups", token="gm_not-a-token", headers={"X-Forwarded-For": forged}
        )
        statuses.append(status)
        if status == 429:
            break
    check(set(statuses) <= {401, 429}, "bad tokens through nginx get 401 or 429", statuses)
    check(statuses[-1] == 429 and len(statuses) <= 22, "a forged X-Forwarded-For does not escape the limit", statuses)


if __name__ == "__main__":
    phases = {"across": across, "kill": kill, "restarted": restarted}
    if len(sys.argv) != 2 or sys.argv[1] not in phases:
        sys.exit(f"usage: {sys.argv[0]} {'|'.join(phases)}")
    try:
        phases[sys.argv[1]]()
    except Failed as e:
        print(f"FAIL {e}", flush=True)
        sys.exit(1)
