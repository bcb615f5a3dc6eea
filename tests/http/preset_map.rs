//! `GET /v1/presets/{id}/map`: the answer of `POST /v1/map` to `{"preset": id}` (but
//! `stats.time_ms`, the first computation's), computed at the first request and kept (`X-Gripmap-Cache`), in brotli when
//! asked (smaller than the per-response fastest level makes it), with a strong ETag
//! that answers 304; an unknown preset is a 404 and a grid beyond `max_solves` a 422,
//! as for the POST.

use gripmap::api::Config;
use reqwest::StatusCode;
use reqwest::header::{ACCEPT_ENCODING, CONTENT_ENCODING, ETAG, IF_NONE_MATCH, VARY};
use serde_json::{Value, json};

use super::util::{header, start};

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
    // Another preset is computed at its first request.
    let gp2 = get(&base, "/v1/presets/gp2/map", &[]).await;
    assert_eq!(header(&gp2, "x-gripmap-cache"), "miss");
}
