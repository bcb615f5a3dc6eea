//! `{"saved": "name@3"}` in a compute body (issue 13): the saved versions a body
//! names are fetched here, on the async side and before the job, so that the job
//! validates the body with them at hand ([`crate::request::saved`]).
//!
//! A body whose bytes cannot name one (no `saved`, no `\u` escape) is read in the
//! job as before: one pool job, nothing else. Any other is read into JSON on the pool
//! first; if it names saved versions, the caller must be allowed to read the library
//! ([`super::access`], role `read`), and each distinct address is fetched once, its
//! refusal (404, 410) naming the address and the members that wrote it.

use serde::Serialize;
use serde_json::Value;

use super::access::Credentials;
use super::body::JsonBody;
use super::cache::{CacheKey, rest_bytes};
use super::error::AppError;
use super::{AppState, compute};
use crate::library::{Address, Role, StoredVersion};
use crate::request::FieldError;
use crate::request::saved::{
    SavedRef, SavedSetUps, SavedVersion, may_name_saved, same_address, saved_members,
};

/// A compute body on its way to the job.
#[derive(Debug)]
pub enum Input {
    /// Not read yet, and naming no saved version.
    Raw(JsonBody),
    /// Read, with the saved versions it names fetched.
    Read(Value, Vec<(Address, StoredVersion)>),
}

impl Input {
    /// In the job: the body as JSON and the saved versions it names.
    ///
    /// # Errors
    /// 400 `malformed_json`; 500 for a stored version that is not JSON.
    pub fn read(self) -> Result<(Value, SavedSetUps), AppError> {
        match self {
            Input::Raw(body) => Ok((body.value()?, SavedSetUps::default())),
            Input::Read(value, fetched) => {
                let mut saved = SavedSetUps::default();
                for (asked, stored) in fetched {
                    let setup = serde_json::from_str(&stored.setup).map_err(|e| {
                        AppError::internal(format!("a stored set-up is not JSON: {e}"))
                    })?;
                    let id = SavedRef {
                        name: stored.meta.name.clone(),
                        version: stored.meta.version,
                        etag: stored.meta.etag().to_string(),
                    };
                    saved.insert(asked, SavedVersion { id, setup });
                }
                Ok((value, saved))
            }
        }
    }
}

/// The body of a compute request with the saved versions it names fetched (none for
/// most bodies, which stay unread).
///
/// # Errors
/// 400 `malformed_json`; 401, 403, 429 as for a library read; 404
/// `setup_not_found` / `version_not_found`, 410 `setup_gone`, naming the address and
/// the members; 503 `library_unavailable` (or `queue_full`).
pub async fn input(
    state: &AppState,
    credentials: &Credentials,
    body: JsonBody,
) -> Result<Input, AppError> {
    Ok(fetch(state, credentials, body, None).await?.0)
}

/// [`input`], with the key of `route`'s answer in the MAP cache when the body names
/// saved versions and the server has a cache ([`super::cache`]): the key's canonical
/// JSON is written in the same pool job that reads the body. The same refusals, in
/// the same order, whether or not the answer is cached.
///
/// # Errors
/// As [`input`].
pub async fn cacheable_input(
    state: &AppState,
    credentials: &Credentials,
    body: JsonBody,
    route: &'static str,
) -> Result<(Input, Option<CacheKey>), AppError> {
    let route = state.map_cache.is_some().then_some(route);
    fetch(state, credentials, body, route).await
}

/// [`input`], and `route`'s cache key when asked for.
async fn fetch(
    state: &AppState,
    credentials: &Credentials,
    body: JsonBody,
    route: Option<&'static str>,
) -> Result<(Input, Option<CacheKey>), AppError> {
    if !may_name_saved(&body.0) {
        return Ok((Input::Raw(body), None));
    }
    let (value, members, rest) = compute(state, move |_| {
        let value = body.value()?;
        let members = saved_members(&value);
        let rest = match route {
            Some(_) if !members.is_empty() => Some(rest_bytes(&value)?),
            _ => None,
        };
        Ok((value, members, rest))
    })
    .await?;
    if members.is_empty() {
        return Ok((Input::Read(value, Vec::new()), None));
    }
    let lib = super::library::service(state)?;
    lib.authorize(credentials, Role::Read).await?;
    let mut fetched: Vec<(Address, StoredVersion)> = Vec::new();
    for (_, address) in &members {
        if fetched.iter().any(|(a, _)| same_address(a, address)) {
            continue;
        }
        let stored = lib
            .library
            .get(&address.name, address.version)
            .await
            .map_err(|e| naming(AppError::from(e), address, &members))?;
        fetched.push((address.clone(), stored));
    }
    let key = route
        .zip(rest)
        .and_then(|(route, rest)| CacheKey::new(route, rest, &members, &fetched));
    Ok((Input::Read(value, fetched), key))
}

/// A refusal to read `address`, its message and fields naming it and every member
/// that wrote it (`entries[1].saved`).
fn naming(mut error: AppError, address: &Address, members: &[(String, Address)]) -> AppError {
    error.message = format!("saved set-up {address}: {}", error.message);
    error.fields = members
        .iter()
        .filter(|(_, a)| same_address(a, address))
        .map(|(path, _)| FieldError::new(path.clone(), error.message.clone()))
        .collect();
    error
}

/// The `provenance` of a result that has none of its own: the saved version it was
/// computed from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, utoipa::ToSchema)]
pub struct SavedProvenance {
    /// The saved version the set-up is (or was patched from).
    pub saved: SavedRef,
}

impl SavedProvenance {
    /// The provenance of a result computed from `saved`, if from a saved version.
    pub fn of(saved: Option<SavedRef>) -> Option<Self> {
        saved.map(|saved| Self { saved })
    }
}

/// A result whose own type has no provenance, with `provenance` naming the saved
/// version it was computed from (absent for a posted set-up or a preset: the
/// answer is then the result alone, as before).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WithProvenance<T: utoipa::ToSchema> {
    /// The result.
    #[serde(flatten)]
    pub result: T,
    /// The saved version the result was computed from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub provenance: Option<SavedProvenance>,
}

/// `allOf: [T, {provenance}]`, with `T` by reference (a derive would copy its whole
/// schema into each use).
impl<T: utoipa::ToSchema> utoipa::PartialSchema for WithProvenance<T> {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::Ref;
        use utoipa::openapi::schema::{AllOfBuilder, ObjectBuilder};
        let provenance =
            ObjectBuilder::new().property("provenance", Ref::from_schema_name("SavedProvenance"));
        AllOfBuilder::new()
            .item(Ref::from_schema_name(T::name()))
            .item(provenance)
            .description(Some(format!(
                "{}, with the saved version it was computed from",
                T::name()
            )))
            .into()
    }
}

impl<T: utoipa::ToSchema> utoipa::ToSchema for WithProvenance<T> {
    fn name() -> std::borrow::Cow<'static, str> {
        format!("{}WithProvenance", T::name()).into()
    }

    fn schemas(
        schemas: &mut Vec<(
            String,
            utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>,
        )>,
    ) {
        use utoipa::PartialSchema;
        schemas.push((T::name().into_owned(), T::schema()));
        T::schemas(schemas);
        schemas.push((
            SavedProvenance::name().into_owned(),
            SavedProvenance::schema(),
        ));
        SavedProvenance::schemas(schemas);
    }
}

impl<T: utoipa::ToSchema> WithProvenance<T> {
    /// `result`, computed from `saved` when that is a saved version.
    pub fn new(result: T, saved: Option<SavedRef>) -> Self {
        Self {
            result,
            provenance: SavedProvenance::of(saved),
        }
    }
}

#[cfg(test)]
mod tests {
    use serde_json::Value;

    /// Every body that takes a car documents `saved` with the address rule, as a third
    /// choice beside `setup` and `preset`; every compute route that takes one documents
    /// the library's refusals.
    #[test]
    fn saved_is_in_the_document_wherever_a_car_is() {
        let doc = serde_json::to_value(crate::api::openapi::document()).expect("JSON");
        let pattern = crate::request::library::address_pattern();
        for body in [
            "MapBody",
            "SolveBody",
            "AnalyzeBody",
            "CompareEntry",
            "SweepBody",
            "YmdBody",
            "SensitivityBody",
            "SimulateBody",
            "FrequencyResponseBody",
            "PutSetupBody",
        ] {
            let schema = &doc["components"]["schemas"][body]["allOf"];
            assert_eq!(
                schema[0]["properties"]["saved"]["pattern"], pattern,
                "{body}"
            );
            let choices = schema[1]["oneOf"].as_array().expect("a car choice");
            let saved: Vec<&Value> = choices
                .iter()
                .filter(|c| c["required"] == serde_json::json!(["saved"]))
                .collect();
            assert_eq!(saved.len(), 1, "{body}");
            assert_eq!(
                saved[0]["properties"]["saved"]["pattern"], pattern,
                "{body}"
            );
        }
        for route in [
            "/v1/map",
            "/v1/map/stream",
            "/v1/compare",
            "/v1/compare/stream",
            "/v1/solve",
            "/v1/setup/analyze",
            "/v1/sweep",
            "/v1/sweep/stream",
            "/v1/ymd",
            "/v1/ymd/stream",
            "/v1/sensitivity",
            "/v1/simulate",
            "/v1/frequency-response",
        ] {
            let responses = &doc["paths"][route]["post"]["responses"];
            for status in ["401", "403", "404", "410", "422", "503"] {
                assert!(responses[status].is_object(), "{route} {status}");
            }
            let not_found = responses["404"]["description"].as_str().unwrap_or("");
            assert!(not_found.contains("version_not_found"), "{route}");
        }
    }
}
