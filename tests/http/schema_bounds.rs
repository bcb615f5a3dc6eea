//! The set-up rules in the contract, tested by behaviour (issue 8 A): for every
//! numeric set-up field, its bounds are read from the served `/openapi.json`; the
//! bound is accepted and the closest number outside it is a 422 naming the field with
//! the same `min`/`max`/`got`/`unit`. The rules a min/max cannot state are listed in
//! [`rules_no_range_can_state`] and tested one by one.

use crate::util::{post_json as post, start};
use gripmap::api::Config;
use serde_json::{Value, json};

async fn get(base: &str, path: &str) -> Value {
    reqwest::get(format!("{base}{path}"))
        .await
        .expect("request")
        .json()
        .await
        .expect("JSON")
}

/// `/v1/setup/analyze` (no solve, the same set-up validation) on `setup`.
async fn analyze(base: &str, setup: &Value) -> (u16, Value) {
    let response = reqwest::Client::new()
        .post(format!("{base}/v1/setup/analyze"))
        .json(&json!({ "setup": setup }))
        .send()
        .await
        .expect("request");
    let status = response.status().as_u16();
    (status, response.json().await.expect("JSON"))
}

/// The component schemas of a set-up and where each sits in one (JSON pointer).
const PLACES: &[(&str, &[&str])] = &[
    ("SetUp", &[""]),
    ("Axle", &["/front", "/rear"]),
    ("TireParams", &["/front/tire", "/rear/tire"]),
    ("Steering", &["/steering"]),
    ("Aero", &["/aero"]),
    ("Driveline", &["/driveline"]),
    ("Differential", &["/driveline/differential"]),
];

/// Numeric members that have no range because their rule is not one.
const WITHOUT_RANGE: &[&str] = &["camber_arm"];

/// A bound to probe: the member's pointer, the value, whether it must be accepted.
struct Probe {
    pointer: String,
    value: f64,
    accepted: bool,
    bounds: (Option<f64>, Option<f64>, bool, bool),
}

/// The bounds of one property schema: (min, max, min exclusive, max exclusive).
fn bounds(property: &Value) -> (Option<f64>, Option<f64>, bool, bool) {
    let (min, min_exclusive) = match property["exclusiveMinimum"].as_f64() {
        Some(x) => (Some(x), true),
        None => (property["minimum"].as_f64(), false),
    };
    let (max, max_exclusive) = match property["exclusiveMaximum"].as_f64() {
        Some(x) => (Some(x), true),
        None => (property["maximum"].as_f64(), false),
    };
    (min, max, min_exclusive, max_exclusive)
}

fn is_number(property: &Value) -> bool {
    property["type"] == "number"
        || property["type"]
            .as_array()
            .is_some_and(|t| t.contains(&json!("number")))
}

fn probes(doc: &Value) -> Vec<Probe> {
    let mut out = Vec::new();
    for (component, places) in PLACES {
        let schema = &doc["components"]["schemas"][component];
        let objects: Vec<&Value> = match schema["oneOf"].as_array() {
            Some(variants) => variants.iter().collect(),
            None => vec![schema],
        };
        for object in objects {
            let Some(properties) = object["properties"].as_object() else {
                continue;
            };
            for (name, property) in properties.iter().filter(|(_, p)| is_number(p)) {
                let b @ (min, max, min_exclusive, max_exclusive) = bounds(property);
                if WITHOUT_RANGE.contains(&name.as_str()) {
                    assert_eq!((min, max), (None, None), "{component}.{name}");
                    continue;
                }
                // model.md section 2: every numeric field has a finite range.
                let (Some(min), Some(max)) = (min, max) else {
                    panic!("{component}.{name} has no finite range in the schema: {property}");
                };
                for place in *places {
                    let pointer = format!("{place}/{name}");
                    let at = |value, accepted| Probe {
                        pointer: pointer.clone(),
                        value,
                        accepted,
                        bounds: b,
                    };
                    if min_exclusive {
                        out.push(at(min, false));
                        out.push(at(min.next_up(), true));
                    } else {
                        out.push(at(min, true));
                        out.push(at(min.next_down(), false));
                    }
                    if max_exclusive {
                        out.push(at(max, false));
                        out.push(at(max.next_down(), true));
                    } else {
                        out.push(at(max, true));
                        out.push(at(max.next_up(), false));
                    }
                }
            }
        }
    }
    out
}

/// The gp2 set-up (limited slip, so the differential's members apply).
async fn base_setup(base: &str) -> Value {
    get(base, "/v1/presets/gp2").await["setup"].clone()
}

#[tokio::test]
async fn every_numeric_set_up_bound_is_the_servers() {
    let base = start(Config::default()).await;
    let doc = get(&base, "/openapi.json").await;
    let gp2 = base_setup(&base).await;
    assert_eq!(gp2["driveline"]["differential"]["type"], "limited_slip");
    let probes = probes(&doc);
    assert!(probes.len() > 100, "{} probes", probes.len());
    for probe in probes {
        let mut setup = gp2.clone();
        *setup.pointer_mut(&probe.pointer).expect("member exists") = json!(probe.value);
        // The listed rule roll_center_height ≤ cg_height: probe the top with a cg
        // there, and the bottom of cg_height with roll centres at the ground.
        if probe.pointer.ends_with("/roll_center_height") && probe.value > 1.0 {
            setup["cg_height"] = json!(2.0);
        }
        if probe.pointer == "/cg_height" {
            setup["front"]["roll_center_height"] = json!(0.0);
            setup["rear"]["roll_center_height"] = json!(0.0);
        }
        let (status, body) = analyze(&base, &setup).await;
        let path = format!("setup{}", probe.pointer.replace('/', "."));
        if probe.accepted {
            assert_eq!(
                status, 200,
                "{path} = {} must be accepted: {body}",
                probe.value
            );
            continue;
        }
        assert_eq!(status, 422, "{path} = {} must be refused", probe.value);
        let fields = body["error"]["fields"].as_array().expect("fields");
        assert_eq!(fields.len(), 1, "{path}: {body}");
        let e = &fields[0];
        assert_eq!(e["path"], path.as_str());
        let (min, max, min_exclusive, max_exclusive) = probe.bounds;
        assert_eq!(e["min"].as_f64(), min, "{path}");
        assert_eq!(e["max"].as_f64(), max, "{path}");
        assert_eq!(e["min_exclusive"], min_exclusive, "{path}");
        assert_eq!(e["max_exclusive"], max_exclusive, "{path}");
        assert_eq!(e["got"].as_f64(), Some(probe.value), "{path}");
        assert!(e["unit"].is_string(), "{path}: {e}");
    }
}

/// The rules no min/max can state, each written in its field's description.
#[tokio::test]
async fn rules_no_range_can_state() {
    let base = start(Config::default()).await;
    let doc = get(&base, "/openapi.json").await;
    let axle = &doc["components"]["schemas"]["Axle"]["properties"];
    assert!(
        axle["roll_center_height"]["description"]
            .as_str()
            .expect("described")
            .contains("cg_height")
    );
    assert!(
        axle["camber_arm"]["description"]
            .as_str()
            .expect("described")
            .contains("not 0")
    );
    // camber_arm ≠ 0 is in the schema too: a negative, a positive number, or null.
    let branches = axle["camber_arm"]["oneOf"].as_array().expect("oneOf");
    let sides: Vec<(&Value, &Value, &Value)> = branches
        .iter()
        .map(|b| (&b["type"], &b["exclusiveMaximum"], &b["exclusiveMinimum"]))
        .collect();
    assert_eq!(
        sides,
        [
            (&json!("number"), &json!(0), &Value::Null),
            (&json!("number"), &Value::Null, &json!(0)),
            (&json!("null"), &Value::Null, &Value::Null)
        ]
    );
    let gp2 = base_setup(&base).await;

    // roll_center_height ≤ cg_height.
    let mut setup = gp2.clone();
    setup["cg_height"] = json!(0.3);
    setup["rear"]["roll_center_height"] = json!(0.3);
    assert_eq!(analyze(&base, &setup).await.0, 200);
    setup["rear"]["roll_center_height"] = json!(0.31);
    let (status, body) = analyze(&base, &setup).await;
    assert_eq!(status, 422);
    assert_eq!(
        body["error"]["fields"][0]["path"],
        "setup.rear.roll_center_height"
    );

    // camber_arm ≠ 0 (null is an infinite arm).
    for (arm, accepted) in [
        (json!(0.5), true),
        (json!(-0.5), true),
        (Value::Null, true),
        (json!(0), false),
        (json!(-0.0), false),
        (json!(5e-324), true),
    ] {
        let mut setup = gp2.clone();
        setup["front"]["camber_arm"] = arm.clone();
        let (status, body) = analyze(&base, &setup).await;
        assert_eq!(status == 200, accepted, "camber_arm {arm}: {body}");
        if !accepted {
            assert_eq!(body["error"]["fields"][0]["path"], "setup.front.camber_arm");
        }
    }

    // /v1/solve: ay ≠ 0 (straight running is delta_deg = 0).
    let (status, body) = post(
        &base,
        "/v1/solve",
        &json!({"preset": "gp2", "u": 30, "ay": 0}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(body["error"]["fields"][0]["path"], "ay");

    // name: 1 to 200 characters (minLength/maxLength).
    let name = &doc["components"]["schemas"]["SetUp"]["properties"]["name"];
    assert_eq!(
        (&name["minLength"], &name["maxLength"]),
        (&json!(1), &json!(200))
    );
    for (name, accepted) in [
        ("é".repeat(200), true),
        ("é".repeat(201), false),
        (String::new(), false),
    ] {
        let mut setup = gp2.clone();
        setup["name"] = json!(name);
        assert_eq!(
            analyze(&base, &setup).await.0 == 200,
            accepted,
            "{} chars",
            name.chars().count()
        );
    }
}

/// A cheap valid body for each request component, where it is posted and where the
/// component sits in it (a JSON pointer).
fn request_base(component: &str) -> (&'static str, Value, &'static str) {
    let grid =
        json!({"speeds": [30], "steer_deg": {"from": 0, "to": 2, "step": 1}, "ay_levels": [5]});
    let mut map = grid.clone();
    map["preset"] = json!("formula");
    let mut compare = grid;
    compare["entries"] = json!([{"preset": "formula"}, {"preset": "gp2"}]);
    let n = 5;
    let t: Vec<f64> = (0..n).map(|k| f64::from(k) * 0.01).collect();
    let column = |x: f64| vec![x; t.len()];
    let kinematics = json!({"t": t, "u": column(20.0), "beta_hat_deg": column(0.0),
        "r": column(0.5), "ax": column(0.0), "ay": column(10.0)});
    match component {
        "MapBody" => ("/v1/map", map, ""),
        "SteerRange" => {
            map["steer_deg"] = json!({"from": 0, "to": 45, "step": 5});
            ("/v1/map", map, "/steer_deg")
        }
        "SpeedRange" => {
            map["speeds"] = json!({"from": 10, "to": 150, "step": 70});
            ("/v1/map", map, "/speeds")
        }
        "SolveBody" => (
            "/v1/solve",
            json!({"preset": "formula", "u": 30, "delta_deg": 0}),
            "",
        ),
        "AnalyzeBody" => ("/v1/setup/analyze", json!({"preset": "formula"}), ""),
        "CompareBody" => ("/v1/compare", compare, ""),
        "CompareEntry" => ("/v1/compare", compare, "/entries/1"),
        "KinematicsBody" => ("/v1/kinematics", kinematics, ""),
        "YmdBody" | "AngleRange" => (
            "/v1/ymd",
            json!({"preset": "formula", "u": 30, "beta_deg": {"from": -1, "to": 1, "step": 1},
                   "steer_deg": {"from": 0, "to": 2, "step": 1}}),
            if component == "YmdBody" {
                ""
            } else {
                "/beta_deg"
            },
        ),
        other => panic!("no base body for {other}"),
    }
}

/// The members of a request component's schema (inside `allOf` when the schema
/// also states the choice of car).
fn request_properties<'a>(doc: &'a Value, component: &str) -> &'a serde_json::Map<String, Value> {
    let schema = &doc["components"]["schemas"][component];
    let object = match schema["allOf"].as_array() {
        Some(parts) => &parts[0],
        None => schema,
    };
    object["properties"]
        .as_object()
        .unwrap_or_else(|| panic!("{component} has properties"))
}

/// The request members' bounds (speed, steer, ã_y, a_x^p, lateral load, list items,
/// grid ranges, telemetry options) read from the document and posted: the bound
/// passes validation, just outside is a 422 naming the member with its range.
#[tokio::test]
async fn every_numeric_request_bound_is_the_servers() {
    let base = start(Config::default()).await;
    let doc = get(&base, "/openapi.json").await;
    let mut probed = 0;
    for component in [
        "MapBody",
        "SteerRange",
        "SpeedRange",
        "SolveBody",
        "AnalyzeBody",
        "CompareBody",
        "CompareEntry",
        "KinematicsBody",
        "YmdBody",
        "AngleRange",
    ] {
        for (name, property) in request_properties(&doc, component) {
            let (items, schema) = if property["items"].is_object() {
                (true, &property["items"])
            } else {
                (false, property)
            };
            let (min, max, min_exclusive, max_exclusive) = bounds(schema);
            if !is_number(schema) {
                continue;
            }
            let (min, max) = match (min, max) {
                (Some(min), Some(max)) => (min, max),
                // Telemetry columns take any finite value (their rules are the
                // section 10 checks: increasing time, |β̂| < 90°…).
                (None, None) if component == "KinematicsBody" && items => continue,
                _ => panic!("{component}.{name} is a number without a finite range"),
            };
            let inside = |x: f64, exclusive: bool, up: bool| match (exclusive, up) {
                (true, true) => x.next_up(),
                (true, false) => x.next_down(),
                (false, _) => x,
            };
            let outside = |x: f64, exclusive: bool, up: bool| match (exclusive, up) {
                (true, _) => x,
                (false, true) => x.next_down(),
                (false, false) => x.next_up(),
            };
            let mut cases = vec![
                (inside(max, max_exclusive, false), true),
                (outside(max, max_exclusive, false), false),
            ];
            cases.push((inside(min, min_exclusive, true), true));
            cases.push((outside(min, min_exclusive, true), false));
            for (value, accepted) in cases {
                let (path, mut body, at) = request_base(component);
                // solve: one target only; ay = 0 is the listed rule (straight running
                // is delta_deg = 0), so probe ay without delta_deg.
                if name == "ay" && component == "SolveBody" {
                    body.as_object_mut().expect("object").remove("delta_deg");
                }
                if component == "SpeedRange" && name == "to" {
                    let from = if value > 0.0 { value.min(1e-3) } else { 1e-3 };
                    body["speeds"]["from"] = json!(from);
                }
                // Steps probed on short spans, so that the smallest makes few points.
                if component == "SpeedRange" && name == "step" {
                    body["speeds"] = json!({"from": 10, "to": 10.03});
                }
                if component == "SteerRange" && name == "step" {
                    body["steer_deg"] = json!({"from": 0, "to": 0.009});
                }
                if component == "SteerRange" && name == "to" {
                    body["steer_deg"]["from"] = json!(0.0_f64.min(value));
                    body["steer_deg"]["step"] = json!(1.0);
                }
                // An angle grid of the diagram: the other end at its far bound, few
                // points.
                if component == "AngleRange" {
                    body["beta_deg"] = match name.as_str() {
                        "from" => json!({"to": 45, "step": 1}),
                        "to" => json!({"from": -45, "step": 1}),
                        _ => json!({"from": 0, "to": 0.04}),
                    };
                }
                let value_json = if items { json!([value]) } else { json!(value) };
                let target = if at.is_empty() {
                    &mut body
                } else {
                    body.pointer_mut(at).expect("component in the body")
                };
                target[name] = value_json;
                let (status, answer) = post(&base, path, &body).await;
                let member = format!(
                    "{}{name}{}",
                    at.trim_start_matches('/')
                        .replace("/1", "[1]")
                        .replace('/', ".")
                        .to_owned()
                        + if at.is_empty() { "" } else { "." },
                    if items { "[0]" } else { "" }
                );
                let refused = answer["error"]["code"] == "invalid_input";
                assert_eq!(
                    !refused, accepted,
                    "{component}.{name} = {value}: {status} {answer}"
                );
                if refused {
                    let e = &answer["error"]["fields"][0];
                    assert_eq!(e["path"], member.as_str(), "{answer}");
                    assert_eq!(e["got"].as_f64(), Some(value));
                    assert!(e["unit"].is_string());
                }
                probed += 1;
            }
        }
    }
    assert!(probed >= 60, "{probed} probes");
}

/// The query parameters of a CSV `/v1/kinematics` upload: their bounds read from the
/// document, the bound accepted and just outside it a 422 naming the parameter.
#[tokio::test]
async fn kinematics_query_bounds_are_the_servers() {
    let base = start(Config::default()).await;
    let doc = get(&base, "/openapi.json").await;
    let parameters = doc["paths"]["/v1/kinematics"]["post"]["parameters"]
        .as_array()
        .expect("parameters");
    let csv = "t,u,beta_hat_deg,r,ax,ay\n0,20,0,0.5,0,10\n0.01,20,0,0.5,0,10\n0.02,20,0,0.5,0,10\n";
    let mut probed = 0;
    for parameter in parameters {
        let name = parameter["name"].as_str().expect("a name");
        let (min, max, min_exclusive, max_exclusive) = bounds(&parameter["schema"]);
        let (Some(min), Some(max)) = (min, max) else {
            panic!("{name} has no finite range: {parameter}");
        };
        let inside_min = if min_exclusive { min.next_up() } else { min };
        let outside_min = if min_exclusive { min } else { min.next_down() };
        let inside_max = if max_exclusive { max.next_down() } else { max };
        let outside_max = if max_exclusive { max } else { max.next_up() };
        for (value, accepted) in [
            (inside_min, true),
            (outside_min, false),
            (inside_max, true),
            (outside_max, false),
        ] {
            let response = reqwest::Client::new()
                .post(format!("{base}/v1/kinematics?{name}={value:e}"))
                .header("content-type", "text/csv")
                .body(csv)
                .send()
                .await
                .expect("request");
            let status = response.status().as_u16();
            let answer: Value = response.json().await.expect("JSON");
            assert_eq!(status == 200, accepted, "{name} = {value}: {answer}");
            if !accepted {
                assert_eq!(status, 422);
                assert_eq!(answer["error"]["fields"][0]["path"], name, "{answer}");
            }
            probed += 1;
        }
    }
    assert_eq!(probed, 12);
}

/// `/v1/tires/curves` on a tyre object (cheap: one tyre, no solve).
async fn curves(base: &str, tyre: &Value) -> (u16, Value) {
    post(base, "/v1/tires/curves", &json!({ "tire": tyre })).await
}

/// The Magic Formula tyre object's rules, read from the document: each λ override's
/// range (model.md section 12: > 0 and ≤ 10), each built-in tyre's pressure range and
/// hash, and exactly one of `tir` and `tir_id`; the bound is accepted, just outside it
/// is a 422 naming the member with the same range.
#[tokio::test]
async fn magic_formula_tyre_bounds_are_the_servers() {
    let base = start(Config::default()).await;
    let doc = get(&base, "/openapi.json").await;
    let schema = &doc["components"]["schemas"]["MagicFormulaTire"];
    let object = &schema["allOf"][0];
    let choice = schema["allOf"][1]["oneOf"].as_array().expect("oneOf");

    // λ overrides: bounds and names.
    let scaling = &object["properties"]["scaling"];
    let (min, max, min_exclusive, max_exclusive) = bounds(&scaling["additionalProperties"]);
    let (Some(min), Some(max)) = (min, max) else {
        panic!("scaling has no finite range: {scaling}");
    };
    let inside_min = if min_exclusive { min.next_up() } else { min };
    let outside_min = if min_exclusive { min } else { min.next_down() };
    let inside_max = if max_exclusive { max.next_down() } else { max };
    let outside_max = if max_exclusive { max } else { max.next_up() };
    let mut probed = 0;
    for name in ["LMUY", "lkx"] {
        for (value, accepted) in [
            (inside_min, true),
            (outside_min, false),
            (inside_max, true),
            (outside_max, false),
        ] {
            let tyre = json!({"model": "magic_formula", "tir_id": "race_slick",
                              "scaling": { name: value }});
            let (status, answer) = curves(&base, &tyre).await;
            assert_eq!(status == 200, accepted, "{name} = {value}: {answer}");
            if !accepted {
                let e = &answer["error"]["fields"][0];
                assert_eq!(e["path"], format!("tire.scaling.{name}"), "{answer}");
                assert_eq!(
                    (e["min"].as_f64(), e["max"].as_f64()),
                    (Some(min), Some(max))
                );
                assert_eq!(e["min_exclusive"], min_exclusive);
                assert_eq!(e["max_exclusive"], max_exclusive);
            }
            probed += 1;
        }
    }
    // The pattern of the names matches a known one in any case, and only those.
    let pattern = scaling["propertyNames"]["pattern"]
        .as_str()
        .expect("a pattern");
    assert!(pattern.contains("[Ll][Mm][Uu][Yy]"), "{pattern}");
    let (status, answer) = curves(
        &base,
        &json!({"model": "magic_formula", "tir_id": "race_slick", "scaling": {"PKY1": 1.0}}),
    )
    .await;
    assert_eq!(status, 422, "{answer}");
    assert_eq!(answer["error"]["fields"][0]["path"], "tire.scaling.PKY1");

    // A posted file, or one branch per built-in tyre with its pressure range and hash.
    assert_eq!(choice[0]["required"], json!(["tir"]));
    let builtins: Vec<&Value> = choice[1..].iter().collect();
    let listed = get(&base, "/v1/tires").await;
    assert_eq!(
        builtins.len(),
        listed.as_array().map_or(0, Vec::len),
        "one branch per built-in tyre"
    );
    for branch in builtins {
        let id = branch["properties"]["tir_id"]["enum"][0]
            .as_str()
            .expect("an id");
        let pressure = &branch["properties"]["pressure"]["oneOf"][0];
        let (Some(lo), Some(hi), false, false) = bounds(pressure) else {
            panic!("{id}: an inclusive pressure range: {pressure}");
        };
        for (value, accepted) in [
            (lo, true),
            (lo.next_down(), false),
            (hi, true),
            (hi.next_up(), false),
        ] {
            let tyre = json!({"model": "magic_formula", "tir_id": id, "pressure": value});
            let (status, answer) = curves(&base, &tyre).await;
            assert_eq!(status == 200, accepted, "{id} at {value} Pa: {answer}");
            if !accepted {
                let e = &answer["error"]["fields"][0];
                assert_eq!(e["path"], "tire.pressure", "{answer}");
                assert_eq!((e["min"].as_f64(), e["max"].as_f64()), (Some(lo), Some(hi)));
            }
            probed += 1;
        }
        // The hash the document states is the one the server checks.
        let pattern = branch["properties"]["tir_sha256"]["pattern"]
            .as_str()
            .expect("a hash pattern");
        // Digits as themselves, each letter as `[Aa]`: the lower-case letters and
        // the digits spell the hash.
        let hash: String = pattern
            .chars()
            .filter(|c| c.is_ascii_digit() || c.is_ascii_lowercase())
            .collect();
        assert_eq!(hash.len(), 64, "{id}: {pattern}");
        let (status, answer) = curves(
            &base,
            &json!({"model": "magic_formula", "tir_id": id, "tir_sha256": hash.to_uppercase()}),
        )
        .await;
        assert_eq!(status, 200, "{id}: the stated hash is accepted: {answer}");
        let wrong = "0".repeat(64);
        let (status, answer) = curves(
            &base,
            &json!({"model": "magic_formula", "tir_id": id, "tir_sha256": wrong}),
        )
        .await;
        assert_eq!(status, 422, "{id}: another hash is refused: {answer}");
    }
    assert!(probed >= 24, "{probed} probes");

    // Neither file nor id (no branch of the document) is refused, naming `tir`.
    let (status, answer) = curves(&base, &json!({"model": "magic_formula"})).await;
    assert_eq!(status, 422);
    assert_eq!(answer["error"]["fields"][0]["path"], "tire.tir");
}

/// The grid ranges refuse members other than `from`, `to` and `step`, and the
/// document says so (schemathesis posted `steer_deg` with an empty-named member).
#[tokio::test]
async fn grid_ranges_have_no_other_members() {
    let base = start(Config::default()).await;
    let doc = get(&base, "/openapi.json").await;
    for (name, member, range) in [
        (
            "SteerRange",
            "steer_deg",
            json!({"from": 0, "to": 4, "step": 1}),
        ),
        (
            "SpeedRange",
            "speeds",
            json!({"from": 20, "to": 40, "step": 10}),
        ),
    ] {
        let schema = &doc["components"]["schemas"][name];
        assert_eq!(
            schema["additionalProperties"],
            json!(false),
            "{name}: {schema}"
        );
        let body = json!({"preset": "formula", member: range.clone()});
        let (status, answer) = post(&base, "/v1/map", &body).await;
        assert_eq!(status, 200, "{name}: {answer}");
        let mut extra = range;
        extra[""] = json!(1);
        let (status, answer) = post(
            &base,
            "/v1/map",
            &json!({"preset": "formula", member: extra}),
        )
        .await;
        assert_eq!(status, 422, "{name}: {answer}");
        assert_eq!(answer["error"]["fields"][0]["path"], format!("{member}."));
    }
}
