//! Magic Formula tyres through the service (issue 10): a set-up whose tyre object names
//! a `.tir` file works on the existing endpoints, its problems are 422s at their paths,
//! and the answer's provenance names the file by id and hash.

use crate::util::{post_json as post, start};
use gripmap::api::Config;
use serde_json::{Value, json};

const MF61: &str = include_str!("../../tyres/MagicFormula61_Parameters.tir");

fn mf61_everywhere() -> Value {
    let tyre = json!({"model": "magic_formula", "tir_id": "mf61_sample"});
    json!({"front": {"tire": tyre}, "rear": {"tire": tyre}})
}

fn sha256(text: &str) -> String {
    gripmap::request::tyre::sha256_hex(text)
}

#[tokio::test]
async fn a_map_with_a_built_in_tyre_names_it_in_its_provenance() {
    let base = start(Config::default()).await;
    let body = json!({"preset": "formula", "patch": mf61_everywhere(), "speeds": [40],
                      "steer_deg": {"from": 0, "to": 12, "step": 0.05}});
    let (status, answer) = post(&base, "/v1/map", &body).await;
    assert_eq!(status, 200, "{answer}");
    let limit = &answer["lines"]["constant_speed"][0]["limit"];
    let ay = limit["ay"].as_f64().expect("a limit");
    assert!((ay - 16.0781).abs() < 1e-4, "the section 12 check: {ay}");
    let tyre = &answer["provenance"]["setup"]["rear"]["tire"];
    assert_eq!(tyre["model"], "magic_formula");
    assert_eq!(tyre["tir_id"], "mf61_sample");
    assert_eq!(tyre["tir_sha256"], sha256(MF61).as_str());
    assert!(tyre.get("tir").is_none(), "a built-in's text is not echoed");
}

#[tokio::test]
async fn solve_takes_a_posted_file() {
    let base = start(Config::default()).await;
    let tyre = json!({"model": "magic_formula", "tir": MF61});
    let patch = json!({"front": {"tire": tyre}, "rear": {"tire": tyre}});
    let (status, answer) = post(
        &base,
        "/v1/solve",
        &json!({"preset": "formula", "patch": patch, "u": 40, "delta_deg": 2}),
    )
    .await;
    assert_eq!(status, 200, "{answer}");
    let (status, by_id) = post(
        &base,
        "/v1/solve",
        &json!({"preset": "formula", "patch": mf61_everywhere(), "u": 40, "delta_deg": 2}),
    )
    .await;
    assert_eq!(status, 200);
    assert!(answer["ay"].as_f64().is_some_and(|ay| ay > 1.0), "{answer}");
    assert_eq!(
        answer["ay"], by_id["ay"],
        "the same file, posted or built in"
    );
}

async fn field_errors(base: &str, body: &Value) -> Vec<(String, String)> {
    let (status, answer) = post(base, "/v1/setup/analyze", body).await;
    assert_eq!(status, 422, "{answer}");
    answer["error"]["fields"]
        .as_array()
        .expect("fields")
        .iter()
        .map(|e| {
            (
                e["path"].as_str().expect("path").to_owned(),
                e["message"].as_str().expect("message").to_owned(),
            )
        })
        .collect()
}

#[tokio::test]
async fn tyre_problems_are_422s_at_their_paths() {
    let base = start(Config::default()).await;
    let gp2 = reqwest::get(format!("{base}/v1/presets/gp2"))
        .await
        .expect("request")
        .json::<Value>()
        .await
        .expect("JSON")["setup"]
        .clone();
    // A file that does not read: its line, under the set-up's path.
    let mut setup = gp2.clone();
    setup["front"]["tire"] = json!({"model": "magic_formula",
                                    "tir": MF61.replace("-28.3155", "fast")});
    let errors = field_errors(&base, &json!({ "setup": setup })).await;
    assert_eq!(errors[0].0, "setup.front.tire.tir");
    assert!(
        errors[0].1.starts_with("line 206: PKY1 is not a number"),
        "{errors:?}"
    );
    // A pressure outside the file's range.
    let mut setup = gp2.clone();
    setup["rear"]["tire"] = json!({"model": "magic_formula", "tir_id": "mf62_sample",
                                   "pressure": 5e5});
    let errors = field_errors(&base, &json!({ "setup": setup })).await;
    assert_eq!(errors[0].0, "setup.rear.tire.pressure");
    // An unknown built-in, through a preset's patch.
    let patch = json!({"rear": {"tire": {"model": "magic_formula", "tir_id": "soft"}}});
    let errors = field_errors(&base, &json!({"preset": "gp2", "patch": patch})).await;
    assert_eq!(errors[0].0, "setup.rear.tire.tir_id");
    assert!(errors[0].1.contains("race_slick"), "{errors:?}");
}

#[tokio::test]
async fn the_schema_describes_the_tagged_tyre() {
    let base = start(Config::default()).await;
    let doc: Value = reqwest::get(format!("{base}/openapi.json"))
        .await
        .expect("request")
        .json()
        .await
        .expect("JSON");
    let schemas = &doc["components"]["schemas"];
    let variants: Vec<&str> = schemas["Tire"]["oneOf"]
        .as_array()
        .expect("oneOf")
        .iter()
        .map(|v| v["$ref"].as_str().expect("a reference"))
        .collect();
    assert_eq!(
        variants,
        [
            "#/components/schemas/TireParams",
            "#/components/schemas/MagicFormulaTire"
        ]
    );
    assert_eq!(schemas["MagicFormulaTire"]["required"], json!(["model"]));
    assert_eq!(
        schemas["Axle"]["properties"]["tire"]["$ref"],
        "#/components/schemas/Tire"
    );
}
