//! `GET /v1/presets/{id}/map`: the answer of `POST /v1/map` to `{"preset": id}` (but
//! `stats.time_ms`, the first computation's), computed at the first request and kept (`X-Gripmap-Cache`), in brotli when
//! asked (smaller than the per-response fastest level makes it), with a strong ETag
//! that answers 304; an unknown preset is a 404 and a grid beyond `max_solves` a 422,
//! as for the POST.

use gripmap::api::Config;
use reqwest::StatusCode;
use reqwest::header::{ACCEPT_ENCODING, CONTENT_ENCODING, ETAG, IF_NONE_MATCH, VARY};
use serde_json::{Value, json};

use gripmap::api::preset_map::FIGURE_POINTS;

use super::util::{header, post_json, start};

async fn get(
    base: &str,
    path: &str,
    headers: &[(reqwest::header::HeaderName, &str)],
) -> reqwest::Response {
    let mut request = reqwest::Client::new().get(format!("{base}{path}"));
    for (name, value) in headers {
        request = request.header(name, *value);
    }
    request.send().await.expect("request")
}

#[tokio::test]
async fn a_presets_map_is_the_posted_one_kept_and_tagged() {
    let base = start(Config::default()).await;
    let posted = reqwest::Client::new()
        .post(format!("{base}/v1/map"))
        .json(&json!({"preset": "formula"}))
        .send()
        .await
        .expect("request");
    assert_eq!(posted.status(), StatusCode::OK);
    let posted = posted.bytes().await.unwrap();

    let first = get(&base, "/v1/presets/formula/map", &[]).await;
    assert_eq!(first.status(), StatusCode::OK);
    assert_eq!(header(&first, "x-gripmap-cache"), "miss");
    assert_eq!(header(&first, "content-type"), "application/json");
    assert_eq!(header(&first, "cache-control"), "no-cache");
    assert_eq!(first.headers()[VARY], "accept-encoding");
    assert!(first.headers().get(CONTENT_ENCODING).is_none());
    let tag = header(&first, ETAG.as_str());
    assert!(
        tag.len() == 34 && tag.starts_with('"') && tag.ends_with('"'),
        "{tag}"
    );
    let kept = first.bytes().await.unwrap();
    let without_time = |bytes: &[u8]| {
        let mut map: Value = serde_json::from_slice(bytes).unwrap();
        let time = map["stats"].as_object_mut().unwrap().remove("time_ms");
        assert!(time.is_some_and(|t| t.as_f64().unwrap() > 0.0));
        map
    };
    let map = without_time(&kept);
    assert!(
        map == without_time(&posted),
        "the GET's answer is not the POST's"
    );
    assert_eq!(
        map["provenance"]["setup"]["name"],
        "Formula car (2013-like)"
    );
    assert!(map["stats"]["solves"].as_u64().unwrap() > 10_000);

    let again = get(&base, "/v1/presets/formula/map", &[]).await;
    assert_eq!(header(&again, "x-gripmap-cache"), "hit");
    assert_eq!(header(&again, ETAG.as_str()), tag);
    assert!(again.bytes().await.unwrap() == kept);

    // brotli, made once at a higher quality than the fastest level the service uses
    // for other answers (3.13 of 7.01 MB, 44.6 %): under 42 % of the JSON (39.5 % at 4).
    let br = get(
        &base,
        "/v1/presets/formula/map",
        &[(ACCEPT_ENCODING, "gzip, deflate, br")],
    )
    .await;
    assert_eq!(br.status(), StatusCode::OK);
    assert_eq!(header(&br, CONTENT_ENCODING.as_str()), "br");
    assert_eq!(header(&br, ETAG.as_str()), tag);
    let compressed = br.bytes().await.unwrap();
    let mut plain = Vec::new();
    brotli::BrotliDecompress(&mut compressed.as_ref(), &mut plain).expect("brotli");
    assert!(plain == kept, "the brotli answer decodes to other bytes");
    assert!(
        compressed.len() * 100 < kept.len() * 42,
        "{} bytes of brotli for {}",
        compressed.len(),
        kept.len()
    );
    // gzip only: the service's own compression (the kept answer is not brotli).
    let gzip = get(
        &base,
        "/v1/presets/formula/map",
        &[(ACCEPT_ENCODING, "gzip, br;q=0")],
    )
    .await;
    assert_eq!(header(&gzip, CONTENT_ENCODING.as_str()), "gzip");

    let unchanged = get(
        &base,
        "/v1/presets/formula/map",
        &[(IF_NONE_MATCH, tag.as_str())],
    )
    .await;
    assert_eq!(unchanged.status(), StatusCode::NOT_MODIFIED);
    assert_eq!(header(&unchanged, ETAG.as_str()), tag);
    assert!(unchanged.bytes().await.unwrap().is_empty());
    let other = get(
        &base,
        "/v1/presets/formula/map",
        &[(IF_NONE_MATCH, "\"0123\"")],
    )
    .await;
    assert_eq!(other.status(), StatusCode::OK);
    assert!(other.bytes().await.unwrap() == kept);
}

#[tokio::test]
async fn each_preset_has_its_own_map_and_an_unknown_one_is_404() {
    let base = start(Config::default()).await;
    let formula = get(&base, "/v1/presets/formula/map", &[]).await;
    let gp2 = get(&base, "/v1/presets/gp2/map", &[]).await;
    assert_eq!(gp2.status(), StatusCode::OK);
    assert_eq!(header(&gp2, "x-gripmap-cache"), "miss");
    assert_ne!(header(&gp2, ETAG.as_str()), header(&formula, ETAG.as_str()));
    let gp2: Value = gp2.json().await.unwrap();
    assert_eq!(gp2["provenance"]["setup"]["name"], "GP2-like car");

    let unknown = get(&base, "/v1/presets/tractor/map", &[]).await;
    assert_eq!(unknown.status(), StatusCode::NOT_FOUND);
    let body: Value = unknown.json().await.unwrap();
    assert_eq!(body["error"]["code"], "unknown_preset", "{body}");
}

#[tokio::test]
async fn a_grid_beyond_max_solves_is_422_as_for_the_post_and_not_kept() {
    let base = start(Config {
        max_solves: 10,
        ..Config::default()
    })
    .await;
    for _ in 0..2 {
        let response = get(&base, "/v1/presets/formula/map", &[]).await;
        assert_eq!(response.status(), StatusCode::UNPROCESSABLE_ENTITY);
        let body: Value = response.json().await.unwrap();
        assert_eq!(body["error"]["code"], "too_many_solves", "{body}");
    }
}

#[tokio::test]
async fn a_router_that_warms_keeps_the_first_visits_map_before_it_is_asked() {
    // The page's first visit asks for this preset (static/js/state.js).
    let page = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/static/js/state.js"))
        .unwrap();
    let quoted = format!(
        "export const FIRST_PRESET = '{}';",
        gripmap::api::preset_map::FIRST_VISIT_PRESET
    );
    assert!(page.contains(&quoted), "state.js does not say {quoted}");

    let base = start(Config {
        warm_first_visit: true,
        ..Config::default()
    })
    .await;
    let path = format!(
        "/v1/presets/{}/map",
        gripmap::api::preset_map::FIRST_VISIT_PRESET
    );
    let response = get(&base, &path, &[]).await;
    assert_eq!(response.status(), StatusCode::OK);
    // Computed by the router's own job (this request waited for it at most).
    assert_eq!(header(&response, "x-gripmap-cache"), "hit");
    // With the figures' quantities too (what the page asks for).
    let lean = get(
        &base,
        &format!("{path}?points={}", FIGURE_POINTS.join(",")),
        &[],
    )
    .await;
    assert_eq!(lean.status(), StatusCode::OK);
    assert_eq!(header(&lean, "x-gripmap-cache"), "hit");
    // Another preset is computed at its first request.
    let gp2 = get(&base, "/v1/presets/gp2/map", &[]).await;
    assert_eq!(header(&gp2, "x-gripmap-cache"), "miss");
}

/// The names of each line's point columns in a MAP answer (sorted), per family.
fn column_names(map: &Value) -> Vec<Vec<String>> {
    ["constant_speed", "constant_steer", "constant_ay"]
        .iter()
        .flat_map(|family| map["lines"][family].as_array().unwrap())
        .map(|line| {
            line["points"]
                .as_object()
                .unwrap()
                .keys()
                .cloned()
                .collect()
        })
        .collect()
}

#[tokio::test]
async fn points_choose_the_columns_of_the_posted_answer_and_the_figures_choice_is_kept() {
    let base = start(Config::default()).await;
    let names = ["rho", "u", "delta_deg", "stable"];
    let (status, posted) = post_json(
        &base,
        "/v1/map",
        &json!({"preset": "formula", "points": names}),
    )
    .await;
    assert_eq!(status, 200, "{posted}");
    let (_, whole) = post_json(&base, "/v1/map", &json!({"preset": "formula"})).await;
    // Each line carries the columns named, with the whole answer's values; nothing
    // else of the answer differs.
    let lines = column_names(&posted);
    assert_eq!(lines.len(), column_names(&whole).len());
    for cols in &lines {
        assert_eq!(cols, &["delta_deg", "rho", "stable", "u"]);
    }
    for family in ["constant_speed", "constant_steer", "constant_ay"] {
        for (a, b) in posted["lines"][family]
            .as_array()
            .unwrap()
            .iter()
            .zip(whole["lines"][family].as_array().unwrap())
        {
            for name in names {
                assert_eq!(a["points"][name], b["points"][name], "{family} {name}");
            }
        }
    }
    let strip = |mut map: Value| {
        map["stats"].as_object_mut().unwrap().remove("time_ms");
        for family in ["constant_speed", "constant_steer", "constant_ay"] {
            for line in map["lines"][family].as_array_mut().unwrap() {
                line.as_object_mut().unwrap().remove("points");
            }
        }
        map
    };
    // The limits stay whole (with their wheels and stability).
    assert!(posted["lines"]["constant_speed"][0]["limit"]["wheels"]["fl"]["fy"].is_number());
    assert!(
        strip(posted.clone()) == strip(whole.clone()),
        "points changed more than the columns"
    );

    // The GET's answer is the POST's; a choice other than the figures' is computed
    // each time, the figures' is kept.
    let query = "/v1/presets/formula/map?points=rho,u,delta_deg,stable";
    for _ in 0..2 {
        let response = get(&base, query, &[]).await;
        assert_eq!(response.status(), StatusCode::OK);
        assert_eq!(header(&response, "x-gripmap-cache"), "miss");
        let map: Value = response.json().await.unwrap();
        assert!(strip(map.clone()) == strip(posted.clone()));
        assert_eq!(column_names(&map), lines);
    }
    let figures = format!("/v1/presets/formula/map?points={}", FIGURE_POINTS.join(","));
    let first = get(&base, &figures, &[]).await;
    assert_eq!(header(&first, "x-gripmap-cache"), "miss");
    let tag = header(&first, ETAG.as_str());
    let map: Value = first.json().await.unwrap();
    let mut expected: Vec<String> = gripmap::map::QUANTITIES
        .iter()
        .filter(|q| FIGURE_POINTS.contains(q))
        .map(|q| (*q).to_owned())
        .collect();
    expected.sort();
    assert_eq!(
        expected.len(),
        FIGURE_POINTS.len(),
        "a figure quantity is not a quantity"
    );
    for cols in column_names(&map) {
        assert_eq!(cols, expected);
    }
    let again = get(&base, &figures, &[(ACCEPT_ENCODING, "br")]).await;
    assert_eq!(header(&again, "x-gripmap-cache"), "hit");
    assert_eq!(header(&again, CONTENT_ENCODING.as_str()), "br");
    assert_eq!(header(&again, ETAG.as_str()), tag);
    // A quarter of the whole answer's bytes, or less.
    let whole_bytes = serde_json::to_vec(&whole).unwrap().len();
    let lean_bytes = serde_json::to_vec(&map).unwrap().len();
    assert!(
        lean_bytes * 100 < whole_bytes * 40,
        "{lean_bytes} of {whole_bytes} bytes"
    );
}

#[tokio::test]
async fn points_that_are_not_quantities_are_422_at_their_index() {
    let base = start(Config::default()).await;
    let (status, body) = post_json(
        &base,
        "/v1/map",
        &json!({"preset": "formula", "points": ["u", "wheels"]}),
    )
    .await;
    assert_eq!(status, 422, "{body}");
    assert_eq!(body["error"]["fields"][0]["path"], "points[1]", "{body}");
    let message = body["error"]["fields"][0]["message"].as_str().unwrap();
    assert!(
        message.contains("\"wheels\" is not a point quantity") && message.contains("delta_deg"),
        "{message}"
    );
    let (status, body) = post_json(
        &base,
        "/v1/map",
        &json!({"preset": "formula", "points": []}),
    )
    .await;
    assert_eq!(status, 422, "{body}");
    assert_eq!(body["error"]["fields"][0]["path"], "points", "{body}");

    for (query, path) in [
        ("points=u,,rho", "points[1]"),
        ("points=", "points[0]"),
        ("point=u", "point"),
    ] {
        let response = get(&base, &format!("/v1/presets/formula/map?{query}"), &[]).await;
        assert_eq!(
            response.status(),
            StatusCode::UNPROCESSABLE_ENTITY,
            "{query}"
        );
        let body: Value = response.json().await.unwrap();
        assert_eq!(body["error"]["code"], "invalid_input", "{body}");
        assert_eq!(body["error"]["fields"][0]["path"], path, "{query}: {body}");
    }
}

#[test]
fn the_figures_quantities_are_the_pages() {
    // static/js/state.js' FIGURE_POINTS, which boot.js asks for.
    let page = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/static/js/state.js"))
        .unwrap();
    let quoted: Vec<String> = FIGURE_POINTS.iter().map(|q| format!("'{q}'")).collect();
    let line = format!(
        "export const FIGURE_POINTS = Object.freeze([{}]);",
        quoted.join(", ")
    );
    assert!(page.contains(&line), "state.js does not say {line}");
}
