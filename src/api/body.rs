//! Request bodies: the [`JsonBody`] extractor (size limit, JSON syntax, errors as
//! JSON) and [`Fields`], which takes a body object apart field by field and collects
//! every failing field, including the shared `setup` / `preset` choice.

use axum::body::Bytes;
use axum::extract::rejection::{BytesRejection, FailedToBufferBody};
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::request::Parts;
use serde::de::DeserializeOwned;
use serde_json::{Map, Value};

use super::AppState;
use super::error::{AppError, ErrorCode};
use crate::request::{FieldError, Range};
use crate::request::{SetUpError, from_value};
use crate::setup::{Grid, SetUp, StepRange, preset};

/// A request body parsed as JSON. Rejections are [`AppError`]s: 413 `body_too_large`
/// over [`super::Config::max_body_bytes`], 400 `malformed_json` with line and column.
#[derive(Clone, Debug, PartialEq)]
pub struct JsonBody(pub Value);

impl FromRequest<AppState> for JsonBody {
    type Rejection = AppError;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, Self::Rejection> {
        let limit = state.config.max_body_bytes;
        let bytes = Bytes::from_request(req, state)
            .await
            .map_err(|rejection| match rejection {
                BytesRejection::FailedToBufferBody(FailedToBufferBody::LengthLimitError(_)) => {
                    AppError::body_too_large(limit)
                }
                other => AppError::new(ErrorCode::UnreadableBody, other.body_text()),
            })?;
        serde_json::from_slice(&bytes)
            .map(JsonBody)
            .map_err(|err| AppError::malformed_json(err.line(), err.column(), &bare_message(&err)))
    }
}

/// serde_json's message without its " at line L column C" suffix.
fn bare_message(err: &serde_json::Error) -> String {
    let full = err.to_string();
    let suffix = format!(" at line {} column {}", err.line(), err.column());
    match full.strip_suffix(&suffix) {
        Some(message) => message.to_owned(),
        None => full,
    }
}

/// `parent.child`, `parent[k]`, or `parent` when `child` is the root (`.` or empty).
fn join(parent: &str, child: &str) -> String {
    match child {
        "" | "." => parent.to_owned(),
        c if c.starts_with('[') => format!("{parent}{c}"),
        c if parent.is_empty() => c.to_owned(),
        c => format!("{parent}.{c}"),
    }
}

/// The car of a request: a validated set-up and the grid that fills what the request
/// leaves out.
#[derive(Clone, Debug, PartialEq)]
pub struct Car {
    /// The validated set-up (defaults filled).
    pub setup: SetUp,
    /// Default grid: the preset's, or the `formula` preset's for a custom set-up.
    pub default_grid: Grid,
}

/// A body object being taken apart. Each `take_*` removes one member and records its
/// error, if any; [`Fields::finish`] reports them all at once.
#[derive(Debug)]
pub struct Fields {
    members: Map<String, Value>,
    errors: Vec<FieldError>,
}

impl Fields {
    /// Starts on `body`, which must be an object with only the `allowed` members.
    /// Unknown members are recorded as errors (all of them).
    pub fn new(body: Value, allowed: &[&str]) -> Result<Self, AppError> {
        let Value::Object(members) = body else {
            return Err(AppError::invalid_input(vec![FieldError::new(
                "",
                format!(
                    "the request body must be a JSON object, got {}",
                    kind(&body)
                ),
            )]));
        };
        let errors = members
            .keys()
            .filter(|key| !allowed.contains(&key.as_str()))
            .map(|key| {
                FieldError::new(
                    key.as_str(),
                    format!(
                        "unknown field `{key}`, expected one of: {}",
                        allowed.join(", ")
                    ),
                )
            })
            .collect();
        Ok(Self { members, errors })
    }

    /// Records `error`.
    pub fn push(&mut self, error: FieldError) {
        self.errors.push(error);
    }

    /// Records an error at `path`.
    pub fn error(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.errors.push(FieldError::new(path, message));
    }

    /// Whether member `key` is present (and not yet taken).
    pub fn has(&self, key: &str) -> bool {
        self.members.contains_key(key)
    }

    /// Member `key` deserialised as `T`; `None` when absent or wrong (then recorded).
    pub fn take<T: DeserializeOwned>(&mut self, key: &str) -> Option<T> {
        let value = self.members.remove(key)?;
        match serde_path_to_error::deserialize::<_, T>(value) {
            Ok(v) => Some(v),
            Err(err) => {
                let path = join(key, &err.path().to_string());
                self.error(path, bare_message(err.inner()));
                None
            }
        }
    }

    /// Member `key`, a finite number within `range` (else a range error).
    pub fn take_number(&mut self, key: &str, range: &Range) -> Option<f64> {
        let x: f64 = self.take(key)?;
        match range.check(key, x) {
            Ok(x) => Some(x),
            Err(e) => {
                self.errors.push(e);
                None
            }
        }
    }

    /// Member `key`, a list of at most `max_items` `T`s. A longer list is one error,
    /// found before any item is looked at, so a huge list costs no more than a short one.
    pub fn take_list<T: DeserializeOwned>(
        &mut self,
        key: &str,
        max_items: usize,
    ) -> Option<Vec<T>> {
        let list: Vec<T> = self.take(key)?;
        if list.len() > max_items {
            self.error(key, too_many_items(max_items, list.len()));
            return None;
        }
        Some(list)
    }

    /// The length of member `key` when it is an array.
    pub fn array_len(&self, key: &str) -> Option<usize> {
        self.members.get(key)?.as_array().map(Vec::len)
    }

    /// Removes member `key` unread (after an error about it was recorded).
    pub fn discard(&mut self, key: &str) {
        self.members.remove(key);
    }

    /// Member `key`, a `{"from", "to", "step"}` object of numbers.
    pub fn take_range(&mut self, key: &str) -> Option<StepRange> {
        let value = self.members.remove(key)?;
        self.range_from(key, value)
    }

    fn range_from(&mut self, key: &str, value: Value) -> Option<StepRange> {
        let Value::Object(mut members) = value else {
            self.error(
                key,
                format!(
                    "must be an object {{\"from\", \"to\", \"step\"}}, got {}",
                    kind(&value)
                ),
            );
            return None;
        };
        let mut number = |name: &str, errors: &mut Vec<FieldError>| {
            let path = format!("{key}.{name}");
            match members.remove(name) {
                Some(Value::Number(n)) => n.as_f64(),
                Some(other) => {
                    errors.push(FieldError::new(
                        path,
                        format!("must be a number, got {}", kind(&other)),
                    ));
                    None
                }
                None => {
                    errors.push(FieldError::new(path, format!("missing field `{name}`")));
                    None
                }
            }
        };
        let from = number("from", &mut self.errors);
        let to = number("to", &mut self.errors);
        let step = number("step", &mut self.errors);
        for extra in members.keys() {
            self.errors.push(FieldError::new(
                format!("{key}.{extra}"),
                format!("unknown field `{extra}`, expected from, to, step"),
            ));
        }
        Some(StepRange {
            from: from?,
            to: to?,
            step: step?,
        })
    }

    /// Member `key` as a list of numbers, or a `{"from", "to", "step"}` range expanded
    /// to its values (at most `max_values` of them).
    pub fn take_values(&mut self, key: &str, max_values: usize) -> Option<Vec<f64>> {
        match self.members.get(key)? {
            Value::Object(_) => {
                let value = self.members.remove(key)?;
                let range = self.range_from(key, value)?;
                let count = (range.to - range.from) / range.step;
                if !(range.step.is_finite() && range.step > 0.0) {
                    self.error(
                        format!("{key}.step"),
                        format!("must be > 0 (got {})", range.step),
                    );
                    None
                } else if count.is_nan()
                    || count < 0.0
                    || !range.from.is_finite()
                    || !range.to.is_finite()
                {
                    self.error(
                        format!("{key}.to"),
                        format!(
                            "must be finite and ≥ from = {} (got {})",
                            range.from, range.to
                        ),
                    );
                    None
                } else if count >= max_values as f64 {
                    self.error(
                        format!("{key}.step"),
                        format!(
                            "gives more than {max_values} values (got step {})",
                            range.step
                        ),
                    );
                    None
                } else {
                    Some(range.values())
                }
            }
            _ => self.take_list(key, max_values),
        }
    }

    /// The car: exactly one of `setup` (a set-up object; its error paths are prefixed
    /// with `setup.`) and `preset` (an id). An unknown preset id is a 404 at once.
    pub fn take_car(&mut self) -> Result<Option<Car>, AppError> {
        match (self.has("setup"), self.has("preset")) {
            (true, true) => {
                self.error("preset", "give either `setup` or `preset`, not both");
                Ok(None)
            }
            (false, false) => {
                self.error(
                    "setup",
                    "missing: give `setup` (a set-up object) or `preset` (a preset id)",
                );
                Ok(None)
            }
            (false, true) => {
                let Some(id) = self.take::<String>("preset") else {
                    return Ok(None);
                };
                let preset = preset(&id).ok_or_else(|| AppError::unknown_preset(&id))?;
                Ok(Some(Car {
                    setup: preset.setup.clone(),
                    default_grid: preset.grid.clone(),
                }))
            }
            (true, false) => {
                let Some(value) = self.members.remove("setup") else {
                    return Ok(None);
                };
                let setup = match from_value(value) {
                    Ok(setup) => setup,
                    Err(SetUpError::Structure(e)) => {
                        self.push(e.within("setup"));
                        return Ok(None);
                    }
                    Err(SetUpError::Invalid(errors)) => {
                        self.absorb("setup", errors);
                        return Ok(None);
                    }
                    Err(other @ SetUpError::Syntax { .. }) => {
                        // A parsed value cannot have a syntax error; report it anyway.
                        self.error("setup", other.to_string());
                        return Ok(None);
                    }
                };
                let formula = preset("formula")
                    .ok_or_else(|| AppError::internal("the formula preset is missing"))?;
                Ok(Some(Car {
                    setup,
                    default_grid: formula.grid.clone(),
                }))
            }
        }
    }

    /// Member `key` as an array of objects, each taken apart by `each` on a
    /// [`Fields`] of its own with the `allowed` members; their errors are recorded
    /// here with paths prefixed `key[k]`. `None` when absent or not an array (recorded).
    pub fn take_each<T>(
        &mut self,
        key: &str,
        allowed: &[&str],
        mut each: impl FnMut(&mut Fields) -> Result<Option<T>, AppError>,
    ) -> Result<Option<Vec<T>>, AppError> {
        let Some(value) = self.members.remove(key) else {
            return Ok(None);
        };
        let Value::Array(items) = value else {
            self.error(key, format!("must be an array, got {}", kind(&value)));
            return Ok(None);
        };
        let mut out = Vec::with_capacity(items.len());
        for (k, item) in items.into_iter().enumerate() {
            let prefix = format!("{key}[{k}]");
            let mut sub = match Fields::new(item, allowed) {
                Ok(sub) => sub,
                Err(e) => {
                    self.absorb(&prefix, e.fields);
                    continue;
                }
            };
            let taken = each(&mut sub)?;
            self.absorb(&prefix, std::mem::take(&mut sub.errors));
            out.extend(taken);
        }
        Ok(Some(out))
    }

    /// Records `errors` found inside member `prefix` (`""` for the body itself).
    pub fn absorb(&mut self, prefix: &str, errors: Vec<FieldError>) {
        self.errors
            .extend(errors.into_iter().map(|e| e.within(prefix)));
    }

    /// All errors recorded so far, as one 422 `invalid_input`, or `Ok`.
    pub fn check(&self) -> Result<(), AppError> {
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(AppError::invalid_input(self.errors.clone()))
        }
    }
}

/// The message of a list over its `maxItems`.
pub fn too_many_items(max_items: usize, got: usize) -> String {
    format!("must have at most {max_items} items (got {got})")
}

/// The query string of a request deserialised as `T`. Rejections are [`AppError`]s
/// (422 `invalid_input` naming the parameter), never axum's plain-text answers.
#[derive(Clone, Debug, PartialEq)]
pub struct Query<T>(pub T);

impl<T: DeserializeOwned, S: Send + Sync> FromRequestParts<S> for Query<T> {
    type Rejection = AppError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, Self::Rejection> {
        let query = parts.uri.query().unwrap_or_default();
        let deserializer =
            serde_urlencoded::Deserializer::new(form_urlencoded::parse(query.as_bytes()));
        serde_path_to_error::deserialize(deserializer)
            .map(Query)
            .map_err(|err| {
                let message = err.inner().to_string();
                let path = crate::request::parse::field_path(&err.path().to_string(), &message);
                AppError::invalid_input(vec![FieldError::new(path, message)])
            })
    }
}

/// The JSON kind of a value, for messages.
fn kind(value: &Value) -> &'static str {
    match value {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}
