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
    // Every problem of both tyres, each at its path (the map body and a comparison
    // entry alike).
    let mut setup = gp2.clone();
    setup["front"]["tire"] = json!({"model": "magic_formula",
                                    "tir": MF61.replace("-28.3155", "fast"),
                                    "scaling": {"LMUY": 0}});
    setup["rear"]["tire"] = json!({"model": "magic_formula", "tir_id": "mf62_sample",
                                   "pressure": 5e5, "tir_sha256": "00"});
    let expected = [
        "setup.front.tire.scaling.LMUY",
        "setup.front.tire.tir",
        "setup.rear.tire.tir_sha256",
        "setup.rear.tire.pressure",
    ];
    let errors = field_errors(&base, &json!({ "setup": setup.clone() })).await;
    let paths: Vec<&str> = errors.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(paths, expected, "{errors:?}");
    let (status, answer) = post(
        &base,
        "/v1/compare",
        &json!({"entries": [{"preset": "gp2"}, {"setup": setup}]}),
    )
    .await;
    assert_eq!(status, 422);
    let paths: Vec<String> = answer["error"]["fields"]
        .as_array()
        .expect("fields")
        .iter()
        .map(|e| e["path"].as_str().expect("a path").to_owned())
        .collect();
    let in_entry: Vec<String> = expected.iter().map(|p| format!("entries[1].{p}")).collect();
    assert_eq!(paths, in_entry, "{answer}");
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
    // The object's members, and `oneOf` a posted file or a built-in (the rules of
    // each are probed in schema_bounds).
    let mf = &schemas["MagicFormulaTire"]["allOf"];
    assert_eq!(mf[0]["required"], json!(["model"]));
    assert!(
        mf[1]["oneOf"].as_array().is_some_and(|b| b.len() > 1),
        "{mf}"
    );
    assert_eq!(
        schemas["Axle"]["properties"]["tire"]["$ref"],
        "#/components/schemas/Tire"
    );
}

async fn get(base: &str, path: &str) -> (u16, Value) {
    let response = reqwest::get(format!("{base}{path}"))
        .await
        .expect("request");
    let status = response.status().as_u16();
    (status, response.json().await.expect("JSON"))
}

#[tokio::test]
async fn the_built_in_tyres_are_listed_and_served() {
    let base = start(Config::default()).await;
    let (status, list) = get(&base, "/v1/tires").await;
    assert_eq!(status, 200);
    let ids: Vec<&str> = list
        .as_array()
        .expect("a list")
        .iter()
        .map(|t| t["id"].as_str().expect("id"))
        .collect();
    assert_eq!(
        ids,
        ["mf61_sample", "mf62_sample", "race_slick", "fsae_slick"]
    );
    assert_eq!(
        list[0],
        json!({"id": "mf61_sample", "name": list[0]["name"], "fittyp": 61, "fnomin": 6752.0,
               "side": "right"})
    );
    assert_eq!(list[2]["side"], "symmetric");
    let (status, one) = get(&base, "/v1/tires/mf61_sample").await;
    assert_eq!(status, 200);
    assert_eq!(one["tir"], MF61);
    assert!(
        one["attribution"]
            .as_str()
            .expect("attribution")
            .contains("Marco Furlan")
    );
    let (status, missing) = get(&base, "/v1/tires/soft").await;
    assert_eq!(status, 404);
    assert!(
        missing["error"]["message"]
            .as_str()
            .expect("message")
            .contains("race_slick")
    );
}

#[tokio::test]
async fn forces_are_the_section_12_table() {
    let base = start(Config::default()).await;
    // Rows 1–3 of the table (α* on, p = NOMPRES, the file's own side).
    let body = json!({
        "tire": {"model": "magic_formula", "tir_id": "mf61_sample", "alpha_star": true},
        "points": {
            "fz": [6752, 6752, 6752],
            "kappa": [0.05, 0.0, -0.10],
            "alpha_deg": [0.0, 0.05f64.to_degrees(), 0.10f64.to_degrees()],
            "gamma_deg": [0.0, 0.05f64.to_degrees(), 0.0]
        }
    });
    let (status, answer) = post(&base, "/v1/tires/forces", &body).await;
    assert_eq!(status, 200, "{answer}");
    let want = [
        (7471.078083, 33.037361),
        (43.354098, -5663.850081),
        (-5046.736297, -4646.385678),
    ];
    for (k, (fx, fy)) in want.into_iter().enumerate() {
        let got_x = answer["points"]["fx"][k].as_f64().expect("fx");
        let got_y = answer["points"]["fy"][k].as_f64().expect("fy");
        assert!((got_x - fx).abs() <= 1e-6 * fx.abs(), "{k}: {got_x}");
        assert!((got_y - fy).abs() <= 1e-6 * fy.abs(), "{k}: {got_y}");
    }
    assert_eq!(answer["points"]["inside_range"], json!([true, true, true]));
    // A per-point pressure overrides the object's, and must lie in the file's range.
    let mut at_pressure = body.clone();
    at_pressure["points"]["pressure"] = json!([220000, 260000, 500000]);
    let (status, refused) = post(&base, "/v1/tires/forces", &at_pressure).await;
    assert_eq!(status, 422);
    assert_eq!(refused["error"]["fields"][0]["path"], "points.pressure[2]");
    // Mirroring: a left wheel sees F_y(κ, α, γ) = −F_y,file(κ, −α, −γ).
    let mut left = body.clone();
    left["side"] = json!("left");
    left["points"]["alpha_deg"] = json!([0.0, -(0.05f64.to_degrees()), -(0.10f64.to_degrees())]);
    left["points"]["gamma_deg"] = json!([0.0, -(0.05f64.to_degrees()), 0.0]);
    let (_, mirrored) = post(&base, "/v1/tires/forces", &left).await;
    for k in 0..3 {
        let (a, b) = (&mirrored["points"]["fy"][k], &answer["points"]["fy"][k]);
        assert!((a.as_f64().expect("fy") + b.as_f64().expect("fy")).abs() < 1e-6);
    }
    // A theoretical_slip tyre is accepted, always inside its range.
    let theoretical = json!({
        "tire": {"nominal_load": 3000.0, "friction": 1.6, "slip_stiffness": 9e4},
        "points": {"fz": [3000, 9e5], "kappa": [0, 0.1], "alpha_deg": [2, 0], "gamma_deg": [0, 0]}
    });
    let (status, answer) = post(&base, "/v1/tires/forces", &theoretical).await;
    assert_eq!(status, 200, "{answer}");
    assert_eq!(answer["points"]["inside_range"], json!([true, true]));
    // Columns of unequal length, a load ≤ 0.
    let bad = json!({"tire": {"model": "magic_formula", "tir_id": "race_slick"},
                     "points": {"fz": [0, 1000], "kappa": [0], "alpha_deg": [0, 0], "gamma_deg": [0, 0]}});
    let (status, refused) = post(&base, "/v1/tires/forces", &bad).await;
    assert_eq!(status, 422);
    assert_eq!(refused["error"]["fields"][0]["path"], "points.kappa");
}

#[tokio::test]
async fn curves_have_the_documented_shape() {
    let base = start(Config::default()).await;
    let (status, c) = post(
        &base,
        "/v1/tires/curves",
        &json!({"tire": {"model": "magic_formula", "tir_id": "race_slick"}}),
    )
    .await;
    assert_eq!(status, 200, "{c}");
    let loads: Vec<f64> = c["fy_alpha"]
        .as_array()
        .expect("fy_alpha")
        .iter()
        .map(|l| l["fz"].as_f64().expect("fz"))
        .collect();
    assert_eq!(loads, [1850.0, 3700.0, 5550.0], "0.5, 1, 1.5 × FNOMIN");
    let alpha = c["fy_alpha"][0]["alpha_deg"].as_array().expect("α");
    assert!(
        (alpha[0].as_f64().expect("α") + 0.35f64.to_degrees()).abs() < 1e-9,
        "±ALPMAX"
    );
    assert!(
        c["fx_kappa"][1]["kappa"][0].as_f64() == Some(-0.5),
        "KPUMIN"
    );
    assert!(c["ellipse"][2]["fx"].is_array() && c["mu_y_load"]["mu_y"].is_array());
    // A pressure outside the file's range, and a tyre file that does not read.
    let (status, refused) = post(
        &base,
        "/v1/tires/curves",
        &json!({"tire": {"model": "magic_formula", "tir_id": "race_slick"}, "pressure": 1e6}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(refused["error"]["fields"][0]["path"], "pressure");
    let (status, refused) = post(
        &base,
        "/v1/tires/curves",
        &json!({"tire": {"model": "magic_formula", "tir": "[MODEL]\nFITTYP = 5"}}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(refused["error"]["fields"][0]["path"], "tire.tir");
    assert!(
        refused["error"]["fields"][0]["message"]
            .as_str()
            .expect("message")
            .contains("FITTYP"),
        "{refused}"
    );
}

/// A theoretical-slip tyre posted to the tyre endpoints is checked by the section 4
/// rules, as in a set-up (schemathesis found `stiffness_peak_load_ratio: -0.5`
/// answered 200), with `model` absent or null.
#[tokio::test]
async fn a_theoretical_slip_tyre_body_is_range_checked() {
    let base = start(Config::default()).await;
    for model in [None, Some(Value::Null), Some(json!("theoretical_slip"))] {
        let mut tyre = json!({"nominal_load": 3000.0, "friction": 1.6, "slip_stiffness": 9e4,
                              "stiffness_peak_load_ratio": -0.5});
        if let Some(m) = &model {
            tyre["model"] = m.clone();
        }
        for (path, body) in [
            ("/v1/tires/curves", json!({"tire": tyre})),
            (
                "/v1/tires/forces",
                json!({"tire": tyre, "points": {"fz": [3000.0], "kappa": [0.0],
                                                "alpha_deg": [2.0], "gamma_deg": [0.0]}}),
            ),
        ] {
            let (status, answer) = post(&base, path, &body).await;
            assert_eq!(status, 422, "{path} {model:?}: {answer}");
            let e = &answer["error"]["fields"][0];
            assert_eq!(e["path"], "tire.stiffness_peak_load_ratio", "{answer}");
            assert_eq!(e["got"], -0.5);
            // In range, it is answered.
            let mut good = body.clone();
            good["tire"]["stiffness_peak_load_ratio"] = json!(0.5);
            let (status, answer) = post(&base, path, &good).await;
            assert_eq!(status, 200, "{path} {model:?}: {answer}");
        }
    }
}
