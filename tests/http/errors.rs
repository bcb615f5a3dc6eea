//! The error contract on a real socket (issue 8 A and B.1, B.10): every error code a
//! request can trigger answers the status the served OpenAPI document gives it, field
//! errors are machine-readable, the list is capped, an over-long list is one error,
//! every axum rejection is JSON, and `/v1/limits` and `/openapi.json` are served.

use crate::util::start;
use gripmap::api::{Config, ErrorCode};
use serde_json::{Value, json};

/// A request body and its content type.
type Body = Option<(&'static str, Vec<u8>)>;

/// Status, content type and raw body of a request.
async fn send(base: &str, method: &str, path: &str, body: Body) -> (u16, String, String) {
    let client = reqwest::Client::new();
    let url = format!("{base}{path}");
    let mut request = match method {
        "GET" => client.get(url),
        "POST" => client.post(url),
        "DELETE" => client.delete(url),
        other => panic!("no method {other}"),
    };
    if let Some((content_type, text)) = body {
        request = request.header("content-type", content_type).body(text);
    }
    let response = request.send().await.expect("request");
    let status = response.status().as_u16();
    let content_type = response
        .headers()
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .unwrap_or_default()
        .to_owned();
    (status, content_type, response.text().await.expect("body"))
}

async fn post(base: &str, path: &str, body: &Value) -> (u16, Value) {
    let (status, _, text) = send(
        base,
        "POST",
        path,
        Some(("application/json", body.to_string().into_bytes())),
    )
    .await;
    (status, serde_json::from_str(&text).expect("a JSON answer"))
}

async fn openapi(base: &str) -> Value {
    let (status, content_type, text) = send(base, "GET", "/openapi.json", None).await;
    assert_eq!(status, 200);
    assert_eq!(content_type, "application/json");
    serde_json::from_str(&text).expect("the document is JSON")
}

fn fields(body: &Value) -> &Vec<Value> {
    body["error"]["fields"].as_array().expect("fields")
}

/// Every code a client can trigger, triggered: the answer is JSON with that code, at
/// the status the served document lists for that code on that operation, and the
/// document's `ErrorCode` enum is exactly the server's codes.
#[tokio::test]
async fn every_triggerable_code_answers_its_documented_status() {
    let base = start(Config {
        max_body_bytes: 4096,
        ..Config::default()
    })
    .await;
    let doc = openapi(&base).await;
    let documented: Vec<&str> = doc["components"]["schemas"]["ErrorCode"]["enum"]
        .as_array()
        .expect("ErrorCode is an enum")
        .iter()
        .filter_map(Value::as_str)
        .collect();
    let codes: Vec<&str> = ErrorCode::ALL.iter().map(|c| c.as_str()).collect();
    assert_eq!(documented, codes);

    let csv = |text: &[u8]| Some(("text/csv", text.to_vec()));
    let json = |v: Value| Some(("application/json", v.to_string().into_bytes()));
    let cases: Vec<(&str, &str, &str, Body, ErrorCode)> = vec![
        (
            "POST",
            "/v1/map",
            "/v1/map",
            Some(("application/json", b"{\"preset\": ".to_vec())),
            ErrorCode::MalformedJson,
        ),
        (
            "POST",
            "/v1/map",
            "/v1/map",
            json(json!({"preset": "kart"})),
            ErrorCode::UnknownPreset,
        ),
        (
            "POST",
            "/v1/map",
            "/v1/map",
            json(json!({"preset": "formula", "mass": 1})),
            ErrorCode::InvalidInput,
        ),
        (
            "POST",
            "/v1/map",
            "/v1/map",
            json(json!({"preset": "formula", "name": "x".repeat(5000)})),
            ErrorCode::BodyTooLarge,
        ),
        (
            "POST",
            "/v1/map",
            "/v1/map",
            json(json!({"preset": "formula",
            "speeds": {"from": 1, "to": 150, "step": 0.1}, "steer_deg": {"from": 0, "to": 45, "step": 0.01}})),
            ErrorCode::TooManySolves,
        ),
        (
            "POST",
            "/v1/solve",
            "/v1/solve",
            json(json!({"preset": "road", "u": 30, "ay": 40})),
            ErrorCode::BeyondLimit,
        ),
        (
            "POST",
            "/v1/kinematics",
            "/v1/kinematics",
            csv(b"t,u\n0,\xff\n"),
            ErrorCode::MalformedCsv,
        ),
        (
            "POST",
            "/v1/kinematics?mass=heavy",
            "/v1/kinematics",
            csv(b"t,u\n0,1\n"),
            ErrorCode::InvalidInput,
        ),
        (
            "GET",
            "/v1/presets/kart",
            "/v1/presets/{id}",
            None,
            ErrorCode::UnknownPreset,
        ),
    ];
    for (method, path, operation, body, code) in cases {
        let (status, content_type, text) = send(&base, method, path, body).await;
        let answer: Value = serde_json::from_str(&text)
            .unwrap_or_else(|_| panic!("{method} {path}: not JSON: {text}"));
        assert_eq!(
            answer["error"]["code"],
            code.as_str(),
            "{method} {path}: {answer}"
        );
        assert_eq!(status, code.status().as_u16(), "{method} {path}");
        assert_eq!(content_type, "application/json", "{method} {path}");
        let response =
            &doc["paths"][operation][method.to_lowercase()]["responses"][status.to_string()];
        let description = response["description"].as_str().unwrap_or_default();
        assert!(
            description.contains(&format!("`{}`", code.as_str())),
            "{method} {operation} documents {status} as {description:?}, without `{code}`"
        );
        assert_eq!(
            response["content"]["application/json"]["schema"]["$ref"],
            "#/components/schemas/ErrorBody"
        );
    }
    // The router's own answers: JSON, at their code's status.
    for (method, path, code) in [
        ("GET", "/v2/nothing", ErrorCode::NotFound),
        ("DELETE", "/v1/map", ErrorCode::MethodNotAllowed),
    ] {
        let (status, _, text) = send(&base, method, path, None).await;
        let answer: Value = serde_json::from_str(&text).expect("JSON");
        assert_eq!(answer["error"]["code"], code.as_str());
        assert_eq!(status, code.status().as_u16());
    }
}

#[tokio::test]
async fn range_errors_carry_min_max_got_and_unit() {
    let base = start(Config::default()).await;
    let (_, preset) = {
        let (status, _, text) = send(&base, "GET", "/v1/presets/gp2", None).await;
        (status, serde_json::from_str::<Value>(&text).expect("JSON"))
    };
    let mut setup = preset["setup"].clone();
    setup["mass"] = json!(20);
    let (status, body) = post(&base, "/v1/map", &json!({"setup": setup})).await;
    assert_eq!(status, 422);
    let mass = &fields(&body)[0];
    assert_eq!(mass["path"], "setup.mass");
    assert_eq!(mass["message"], "must be between 50 and 5000 kg (got 20)");
    assert_eq!(
        (&mass["min"], &mass["max"], &mass["got"], &mass["unit"]),
        (&json!(50.0), &json!(5000.0), &json!(20.0), &json!("kg"))
    );
    assert_eq!(
        (&mass["min_exclusive"], &mass["max_exclusive"]),
        (&json!(false), &json!(false))
    );

    // An exclusive lower bound, and a dimensionless field ("" unit).
    let (_, body) = post(
        &base,
        "/v1/solve",
        &json!({"preset": "gp2", "u": 0, "delta_deg": 1}),
    )
    .await;
    let u = &fields(&body)[0];
    assert_eq!(u["path"], "u");
    assert_eq!(
        (&u["min"], &u["min_exclusive"], &u["max"], &u["unit"]),
        (&json!(0.0), &json!(true), &json!(150.0), &json!("m/s"))
    );
    let mut setup = preset["setup"].clone();
    setup["front_weight_fraction"] = json!(0.9);
    let (_, body) = post(&base, "/v1/map", &json!({"setup": setup})).await;
    assert_eq!(fields(&body)[0]["unit"], "");
    // Not a range error: no range members.
    let (_, body) = post(&base, "/v1/map", &json!({"preset": "gp2", "colour": 1})).await;
    let unknown = fields(&body)[0].as_object().expect("object");
    assert_eq!(unknown.keys().collect::<Vec<_>>(), ["message", "path"]);
}

#[tokio::test]
async fn the_field_list_is_capped_at_20_with_the_rest_counted() {
    let base = start(Config::default()).await;
    let levels: Vec<f64> = (0..30).map(|k| -1.0 - k as f64).collect();
    let (status, body) = post(
        &base,
        "/v1/map",
        &json!({"preset": "formula", "ay_levels": levels}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(fields(&body).len(), 20);
    assert_eq!(body["error"]["more_fields"], 10);
    assert_eq!(fields(&body)[19]["path"], "ay_levels[19]");
    let (_, body) = post(
        &base,
        "/v1/map",
        &json!({"preset": "formula", "ay_levels": [-1]}),
    )
    .await;
    assert!(body["error"].get("more_fields").is_none(), "{body}");
}

/// B.1: a 1.8 MB body of 900k speeds is one small error, not 900k of them.
#[tokio::test]
async fn an_over_long_list_is_one_error_before_its_items() {
    let base = start(Config::default()).await;
    let speeds = format!("[{}0]", "0,".repeat(899_999));
    let body = format!("{{\"preset\":\"formula\",\"speeds\":{speeds}}}");
    assert!(body.len() > 1_800_000);
    let (status, _, text) = send(
        &base,
        "POST",
        "/v1/map",
        Some(("application/json", body.into_bytes())),
    )
    .await;
    assert_eq!(status, 422);
    assert!(text.len() < 1000, "{} bytes: {}", text.len(), &text[..200]);
    let answer: Value = serde_json::from_str(&text).expect("JSON");
    assert_eq!(fields(&answer).len(), 1);
    assert_eq!(fields(&answer)[0]["path"], "speeds");
    assert_eq!(
        fields(&answer)[0]["message"],
        "must have at most 10000 items (got 900000)"
    );

    // The same for the entries of a comparison: counted before any is read.
    let entries: Vec<Value> = (0..50_000).map(|_| json!({"preset": "kart"})).collect();
    let (status, answer) = post(&base, "/v1/compare", &json!({"entries": entries})).await;
    assert_eq!(
        status, 422,
        "an unknown preset in an entry would be a 404: {answer}"
    );
    assert_eq!(
        fields(&answer)[0]["message"],
        "must hold 2 to 6 entries (got 50000)"
    );
    for (key, max) in [("steer_lines_deg", 1000), ("ay_levels", 1000)] {
        let list = vec![1.0; max + 1];
        let (status, answer) =
            post(&base, "/v1/map", &json!({"preset": "formula", key: list})).await;
        assert_eq!(status, 422);
        assert_eq!(fields(&answer).len(), 1, "{answer}");
        assert_eq!(fields(&answer)[0]["path"], key);
    }
}

#[tokio::test]
async fn a_bad_query_string_is_a_json_error_naming_the_parameter() {
    let base = start(Config::default()).await;
    let csv = Some((
        "text/csv",
        "t,u,beta_hat_deg,r,ax,ay\n0,20,0,0.5,0,10\n"
            .as_bytes()
            .to_vec(),
    ));
    for (query, path) in [("mass=heavy", "mass"), ("colour=red", "colour")] {
        let (status, content_type, text) = send(
            &base,
            "POST",
            &format!("/v1/kinematics?{query}"),
            csv.clone(),
        )
        .await;
        assert_eq!(status, 422, "{text}");
        assert_eq!(content_type, "application/json");
        let answer: Value = serde_json::from_str(&text).expect("JSON");
        assert_eq!(answer["error"]["code"], "invalid_input");
        assert_eq!(fields(&answer)[0]["path"], path, "{answer}");
    }
}

#[tokio::test]
async fn limits_are_the_configured_ones_and_documented() {
    let base = start(Config {
        max_solves: 1234,
        max_body_bytes: 5678,
        max_upload_bytes: 91011,
        ..Config::default()
    })
    .await;
    let (status, _, text) = send(&base, "GET", "/v1/limits", None).await;
    assert_eq!(status, 200);
    let limits: Value = serde_json::from_str(&text).expect("JSON");
    assert_eq!(
        limits,
        json!({"max_solves": 1234, "max_body_bytes": 5678, "max_upload_bytes": 91011,
               "compare_entries": {"min": 2, "max": 6}})
    );
    let doc = openapi(&base).await;
    let schema = &doc["paths"]["/v1/limits"]["get"]["responses"]["200"]["content"]["application/json"]
        ["schema"]["$ref"];
    assert_eq!(schema, "#/components/schemas/Limits");
    let properties = doc["components"]["schemas"]["Limits"]["properties"]
        .as_object()
        .expect("properties");
    assert_eq!(properties.len(), limits.as_object().map_or(0, |l| l.len()));
    // The JSON document is the YAML one.
    let (_, _, yaml) = send(&base, "GET", "/openapi.yaml", None).await;
    assert_eq!(yaml, gripmap::api::openapi::yaml());
    assert_eq!(
        doc,
        serde_json::to_value(gripmap::api::openapi::document()).expect("JSON")
    );
}

/// The schema says optional members are nullable: the server takes `null` as absent.
#[tokio::test]
async fn null_optional_members_count_as_absent() {
    let base = start(Config::default()).await;
    let (status, with_nulls) = post(
        &base,
        "/v1/solve",
        &json!({"preset": "formula", "patch": null, "setup": null, "u": 40, "delta_deg": 1,
                "ay": null, "longitudinal_acceleration": null}),
    )
    .await;
    assert_eq!(status, 200, "{with_nulls}");
    let (_, plain) = post(
        &base,
        "/v1/solve",
        &json!({"preset": "formula", "u": 40, "delta_deg": 1}),
    )
    .await;
    assert_eq!(with_nulls, plain);
    // A required member given as null is missing.
    let (status, body) = post(
        &base,
        "/v1/solve",
        &json!({"preset": "formula", "u": null, "delta_deg": 1}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(fields(&body)[0]["path"], "u");
    let doc = openapi(&base).await;
    let ay = &doc["components"]["schemas"]["SolveBody"]["allOf"][0]["properties"]["ay"]["type"];
    assert!(
        ay.as_array().is_some_and(|t| t.contains(&json!("null"))),
        "{ay}"
    );
}

/// B.2: per-wheel output doubles the answer, so `wheels: true` counts twice against
/// `--max-solves` (3 solves here, 6 with wheels; the limit is 5).
#[tokio::test]
async fn wheels_count_twice_against_the_solve_limit() {
    let base = start(Config {
        max_solves: 5,
        ..Config::default()
    })
    .await;
    let grid = json!({"preset": "formula", "speeds": [30], "steer_deg": {"from": 0, "to": 2, "step": 1},
        "steer_lines_deg": [], "ay_levels": []});
    let (status, body) = post(&base, "/v1/map", &grid).await;
    assert_eq!(status, 200, "{body}");
    let mut with_wheels = grid.clone();
    with_wheels["wheels"] = json!(true);
    let (status, body) = post(&base, "/v1/map", &with_wheels).await;
    assert_eq!(status, 422);
    assert_eq!(body["error"]["code"], "too_many_solves");
    assert!(
        body["error"]["message"]
            .as_str()
            .expect("message")
            .contains("asks for 6 solves"),
        "{body}"
    );
}
