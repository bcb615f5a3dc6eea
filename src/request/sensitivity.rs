//! The fields of `/v1/sensitivity` (model.md section 15): which set-up fields have
//! derivatives, by JSON path.

use serde_json::Value;

use crate::map::sensitivity::Field;
use crate::setup::SetUp;

/// Every numeric field of `setup` after its defaults are filled, by JSON path in
/// document order: the default list of a sensitivity request. Fields left null (rigid
/// tyres, an infinite camber arm) are skipped, and so is a Magic Formula tyre's
/// object (its pressure and λ scalings are not differentiated yet).
pub fn default_fields(setup: &SetUp) -> Vec<Field> {
    fn walk(value: &Value, prefix: &str, out: &mut Vec<Field>) {
        match value {
            Value::Object(members) => {
                if prefix.ends_with("tire")
                    && members.get("model").and_then(Value::as_str) == Some("magic_formula")
                {
                    return;
                }
                for (name, member) in members {
                    walk(member, &super::rules::join(prefix, name), out);
                }
            }
            Value::Number(n) => {
                if let Some(value) = n.as_f64() {
                    out.push(Field {
                        path: prefix.to_owned(),
                        value,
                    });
                }
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    if let Ok(value) = serde_json::to_value(setup) {
        walk(&value, "", &mut out);
    }
    out
}
