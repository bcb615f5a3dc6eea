//! The service against hostile or careless clients and operators: timeouts
//! (slowloris, idle, stalled readers, shutdown), bounded streams, load shedding before
//! the body, request ids and logs, cross-site and host guards, security headers,
//! option checks, and the bounded kinematics answer. Loopback only; bounded counts and
//! times; short configured timeouts instead of the defaults.

use std::io::{BufRead, BufReader};
use std::process::{Child, ChildStderr, Command, Stdio};
use std::time::{Duration, Instant};

use gripmap::api::server::{ServerConfig, serve};
use gripmap::api::{Config, PoolConfig, app, default_allowed_hosts};
use serde_json::{Value, json};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;

// ---------------------------------------------------------------------------------
// Helpers

/// Starts the service in-process with `server` timeouts; returns its address.
async fn start_with(
    config: impl FnOnce(std::net::SocketAddr) -> Config,
    server: ServerConfig,
) -> std::net::SocketAddr {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind");
    let addr = listener.local_addr().expect("address");
    let router = app(config(addr)).expect("compute pool starts");
    tokio::spawn(serve(listener, router, server, std::future::pending()));
    addr
}

/// Starts the service with `config` and the default timeouts.
async fn start(config: Config) -> std::net::SocketAddr {
    start_with(|_| config, ServerConfig::default()).await
}

fn timeouts(header_ms: u64, idle_ms: u64, write_ms: u64) -> ServerConfig {
    ServerConfig {
        header_timeout: Duration::from_millis(header_ms),
        idle_timeout: Duration::from_millis(idle_ms),
        write_timeout: Duration::from_millis(write_ms),
        shutdown_grace: Duration::from_millis(300),
    }
}

fn pool(threads: usize, queue: usize) -> Config {
    Config {
        pool: PoolConfig {
            threads,
            queue,
            deadline: Duration::from_secs(30),
        },
        max_solves: u64::MAX,
        ..Config::default()
    }
}

/// A MAP request that takes seconds on one thread.
fn heavy() -> Value {
    json!({"preset": "formula", "speeds": {"from": 20, "to": 80, "step": 0.1},
           "steer_deg": {"from": 0, "to": 15, "step": 0.005}, "steer_lines_deg": [], "ay_levels": []})
}

/// A stream whose answer is tens of MB and takes a second or two.
fn big_stream() -> Value {
    json!({"preset": "formula", "speeds": {"from": 20, "to": 80, "step": 1.5},
           "steer_deg": {"from": 0, "to": 12, "step": 0.005}, "steer_lines_deg": [], "ay_levels": []})
}

fn solve_body() -> Value {
    json!({"preset": "formula", "u": 40, "delta_deg": 1})
}

fn url(addr: std::net::SocketAddr, path: &str) -> String {
    format!("http://{addr}{path}")
}

async fn health(addr: std::net::SocketAddr) -> Value {
    reqwest::get(url(addr, "/healthz"))
        .await
        .expect("healthz")
        .json()
        .await
        .expect("json")
}

/// Polls `/healthz` until `check` holds (at most 10 s).
async fn until(addr: std::net::SocketAddr, check: impl Fn(&Value) -> bool) -> Value {
    for _ in 0..200 {
        let h = health(addr).await;
        if check(&h) {
            return h;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    panic!(
        "healthz never satisfied the condition: {}",
        health(addr).await
    );
}

/// A raw HTTP/1.1 POST head (and body) for `body`, as a client that may never read
/// the answer writes it.
fn raw_post(addr: std::net::SocketAddr, path: &str, body: &Value) -> Vec<u8> {
    let body = body.to_string();
    format!(
        "POST {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\n\
         Content-Length: {}\r\n\r\n{body}",
        body.len()
    )
    .into_bytes()
}

/// Whether the server closed `stream` within `within` (EOF or a reset).
async fn closed_within(stream: &mut TcpStream, within: Duration) -> bool {
    let mut buf = [0u8; 4096];
    let deadline = tokio::time::Instant::now() + within;
    loop {
        match tokio::time::timeout_at(deadline, stream.read(&mut buf)).await {
            Err(_) => return false,
            Ok(Ok(0) | Err(_)) => return true,
            // A 408 or similar answer before the close is fine; keep reading.
            Ok(Ok(_)) => {}
        }
    }
}

/// The release or debug binary under test, killed when dropped.
struct Binary {
    child: Child,
    addr: std::net::SocketAddr,
    stderr: Option<ChildStderr>,
    /// The library's directory: never the user's data directory.
    _library: tempfile::TempDir,
}

impl Binary {
    /// Starts `gripmap` on an ephemeral loopback port with `args`; waits for its
    /// "listening" line.
    fn start(args: &[&str]) -> Self {
        let library = tempfile::tempdir().expect("temp dir");
        let mut child = Command::new(env!("CARGO_BIN_EXE_gripmap"))
            .args(["--addr", "127.0.0.1:0"])
            .args(args)
            .env_remove("RUST_LOG")
            .env("GRIPMAP_DB", library.path().join("library.sqlite3"))
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("the binary starts");
        let stdout = child.stdout.take().expect("stdout");
        let mut line = String::new();
        BufReader::new(stdout)
            .read_line(&mut line)
            .expect("reads stdout");
        let addr = line
            .trim()
            .strip_prefix("gripmap listening on http://")
            .unwrap_or_else(|| panic!("no listening line: {line:?}"))
            .parse()
            .expect("an address");
        let stderr = child.stderr.take();
        Self {
            child,
            addr,
            stderr,
            _library: library,
        }
    }

    fn pid(&self) -> u32 {
        self.child.id()
    }

    /// A `/proc/<pid>/status` figure, kB.
    fn status_kb(&self, key: &str) -> u64 {
        let status =
            std::fs::read_to_string(format!("/proc/{}/status", self.pid())).expect("status");
        status
            .lines()
            .find_map(|l| l.strip_prefix(key))
            .and_then(|rest| rest.trim().trim_end_matches("kB").trim().parse().ok())
            .unwrap_or_else(|| panic!("{key} in /proc status"))
    }

    fn terminate(&self) {
        let status = Command::new("kill")
            .args(["-TERM", &self.pid().to_string()])
            .status()
            .expect("kill runs");
        assert!(status.success());
    }

    /// Waits for the process to exit, at most `within`.
    fn wait_exit(&mut self, within: Duration) -> Option<std::process::ExitStatus> {
        let start = Instant::now();
        while start.elapsed() < within {
            if let Some(status) = self.child.try_wait().expect("try_wait") {
                return Some(status);
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        None
    }
}

impl Drop for Binary {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Runs the binary with `args` and expects it to refuse them: non-zero exit, a
/// message on stderr, never "listening".
fn refused(args: &[&str]) -> String {
    let library = tempfile::tempdir().expect("temp dir");
    let output = Command::new(env!("CARGO_BIN_EXE_gripmap"))
        .args(["--addr", "127.0.0.1:0"])
        .args(args)
        .env("GRIPMAP_DB", library.path().join("library.sqlite3"))
        .stdin(Stdio::null())
        .output()
        .expect("the binary runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(!output.status.success(), "{args:?} accepted");
    assert_ne!(
        output.status.code(),
        Some(101),
        "{args:?} panicked: {stderr}"
    );
    assert!(!stdout.contains("listening"), "{args:?}: {stdout}");
    assert!(!stderr.trim().is_empty(), "{args:?}: no message");
    stderr
}

// ---------------------------------------------------------------------------------
// B.3 timeouts

#[tokio::test]
async fn slowloris_connections_are_closed_after_the_header_timeout() {
    let addr = start_with(|_| Config::default(), timeouts(300, 30_000, 30_000)).await;
    let mut held = Vec::new();
    for _ in 0..300 {
        let mut s = TcpStream::connect(addr).await.expect("connect");
        s.write_all(b"POST /v1/map HTTP/1.1\r\nHost: x\r\nContent-Ty")
            .await
            .expect("half a head");
        held.push(s);
    }
    // The service answers meanwhile.
    let started = Instant::now();
    assert_eq!(health(addr).await["status"], "ok");
    assert!(started.elapsed() < Duration::from_secs(1));
    // Every half-sent head is cut off: 300 ms after its first byte, well before the
    // 30 s idle timeout.
    for s in &mut held {
        assert!(
            closed_within(s, Duration::from_secs(3)).await,
            "a slowloris connection outlived the header timeout"
        );
    }
    assert_eq!(health(addr).await["status"], "ok");
}

#[tokio::test]
async fn a_slowloris_sending_a_byte_at_a_time_is_still_cut_off() {
    let addr = start_with(|_| Config::default(), timeouts(300, 30_000, 30_000)).await;
    let mut s = TcpStream::connect(addr).await.expect("connect");
    let started = Instant::now();
    let head = b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";
    let mut closed = false;
    for byte in head {
        if s.write_all(&[*byte]).await.is_err() {
            closed = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    // 64 bytes at 50 ms each would take 3.2 s; the header timeout ends it first.
    closed = closed || closed_within(&mut s, Duration::from_secs(2)).await;
    assert!(closed);
    assert!(started.elapsed() < Duration::from_millis(2500));
}

#[tokio::test]
async fn idle_connections_get_the_idle_timeout_not_the_header_timeout() {
    let addr = start_with(|_| Config::default(), timeouts(200, 1500, 30_000)).await;
    // A connection that never sends a byte.
    let mut silent = TcpStream::connect(addr).await.expect("connect");
    // A keep-alive connection after one answered request.
    let mut kept = TcpStream::connect(addr).await.expect("connect");
    kept.write_all(format!("GET /healthz HTTP/1.1\r\nHost: {addr}\r\n\r\n").as_bytes())
        .await
        .expect("request");
    let mut buf = vec![0u8; 4096];
    let n = kept.read(&mut buf).await.expect("answer");
    assert!(String::from_utf8_lossy(&buf[..n]).starts_with("HTTP/1.1 200"));
    // Both outlive the 200 ms header timeout...
    assert!(!closed_within(&mut silent, Duration::from_millis(700)).await);
    assert!(!closed_within(&mut kept, Duration::from_millis(10)).await);
    // ...and the kept one still serves a request.
    kept.write_all(format!("GET /healthz HTTP/1.1\r\nHost: {addr}\r\n\r\n").as_bytes())
        .await
        .expect("second request");
    let n = kept.read(&mut buf).await.expect("answer");
    assert!(String::from_utf8_lossy(&buf[..n]).starts_with("HTTP/1.1 200"));
    // Then the idle timeout (1.5 s) closes both.
    assert!(closed_within(&mut silent, Duration::from_secs(3)).await);
    assert!(closed_within(&mut kept, Duration::from_secs(3)).await);
}

#[test]
fn sigterm_with_a_half_open_connection_exits_within_the_grace_period() {
    let mut server = Binary::start(&[
        "--shutdown-grace-ms",
        "300",
        "--header-timeout-ms",
        "60000",
        "--idle-timeout-ms",
        "60000",
    ]);
    let mut half = std::net::TcpStream::connect(server.addr).expect("connect");
    std::io::Write::write_all(&mut half, b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Half")
        .expect("half a head");
    // Let the server take the connection in.
    std::thread::sleep(Duration::from_millis(200));
    let sent = Instant::now();
    server.terminate();
    let status = server
        .wait_exit(Duration::from_secs(5))
        .expect("the process exits despite the half-open connection");
    assert!(status.success(), "{status:?}");
    assert!(
        sent.elapsed() < Duration::from_secs(3),
        "took {:?}",
        sent.elapsed()
    );
    drop(half);
}

// ---------------------------------------------------------------------------------
// B.4 streams

/// Reads a whole stream with a client that does read; its size, bytes.
async fn stream_size(addr: std::net::SocketAddr, body: &Value) -> usize {
    let response = reqwest::Client::new()
        .post(url(addr, "/v1/map/stream"))
        .json(body)
        .send()
        .await
        .expect("stream");
    assert_eq!(response.status().as_u16(), 200);
    let text = response.text().await.expect("body");
    assert!(
        text.lines()
            .last()
            .is_some_and(|l| l.starts_with("{\"result\":"))
    );
    text.len()
}

#[tokio::test]
async fn stalled_stream_readers_do_not_buffer_their_answers() {
    let server = Binary::start(&[
        "--threads",
        "3",
        "--write-timeout-ms",
        "60000",
        "--max-solves",
        "10000000",
    ]);
    let addr = server.addr;
    // One reading client first: the peak of one computed stream is the baseline.
    let size = stream_size(addr, &big_stream()).await;
    assert!(size > 20_000_000, "the test stream is only {size} bytes");
    let before = server.status_kb("VmHWM:") * 1024;
    let mut stalled = Vec::new();
    for _ in 0..3 {
        let mut s = TcpStream::connect(addr).await.expect("connect");
        s.write_all(&raw_post(addr, "/v1/map/stream", &big_stream()))
            .await
            .expect("request");
        stalled.push(s);
    }
    // Long enough for the three to compute (one took a second or two above) and to
    // write whatever they would buffer.
    until(addr, |h| h["in_flight"] == 3).await;
    tokio::time::sleep(Duration::from_secs(4)).await;
    let after = server.status_kb("VmHWM:") * 1024;
    let growth = after.saturating_sub(before) as usize;
    eprintln!("answer {size} bytes; VmHWM {before} -> {after} with three stalled readers");
    // Rendering each answer whole would add 3 × size on top of the three computed
    // MAPs; streamed in chunks, what a stalled stream holds is its computed MAP (until
    // the write timeout ends it) and a few 64 KiB chunks.
    assert!(
        growth < 3 * size,
        "three stalled readers grew the peak memory by {growth} bytes (answer {size} bytes each)"
    );
    drop(stalled);
    until(addr, |h| h["in_flight"] == 0).await;
}

#[tokio::test]
async fn a_stalled_stream_reader_is_cut_off_and_its_job_cancelled() {
    let server = Binary::start(&[
        "--threads",
        "2",
        "--write-timeout-ms",
        "300",
        "--max-solves",
        "10000000",
    ]);
    let addr = server.addr;
    let mut s = TcpStream::connect(addr).await.expect("connect");
    s.write_all(&raw_post(addr, "/v1/map/stream", &big_stream()))
        .await
        .expect("request");
    // Never read: the write timeout ends the connection, which cancels the job.
    let h = until(addr, |h| h["in_flight"] == 0 && h["cancelled_total"] == 1).await;
    assert_eq!(h["queued"], 0);
    assert!(closed_within(&mut s, Duration::from_secs(5)).await);
}

#[tokio::test]
async fn streams_beyond_max_streams_get_503() {
    let server = Binary::start(&[
        "--threads",
        "2",
        "--max-streams",
        "2",
        "--max-solves",
        "10000000",
    ]);
    let addr = server.addr;
    let mut open = Vec::new();
    for _ in 0..2 {
        let mut s = TcpStream::connect(addr).await.expect("connect");
        s.write_all(&raw_post(addr, "/v1/map/stream", &heavy()))
            .await
            .expect("request");
        open.push(s);
    }
    until(addr, |h| h["in_flight"] == 2).await;
    let third = reqwest::Client::new()
        .post(url(addr, "/v1/map/stream"))
        .json(&heavy())
        .send()
        .await
        .expect("third");
    assert_eq!(third.status().as_u16(), 503);
    assert_eq!(third.headers()["retry-after"], "1");
    let body: Value = third.json().await.expect("json");
    assert_eq!(body["error"]["code"], "queue_full");
    // Closing a stream frees its place.
    drop(open);
    until(addr, |h| h["in_flight"] == 0).await;
    let small =
        json!({"preset": "formula", "speeds": [30], "steer_deg": {"from": 0, "to": 2, "step": 1}});
    assert!(stream_size(addr, &small).await > 0);
}

// ---------------------------------------------------------------------------------
// B.9 load shedding before the body

#[tokio::test]
async fn a_full_pool_refuses_before_reading_the_body() {
    let addr = start(pool(1, 0)).await;
    let busy = tokio::spawn(async move {
        reqwest::Client::new()
            .post(url(addr, "/v1/map"))
            .json(&heavy())
            .send()
            .await
    });
    until(addr, |h| h["in_flight"] == 1).await;
    // The head promises a megabyte that never comes: only a server that does not
    // wait for the body can answer.
    let mut s = TcpStream::connect(addr).await.expect("connect");
    s.write_all(
        format!(
            "POST /v1/solve HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\n\
             Content-Length: 1000000\r\n\r\n{{\"preset\":"
        )
        .as_bytes(),
    )
    .await
    .expect("head");
    let mut buf = vec![0u8; 4096];
    let n = tokio::time::timeout(Duration::from_secs(2), s.read(&mut buf))
        .await
        .expect("answered without the body")
        .expect("read");
    let answer = String::from_utf8_lossy(&buf[..n]);
    assert!(answer.starts_with("HTTP/1.1 503"), "{answer}");
    assert!(answer.to_ascii_lowercase().contains("retry-after: 1"));
    assert!(answer.contains("queue_full"));
    busy.abort();
}

/// B.1: a body is parsed and validated in the pool, not on the async workers: with
/// the pool busy, even a body that will be refused waits in the queue for its turn.
#[tokio::test]
async fn bodies_are_read_and_validated_in_the_pool() {
    let addr = start(pool(1, 1)).await;
    let busy = tokio::spawn(async move {
        reqwest::Client::new()
            .post(url(addr, "/v1/map"))
            .json(&heavy())
            .send()
            .await
    });
    until(addr, |h| h["in_flight"] == 1).await;
    let refused = tokio::spawn(async move {
        reqwest::Client::new()
            .post(url(addr, "/v1/map"))
            .json(&json!({"preset": "formula", "speeds": [-1]}))
            .send()
            .await
    });
    until(addr, |h| h["queued"] == 1).await;
    assert!(!refused.is_finished(), "validated before the pool had room");
    busy.abort();
    let answer = refused.await.expect("joined").expect("answered");
    assert_eq!(answer.status(), 422);
}

// ---------------------------------------------------------------------------------
// B.2 kinematics: deadline and answer size

/// A CSV log of `rows` samples at 100 Hz.
fn csv_log(rows: usize) -> String {
    let mut text = String::from("t,u,beta_hat_deg,r,ax,ay\n");
    for k in 0..rows {
        let t = k as f64 * 0.01;
        text.push_str(&format!("{t:.2},30.5,1.25,0.35,0.5,10.25\n"));
    }
    text
}

async fn post_csv(addr: std::net::SocketAddr, csv: String) -> reqwest::Response {
    reqwest::Client::new()
        .post(url(addr, "/v1/kinematics"))
        .header("content-type", "text/csv")
        .body(csv)
        .send()
        .await
        .expect("kinematics")
}

#[tokio::test]
async fn kinematics_answers_beyond_the_output_limit_are_refused() {
    let addr = start(Config {
        max_output_values: 19 * 1000,
        ..Config::default()
    })
    .await;
    assert_eq!(post_csv(addr, csv_log(1000)).await.status().as_u16(), 200);
    let response = post_csv(addr, csv_log(1001)).await;
    assert_eq!(response.status().as_u16(), 422);
    let body: Value = response.json().await.expect("json");
    assert_eq!(body["error"]["code"], "output_too_large");
    assert!(
        body["error"]["message"]
            .as_str()
            .expect("message")
            .contains("19019")
    );
}

#[tokio::test]
async fn kinematics_honours_the_deadline() {
    let mut config = Config::default();
    config.pool.deadline = Duration::from_millis(30);
    let addr = start(config).await;
    // 300 000 rows (10 MB) take far longer than 30 ms to parse, compute and render.
    let response = post_csv(addr, csv_log(300_000)).await;
    assert_eq!(response.status().as_u16(), 503);
    let body: Value = response.json().await.expect("json");
    assert_eq!(body["error"]["code"], "deadline_exceeded");
    let h = until(addr, |h| h["in_flight"] == 0).await;
    assert_eq!(h["cancelled_total"], 1);
}

// ---------------------------------------------------------------------------------
// B.5 options

#[tokio::test]
async fn cors_origin_star_allows_any_origin_without_credentials() {
    let server = Binary::start(&["--cors-origin", "*"]);
    let response = reqwest::Client::new()
        .post(url(server.addr, "/v1/solve"))
        .header("origin", "https://pit.example")
        .json(&solve_body())
        .send()
        .await
        .expect("solve");
    assert_eq!(response.status().as_u16(), 200);
    assert_eq!(response.headers()["access-control-allow-origin"], "*");
    assert!(
        !response
            .headers()
            .contains_key("access-control-allow-credentials")
    );
}

#[test]
fn bad_options_are_refused_before_listening() {
    let message = refused(&["--cors-origin", "not an origin"]);
    assert!(message.contains("--cors-origin"), "{message}");
    refused(&["--cors-origin", "https://pit.example/path"]);
    for (flag, value) in [
        ("--threads", "0"),
        ("--deadline-ms", "0"),
        ("--max-streams", "0"),
        ("--header-timeout-ms", "0"),
        ("--idle-timeout-ms", "soon"),
        ("--log-format", "xml"),
        ("--allowed-host", "pit example"),
        ("--allowed-host", "http://pit.example/"),
    ] {
        let message = refused(&[flag, value]);
        assert!(message.contains(flag), "{flag}: {message}");
    }
}

// ---------------------------------------------------------------------------------
// B.6 request ids and logs

async fn request_id_echoed(addr: std::net::SocketAddr, sent: &str) -> String {
    let response = reqwest::Client::new()
        .get(url(addr, "/healthz"))
        .header("x-request-id", sent)
        .send()
        .await
        .expect("healthz");
    assert_eq!(response.status().as_u16(), 200);
    response.headers()["x-request-id"]
        .to_str()
        .expect("ascii")
        .to_owned()
}

#[tokio::test]
async fn only_well_formed_request_ids_are_kept() {
    let addr = start(Config::default()).await;
    assert_eq!(request_id_echoed(addr, "run-42.a_B").await, "run-42.a_B");
    let forged = "abc method=DELETE uri=/admin";
    let replaced = request_id_echoed(addr, forged).await;
    assert_ne!(replaced, forged);
    assert!(gripmap::api::layers::is_valid_request_id(
        replaced.as_bytes()
    ));
    let long = "a".repeat(20_000);
    let replaced = request_id_echoed(addr, &long).await;
    assert!(replaced.len() <= 64, "a {} byte id echoed", replaced.len());
}

/// Reads stderr lines until one satisfies `check` (at most 10 s).
fn log_line(stderr: ChildStderr, check: impl Fn(&str) -> bool) -> (String, Vec<String>) {
    let (sender, receiver) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            if sender.send(line).is_err() {
                break;
            }
        }
    });
    let deadline = Instant::now() + Duration::from_secs(10);
    let mut seen = Vec::new();
    while let Ok(line) = receiver.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
        if check(&line) {
            return (line, seen);
        }
        seen.push(line);
    }
    panic!("no such log line; saw {seen:#?}");
}

#[tokio::test]
async fn one_json_log_line_per_request_with_its_fields() {
    let mut server = Binary::start(&["--log-format", "json"]);
    let response = reqwest::Client::new()
        .post(url(server.addr, "/v1/solve"))
        .header("x-request-id", "lap-7")
        .json(&solve_body())
        .send()
        .await
        .expect("solve");
    assert_eq!(response.status().as_u16(), 200);
    let stderr = server.stderr.take().expect("stderr");
    let (line, before) = log_line(stderr, |l| l.contains("lap-7"));
    let entry: Value = serde_json::from_str(&line).expect("the log line is JSON");
    assert_eq!(entry["level"], "INFO");
    assert_eq!(entry["message"], "request");
    assert_eq!(entry["method"], "POST");
    assert_eq!(entry["path"], "/v1/solve");
    assert_eq!(entry["status"], 200);
    assert_eq!(entry["request_id"], "lap-7");
    assert_eq!(entry["solves"], 1);
    assert!(entry["duration_ms"].as_f64().is_some_and(|d| d > 0.0));
    // stderr is a pipe: no colours anywhere.
    assert!(!line.contains('\u{1b}') && before.iter().all(|l| !l.contains('\u{1b}')));
}

#[tokio::test]
async fn text_logs_keep_client_text_out_of_the_message() {
    let mut server = Binary::start(&[]);
    let response = reqwest::Client::new()
        .get(url(server.addr, "/healthz"))
        .header("x-request-id", "abc method=DELETE uri=/admin")
        .send()
        .await
        .expect("healthz");
    assert_eq!(response.status().as_u16(), 200);
    let stderr = server.stderr.take().expect("stderr");
    let (line, _) = log_line(stderr, |l| l.contains("path=/healthz"));
    assert!(
        !line.contains("DELETE") && !line.contains("/admin"),
        "{line}"
    );
    assert!(
        line.contains("status=200") && line.contains("method=GET"),
        "{line}"
    );
    assert!(!line.contains('\u{1b}'), "{line:?}");
}

// ---------------------------------------------------------------------------------
// B.7 cross-site requests

async fn post_with(
    addr: std::net::SocketAddr,
    path: &str,
    headers: &[(&str, &str)],
    body: String,
) -> (u16, Value) {
    let mut request = reqwest::Client::new().post(url(addr, path)).body(body);
    for (k, v) in headers {
        request = request.header(*k, *v);
    }
    let response = request.send().await.expect("request");
    let status = response.status().as_u16();
    let body = response.json().await.unwrap_or(Value::Null);
    (status, body)
}

#[tokio::test]
async fn bodies_must_be_declared_json_or_csv() {
    let addr = start(Config::default()).await;
    let body = solve_body().to_string();
    for content_type in [
        None,
        Some("text/plain"),
        Some("application/x-www-form-urlencoded"),
    ] {
        let headers: Vec<(&str, &str)> = content_type
            .map(|c| ("content-type", c))
            .into_iter()
            .collect();
        let (status, error) = post_with(addr, "/v1/solve", &headers, body.clone()).await;
        assert_eq!(status, 415, "{content_type:?}");
        assert_eq!(error["error"]["code"], "unsupported_media_type");
    }
    let json = [("content-type", "application/json; charset=utf-8")];
    assert_eq!(post_with(addr, "/v1/solve", &json, body).await.0, 200);
    let csv = [("content-type", "text/csv")];
    assert_eq!(
        post_with(addr, "/v1/kinematics", &csv, csv_log(3)).await.0,
        200
    );
    assert_eq!(post_with(addr, "/v1/map", &csv, csv_log(3)).await.0, 415);
}

#[tokio::test]
async fn cross_site_browser_posts_are_refused_unless_allowed() {
    let addr = start(Config {
        cors_origins: vec!["https://pit.example".into()],
        ..Config::default()
    })
    .await;
    let body = solve_body().to_string();
    let own = format!("http://{addr}");
    let cases: [(&[(&str, &str)], u16); 5] = [
        (&[("origin", "https://evil.example")], 403),
        (&[("sec-fetch-site", "cross-site")], 403),
        (&[("origin", "null")], 403),
        (
            &[
                ("origin", "https://pit.example"),
                ("sec-fetch-site", "cross-site"),
            ],
            200,
        ),
        (
            &[("origin", own.as_str()), ("sec-fetch-site", "same-origin")],
            200,
        ),
    ];
    for (headers, expected) in cases {
        let mut all = vec![("content-type", "application/json")];
        all.extend_from_slice(headers);
        let (status, error) = post_with(addr, "/v1/solve", &all, body.clone()).await;
        assert_eq!(status, expected, "{headers:?}");
        if expected == 403 {
            assert_eq!(error["error"]["code"], "cross_site_request");
        }
    }
    // A link from another site to the page is a GET: not refused.
    let page = reqwest::Client::new()
        .get(url(addr, "/"))
        .header("sec-fetch-site", "cross-site")
        .send()
        .await
        .expect("page");
    assert_eq!(page.status().as_u16(), 200);
}

#[tokio::test]
async fn hosts_outside_the_allowlist_are_refused() {
    let addr = start_with(
        |addr| Config {
            allowed_hosts: default_allowed_hosts(addr),
            ..Config::default()
        },
        ServerConfig::default(),
    )
    .await;
    let port = addr.port();
    for (host, expected) in [
        (format!("127.0.0.1:{port}"), 200),
        (format!("localhost:{port}"), 200),
        (format!("[::1]:{port}"), 200),
        (format!("rebound.example:{port}"), 403),
        (format!("localhost:{}", port.wrapping_add(1)), 403),
        ("localhost".to_owned(), 403),
    ] {
        let response = reqwest::Client::new()
            .get(url(addr, "/healthz"))
            .header("host", &host)
            .send()
            .await
            .expect("healthz");
        assert_eq!(response.status().as_u16(), expected, "{host}");
        if expected == 403 {
            let body: Value = response.json().await.expect("json");
            assert_eq!(body["error"]["code"], "host_not_allowed");
        }
    }
}

#[test]
fn every_host_is_allowed_off_loopback_unless_configured() {
    assert!(default_allowed_hosts("0.0.0.0:8080".parse().expect("addr")).is_empty());
    assert!(default_allowed_hosts("10.1.2.3:8080".parse().expect("addr")).is_empty());
    let loopback = default_allowed_hosts("127.0.0.1:8080".parse().expect("addr"));
    assert_eq!(loopback, ["localhost:8080", "127.0.0.1:8080", "[::1]:8080"]);
}

#[tokio::test]
async fn the_binary_refuses_a_rebound_host_by_default() {
    let server = Binary::start(&[]);
    let response = reqwest::Client::new()
        .get(url(server.addr, "/v1/presets"))
        .header("host", "attacker.example")
        .send()
        .await
        .expect("presets");
    assert_eq!(response.status().as_u16(), 403);
    let ok = reqwest::get(url(server.addr, "/v1/presets"))
        .await
        .expect("presets");
    assert_eq!(ok.status().as_u16(), 200);
}

// ---------------------------------------------------------------------------------
// B.8 security headers

#[tokio::test]
async fn every_response_has_the_security_headers() {
    let addr = start(Config::default()).await;
    for path in ["/", "/healthz", "/no-such-route", "/openapi.yaml"] {
        let response = reqwest::get(url(addr, path)).await.expect("get");
        let h = response.headers();
        assert_eq!(h["x-content-type-options"], "nosniff", "{path}");
        assert_eq!(h["referrer-policy"], "no-referrer", "{path}");
        let csp = h["content-security-policy"].to_str().expect("ascii");
        assert_eq!(csp, gripmap::api::layers::CONTENT_SECURITY_POLICY, "{path}");
    }
    let csp = gripmap::api::layers::CONTENT_SECURITY_POLICY;
    for part in [
        "script-src 'self'",
        "frame-ancestors 'none'",
        "img-src 'self' data: blob:",
        "object-src 'none'",
    ] {
        assert!(csp.contains(part), "{part}");
    }
    assert!(!csp.contains("unsafe-eval"));
}
