-- wrk script: POST one steady-state solve; at the end, one line of figures for run.sh.
wrk.method = "POST"
wrk.body = '{"preset":"formula","u":40,"delta_deg":1}'
wrk.headers["Content-Type"] = "application/json"

function done(summary, latency, requests)
  local seconds = summary.duration / 1e6
  local rejected = summary.errors.status
  io.write(string.format(
    "FIGURES requests=%d ok_per_s=%.1f rejected_share=%.4f p50_ms=%.3f p99_ms=%.3f socket_errors=%d\n",
    summary.requests,
    (summary.requests - rejected) / seconds,
    summary.requests > 0 and rejected / summary.requests or 0,
    latency:percentile(50) / 1000,
    latency:percentile(99) / 1000,
    summary.errors.connect + summary.errors.read + summary.errors.write + summary.errors.timeout))
end
