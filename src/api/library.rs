//! `/v1/setups…`: the set-up library (issue 13). Thin handlers: the caller is
//! authorised ([`super::access`]), bodies are parsed and validated on the compute
//! pool (a PUT's set-up is validated as `/v1/map` validates it), the store
//! ([`crate::library`]) is asynchronous and never blocks a worker.

use std::time::{Duration, UNIX_EPOCH};

use axum::Json;
use axum::extract::rejection::PathRejection;
use axum::extract::{Path, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use serde_json::value::RawValue;

use super::access::{Credentials, LibraryService};
use super::body::{JsonBody, Query};
use super::error::{AppError, ErrorCode};
use super::{AppState, compute};
use crate::library::diff::{Change, diff};
use crate::library::{ETag, LibraryError, Role, SetupName, StoredVersion, Summary, VersionMeta};
use crate::request::library::{DiffBody, DiffSide, ListParams, PutSetupBody, TagsBody};
use crate::request::{FieldError, from_value, parse_body};

/// One version of a set-up, without the set-up.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, utoipa::ToSchema)]
pub struct VersionInfo {
    /// The set-up's name as first saved.
    pub name: String,
    /// The version, from 1.
    pub version: i64,
    /// Its strong ETag (also the `ETag` header): send it as `If-Match` to save the
    /// next version.
    pub etag: String,
    /// Who saved it (the token's name; `local` on an open library).
    pub author: String,
    /// When, RFC 3339 UTC.
    pub saved_at: String,
    /// Why, as given.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub note: Option<String>,
}

impl From<&VersionMeta> for VersionInfo {
    fn from(meta: &VersionMeta) -> Self {
        Self {
            name: meta.name.clone(),
            version: meta.version,
            etag: meta.etag().to_string(),
            author: meta.author.clone(),
            saved_at: rfc3339(meta.saved_at_ms),
            note: meta.note.clone(),
        }
    }
}

/// A version with its set-up and the set-up's tags.
#[derive(Debug, Serialize, utoipa::ToSchema)]
pub struct SetupVersion {
    /// Who, when, why.
    #[serde(flatten)]
    pub info: VersionInfo,
    /// The set-up's current tags.
    pub tags: Vec<String>,
    /// The set-up in canonical form (defaults filled, built-in tyres as text).
    #[schema(value_type = crate::setup::SetUp)]
    pub setup: Box<RawValue>,
}

/// A set-up in a listing.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, utoipa::ToSchema)]
pub struct SetupSummary {
    /// The name as first saved.
    pub name: String,
    /// Its latest version.
    pub latest_version: i64,
    /// Its tags, sorted.
    pub tags: Vec<String>,
    /// When it was created, RFC 3339 UTC.
    pub created_at: String,
    /// When a version or its tags last changed, RFC 3339 UTC.
    pub updated_at: String,
    /// Who saved the latest version (a token's name, `local` on an open library).
    pub latest_author: String,
    /// The latest version's note, null without one.
    pub latest_note: Option<String>,
}

impl From<Summary> for SetupSummary {
    fn from(s: Summary) -> Self {
        Self {
            name: s.name,
            latest_version: s.latest_version,
            tags: s.tags,
            created_at: rfc3339(s.created_at_ms),
            updated_at: rfc3339(s.updated_at_ms),
            latest_author: s.latest_author,
            latest_note: s.latest_note,
        }
    }
}

/// One page of `GET /v1/setups`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, utoipa::ToSchema)]
pub struct SetupList {
    /// The set-ups, by name regardless of case.
    pub items: Vec<SetupSummary>,
    /// Pass as `cursor` for the next page; absent on the last.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub next_cursor: Option<String>,
}

/// The versions of a set-up.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, utoipa::ToSchema)]
pub struct VersionList {
    /// The set-up.
    pub name: String,
    /// Every version, oldest first.
    pub versions: Vec<VersionInfo>,
}

/// A set-up's tags.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, utoipa::ToSchema)]
pub struct SetupTags {
    /// The set-up.
    pub name: String,
    /// Its tags after the change, sorted.
    pub tags: Vec<String>,
}

/// The answer of `POST /v1/setups/diff`.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct SetupDiff {
    /// The first set-up: its version's address (`name@3`), or `posted`.
    pub a: String,
    /// The second set-up, the same way.
    pub b: String,
    /// The fields that differ, by path.
    pub changes: Vec<Change>,
}

fn rfc3339(ms: i64) -> String {
    let at = UNIX_EPOCH + Duration::from_millis(u64::try_from(ms).unwrap_or(0));
    humantime::format_rfc3339_millis(at).to_string()
}

/// The library, or 503 `library_unavailable` when this server runs without one.
pub(crate) fn service(state: &AppState) -> Result<&LibraryService, AppError> {
    state.library.as_deref().ok_or_else(|| {
        AppError::new(
            ErrorCode::LibraryUnavailable,
            "this server runs without a set-up library (its database could not be opened at \
             start; see its log, and give --db PATH or --database-url)",
        )
    })
}

fn setup_name(name: Result<Path<String>, PathRejection>) -> Result<SetupName, AppError> {
    let Path(name) = name.map_err(|e| AppError::new(ErrorCode::InvalidPath, e.body_text()))?;
    SetupName::new(&name).map_err(|e| AppError::invalid_input(vec![FieldError::new("name", e.0)]))
}

fn with_etag(mut response: Response, etag: &ETag) -> Response {
    if let Ok(value) = HeaderValue::from_str(&etag.to_string()) {
        response.headers_mut().insert(header::ETAG, value);
    }
    response
}

/// A stored version as answered, with its `ETag` header.
async fn version_response(
    lib: &LibraryService,
    stored: StoredVersion,
) -> Result<Response, AppError> {
    let name = SetupName::new(&stored.meta.name)
        .map_err(|e| AppError::internal(format!("a stored name is invalid: {e}")))?;
    let tags = lib.library.tags(&name).await?;
    let etag = stored.meta.etag();
    let setup = RawValue::from_string(stored.setup)
        .map_err(|e| AppError::internal(format!("a stored set-up is not JSON: {e}")))?;
    let body = SetupVersion {
        info: VersionInfo::from(&stored.meta),
        tags,
        setup,
    };
    Ok(with_etag(Json(body).into_response(), &etag))
}

/// The saved set-ups (not the deleted ones), by name regardless of case, filtered by
/// tag and name prefix, a page at a time (role `read`).
#[utoipa::path(get, path = "/v1/setups", tag = "library", params(ListParams), responses(
    (status = 200, description = "One page of set-ups", body = SetupList),
    super::error::LibraryReadErrors))]
pub async fn list(
    State(state): State<AppState>,
    credentials: Credentials,
    Query(params): Query<ListParams>,
) -> Result<Json<SetupList>, AppError> {
    let lib = service(&state)?;
    lib.authorize(&credentials, Role::Read).await?;
    let query = params.validate()?;
    let page = lib.library.list(&query).await?;
    Ok(Json(SetupList {
        items: page.items.into_iter().map(SetupSummary::from).collect(),
        next_cursor: page.next,
    }))
}

/// The latest version of a set-up, with its `ETag` (role `read`); 410 once deleted.
#[utoipa::path(get, path = "/v1/setups/{name}", tag = "library",
    params(("name" = String, Path, description = "The set-up's name (any case)")),
    responses(
        (status = 200, description = "The latest version", body = SetupVersion,
            headers(("ETag" = String, description = "The version's strong ETag"))),
        super::error::LibraryReadErrors))]
pub async fn get(
    State(state): State<AppState>,
    credentials: Credentials,
    name: Result<Path<String>, PathRejection>,
) -> Result<Response, AppError> {
    let lib = service(&state)?;
    lib.authorize(&credentials, Role::Read).await?;
    let name = setup_name(name)?;
    let stored = lib.library.get(&name, None).await?;
    version_response(lib, stored).await
}

/// Every version of a set-up, oldest first, without the set-ups (role `read`).
#[utoipa::path(get, path = "/v1/setups/{name}/versions", tag = "library",
    params(("name" = String, Path, description = "The set-up's name (any case)")),
    responses(
        (status = 200, description = "The versions", body = VersionList),
        super::error::LibraryReadErrors))]
pub async fn versions(
    State(state): State<AppState>,
    credentials: Credentials,
    name: Result<Path<String>, PathRejection>,
) -> Result<Json<VersionList>, AppError> {
    let lib = service(&state)?;
    lib.authorize(&credentials, Role::Read).await?;
    let name = setup_name(name)?;
    let versions = lib.library.versions(&name).await?;
    Ok(Json(VersionList {
        name: versions
            .first()
            .map_or_else(|| name.to_string(), |v| v.name.clone()),
        versions: versions.iter().map(VersionInfo::from).collect(),
    }))
}

/// One version of a set-up, with its `ETag` (role `read`).
#[utoipa::path(get, path = "/v1/setups/{name}/versions/{version}", tag = "library",
    params(
        ("name" = String, Path, description = "The set-up's name (any case)"),
        ("version" = i64, Path, description = "The version, from 1", minimum = 1)),
    responses(
        (status = 200, description = "The version", body = SetupVersion,
            headers(("ETag" = String, description = "The version's strong ETag"))),
        super::error::LibraryReadErrors))]
pub async fn version(
    State(state): State<AppState>,
    credentials: Credentials,
    path: Result<Path<(String, String)>, PathRejection>,
) -> Result<Response, AppError> {
    let lib = service(&state)?;
    lib.authorize(&credentials, Role::Read).await?;
    let Path((name, version)) =
        path.map_err(|e| AppError::new(ErrorCode::InvalidPath, e.body_text()))?;
    let name = setup_name(Ok(Path(name)))?;
    let version = version
        .parse::<i64>()
        .ok()
        .filter(|v| *v >= 1 && version.bytes().all(|b| b.is_ascii_digit()))
        .ok_or_else(|| {
            AppError::invalid_input(vec![FieldError::new(
                "version",
                format!("a version is a whole number from 1, got {version:?}"),
            )])
        })?;
    let stored = lib.library.get(&name, Some(version)).await?;
    version_response(lib, stored).await
}

/// Saves a new version (role `write`): 201 with its `ETag`. Without `If-Match` it
/// creates the name (428 if it exists, regardless of case); an existing set-up needs
/// `If-Match` with its latest version's ETag (412 with the current version's `ETag`
/// when stale, 400 when malformed). The set-up is validated as `/v1/map` validates it
/// (422 naming the field, nothing saved) and stored in canonical form (at most 1 MiB).
#[utoipa::path(put, path = "/v1/setups/{name}", tag = "library",
    params(
        ("name" = String, Path, description = "1–100 characters of ASCII letters, digits and `-_. `"),
        ("If-Match" = Option<String>, Header, description = "The latest version's ETag (required once the set-up exists)")),
    request_body = PutSetupBody,
    responses(
        (status = 201, description = "The version saved", body = VersionInfo,
            headers(("ETag" = String, description = "The new version's strong ETag"))),
        super::error::LibraryWriteErrors))]
pub async fn put(
    State(state): State<AppState>,
    credentials: Credentials,
    name: Result<Path<String>, PathRejection>,
    headers: HeaderMap,
    body: JsonBody,
) -> Result<Response, AppError> {
    let lib = service(&state)?;
    let caller = lib.authorize(&credentials, Role::Write).await?;
    let name = setup_name(name)?;
    let if_match = match headers.get(header::IF_MATCH) {
        None => None,
        Some(value) => {
            let text = value.to_str().unwrap_or("");
            Some(
                ETag::parse_if_match(text)
                    .map_err(|e| AppError::new(ErrorCode::MalformedIfMatch, e.0))?,
            )
        }
    };
    // A PUT may copy a saved version (`saved`, optionally patched); the caller can
    // write, so it may read it.
    let input = super::saved::input(&state, &credentials, body).await?;
    let put = compute(&state, move |_| {
        let (value, saved) = input.read()?;
        Ok(parse_body::<PutSetupBody>(value)?.validate(&saved)?)
    })
    .await?;
    let new = crate::library::NewVersion {
        setup: put.canonical,
        author: caller.name,
        note: put.note,
        tags: put.tags,
    };
    let meta = match &if_match {
        None => lib.library.create(&name, &new).await?,
        Some(read) => lib.library.append(&name, read, &new).await?,
    };
    let mut response = (StatusCode::CREATED, Json(VersionInfo::from(&meta))).into_response();
    let location = format!(
        "/v1/setups/{}/versions/{}",
        urlencode(&meta.name),
        meta.version
    );
    if let Ok(value) = HeaderValue::from_str(&location) {
        response.headers_mut().insert(header::LOCATION, value);
    }
    Ok(with_etag(response, &meta.etag()))
}

/// A name as a path segment (names have only letters, digits, `-_.` and spaces).
fn urlencode(name: &str) -> String {
    name.replace(' ', "%20")
}

/// Adds and removes tags (role `write`); a tag in both lists is removed.
#[utoipa::path(post, path = "/v1/setups/{name}/tags", tag = "library",
    params(("name" = String, Path, description = "The set-up's name (any case)")),
    request_body = TagsBody,
    responses(
        (status = 200, description = "The tags after", body = SetupTags),
        super::error::LibraryWriteErrors))]
pub async fn tags(
    State(state): State<AppState>,
    credentials: Credentials,
    name: Result<Path<String>, PathRejection>,
    body: JsonBody,
) -> Result<Json<SetupTags>, AppError> {
    let lib = service(&state)?;
    lib.authorize(&credentials, Role::Write).await?;
    let name = setup_name(name)?;
    let (add, remove) = parse_body::<TagsBody>(body.value()?)?.validate()?;
    let tags = lib.library.tag(&name, &add, &remove).await?;
    Ok(Json(SetupTags {
        name: name.to_string(),
        tags,
    }))
}

/// Deletes a set-up (role `admin`): a tombstone, its versions kept; GET then answers
/// 410, PUT 409, until `POST /v1/setups/{name}/restore`.
#[utoipa::path(delete, path = "/v1/setups/{name}", tag = "library",
    params(("name" = String, Path, description = "The set-up's name (any case)")),
    responses(
        (status = 204, description = "Deleted"),
        super::error::LibraryAdminErrors))]
pub async fn delete(
    State(state): State<AppState>,
    credentials: Credentials,
    name: Result<Path<String>, PathRejection>,
) -> Result<StatusCode, AppError> {
    let lib = service(&state)?;
    let caller = lib.authorize(&credentials, Role::Admin).await?;
    let name = setup_name(name)?;
    lib.library.delete(&name, &caller.name).await?;
    Ok(StatusCode::NO_CONTENT)
}

/// Undoes a delete (role `admin`); answers the latest version.
#[utoipa::path(post, path = "/v1/setups/{name}/restore", tag = "library",
    params(("name" = String, Path, description = "The set-up's name (any case)")),
    responses(
        (status = 200, description = "Restored: its latest version", body = VersionInfo),
        super::error::LibraryAdminErrors))]
pub async fn restore(
    State(state): State<AppState>,
    credentials: Credentials,
    name: Result<Path<String>, PathRejection>,
) -> Result<Json<VersionInfo>, AppError> {
    let lib = service(&state)?;
    lib.authorize(&credentials, Role::Admin).await?;
    let name = setup_name(name)?;
    let meta = lib.library.restore(&name).await?;
    Ok(Json(VersionInfo::from(&meta)))
}

/// The fields that differ between two set-ups (role `read`), each a saved version
/// (`"name@3"`, `"name"` for the latest) or a set-up object: by JSON path, both values
/// and the field's unit.
#[utoipa::path(post, path = "/v1/setups/diff", tag = "library",
    request_body = DiffBody,
    responses(
        (status = 200, description = "The differing fields", body = SetupDiff),
        super::error::LibraryReadErrors))]
pub async fn post_diff(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Json<SetupDiff>, AppError> {
    let lib = service(&state)?;
    lib.authorize(&credentials, Role::Read).await?;
    let (a, b) = compute(&state, move |_| {
        Ok(parse_body::<DiffBody>(body.value()?)?.validate()?)
    })
    .await?;
    let a = fetch_side(lib, a).await?;
    let b = fetch_side(lib, b).await?;
    let diffed = compute(&state, move |_| {
        let (a_label, a_value) = side_value(a)?;
        let (b_label, b_value) = side_value(b)?;
        let mut units = std::collections::BTreeMap::new();
        for value in [&a_value, &b_value] {
            // Both are canonical (validated before they were stored or here).
            let setup = from_value(value.clone()).map_err(|e| {
                AppError::internal(format!("a canonical set-up does not read back: {e}"))
            })?;
            units.extend(crate::request::validate::field_units(&setup));
        }
        Ok(SetupDiff {
            a: a_label,
            b: b_label,
            changes: diff(&a_value, &b_value, &units),
        })
    })
    .await?;
    Ok(Json(diffed))
}

/// A diff side with a saved version fetched: `(label, stored text or posted value)`.
enum Side {
    Saved(String, String),
    Posted(serde_json::Value),
}

async fn fetch_side(lib: &LibraryService, side: DiffSide) -> Result<Side, AppError> {
    match side {
        DiffSide::Posted(value) => Ok(Side::Posted(value)),
        DiffSide::Saved(address) => {
            let stored = lib.library.get(&address.name, address.version).await?;
            Ok(Side::Saved(
                format!("{}@{}", stored.meta.name, stored.meta.version),
                stored.setup,
            ))
        }
    }
}

fn side_value(side: Side) -> Result<(String, serde_json::Value), AppError> {
    match side {
        Side::Posted(value) => Ok(("posted".to_owned(), value)),
        Side::Saved(label, text) => {
            let value = serde_json::from_str(&text)
                .map_err(|e| AppError::internal(format!("a stored set-up is not JSON: {e}")))?;
            Ok((label, value))
        }
    }
}

impl From<LibraryError> for AppError {
    fn from(e: LibraryError) -> Self {
        use LibraryError as E;
        let code = match &e {
            E::NotFound(_) => ErrorCode::SetupNotFound,
            E::VersionNotFound { .. } => ErrorCode::VersionNotFound,
            E::Gone(_) => ErrorCode::SetupGone,
            E::Deleted(_) => ErrorCode::SetupDeleted,
            E::NotDeleted(_) => ErrorCode::SetupNotDeleted,
            E::Exists(_) => ErrorCode::PreconditionRequired,
            E::Stale { .. } => ErrorCode::PreconditionFailed,
            E::TooManyTags(n) => {
                return AppError::invalid_input(vec![FieldError::new(
                    "add",
                    format!(
                        "a set-up has at most {} tags, this change leaves {n}",
                        crate::library::name::MAX_TAGS
                    ),
                )]);
            }
            E::TokenExists(_) | E::TokenNotFound(_) | E::Import { .. } | E::NotSqlite => {
                ErrorCode::InvalidInput
            }
            E::NoDataDir | E::Open { .. } | E::Migrate(_) | E::Database(_) => {
                tracing::error!(error = %e, "library database error");
                ErrorCode::LibraryUnavailable
            }
        };
        let mut error = AppError::new(code, e.to_string());
        if let E::Stale { current } = &e {
            error.etag = Some(current.etag().to_string());
        }
        if code == ErrorCode::LibraryUnavailable {
            error = error.with_retry_after(1);
        }
        error
    }
}
