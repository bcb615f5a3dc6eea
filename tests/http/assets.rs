//! The page's files on a real socket: the index, the JavaScript modules, the vendored
//! Plotly (brotli or gzip as the client prefers), caching, 304s, 404s and 405s.

use std::io::Read;
use std::path::{Path, PathBuf};

use crate::util::{header, start};
use gripmap::api::Config;
use reqwest::header::{
    ACCEPT_ENCODING, CACHE_CONTROL, CONTENT_ENCODING, CONTENT_TYPE, ETAG, IF_NONE_MATCH,
};

fn static_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("static")
}

/// Every file under `static/`, as paths relative to it with `/` separators.
fn static_files() -> Vec<String> {
    fn walk(dir: &Path, root: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, root, out);
            } else {
                let rel = path.strip_prefix(root).unwrap();
                let parts: Vec<_> = rel.iter().map(|p| p.to_string_lossy()).collect();
                out.push(parts.join("/"));
            }
        }
    }
    let mut out = Vec::new();
    walk(&static_dir(), &static_dir(), &mut out);
    out.sort();
    out
}

#[tokio::test]
async fn index_is_the_page() {
    let base = start(Config::default()).await;
    let response = reqwest::get(format!("{base}/")).await.unwrap();
    assert_eq!(response.status().as_u16(), 200);
    assert!(header(&response, CONTENT_TYPE).starts_with("text/html"));
    assert_eq!(header(&response, CACHE_CONTROL), "no-cache");
    let text = response.text().await.unwrap();
    assert!(text.contains("<title>gripmap"), "{text}");
    assert!(text.contains(r#"<script type="module" src="/static/dist/app.js">"#));
    // The page asks for Plotly with its version, which makes a year of caching safe:
    // index.html preloads the basic bundle, figures/plotly.js runs both.
    let version = std::fs::read_to_string(static_dir().join("vendor/plotly-version.txt")).unwrap();
    let basic = format!("/static/vendor/plotly-basic.min.js?v={}", version.trim());
    assert!(text.contains(&basic), "index.html must preload {basic}");
    let loader = std::fs::read_to_string(static_dir().join("js/figures/plotly.js")).unwrap();
    for url in [
        basic,
        format!("/static/vendor/plotly-gl3d.min.js?v={}", version.trim()),
    ] {
        assert!(loader.contains(&url), "figures/plotly.js must load {url}");
    }
}

#[tokio::test]
async fn every_static_file_is_served_as_on_disk_with_its_type_and_caching() {
    let base = start(Config::default()).await;
    let files = static_files();
    assert!(files.len() > 10, "{files:?}");
    for file in &files {
        let response = reqwest::get(format!("{base}/static/{file}")).await.unwrap();
        assert_eq!(response.status().as_u16(), 200, "{file} is not served");
        let content_type = header(&response, CONTENT_TYPE);
        let expected = match file.rsplit_once('.').map(|(_, e)| e) {
            Some("js") => "text/javascript",
            Some("css") => "text/css",
            Some("html") => "text/html",
            Some("txt") => "text/plain",
            // The bundle's source map (memory-serve knows no type for it; devtools
            // read it whatever its type).
            Some("map") => "text/plain",
            other => panic!("{file}: add the type of .{other:?} files to this test"),
        };
        assert!(content_type.starts_with(expected), "{file}: {content_type}");
        let cache = header(&response, CACHE_CONTROL);
        if file.starts_with("vendor/") {
            assert!(cache.contains("max-age=31536000"), "{file}: {cache}");
        } else {
            assert_eq!(cache, "no-cache", "{file}");
        }
        // No Accept-Encoding: the file itself.
        assert_eq!(header(&response, CONTENT_ENCODING), "", "{file}");
        let body = response.bytes().await.unwrap();
        let on_disk = std::fs::read(static_dir().join(file)).unwrap();
        assert!(
            body[..] == on_disk[..],
            "{file} differs from the file on disk"
        );
    }
}

#[tokio::test]
async fn every_module_import_is_served() {
    let base = start(Config::default()).await;
    for file in static_files().iter().filter(|f| f.ends_with(".js")) {
        let source = std::fs::read_to_string(static_dir().join(file)).unwrap();
        let dir = Path::new(file).parent().unwrap().to_path_buf();
        for import in source
            .lines()
            .filter(|l| l.starts_with("import ") || l.starts_with("export {"))
            .filter_map(|l| l.split(" from '").nth(1))
            .filter_map(|rest| rest.split('\'').next())
        {
            let mut path = dir.clone();
            for part in import.split('/') {
                match part {
                    "." => {}
                    ".." => {
                        path.pop();
                    }
                    p => path.push(p),
                }
            }
            let url = format!("{base}/static/{}", path.to_string_lossy());
            let status = reqwest::get(&url).await.unwrap().status().as_u16();
            assert_eq!(status, 200, "{file} imports {import}: {url}");
        }
    }
}

/// The body of `url` asked for with `accept` (an `Accept-Encoding`), decoded, and the
/// `Content-Encoding` it came in.
async fn fetch_encoded(url: &str, accept: Option<&str>) -> (String, Vec<u8>) {
    let mut request = reqwest::Client::new().get(url);
    if let Some(value) = accept {
        request = request.header(ACCEPT_ENCODING, value);
    }
    let response = request.send().await.unwrap();
    assert_eq!(response.status().as_u16(), 200, "{url} {accept:?}");
    assert!(header(&response, "vary").contains("accept-encoding"));
    let encoding = header(&response, CONTENT_ENCODING);
    let body = response.bytes().await.unwrap();
    let mut decoded = Vec::new();
    match encoding.as_str() {
        "br" => {
            brotli::BrotliDecompress(&mut &body[..], &mut decoded).unwrap();
        }
        "gzip" => {
            flate2::read::GzDecoder::new(&body[..])
                .read_to_end(&mut decoded)
                .unwrap();
        }
        "" => decoded = body.to_vec(),
        other => panic!("unexpected encoding {other}"),
    }
    if !encoding.is_empty() {
        assert!(
            body.len() * 3 < decoded.len(),
            "{encoding}: hardly compressed"
        );
    }
    (encoding, decoded)
}

#[tokio::test]
async fn plotly_is_sent_compressed_as_the_client_prefers() {
    let base = start(Config::default()).await;
    for bundle in ["plotly-basic.min.js", "plotly-gl3d.min.js"] {
        let url = format!("{base}/static/vendor/{bundle}?v=1");
        let plain = std::fs::read(static_dir().join("vendor").join(bundle)).unwrap();
        for (accept, expected) in [
            (Some("gzip, deflate, br"), "br"),
            (Some("gzip;q=1.0, br;q=0.5"), "gzip"),
            (Some("gzip, deflate"), "gzip"),
            (Some("identity"), ""),
            (Some("gzip;q=0"), ""),
            (None, ""),
        ] {
            let (encoding, body) = fetch_encoded(&url, accept).await;
            assert_eq!(encoding, expected, "{bundle} {accept:?}");
            assert!(body == plain, "{bundle} {accept:?}: not the file");
            assert!(
                body.starts_with(b"/**\n* plotly.js ("),
                "{bundle} {accept:?}"
            );
        }
    }
}

#[tokio::test]
async fn unchanged_files_answer_304_to_their_etag() {
    let base = start(Config::default()).await;
    let client = reqwest::Client::new();
    let url = format!("{base}/static/dist/app.js");
    let first = client.get(&url).send().await.unwrap();
    let tag = header(&first, ETAG);
    assert!(tag.starts_with('"') && tag.len() > 4, "{tag}");
    let again = client
        .get(&url)
        .header(IF_NONE_MATCH, &tag)
        .send()
        .await
        .unwrap();
    assert_eq!(again.status().as_u16(), 304);
    let other = client
        .get(&url)
        .header(IF_NONE_MATCH, "\"something-else\"")
        .send()
        .await
        .unwrap();
    assert_eq!(other.status().as_u16(), 200);
}

#[tokio::test]
async fn unknown_static_paths_are_json_404s() {
    let base = start(Config::default()).await;
    for path in [
        "/static/nope.js",
        "/static/js/missing.js",
        "/static/vendor/plotly.min.js",
        "/static/../Cargo.toml",
        "/static/%2e%2e/Cargo.toml",
        "/static/",
    ] {
        let response = reqwest::get(format!("{base}{path}")).await.unwrap();
        assert_eq!(response.status().as_u16(), 404, "{path}");
        let body: serde_json::Value = response.json().await.unwrap();
        assert_eq!(body["error"]["code"], "not_found", "{path}");
    }
}

#[tokio::test]
async fn files_are_read_only() {
    let base = start(Config::default()).await;
    // A JSON body, so the content-type guard (415) lets it reach the route.
    let response = reqwest::Client::new()
        .post(format!("{base}/static/js/main.js"))
        .header(CONTENT_TYPE, "application/json")
        .body("{}")
        .send()
        .await
        .unwrap();
    assert_eq!(response.status().as_u16(), 405);
    let body: serde_json::Value = response.json().await.unwrap();
    assert_eq!(body["error"]["code"], "method_not_allowed");
}
