"""schemathesis hooks for gripmap (loaded by run.sh through SCHEMATHESIS_HOOKS): a
deserializer for the NDJSON streams, and the check of schema-valid requests refused
with the refusals the contract documents accepted (below).

The streamed endpoints answer NDJSON (`application/x-ndjson`): one JSON value per line,
progress lines first and one final `result` or `error` line. schemathesis has no
deserializer for it, so without this hook it skips validating those answers. This one
fails an answer whose lines are not each a JSON object with exactly one of the
members `progress`, `result` and `error`, with only progress lines before the last;
the last line is what the documented schema (`StreamLine`) is then checked against.
"""
import json
import os
import re

import schemathesis
from schemathesis.specs.openapi.checks import negative_data_rejection, positive_data_acceptance


@schemathesis.deserializer("application/x-ndjson")
def ndjson(ctx, response):
    text = response.content.decode("utf-8")
    if not text.endswith("\n"):
        raise ValueError("an NDJSON answer ends with a newline")
    lines = [json.loads(line) for line in text.splitlines()]
    if not lines:
        raise ValueError("an empty NDJSON answer")
    for k, line in enumerate(lines):
        members = set(line) if isinstance(line, dict) else None
        last = k == len(lines) - 1
        allowed = [{"result"}, {"error"}] if last else [{"progress"}]
        if members not in allowed:
            raise ValueError(f"line {k + 1} of {len(lines)} has members {members}, expected one of {allowed}")
    return lines[-1]


# -- Schema-valid requests the API refuses, by a rule the contract documents -----------
#
# `positive_data_acceptance` (ST202) fails any refusal of a request that fits the
# schema. A few refusals are documented answers to such requests whose rule no JSON
# Schema keyword can state, so the schema cannot exclude those requests. run.sh
# replaces the built-in check with the one below, which accepts exactly these
# refusals, recognised by their error code (and, for `invalid_input`, by what every
# field error says), and hands every other answer to the built-in check unchanged.
# Each one accepted is appended to $GRIPMAP_WAIVED (one JSON object a line), which
# run.sh counts by category, so what is let through is always printed.

# (category, operations, error code): a whole answer of that code is documented.
# - `too_many_solves`: the solve budget is a server option (`--max-solves`), not a
#   property of the request;
# - `beyond_limit`: whether the primary branch reaches a target at a speed (say
#   u = 5e-324 m/s) is what `/v1/solve` computes; no schema can know it.
DOCUMENTED_CODES = [
    ("solve budget", {"POST /v1/map", "POST /v1/map/stream", "POST /v1/compare",
                      "POST /v1/compare/stream", "POST /v1/ymd", "POST /v1/ymd/stream"},
     "too_many_solves"),
    ("beyond the limit", {"POST /v1/solve"}, "beyond_limit"),
    # issue 12: the starting steady state of a simulation or frequency response is
    # computed as `/v1/solve`'s, and whether the car can follow a manoeuvre (or the
    # linearisation is defined there) is what the endpoint computes
    ("beyond the limit", {"POST /v1/simulate", "POST /v1/frequency-response"}, "beyond_limit"),
    ("no steady state or the simulation stopped", {"POST /v1/simulate", "POST /v1/frequency-response"},
     "no_solution"),
]
# issue 13: what the library holds is state, not part of a request: a name may be
# taken (428 without If-Match), deleted (410, 409), not deleted (409 on restore), or at
# another version than If-Match names (412)
DOCUMENTED_CODES += [
    ("the library's state", {"GET /v1/setups/{name}", "GET /v1/setups/{name}/versions",
                             "GET /v1/setups/{name}/versions/{version}", "PUT /v1/setups/{name}",
                             "DELETE /v1/setups/{name}", "POST /v1/setups/{name}/restore",
                             "POST /v1/setups/{name}/tags", "POST /v1/setups/diff"}, code)
    for code in ["setup_gone", "setup_deleted", "setup_not_deleted", "precondition_failed",
                 "precondition_required"]
]
# issue 13: a compute body's `saved` set-up is library state as well: it may have been
# deleted by an earlier request of the run (410); a name that is not there is a 404,
# which schemathesis accepts (before_call below points them at the seeded one)
COMPUTE_WITH_CAR = {"POST /v1/map", "POST /v1/map/stream", "POST /v1/compare", "POST /v1/compare/stream",
                    "POST /v1/solve", "POST /v1/setup/analyze", "POST /v1/sweep", "POST /v1/sweep/stream",
                    "POST /v1/ymd", "POST /v1/ymd/stream", "POST /v1/sensitivity", "POST /v1/simulate",
                    "POST /v1/frequency-response"}
DOCUMENTED_CODES += [("the library's state", COMPUTE_WITH_CAR, "setup_gone")]

# `invalid_input` answers are documented when every field error is one of these,
# each a rule that relates a value to another value or to a text, which JSON Schema
# cannot do (it compares a value with constants only). The category of each field
# error is recorded. `PATCH` is matched first: a merged set-up's error may be of any
# rule, and the patch is `type: object` in the schema (what the merged set-up must be
# depends on the preset it patches).
PATCH = ("a preset's patch (the merged set-up's rules)",
         re.compile(r" \(in (preset `[\w-]+`|saved set-up `[A-Za-z0-9._ -]+@\d+`) with the patch applied\)$"))
# (category, operations or None for any, path, message)
FIELD_RULES = [
    # model.md section 2 and the grid: one member bounded by another
    ("a member bounded by another", None, r"(^|\.)steer_deg\.to$", r"^must be greater than steer_deg\.from \("),
    ("a member bounded by another", {"POST /v1/ymd", "POST /v1/ymd/stream"}, r"^beta_deg\.to$",
     r"^must be greater than beta_deg\.from \("),
    ("a member bounded by another", None, r"(^|\.)speeds\.to$", r"^must be ≥ from = .*: a range is from:to:step$"),
    ("a member bounded by another", None, r"(^|\.)speeds\[\d+\]$", r"^must be greater than the previous speed .*: speeds must increase"),
    ("a member bounded by another", None, r"(^|\.)roll_center_height$", r"^must not exceed cg_height \("),
    # a λ override named twice in two cases (names are case-insensitive)
    ("a member bounded by another", None, r"(^|\.)tire\.scaling\.\w+$", r"^\w+ is given twice \(names are case-insensitive\)$"),
    # model.md section 10: one value per sample in every column, time increasing
    ("telemetry columns of unequal length or time not increasing", {"POST /v1/kinematics"},
     r"^(t|u|beta_hat_deg|r|ax|ay|delta_deg|r_dot|t\[\d+\])$",
     r"^column `\w+` has \d+ values but `t` has \d+: sample index \d+ is missing from one of them$"
     r"|^column `t` at sample index \d+ \(CSV data row \d+\)(: .* comes before .*| repeats the time .*)"
     r": times must be strictly increasing$"),
    # model.md section 12: the force points' columns as long as `fz`
    ("tyre force points of unequal length", {"POST /v1/tires/forces"},
     r"^points\.(kappa|alpha_deg|gamma_deg|pressure)$", r"^must have as many values as points\.fz \(\d+\), got \d+$"),
    # model.md section 12: a tyre body's pressures within the range of the file it
    # names (the document states a built-in's range on the tyre object only)
    ("a pressure outside its tyre file's range", {"POST /v1/tires/forces", "POST /v1/tires/curves"},
     r"^(pressure|points\.pressure\[\d+\])$", r"\(got .*\)$"),
    # issue 11: a swept path must name a number of the set-up given with it (which
    # members a set-up has depends on its tyre model and differential), the two paths
    # must differ, and the count of combinations × speeds is a product of two lists'
    # lengths
    ("a sweep's paths and counts", {"POST /v1/sweep", "POST /v1/sweep/stream"},
     r"^fields\[\d+\]\.path$",
     r"^(the set-up has no field `|`.*` is not a number of the set-up$|sweep two different fields$)"),
    ("a sweep's paths and counts", {"POST /v1/sweep", "POST /v1/sweep/stream"},
     r"^(fields|speeds)$", r"^at most \d+ (combinations of values|lines of combinations × speeds) \(got "),
    # issue 11 item 3: a sensitivity's field must be a numeric field of the set-up
    # given with it (which depends on its tyre model and differential), named once
    ("a sensitivity's field paths", {"POST /v1/sensitivity"},
     r"^fields\[\d+\]$", r"^`.*` is (not a numeric field of this set-up with a derivative|named twice)"),
    # issue 12 (model.md section 17): a manoeuvre table's times increase from 0, its
    # columns are as long as `t`, it starts at the initial steer; a step or sine keeps
    # δ_0 + its angle within the steer range; the output samples are duration/step;
    # a frequency range's `to` is at least its `from`
    ("a manoeuvre relating its members or the initial steer", {"POST /v1/simulate"},
     r"^manoeuvre\.(t\[\d+\]|delta_deg(\[0\])?|omega_h|amplitude_deg)$",
     r"^(must be 0 \(got |times must increase: |must have as many items as t |"
     r"a table starts at the initial steer |takes the steer to )"),
    ("too many output samples for the duration", {"POST /v1/simulate"},
     r"^output_step_s$", r"^gives \d+ output samples \(duration_s/output_step_s \+ 1\), more than "),
    ("a member bounded by another", {"POST /v1/frequency-response"},
     r"^frequencies_hz\.to$", r"^must be at least from = "),
]
# issue 13: `diff` fits the address pattern but is the route /v1/setups/diff, never a
# set-up's name (JSON Schema's pattern has no portable "but not")
FIELD_RULES += [
    ("the name `diff` (a route)", None, r"(^|\.)saved$", r"^`diff` is not a set-up name"),
]
FIELD_RULES = [(c, ops, re.compile(p), re.compile(m)) for c, ops, p, m in FIELD_RULES]
NAME_PATTERN = r"[A-Za-z0-9._ -]{1,100}"
GENERATED_NAME = "a set-up name outside the documented pattern (not schema-valid)"
POSTED_FILE = "a posted .tir file's own rules (its text, hash, pressure range)"
# A CSV telemetry upload is a string to the schema: every rule of its text (the header
# names the columns, each cell a number, the section 10 rules on the samples) is one
# the schema cannot state. Its query parameters are in the schema and stay checked.
CSV = "a CSV upload's text"
CSV_QUERY = {"mass", "yaw_inertia", "r_dot_window_s"}


def _posted_tyre_object(body, path):
    """The tyre object holding the member at `path` (`setup.front.tire.tir`,
    `entries[1].setup.rear.tire.pressure`, `tire.tir`) when it is a posted file's
    (has a `tir` text), else None."""
    parts = [p for p in re.split(r"\.|\[(\d+)\]", path) if p]
    if len(parts) < 2 or parts[-2] != "tire":
        return None
    node = body
    for part in parts[:-1]:
        if isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        elif isinstance(node, dict) and part in node:
            node = node[part]
        else:
            return None
    return node if isinstance(node, dict) and isinstance(node.get("tir"), str) else None


def _field_category(label, body, error, csv):
    path, message = error.get("path", ""), error.get("message", "")
    if PATCH[1].search(message):
        return PATCH[0]
    if csv:
        return CSV if path not in CSV_QUERY else None
    for category, operations, p, m in FIELD_RULES:
        if (operations is None or label in operations) and p.search(path) and m.search(message):
            return category
    member = path.rsplit(".", 1)[-1]
    if member in {"tir", "tir_sha256", "pressure"} and _posted_tyre_object(body, path) is not None:
        return POSTED_FILE
    return None


def documented_refusal(case, response):
    """The categories of the documented refusal `response` is (a non-empty set), or
    None."""
    if response.status_code not in (400, 409, 410, 412, 422, 428):
        return None
    try:
        error = response.json()["error"]
    except (ValueError, KeyError, TypeError):
        return None
    label = f"{case.method.upper()} {case.path}"
    code = error.get("code")
    csv = label == "POST /v1/kinematics" and (case.media_type or "").startswith("text/csv")
    if csv and code == "malformed_csv":
        return {CSV}
    for category, operations, documented in DOCUMENTED_CODES:
        if label in operations and code == documented:
            return {category}
    if response.status_code != 422:
        return None
    # With `more_fields`, the 20 listed errors stand for the rest (a 10 000-speed list
    # of equal values lists 20 of its 9 999 "must increase" errors).
    fields = error.get("fields") or []
    if code != "invalid_input" or not fields:
        return None
    # A set-up name the server refuses for a character outside the documented pattern
    # (the coverage phase has produced C1 control characters such as U+0084 for it):
    # the request was not schema-valid after all.
    name = (case.path_parameters or {}).get("name")
    if (name is not None and not re.fullmatch(NAME_PATTERN, name)
            and all(e.get("path") == "name" for e in fields)):
        return {GENERATED_NAME}
    body = case.body if isinstance(case.body, (dict, list)) else {}
    categories = {_field_category(label, body, e, csv) for e in fields}
    return None if None in categories else categories


# -- A saved set-up that exists -------------------------------------------------------
#
# run.sh saves SEEDED (the formula preset) before the run. A generated `saved` address
# names a set-up that almost never exists (a 404, which is a documented answer but
# computes nothing) or one the run created and deleted (410), so every generated
# address is pointed at the seeded set-up, its latest or its version 1 as the address
# had a version or not: the compute paths with a saved set-up are then what the run
# exercises. `before_call` sees every case (the coverage phase's as well, which
# `map_body` does not); anything but a valid address string (a negative case's) is
# left as generated, so a negative case stays negative.
SEEDED = "schemathesis-seed"
ADDRESS = re.compile(r"^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$")


def _seeded(value):
    if isinstance(value, str) and ADDRESS.fullmatch(value):
        return SEEDED + ("@1" if "@" in value else "")
    return value


@schemathesis.hook
def before_call(ctx, case, kwargs):
    body = case.body
    if not isinstance(body, dict) or case.path.startswith("/v1/setups/diff"):
        return
    if "saved" in body:
        body["saved"] = _seeded(body["saved"])
    entries = body.get("entries")
    for entry in entries if isinstance(entries, list) else []:
        if isinstance(entry, dict) and "saved" in entry:
            entry["saved"] = _seeded(entry["saved"])


@schemathesis.check
def positive_data_acceptance_but_documented_refusals(ctx, response, case):
    """ST202 (schema-valid request refused), except the documented refusals above."""
    meta = case.meta
    if meta is not None and meta.generation.mode.is_positive:
        categories = documented_refusal(case, response)
        if categories is not None:
            waived = os.environ.get("GRIPMAP_WAIVED")
            if waived:
                with open(waived, "a") as f:
                    f.write(json.dumps({"category": " + ".join(sorted(categories)), "operation": f"{case.method.upper()} {case.path}",
                                        "error": response.json()["error"]}) + "\n")
            return True
    return positive_data_acceptance(ctx, response, case)


@schemathesis.check
def negative_data_rejection_but_library_state(ctx, response, case):
    """ST201 (schema-invalid request accepted), except that a 410 `setup_gone` is a
    refusal too: a `saved` set-up deleted earlier in the run is refused as such before
    the body's other errors are looked at (as an unknown preset is a 404 at once)."""
    if response.status_code == 410:
        try:
            if response.json()["error"]["code"] == "setup_gone":
                return True
        except (ValueError, KeyError, TypeError):
            pass
    return negative_data_rejection(ctx, response, case)
