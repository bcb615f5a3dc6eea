//! The command line: `gripmap map` and `analyze` write what a real server answers to
//! the same request (not what the function the CLI calls returns); `presets` and
//! `openapi` print what the service serves.

use std::process::Command;

use serde_json::{Value, json};

fn gripmap(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_gripmap"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn without_time(mut v: Value) -> Value {
    v["stats"]["time_ms"] = json!(0);
    v
}

/// The answer of a real server (on an ephemeral port) to `body` at `path`.
async fn served(path: &str, body: &Value) -> Value {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind");
    let addr = listener.local_addr().expect("address");
    let router = gripmap::api::app(gripmap::api::Config::default()).expect("pool starts");
    tokio::spawn(async move { axum::serve(listener, router).await.expect("serves") });
    let response = reqwest::Client::new()
        .post(format!("http://{addr}{path}"))
        .json(body)
        .send()
        .await
        .expect("request");
    assert_eq!(response.status(), 200);
    response.json().await.expect("JSON")
}

#[tokio::test(flavor = "multi_thread")]
async fn map_writes_what_the_server_answers() {
    let out = std::env::temp_dir().join(format!("gripmap-cli-{}.json", std::process::id()));
    let run = gripmap(&[
        "map",
        "--preset",
        "gp2",
        "--speeds",
        "30,50",
        "--steer-deg",
        "0:8:0.5",
        "--ay-levels",
        "5,15",
        "--longitudinal-acceleration",
        "-0.5",
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let written: Value =
        serde_json::from_slice(&std::fs::read(&out).expect("written")).expect("JSON");
    std::fs::remove_file(&out).ok();
    let body = json!({"preset": "gp2", "speeds": [30, 50], "steer_deg": {"from": 0, "to": 8, "step": 0.5},
        "ay_levels": [5, 15], "longitudinal_acceleration": -0.5});
    let service = served("/v1/map", &body).await;
    assert!(
        without_time(written) == without_time(service),
        "the CLI's MAP differs from the server's"
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn ymd_writes_what_the_server_answers() {
    let run = gripmap(&[
        "ymd",
        "--preset",
        "formula",
        "--u",
        "40",
        "--beta-deg",
        "-4:4:1",
        "--steer-deg",
        "-3:6:1.5",
        "--longitudinal-acceleration",
        "0.5",
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let written: Value = serde_json::from_slice(&run.stdout).expect("JSON");
    let body = json!({"preset": "formula", "u": 40, "beta_deg": {"from": -4, "to": 4, "step": 1},
        "steer_deg": {"from": -3, "to": 6, "step": 1.5}, "longitudinal_acceleration": 0.5});
    let service = served("/v1/ymd", &body).await;
    assert_eq!(written["constant_beta"].as_array().map(Vec::len), Some(9));
    assert!(
        without_time(written) == without_time(service),
        "the CLI's diagram differs from the server's"
    );
    let refused = gripmap(&[
        "ymd",
        "--preset",
        "formula",
        "--u",
        "40",
        "--beta-deg",
        "2:1:1",
        "--steer-deg",
        "0:5:1",
    ]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("beta_deg.to"));
}

#[tokio::test(flavor = "multi_thread")]
async fn analyze_prints_what_the_server_answers() {
    let run = gripmap(&[
        "analyze",
        "--preset",
        "fsae",
        "--speeds",
        "10,20",
        "--speeds-kmh",
        "100",
        "--lateral-acceleration",
        "-12",
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let printed: Value = serde_json::from_slice(&run.stdout).expect("JSON");
    let body = json!({"preset": "fsae", "speeds": [10, 20], "speeds_kmh": [100], "lateral_acceleration": -12});
    assert_eq!(printed, served("/v1/setup/analyze", &body).await);
}

#[test]
fn map_reports_every_bad_option_and_exits_2() {
    let run = gripmap(&[
        "map",
        "--preset",
        "gp2",
        "--speeds",
        "30,-50",
        "--longitudinal-acceleration",
        "-9",
    ]);
    assert_eq!(run.status.code(), Some(2));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("speeds[1]") && err.contains("longitudinal_acceleration"),
        "{err}"
    );
    let unknown = gripmap(&["map", "--preset", "kart"]);
    assert_eq!(unknown.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&unknown.stderr).contains("kart"));
}

/// A set-up file is read as a typed set-up: its errors name the file and the field.
#[test]
fn a_bad_set_up_file_names_the_file_and_the_field() {
    let setup = gripmap::setup::preset("formula")
        .expect("formula")
        .setup
        .clone();
    let mut value = serde_json::to_value(&setup).expect("JSON");
    value["rear"]["roll_stiffness"] = json!(-1);
    let path = std::env::temp_dir().join(format!("gripmap-cli-setup-{}.json", std::process::id()));
    std::fs::write(&path, value.to_string()).expect("written");
    let run = gripmap(&[
        "map",
        "--setup",
        path.to_str().expect("utf-8"),
        "--speeds",
        "30",
    ]);
    std::fs::remove_file(&path).ok();
    assert_eq!(run.status.code(), Some(2));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("rear.roll_stiffness") && err.contains(path.to_str().expect("utf-8")),
        "{err}"
    );
}

#[test]
fn presets_and_openapi_print_what_the_service_serves() {
    let presets = gripmap(&["presets"]);
    let text = String::from_utf8_lossy(&presets.stdout);
    for id in ["formula", "gp2", "fsae", "road"] {
        assert!(text.lines().any(|l| l.starts_with(id)), "{id} listed");
    }
    let openapi = gripmap(&["openapi"]);
    assert_eq!(
        String::from_utf8_lossy(&openapi.stdout),
        include_str!("../openapi.yaml")
    );
}

#[test]
fn kinematics_writes_the_channels_as_csv() {
    let dir = std::env::temp_dir();
    let log = dir.join(format!("gripmap-log-{}.csv", std::process::id()));
    let out = dir.join(format!("gripmap-channels-{}.csv", std::process::id()));
    std::fs::write(
        &log,
        "t,u,beta_hat_deg,r,ax,ay\n0,20,0,0.5,0,10\n0.01,20,0,0.5,0,10\n0.02,20,0,0.5,0,10\n",
    )
    .expect("log");
    let run = gripmap(&[
        "kinematics",
        log.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(&out).expect("written");
    std::fs::remove_file(&log).ok();
    std::fs::remove_file(&out).ok();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let first: Vec<&str> = lines.next().expect("a row").split(',').collect();
    let at = |name: &str| first[header.iter().position(|h| *h == name).expect("column")];
    assert_eq!(at("velocity_center_y"), "40");
    assert_eq!(at("velocity_center_x"), "0");
    assert_eq!(at("x_n"), "", "no mass given: x_N is empty");
    let bad = gripmap(&["kinematics", "/nonexistent/log.csv"]);
    assert_eq!(bad.status.code(), Some(2));
}

/// `gripmap tire curves FILE.tir` writes what the server answers to the curves body
/// with the file's text (loads and pressure as given), and the same points as CSV.
#[tokio::test(flavor = "multi_thread")]
async fn tire_curves_write_what_the_server_answers() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tyres/MagicFormula61_Parameters.tir"
    );
    let text = std::fs::read_to_string(file).expect("the sample file");
    let run = gripmap(&[
        "tire",
        "curves",
        file,
        "--fz",
        "3000,6000",
        "--pressure",
        "250000",
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let printed: Value = serde_json::from_slice(&run.stdout).expect("JSON");
    let body = json!({"tire": {"model": "magic_formula", "tir": text}, "fz": [3000, 6000],
                      "pressure": 250000});
    let answer = served("/v1/tires/curves", &body).await;
    assert_eq!(printed, answer);
    assert_eq!(printed["fy_alpha"].as_array().map(Vec::len), Some(2));

    // Without options: the defaults of the service.
    let run = gripmap(&["tire", "curves", file]);
    assert!(run.status.success());
    let printed: Value = serde_json::from_slice(&run.stdout).expect("JSON");
    let answer = served(
        "/v1/tires/curves",
        &json!({"tire": {"model": "magic_formula", "tir": text}}),
    )
    .await;
    assert_eq!(printed, answer);

    // CSV: the same points, row by row.
    let run = gripmap(&["tire", "curves", file, "--format", "csv"]);
    assert!(run.status.success());
    let csv = String::from_utf8(run.stdout).expect("UTF-8");
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("curve,fz,x,y"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let fy = &answer["fy_alpha"][1];
    let first: Vec<&Vec<&str>> = rows
        .iter()
        .filter(|r| r[0] == "fy_alpha" && r[1].parse::<f64>().ok() == fy["fz"].as_f64())
        .collect();
    let alphas = fy["alpha_deg"].as_array().expect("alpha");
    assert_eq!(first.len(), alphas.len());
    for (row, (alpha, force)) in first
        .iter()
        .zip(alphas.iter().zip(fy["fy"].as_array().expect("fy")))
    {
        assert_eq!(row[2].parse::<f64>().ok(), alpha.as_f64());
        assert_eq!(row[3].parse::<f64>().ok(), force.as_f64());
    }
    let mu = rows.iter().filter(|r| r[0] == "mu_y_load").count();
    assert_eq!(Some(mu), answer["mu_y_load"]["fz"].as_array().map(Vec::len));
}

/// A bad `.tir` file is reported with the file's name and the line, exit code 2.
#[test]
fn a_bad_tir_file_names_the_file_and_the_line() {
    let sample = include_str!("../tyres/MagicFormula61_Parameters.tir");
    let line = sample
        .lines()
        .position(|l| l.starts_with("PKY1"))
        .expect("PKY1")
        + 1;
    let text: Vec<&str> = sample
        .lines()
        .map(|l| {
            if l.starts_with("PKY1") {
                "PKY1 = fast"
            } else {
                l
            }
        })
        .collect();
    let path = std::env::temp_dir().join(format!("gripmap-bad-{}.tir", std::process::id()));
    std::fs::write(&path, text.join("\n")).expect("written");
    let name = path.to_str().expect("utf-8 path");
    let run = gripmap(&["tire", "curves", name]);
    std::fs::remove_file(&path).ok();
    assert_eq!(run.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.contains(&format!("{name}: line {line}: PKY1 is not a number")),
        "{stderr}"
    );
}

/// `gripmap map --tir FILE` puts the file's tyre on all four wheels at the file's
/// pressure: the same answer as the server's for the preset's set-up with that tyre
/// object on both axles, for a preset on the section 4 tyre and for one whose tyres are
/// a built-in Magic Formula file (gp2-mf: its `tir_id` must go, or the patched tyre
/// would name two files).
#[tokio::test(flavor = "multi_thread")]
async fn map_with_a_tir_file_writes_what_the_server_answers() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tyres/MagicFormula61_Parameters.tir"
    );
    let text = std::fs::read_to_string(file).expect("the sample file");
    for preset in ["gp2", "gp2-mf"] {
        let run = gripmap(&[
            "map",
            "--preset",
            preset,
            "--tir",
            file,
            "--speeds",
            "30,50",
            "--steer-deg",
            "0:6:0.5",
            "--steer-lines-deg",
            "2,4",
            "--ay-levels",
            "5,10",
        ]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let printed: Value = serde_json::from_slice(&run.stdout).expect("JSON");
        let mut setup =
            serde_json::to_value(&gripmap::setup::preset(preset).expect("a preset").setup)
                .expect("serialises");
        for axle in ["front", "rear"] {
            setup[axle]["tire"] = json!({"model": "magic_formula", "tir": text});
        }
        let body = json!({"setup": setup, "speeds": [30, 50],
                          "steer_deg": {"from": 0, "to": 6, "step": 0.5},
                          "steer_lines_deg": [2, 4], "ay_levels": [5, 10]});
        let answer = served("/v1/map", &body).await;
        assert_eq!(
            without_time(printed.clone()),
            without_time(answer),
            "{preset}"
        );
        let tyre = &printed["provenance"]["setup"]["rear"]["tire"];
        assert_eq!(tyre["model"], "magic_formula");
        assert!(
            tyre.get("pressure").is_none() && tyre.get("tir_id").is_none(),
            "{preset}: {tyre}"
        );
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn sensitivity_writes_what_the_server_answers_or_a_table() {
    let args = [
        "sensitivity",
        "--preset",
        "gp2",
        "--speeds",
        "30,50",
        "--steer-deg",
        "0:8:0.5",
        "--fields",
        "mass,rear.tire.friction,front.static_camber_deg",
        "--points",
        "50:1,50:5",
    ];
    let run = gripmap(&args);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let printed: Value = serde_json::from_slice(&run.stdout).expect("JSON");
    let body = json!({"preset": "gp2", "speeds": [30, 50], "steer_deg": {"from": 0, "to": 8, "step": 0.5},
        "fields": ["mass", "rear.tire.friction", "front.static_camber_deg"],
        "points": [{"u": 50, "delta_deg": 1}, {"u": 50, "delta_deg": 5}]});
    let answer = served("/v1/sensitivity", &body).await;
    assert_eq!(without_time(printed), without_time(answer));
    let mut table_args = args.to_vec();
    table_args.extend(["--format", "table"]);
    let run = gripmap(&table_args);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let table = String::from_utf8(run.stdout).expect("utf-8");
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(lines.len(), 2 + 3, "{table}");
    assert!(lines[1].contains("fold"), "{table}");
    assert!(lines[3].starts_with("rear.tire.friction"), "{table}");
    let bad = gripmap(&["sensitivity", "--preset", "gp2", "--fields", "mass,nope"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("fields[1]"));
}

#[tokio::test(flavor = "multi_thread")]
async fn simulate_writes_what_the_server_answers_and_csv() {
    let manoeuvre = json!({"type": "ramp_steer", "to_deg": 2, "ramp_s": 2});
    let served = served(
        "/v1/simulate",
        &json!({"preset": "formula", "initial": {"u": 40}, "manoeuvre": manoeuvre,
            "duration_s": 3, "output_step_s": 0.5}),
    )
    .await;
    let args = [
        "simulate",
        "--preset",
        "formula",
        "--u",
        "40",
        "--manoeuvre",
        &manoeuvre.to_string(),
        "--duration-s",
        "3",
        "--output-step-s",
        "0.5",
    ];
    let out = gripmap(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let written: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(without_time(written), without_time(served.clone()));
    let mut csv_args = args.to_vec();
    csv_args.extend(["--format", "csv"]);
    let out = gripmap(&csv_args);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("UTF-8");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 8, "a header and 7 samples");
    let header: Vec<&str> = lines[0].split(',').collect();
    let r = header.iter().position(|h| *h == "r").expect("r column");
    let last: f64 = lines[7]
        .split(',')
        .nth(r)
        .expect("r")
        .parse()
        .expect("number");
    assert_eq!(json!(last), served["series"]["r"][6]);
    // A refusal names the field and exits 2.
    let out = gripmap(&[
        "simulate",
        "--preset",
        "formula",
        "--u",
        "40",
        "--manoeuvre",
        &manoeuvre.to_string(),
        "--duration-s",
        "-1",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("duration_s: must be between 0.001 and 3600 s")
    );
}
