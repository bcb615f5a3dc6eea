"""schemathesis hooks for gripmap (loaded by run.sh through SCHEMATHESIS_HOOKS).

The streamed endpoints answer NDJSON (`application/x-ndjson`): one JSON value per line,
progress lines first and one final `result` or `error` line. schemathesis has no
deserializer for it, so without this hook it skips validating those answers. This one
fails an answer whose lines are not each a JSON object with exactly one of the
members `progress`, `result` and `error`, with only progress lines before the last;
the last line is what the documented schema (`StreamLine`) is then checked against.
"""
import json

import schemathesis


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
