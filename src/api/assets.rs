//! The browser page: every file of `static/`, served by memory-serve, so that
//! `cargo run --release` serves a working page from any directory, with no internet
//! access (Plotly is vendored). Adding a file to `static/` needs no change here.
//!
//! `GET /` is `static/index.html`; `GET /static/{path}` is `static/{path}`. A release
//! build embeds the files, brotli-compressed at compile time (`build.rs`), and makes
//! a gzip copy at start; a debug build reads them from disk at each request. Each
//! file goes out with its type, a strong `ETag` (answering `If-None-Match` with 304)
//! and, for a text file, in brotli or gzip as the client's `Accept-Encoding` prefers
//! (the compression layer leaves an encoded body alone). The page's own files are
//! revalidated on every load; vendored files (`static/vendor/`, asked for with their
//! version in the query string) are cached for a year.

use axum::Router;
use axum::extract::{OriginalUri, Request};
use axum::http::{HeaderValue, Method, StatusCode, header};
use axum::middleware::{self, Next};
use axum::response::IntoResponse;
use axum::response::Response;
use memory_serve::CacheControl;

use super::error::{AppError, ErrorCode};

/// Where the vendored files are, inside `static/`.
const VENDOR: &str = "/vendor/";

/// Routes of the page's files: `/` and `/static/...`.
pub fn routes<S: Clone + Send + Sync + 'static>() -> Router<S> {
    // `into_router` leaks the files' bytes on purpose (they live as long as the
    // process): it is called once per `app`.
    let files: Router = memory_serve::load!()
        .index_file(Some("/index.html"))
        // On in debug builds too, so the tests see what a release serves.
        .enable_brotli(true)
        .enable_gzip(true)
        .html_cache_control(CacheControl::NoCache)
        .cache_control(CacheControl::NoCache)
        .into_router()
        .layer(middleware::from_fn(by_path))
        .fallback(not_found)
        .method_not_allowed_fallback(method_not_allowed);
    Router::new()
        .route_service("/", files.clone())
        .nest_service("/static", files)
}

/// What depends on where a file is: `/static/` (which reaches the files' `/`, the
/// page) is no file; a vendored file is cached for a year (the page asks for it with
/// its version in the query, so a new version is a new URL).
async fn by_path(OriginalUri(original): OriginalUri, request: Request, next: Next) -> Response {
    if request.uri().path() == "/" && original.path() != "/" {
        return not_found(OriginalUri(original)).await.into_response();
    }
    let vendored = request.uri().path().starts_with(VENDOR);
    let mut response = next.run(request).await;
    if vendored && response.status() == StatusCode::OK {
        response.headers_mut().insert(
            header::CACHE_CONTROL,
            HeaderValue::from_static("public, max-age=31536000, immutable"),
        );
    }
    response
}

/// No such file: 404 `not_found`, naming the path as requested.
async fn not_found(OriginalUri(uri): OriginalUri) -> AppError {
    AppError::not_found(uri.path())
}

/// A file with another method than GET or HEAD: 405 `method_not_allowed`.
async fn method_not_allowed(method: Method, OriginalUri(uri): OriginalUri) -> AppError {
    AppError::new(
        ErrorCode::MethodNotAllowed,
        format!(
            "{method} is not allowed on {}; files are read with GET",
            uri.path()
        ),
    )
}
