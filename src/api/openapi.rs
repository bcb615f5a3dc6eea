//! The OpenAPI 3.1 document, generated from the handlers' annotations and the
//! types' doc comments (which give every unit). `openapi.yaml` at the repository root
//! is this document; a test fails when they drift (`cargo run -- openapi > openapi.yaml`
//! regenerates it).

use std::sync::LazyLock;

use serde::Deserialize;
use utoipa::{OpenApi, ToSchema};

use super::error::{ErrorBody, ErrorCode, ErrorDetail};
use crate::request::FieldError;
use crate::setup::{SetUp, StepRange};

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
    components(schemas(ErrorBody, ErrorCode, FieldError)),
    tags(
        (name = "maps", description = "MAPs, comparisons and single steady states"),
        (name = "presets", description = "The built-in cars"),
        (name = "analysis", description = "Closed-form set-up analysis and telemetry channels"),
        (name = "service", description = "Health of the service")
    )
)]
pub struct ApiDoc;

/// The document, built once.
pub fn document() -> &'static utoipa::openapi::OpenApi {
    static DOCUMENT: LazyLock<utoipa::openapi::OpenApi> = LazyLock::new(|| {
        let mut doc = super::routes().split_for_parts().1;
        crate::request::setup_rules::apply_bounds(&mut doc);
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

/// Forward speeds, m/s: a list, or evenly spaced values.
#[derive(Deserialize, ToSchema)]
#[serde(untagged)]
#[allow(dead_code)]
pub enum Speeds {
    /// Speeds in m/s, strictly increasing, each in (0, 150].
    List(Vec<f64>),
    /// `from`, `from + step`, … up to `to`, m/s.
    Range(StepRange),
}

/// Body of `POST /v1/map`. Give exactly one of `setup` and `preset`; every grid member
/// defaults to the preset's grid (the `formula` grid for a custom set-up).
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct MapBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id (`formula`, `gp2`, `fsae`, `road`).
    pub preset: Option<String>,
    /// Speeds of the constant-speed lines, m/s.
    pub speeds: Option<Speeds>,
    /// Road-wheel steer grid of the constant-speed lines, deg (0 ≤ from < to ≤ 45).
    pub steer_deg: Option<StepRange>,
    /// Road-wheel steer of the constant-steer lines, deg; default every whole degree
    /// of the steer range.
    pub steer_lines_deg: Option<Vec<f64>>,
    /// Levels of the constant-lateral-acceleration lines, m/s², each in (0, 100].
    pub ay_levels: Option<Vec<f64>>,
    /// Pseudo longitudinal acceleration a_x^p, m/s², −5…5 (+0.5 power-on, −0.5
    /// power-off); default 0.
    pub longitudinal_acceleration: Option<f64>,
    /// Include per-wheel loads, slips and forces in the line columns; default false.
    pub wheels: Option<bool>,
}

/// Body of `POST /v1/solve`: a car, a speed, and exactly one of `delta_deg` and `ay`.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct SolveBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// Forward speed, m/s, in (0, 150].
    pub u: f64,
    /// Road-wheel steer δ, deg, −45…45 (negative: a right turn).
    pub delta_deg: Option<f64>,
    /// Lateral acceleration ã_y = u r, m/s², 0 < |ay| ≤ 100 (negative: a right turn).
    pub ay: Option<f64>,
    /// Pseudo longitudinal acceleration a_x^p, m/s², −5…5; default 0.
    pub longitudinal_acceleration: Option<f64>,
}

/// One entry of a comparison: a car and its condition.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct CompareEntry {
    /// Label, 1–60 characters; default `A`, `B`, … by position.
    pub label: Option<String>,
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// Pseudo longitudinal acceleration a_x^p of this entry, m/s², −5…5; default 0.
    pub longitudinal_acceleration: Option<f64>,
}

/// Body of `POST /v1/compare`: 2 to 6 entries on one grid; the first is the
/// baseline. Grid members default to the first entry's preset grid.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct CompareBody {
    /// The cars compared, the baseline first.
    pub entries: Vec<CompareEntry>,
    /// Speeds of the constant-speed lines, m/s.
    pub speeds: Option<Speeds>,
    /// Road-wheel steer grid, deg.
    pub steer_deg: Option<StepRange>,
    /// Road-wheel steer of the constant-steer lines, deg.
    pub steer_lines_deg: Option<Vec<f64>>,
    /// Levels of the constant-lateral-acceleration lines, m/s².
    pub ay_levels: Option<Vec<f64>>,
    /// Include per-wheel data in the line columns; default false.
    pub wheels: Option<bool>,
}

/// Body of `POST /v1/setup/analyze`: a car, optional speeds and optionally one of a
/// lateral acceleration and a lateral force (at G, split between the axles as the
/// static weight is, N_X = 0).
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct AnalyzeBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// Speeds for the aerodynamic loads, m/s.
    pub speeds: Option<Vec<f64>>,
    /// The same in km/h (merged with `speeds`).
    pub speeds_kmh: Option<Vec<f64>>,
    /// Lateral acceleration a_y, m/s² (Y = m a_y).
    pub lateral_acceleration: Option<f64>,
    /// Lateral force Y at G, N.
    pub lateral_force: Option<f64>,
}

/// Body of a JSON `POST /v1/kinematics`: equal-length columns in time order, and
/// options.
#[derive(Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct KinematicsBody {
    /// Time t, s, strictly increasing.
    pub t: Vec<f64>,
    /// Forward speed u of G, m/s.
    pub u: Vec<f64>,
    /// Measured vehicle slip angle β̂, deg.
    pub beta_hat_deg: Vec<f64>,
    /// Yaw rate r, rad/s.
    pub r: Vec<f64>,
    /// Longitudinal acceleration a_x of G (vehicle frame), m/s².
    pub ax: Vec<f64>,
    /// Lateral acceleration a_y of G (vehicle frame), m/s².
    pub ay: Vec<f64>,
    /// Front wheel steer, deg (optional).
    pub delta_deg: Option<Vec<f64>>,
    /// Yaw acceleration ṙ, rad/s² (optional; estimated when absent).
    pub r_dot: Option<Vec<f64>>,
    /// Mass m, kg, for x_N.
    pub mass: Option<f64>,
    /// Yaw inertia J_z, kg m², for x_N.
    pub yaw_inertia: Option<f64>,
    /// Window of the ṙ estimate, s (default 0.1).
    pub r_dot_window_s: Option<f64>,
}

/// One line of an NDJSON stream: exactly one member is present.
#[derive(ToSchema)]
#[allow(dead_code)]
pub struct StreamLine {
    /// Lines finished so far (`done`) of `total`, as they finish.
    pub progress: Option<Progress>,
    /// The final result: the body of the plain endpoint (`/v1/map` or `/v1/compare`).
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
    use std::collections::BTreeSet;

    fn properties(schema: &str) -> BTreeSet<String> {
        let doc = serde_json::to_value(document()).expect("serialisable");
        doc["components"]["schemas"][schema]["properties"]
            .as_object()
            .unwrap_or_else(|| panic!("{schema} has properties"))
            .keys()
            .cloned()
            .collect()
    }

    fn members(list: &[&str]) -> BTreeSet<String> {
        list.iter().map(|s| (*s).to_owned()).collect()
    }

    /// The documented bodies are exactly what the parsers accept.
    #[test]
    fn documented_request_bodies_match_the_parsers() {
        assert_eq!(properties("MapBody"), members(super::super::map::MEMBERS));
        assert_eq!(
            properties("SolveBody"),
            members(super::super::solve::MEMBERS)
        );
        assert_eq!(
            properties("CompareBody"),
            members(super::super::compare::MEMBERS)
        );
        assert_eq!(
            properties("CompareEntry"),
            members(super::super::compare::ENTRY_MEMBERS)
        );
        assert_eq!(
            properties("AnalyzeBody"),
            members(super::super::analysis::ANALYZE_MEMBERS)
        );
        assert_eq!(
            properties("KinematicsBody"),
            members(super::super::analysis::KINEMATICS_MEMBERS)
        );
    }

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
            "/v1/map",
            "/v1/map/stream",
            "/v1/solve",
            "/v1/compare",
            "/v1/compare/stream",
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
