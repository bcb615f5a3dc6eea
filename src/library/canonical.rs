//! A set-up's canonical form, what a version stores: the validated set-up serialised
//! (defaults filled) with every built-in reference replaced by its content, so a
//! version never changes meaning when the built-ins change. A preset is already
//! resolved by the request layer (a body's `preset` + `patch` becomes a `SetUp`); a
//! built-in tyre's `tir_id` becomes the file's text in `tir` (its `tir_sha256` stays,
//! so reading the version back checks the text).

use serde_json::Value;

use crate::model::tyre::library as builtin_tyres;
use crate::setup::SetUp;

/// Largest stored set-up, bytes of canonical JSON text.
pub const MAX_VERSION_BYTES: usize = 1 << 20;

/// Why a set-up has no canonical form to store.
#[derive(Debug, thiserror::Error)]
pub enum CanonicalError {
    /// Larger than [`MAX_VERSION_BYTES`].
    #[error(
        "the set-up is {bytes} bytes in canonical form (built-in tyres included as text), \
         more than the {MAX_VERSION_BYTES} a version may hold"
    )]
    TooLarge {
        /// Its size, bytes.
        bytes: usize,
    },
    /// A `tir_id` the built-ins do not know (a validated set-up cannot have one).
    #[error("unknown built-in tyre {0:?}")]
    UnknownTyre(String),
    /// Serialisation failed (a validated set-up always serialises).
    #[error("serialising the set-up: {0}")]
    Serialise(#[from] serde_json::Error),
}

/// The canonical JSON text of a validated set-up.
///
/// # Errors
/// [`CanonicalError::TooLarge`] above 1 MiB.
pub fn canonical_json(setup: &SetUp) -> Result<String, CanonicalError> {
    let mut value = serde_json::to_value(setup)?;
    inline_builtin_tyres(&mut value)?;
    let text = serde_json::to_string(&value)?;
    if text.len() > MAX_VERSION_BYTES {
        return Err(CanonicalError::TooLarge { bytes: text.len() });
    }
    Ok(text)
}

/// Replaces `"tir_id": id` by `"tir": text` in every Magic Formula tyre object.
fn inline_builtin_tyres(value: &mut Value) -> Result<(), CanonicalError> {
    match value {
        Value::Object(members) => {
            let is_mf = members.get("model").and_then(Value::as_str) == Some("magic_formula");
            if is_mf && let Some(Value::String(id)) = members.remove("tir_id") {
                let tyre = builtin_tyres::get(&id).ok_or(CanonicalError::UnknownTyre(id))?;
                members.insert("tir".to_owned(), Value::String(tyre.tir.to_owned()));
            }
            members.values_mut().try_for_each(inline_builtin_tyres)
        }
        Value::Array(items) => items.iter_mut().try_for_each(inline_builtin_tyres),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::request::from_value;
    use crate::setup::{TyreModel, preset};
    use serde_json::json;

    fn formula() -> SetUp {
        preset("formula").expect("formula preset").setup.clone()
    }

    #[test]
    fn a_plain_set_up_reads_back_equal() {
        let text = canonical_json(&formula()).unwrap();
        let back = from_value(serde_json::from_str(&text).unwrap()).unwrap();
        assert_eq!(back, formula());
        assert_eq!(
            canonical_json(&back).unwrap(),
            text,
            "canonical form is a fixed point"
        );
    }

    #[test]
    fn a_built_in_tyre_is_stored_as_its_text() {
        let mut value = serde_json::to_value(formula()).unwrap();
        value["rear"]["tire"] = json!({"model": "magic_formula", "tir_id": "mf61_sample"});
        let setup = from_value(value).unwrap();
        let text = canonical_json(&setup).unwrap();
        let stored: Value = serde_json::from_str(&text).unwrap();
        let tyre = &stored["rear"]["tire"];
        assert!(tyre.get("tir_id").is_none(), "{tyre}");
        let builtin = builtin_tyres::get("mf61_sample").unwrap();
        assert_eq!(tyre["tir"], builtin.tir);
        // Read back, it is the same tyre: same file hash, same model.
        let back = from_value(stored).unwrap();
        let (TyreModel::MagicFormula(a), TyreModel::MagicFormula(b)) =
            (&back.rear.tyre, &setup.rear.tyre)
        else {
            panic!("both are MF tyres");
        };
        assert_eq!(a.fields().tir_sha256, b.fields().tir_sha256);
        assert_eq!(
            a.fields().tir_sha256.as_deref(),
            Some(crate::request::tyre::sha256_hex(builtin.tir).as_str())
        );
    }

    #[test]
    fn a_set_up_over_one_mebibyte_is_refused() {
        let builtin = builtin_tyres::get("mf61_sample").unwrap();
        let padded = format!(
            "{}\n{}",
            builtin.tir,
            "$ padding line of a tyre file\n".repeat(40_000)
        );
        let mut value = serde_json::to_value(formula()).unwrap();
        value["rear"]["tire"] = json!({"model": "magic_formula", "tir": padded});
        let setup = from_value(value).unwrap();
        match canonical_json(&setup) {
            Err(CanonicalError::TooLarge { bytes }) => assert!(bytes > MAX_VERSION_BYTES),
            other => panic!("expected too large, got {other:?}"),
        }
    }
}
