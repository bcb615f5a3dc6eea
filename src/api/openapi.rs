//! The OpenAPI 3.1 document, generated from the handlers' annotations and the
//! types' doc comments (which give every unit). `openapi.yaml` at the repository root
//! is this document; a test fails when they drift (`cargo run -- openapi > openapi.yaml`
//! regenerates it).

use std::sync::LazyLock;

use utoipa::{OpenApi, ToSchema};

use super::error::{ErrorBody, ErrorCode, ErrorDetail};
use crate::request::FieldError;

/// The document's fixed part; paths and schemas are added by the router.
#[derive(OpenApi)]
#[openapi(
    info(
        title = "gripmap",
        description = "Maps of Achievable Performance (MAP) and handling surfaces of race cars: \
            steady-state cornering of a double-track model over a grid of speeds and steer angles. \
            SI units everywhere; angles in degrees where the name ends in `_deg`.",
        license(name = "MIT")
    ),
    components(schemas(ErrorBody, ErrorCode, FieldError, super::cache::CacheStatus)),
    tags(
        (name = "maps", description = "MAPs, comparisons and single steady states"),
        (name = "presets", description = "The built-in cars"),
        (name = "analysis", description = "Closed-form set-up analysis and telemetry channels"),
        (name = "service", description = "Health of the service"),
        (name = "library", description = "Saved, versioned set-ups (bearer tokens once any exist)")
    )
)]
pub struct ApiDoc;

/// The document, built once.
pub fn document() -> &'static utoipa::openapi::OpenApi {
    static DOCUMENT: LazyLock<utoipa::openapi::OpenApi> = LazyLock::new(|| {
        let mut doc = super::routes().split_for_parts().1;
        crate::request::apply_bounds(&mut doc);
        doc
    });
    &DOCUMENT
}

/// The document as YAML, built once.
pub fn yaml() -> &'static str {
    static YAML: LazyLock<String> = LazyLock::new(|| {
        document()
            .to_yaml()
            .unwrap_or_else(|e| format!("# the OpenAPI document could not be written: {e}\n"))
    });
    &YAML
}

/// The document as JSON, built once.
pub fn json() -> &'static str {
    static JSON: LazyLock<String> = LazyLock::new(|| {
        document().to_json().unwrap_or_else(|e| {
            serde_json::json!({"error": format!("the OpenAPI document could not be written: {e}")})
                .to_string()
        })
    });
    &JSON
}

/// One line of an NDJSON stream: exactly one member is present.
#[derive(ToSchema)]
#[allow(dead_code)]
pub struct StreamLine {
    /// Lines finished so far (`done`) of `total`, as they finish.
    pub progress: Option<Progress>,
    /// The final result: the body of the plain endpoint (`/v1/map`, `/v1/compare`,
    /// `/v1/sweep` or `/v1/ymd`).
    pub result: Option<serde_json::Value>,
    /// The final error, when the computation stopped (e.g. `deadline_exceeded`).
    pub error: Option<ErrorDetail<'static>>,
}

/// Progress of a streamed computation, in constant-speed lines.
#[derive(ToSchema)]
#[allow(dead_code)]
pub struct Progress {
    /// Lines finished.
    pub done: u64,
    /// Lines in all.
    pub total: u64,
}

/// `GET /healthz`.
#[derive(serde::Serialize, ToSchema)]
pub struct Health {
    /// Always `ok`.
    pub status: &'static str,
    /// The gripmap version.
    pub version: &'static str,
    /// Compute jobs running now.
    pub in_flight: usize,
    /// Compute jobs waiting for a slot now.
    pub queued: usize,
    /// Jobs stopped because their client went away or their deadline passed.
    pub cancelled_total: u64,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// B.10: every code the server can send is documented, at its status, on the
    /// operations that send it; the router's own 404 and 405 are documented in the
    /// `ErrorCode` schema, which lists every code.
    #[test]
    fn every_error_code_is_documented_at_its_status() {
        let doc = serde_json::to_value(document()).expect("serialisable");
        let listed = &doc["components"]["schemas"]["ErrorCode"]["enum"];
        let all: Vec<&str> = ErrorCode::ALL.iter().map(|c| c.as_str()).collect();
        assert_eq!(listed, &serde_json::json!(all));
        let routed = [ErrorCode::NotFound, ErrorCode::MethodNotAllowed];
        for code in ErrorCode::ALL.iter().filter(|c| !routed.contains(c)) {
            let status = code.status().as_u16().to_string();
            let documented = doc["paths"]
                .as_object()
                .expect("paths")
                .values()
                .flat_map(|item| item.as_object().expect("path item").values())
                .filter_map(|operation| operation["responses"][&status]["description"].as_str())
                .any(|d| d.contains(&format!("`{code}`")));
            assert!(
                documented,
                "`{code}` is documented at {status} on no operation"
            );
        }
    }

    #[test]
    fn every_route_is_documented() {
        let doc = document();
        for path in [
            "/v1/setup/analyze",
            "/v1/kinematics",
            "/healthz",
            "/v1/presets",
            "/v1/presets/{id}",
            "/v1/presets/{id}/map",
            "/v1/map",
            "/v1/map/stream",
            "/v1/solve",
            "/v1/compare",
            "/v1/compare/stream",
            "/v1/sweep",
            "/v1/sweep/stream",
            "/v1/ymd",
            "/v1/ymd/stream",
            "/v1/sensitivity",
            "/v1/limits",
        ] {
            assert!(doc.paths.paths.contains_key(path), "{path} documented");
        }
    }

    #[test]
    fn openapi_yaml_at_the_root_is_the_generated_document() {
        let committed = include_str!("../../openapi.yaml");
        assert!(
            committed == yaml(),
            "openapi.yaml is out of date: regenerate it with `cargo run -- openapi > openapi.yaml`"
        );
    }
}
