//! The set-up library over HTTP (issue 13): CRUD, If-Match rules, tags, diff,
//! tombstones, bad input, and who may do what (a table of every role on every
//! endpoint). Each server has its own SQLite file in a temporary directory.

use std::net::SocketAddr;

use gripmap::api::access::LibraryService;
use gripmap::api::{Config, app_with_library};
use gripmap::library::{Library, Location, Role};
use reqwest::{Method, StatusCode};
use serde_json::{Value, json};

/// A server with a fresh library; `loopback` is what the access rules believe.
pub(crate) struct Server {
    pub(crate) base: String,
    pub(crate) library: Library,
    _dir: tempfile::TempDir,
}

pub(crate) async fn start(loopback: bool, require_token_for_compute: bool) -> Server {
    let dir = tempfile::tempdir().expect("temp dir");
    let library = Library::open(&Location::Sqlite(dir.path().join("lib.sqlite3")))
        .await
        .expect("opens");
    serve(library, dir, loopback, require_token_for_compute).await
}

/// A server on `library`; `dir` is kept as long as the server.
pub(crate) async fn serve(
    library: Library,
    dir: tempfile::TempDir,
    loopback: bool,
    require_token_for_compute: bool,
) -> Server {
    serve_with(
        Config::default(),
        library,
        dir,
        loopback,
        require_token_for_compute,
    )
    .await
}

/// [`serve`] with `config`.
pub(crate) async fn serve_with(
    config: Config,
    library: Library,
    dir: tempfile::TempDir,
    loopback: bool,
    require_token_for_compute: bool,
) -> Server {
    let service = LibraryService::new(library.clone(), loopback, require_token_for_compute, false);
    let router = app_with_library(config, Some(service)).expect("app");
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind");
    let addr = listener.local_addr().expect("address");
    tokio::spawn(async move {
        axum::serve(
            listener,
            router.into_make_service_with_connect_info::<SocketAddr>(),
        )
        .await
        .expect("serves")
    });
    Server {
        base: format!("http://{addr}"),
        library,
        _dir: dir,
    }
}

/// One request: method, path, optional JSON body, optional token, extra headers.
pub(crate) async fn call(
    server: &Server,
    method: Method,
    path: &str,
    body: Option<&Value>,
    token: Option<&str>,
    headers: &[(&str, &str)],
) -> (StatusCode, reqwest::header::HeaderMap, Value) {
    let mut request =
        reqwest::Client::new().request(method.clone(), format!("{}{path}", server.base));
    if let Some(body) = body {
        request = request.json(body);
    } else if method == Method::POST {
        request = request.header("content-type", "application/json");
    }
    if let Some(token) = token {
        request = request.bearer_auth(token);
    }
    for (name, value) in headers {
        request = request.header(*name, *value);
    }
    let response = request.send().await.expect("request");
    let status = response.status();
    let headers = response.headers().clone();
    let text = response.text().await.expect("body");
    let value = if text.is_empty() {
        Value::Null
    } else {
        serde_json::from_str(&text).unwrap_or(Value::String(text))
    };
    (status, headers, value)
}

pub(crate) fn etag(headers: &reqwest::header::HeaderMap) -> String {
    headers
        .get("etag")
        .expect("an ETag")
        .to_str()
        .unwrap()
        .to_owned()
}

pub(crate) fn code(body: &Value) -> &str {
    body["error"]["code"].as_str().unwrap_or("")
}

fn formula() -> Value {
    json!({"preset": "formula", "note": "baseline", "tags": ["monza"]})
}

#[tokio::test]
async fn versions_if_match_tags_diff_and_tombstones() {
    let s = start(true, false).await;
    let put = |body: Value, if_match: Option<String>| {
        let s = &s;
        async move {
            let headers: Vec<(&str, String)> =
                if_match.into_iter().map(|e| ("if-match", e)).collect();
            let headers: Vec<(&str, &str)> =
                headers.iter().map(|(n, v)| (*n, v.as_str())).collect();
            call(
                s,
                Method::PUT,
                "/v1/setups/Monza%20FP2",
                Some(&body),
                None,
                &headers,
            )
            .await
        }
    };
    let (status, headers, v1) = put(formula(), None).await;
    assert_eq!(status, StatusCode::CREATED, "{v1}");
    assert_eq!(
        (
            v1["version"].clone(),
            v1["author"].clone(),
            v1["note"].clone()
        ),
        (json!(1), json!("local"), json!("baseline"))
    );
    let etag1 = etag(&headers);
    assert_eq!(v1["etag"], etag1);

    // Without If-Match on an existing name (any case): 428.
    let (status, _, body) = call(
        &s,
        Method::PUT,
        "/v1/setups/monza%20fp2",
        Some(&formula()),
        None,
        &[],
    )
    .await;
    assert_eq!(
        (status, code(&body)),
        (StatusCode::PRECONDITION_REQUIRED, "precondition_required")
    );

    let stiffer = json!({"preset": "formula", "patch": {"rear": {"roll_stiffness": 120000}}, "note": "+stiff rear"});
    let (status, headers, v2) = put(stiffer.clone(), Some(etag1.clone())).await;
    assert_eq!(status, StatusCode::CREATED, "{v2}");
    assert_eq!(v2["version"], 2);
    let etag2 = etag(&headers);
    assert_ne!(etag1, etag2);

    // Stale: 412 with the current version's ETag; malformed: 400; nothing saved.
    let (status, headers, body) = put(stiffer.clone(), Some(etag1.clone())).await;
    assert_eq!(
        (status, code(&body)),
        (StatusCode::PRECONDITION_FAILED, "precondition_failed")
    );
    assert_eq!(etag(&headers), etag2);
    let (status, _, body) = put(stiffer.clone(), Some("W/\"2-abc\"".into())).await;
    assert_eq!(
        (status, code(&body)),
        (StatusCode::BAD_REQUEST, "malformed_if_match")
    );
    // A set-up failing validation: 422 naming the field, nothing saved.
    let bad = json!({"preset": "formula", "patch": {"mass": -5}});
    let (status, _, body) = put(bad, Some(etag2.clone())).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(body["error"]["fields"][0]["path"], "setup.mass", "{body}");

    // GET: the latest with its ETag, the versions, one version.
    let (status, headers, latest) =
        call(&s, Method::GET, "/v1/setups/MONZA%20FP2", None, None, &[]).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(etag(&headers), etag2);
    assert_eq!(
        (latest["version"].clone(), latest["name"].clone()),
        (json!(2), json!("Monza FP2"))
    );
    assert_eq!(latest["setup"]["rear"]["roll_stiffness"], 120000.0);
    assert_eq!(latest["tags"], json!(["monza"]));
    let (_, _, versions) = call(
        &s,
        Method::GET,
        "/v1/setups/Monza%20FP2/versions",
        None,
        None,
        &[],
    )
    .await;
    let numbers: Vec<_> = versions["versions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v["version"].clone())
        .collect();
    assert_eq!(numbers, [json!(1), json!(2)]);
    let (status, headers, first) = call(
        &s,
        Method::GET,
        "/v1/setups/Monza%20FP2/versions/1",
        None,
        None,
        &[],
    )
    .await;
    assert_eq!((status, etag(&headers)), (StatusCode::OK, etag1.clone()));
    let preset: Value =
        serde_json::to_value(&gripmap::setup::preset("formula").unwrap().setup).unwrap();
    assert_eq!(first["setup"], preset, "version 1 is the preset resolved");
    let (status, _, body) = call(
        &s,
        Method::GET,
        "/v1/setups/Monza%20FP2/versions/99",
        None,
        None,
        &[],
    )
    .await;
    assert_eq!(
        (status, code(&body)),
        (StatusCode::NOT_FOUND, "version_not_found")
    );
    assert!(
        body["error"]["message"].as_str().unwrap().contains("99"),
        "{body}"
    );

    // Diff: the changed field with both values and its unit.
    let (status, _, diff) = call(
        &s,
        Method::POST,
        "/v1/setups/diff",
        Some(&json!({"a": "Monza FP2@1", "b": "monza fp2"})),
        None,
        &[],
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{diff}");
    assert_eq!(
        (diff["a"].clone(), diff["b"].clone()),
        (json!("Monza FP2@1"), json!("Monza FP2@2"))
    );
    let changes = diff["changes"].as_array().unwrap();
    assert_eq!(changes.len(), 1, "{diff}");
    assert_eq!(changes[0]["path"], "rear.roll_stiffness");
    assert_eq!(changes[0]["b"], 120000.0);
    assert_eq!(changes[0]["a"], preset["rear"]["roll_stiffness"]);
    assert_eq!(changes[0]["unit"], "N m/rad");
    let (status, _, body) = call(
        &s,
        Method::POST,
        "/v1/setups/diff",
        Some(&json!({"a": "Monza FP2@9", "b": preset})),
        None,
        &[],
    )
    .await;
    assert_eq!(
        (status, code(&body)),
        (StatusCode::NOT_FOUND, "version_not_found")
    );

    // Tags, and the listing filtered by them.
    let (status, _, tags) = call(
        &s,
        Method::POST,
        "/v1/setups/Monza%20FP2/tags",
        Some(&json!({"add": ["2026", "dry"], "remove": ["monza"]})),
        None,
        &[],
    )
    .await;
    assert_eq!(
        (status, tags["tags"].clone()),
        (StatusCode::OK, json!(["2026", "dry"]))
    );
    let (_, _, list) = call(&s, Method::GET, "/v1/setups?tag=dry", None, None, &[]).await;
    assert_eq!(list["items"][0]["name"], "Monza FP2");
    // The listing names the latest version's author and note, as its GET does.
    let (_, _, latest) = call(&s, Method::GET, "/v1/setups/Monza%20FP2", None, None, &[]).await;
    assert_eq!(
        [
            &list["items"][0]["latest_version"],
            &list["items"][0]["latest_author"],
            &list["items"][0]["latest_note"]
        ],
        [&latest["version"], &latest["author"], &latest["note"]]
    );
    assert!(
        latest["author"].is_string() && latest["version"].as_i64() > Some(1),
        "{latest}"
    );
    let (_, _, list) = call(&s, Method::GET, "/v1/setups?tag=monza", None, None, &[]).await;
    assert_eq!(list["items"], json!([]));
    let (status, _, body) = call(&s, Method::GET, "/v1/setups?limit=0", None, None, &[]).await;
    assert_eq!(
        (status, body["error"]["fields"][0]["path"].clone()),
        (StatusCode::UNPROCESSABLE_ENTITY, json!("limit"))
    );

    // Tombstone: GET 410, PUT 409, restore undoes it.
    let (status, _, _) = call(
        &s,
        Method::DELETE,
        "/v1/setups/Monza%20FP2",
        None,
        None,
        &[],
    )
    .await;
    assert_eq!(status, StatusCode::NO_CONTENT);
    let (status, _, body) = call(&s, Method::GET, "/v1/setups/Monza%20FP2", None, None, &[]).await;
    assert_eq!((status, code(&body)), (StatusCode::GONE, "setup_gone"));
    let (status, _, body) = put(stiffer.clone(), Some(etag2.clone())).await;
    assert_eq!(
        (status, code(&body)),
        (StatusCode::CONFLICT, "setup_deleted")
    );
    let (status, _, restored) = call(
        &s,
        Method::POST,
        "/v1/setups/Monza%20FP2/restore",
        None,
        None,
        &[],
    )
    .await;
    assert_eq!(
        (status, restored["version"].clone()),
        (StatusCode::OK, json!(2))
    );
    let (status, _, _) = call(&s, Method::GET, "/v1/setups/Monza%20FP2", None, None, &[]).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(
        s.library
            .versions(&gripmap::library::SetupName::new("monza fp2").unwrap())
            .await
            .unwrap()
            .len(),
        2
    );
}

#[tokio::test]
async fn bad_names_and_unknown_set_ups() {
    let s = start(true, false).await;
    let (status, _, body) = call(
        &s,
        Method::PUT,
        "/v1/setups/a%2Fb",
        Some(&formula()),
        None,
        &[],
    )
    .await;
    assert_eq!(
        (status, body["error"]["fields"][0]["path"].clone()),
        (StatusCode::UNPROCESSABLE_ENTITY, json!("name"))
    );
    let long = "x".repeat(101);
    let (status, _, body) = call(
        &s,
        Method::PUT,
        &format!("/v1/setups/{long}"),
        Some(&formula()),
        None,
        &[],
    )
    .await;
    assert_eq!(
        (status, body["error"]["fields"][0]["path"].clone()),
        (StatusCode::UNPROCESSABLE_ENTITY, json!("name"))
    );
    let (status, _, body) = call(&s, Method::GET, "/v1/setups/nothing", None, None, &[]).await;
    assert_eq!(
        (status, code(&body)),
        (StatusCode::NOT_FOUND, "setup_not_found")
    );
    let (status, _, body) = call(
        &s,
        Method::PUT,
        "/v1/setups/x",
        Some(&json!({"preset": "formula", "colour": 1})),
        None,
        &[],
    )
    .await;
    assert_eq!(
        (status, body["error"]["fields"][0]["path"].clone()),
        (StatusCode::UNPROCESSABLE_ENTITY, json!("colour"))
    );
    let (status, _, body) = call(&s, Method::GET, "/v1/setups/x/versions/0", None, None, &[]).await;
    assert_eq!(
        (status, body["error"]["fields"][0]["path"].clone()),
        (StatusCode::UNPROCESSABLE_ENTITY, json!("version"))
    );
    assert!(
        s.library
            .list(&gripmap::library::ListQuery {
                limit: 10,
                ..Default::default()
            })
            .await
            .unwrap()
            .items
            .is_empty(),
        "nothing saved"
    );
}

/// Every endpoint against every role: `None` is no token; the expected status is
/// the success status when the role suffices, 401 without a token, 403 with too
/// little. A set-up `probe` exists (deleted before the restore row).
#[tokio::test]
async fn every_role_on_every_endpoint() {
    let s = start(false, false).await;
    let read = s.library.add_token("reader", Role::Read).await.unwrap();
    let write = s.library.add_token("writer", Role::Write).await.unwrap();
    let admin = s.library.add_token("boss", Role::Admin).await.unwrap();
    let (status, _, _) = call(
        &s,
        Method::PUT,
        "/v1/setups/probe",
        Some(&formula()),
        Some(&write),
        &[],
    )
    .await;
    assert_eq!(status, StatusCode::CREATED);

    // (method, path, body, least role, status on success)
    let table: Vec<(Method, &str, Option<Value>, Role, StatusCode)> = vec![
        (Method::GET, "/v1/setups", None, Role::Read, StatusCode::OK),
        (
            Method::GET,
            "/v1/setups/probe",
            None,
            Role::Read,
            StatusCode::OK,
        ),
        (
            Method::GET,
            "/v1/setups/probe/versions",
            None,
            Role::Read,
            StatusCode::OK,
        ),
        (
            Method::GET,
            "/v1/setups/probe/versions/1",
            None,
            Role::Read,
            StatusCode::OK,
        ),
        (
            Method::POST,
            "/v1/setups/diff",
            Some(json!({"a": "probe@1", "b": "probe"})),
            Role::Read,
            StatusCode::OK,
        ),
        (
            Method::PUT,
            "/v1/setups/new-one",
            Some(formula()),
            Role::Write,
            StatusCode::CREATED,
        ),
        (
            Method::POST,
            "/v1/setups/probe/tags",
            Some(json!({"add": ["x"]})),
            Role::Write,
            StatusCode::OK,
        ),
        (
            Method::DELETE,
            "/v1/setups/probe",
            None,
            Role::Admin,
            StatusCode::NO_CONTENT,
        ),
        (
            Method::POST,
            "/v1/setups/probe/restore",
            None,
            Role::Admin,
            StatusCode::OK,
        ),
    ];
    let probe = gripmap::library::SetupName::new("probe").unwrap();
    let mut fresh = 0;
    for (method, path, body, least, success) in &table {
        for (role, token) in [
            (None, None),
            (Some(Role::Read), Some(&read)),
            (Some(Role::Write), Some(&write)),
            (Some(Role::Admin), Some(&admin)),
        ] {
            // The state the row needs: `probe` deleted before a restore, live
            // otherwise; a name never used before for a create.
            if path.ends_with("/restore") {
                let _ = s.library.delete(&probe, "t").await;
            } else {
                let _ = s.library.restore(&probe).await;
            }
            fresh += 1;
            let path = path.replace("new-one", &format!("new-{fresh}"));
            let expected = match role {
                None => StatusCode::UNAUTHORIZED,
                Some(r) if r < *least => StatusCode::FORBIDDEN,
                Some(_) => *success,
            };
            let (status, headers, answer) = call(
                &s,
                method.clone(),
                &path,
                body.as_ref(),
                token.map(String::as_str),
                &[],
            )
            .await;
            assert_eq!(status, expected, "{method} {path} as {role:?}: {answer}");
            if status == StatusCode::UNAUTHORIZED {
                assert_eq!(headers.get("www-authenticate").unwrap(), "Bearer");
            }
            // Tokens never appear in answers.
            for t in [&read, &write, &admin] {
                assert!(!answer.to_string().contains(t.as_str()));
            }
        }
    }
    let _ = s.library.restore(&probe).await;

    // A revoked token stops at once.
    s.library.revoke_token("reader").await.unwrap();
    let (status, _, _) = call(&s, Method::GET, "/v1/setups", None, Some(&read), &[]).await;
    assert_eq!(status, StatusCode::UNAUTHORIZED);
    // The author of a version is the token's name.
    let (_, _, latest) = call(
        &s,
        Method::GET,
        "/v1/setups/probe/versions/1",
        None,
        Some(&admin),
        &[],
    )
    .await;
    assert_eq!(latest["author"], "writer");
}

#[tokio::test]
async fn without_tokens_the_library_is_locked_off_loopback_and_compute_stays_open() {
    let s = start(false, false).await;
    let (status, _, body) = call(&s, Method::GET, "/v1/setups", None, None, &[]).await;
    assert_eq!(
        (status, code(&body)),
        (StatusCode::FORBIDDEN, "library_locked")
    );
    assert!(
        body["error"]["message"]
            .as_str()
            .unwrap()
            .contains("gripmap token add")
    );
    let (status, _, _) = call(
        &s,
        Method::POST,
        "/v1/setup/analyze",
        Some(&json!({"preset": "formula"})),
        None,
        &[],
    )
    .await;
    assert_eq!(status, StatusCode::OK);
}

#[tokio::test]
async fn require_token_for_compute_and_failed_authentications_are_limited() {
    let s = start(true, true).await;
    let token = s.library.add_token("eng", Role::Read).await.unwrap();
    let analyze = json!({"preset": "formula"});
    let (status, _, _) = call(
        &s,
        Method::POST,
        "/v1/setup/analyze",
        Some(&analyze),
        None,
        &[],
    )
    .await;
    assert_eq!(status, StatusCode::UNAUTHORIZED);
    let (status, _, _) = call(
        &s,
        Method::POST,
        "/v1/setup/analyze",
        Some(&analyze),
        Some(&token),
        &[],
    )
    .await;
    assert_eq!(status, StatusCode::OK);
    for _ in 0..gripmap::api::access::MAX_FAILURES {
        let (status, _, _) = call(&s, Method::GET, "/v1/setups", None, Some("gm_wrong"), &[]).await;
        assert_eq!(status, StatusCode::UNAUTHORIZED);
    }
    // Past the limit even the right token waits: the address is throttled.
    let (status, headers, body) =
        call(&s, Method::GET, "/v1/setups", None, Some(&token), &[]).await;
    assert_eq!(
        (status, code(&body)),
        (
            StatusCode::TOO_MANY_REQUESTS,
            "too_many_failed_authentications"
        )
    );
    assert!(headers.get("retry-after").is_some());
}
