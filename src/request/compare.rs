//! The body of `/v1/compare`: 2 to 6 entries (a label, a set-up, a_x^p) on one grid,
//! validated, with the solve count of all entries checked.

use super::map::{GridParts, check_solve_count, default_grid, take_longitudinal_acceleration};
use super::{Fields, RequestError};
use crate::map::MapRequest;

/// Members a compare request may have.
pub const MEMBERS: &[&str] = &[
    "entries",
    "speeds",
    "steer_deg",
    "steer_lines_deg",
    "ay_levels",
    "wheels",
];
/// Members of one entry.
pub const ENTRY_MEMBERS: &[&str] = &[
    "label",
    "setup",
    "preset",
    "patch",
    "longitudinal_acceleration",
];
/// Entries a comparison may have: a baseline and up to five others.
pub const ENTRIES: std::ops::RangeInclusive<usize> = 2..=6;
/// Longest label, characters.
pub const MAX_LABEL: usize = 60;

/// One validated entry of a comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct ComparisonEntry {
    /// Its label, 1–60 characters.
    pub label: String,
    /// Its set-up, the shared grid and its own a_x^p.
    pub request: MapRequest,
}

/// A validated comparison: 2 to 6 entries on one grid, the first the baseline.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedComparison {
    /// The entries, in request order.
    pub entries: Vec<ComparisonEntry>,
    /// Per-wheel data in the answer.
    pub wheels: bool,
}

/// A `/v1/compare` body taken apart and validated: the entry count first, then every
/// failing member, then the solve count of all entries against `max_solves`.
pub fn parse_compare(
    body: serde_json::Value,
    max_solves: u64,
) -> Result<ValidatedComparison, RequestError> {
    let mut fields = Fields::new(body, MEMBERS)?;
    // The count is checked before any entry is looked at (a long list is one error).
    let given = fields.has("entries");
    if let Some(n) = fields.array_len("entries")
        && !ENTRIES.contains(&n)
    {
        fields.error("entries", entries_message(n));
        fields.discard("entries");
    }
    let mut k = 0;
    let entries = fields.take_each("entries", ENTRY_MEMBERS, |entry| {
        let default_label = char::from(b'A' + (k % 26) as u8).to_string();
        k += 1;
        let label = match entry.take::<String>("label") {
            Some(l) if (1..=MAX_LABEL).contains(&l.chars().count()) => Some(l),
            Some(_) => {
                entry.error("label", format!("must be 1 to {MAX_LABEL} characters long"));
                None
            }
            None if entry.has("label") => None,
            None => Some(default_label),
        };
        let car = entry.take_car()?;
        let ax = take_longitudinal_acceleration(entry);
        Ok(label
            .zip(car)
            .map(|(label, car)| (label, car, ax.unwrap_or(0.0))))
    })?;
    let grid = GridParts::take(&mut fields);
    let wheels: Option<bool> = fields.take("wheels");
    let first_car = entries
        .as_ref()
        .and_then(|e| e.first())
        .map(|(_, car, _)| car);
    let grid = grid.resolve(default_grid(first_car), &mut fields);
    if !given {
        fields.error("entries", "missing: a list of 2 to 6 entries");
    }
    fields.check()?;
    let (entries, Some(grid)) = (entries.unwrap_or_default(), grid) else {
        return Err(RequestError::Internal(
            "comparison without a grid".to_owned(),
        ));
    };
    let wheels = wheels.unwrap_or(false);
    let asked = grid
        .solve_count(wheels)
        .saturating_mul(entries.len() as u64);
    check_solve_count(asked, max_solves)?;
    let entries = entries
        .into_iter()
        .map(|(label, car, ax)| ComparisonEntry {
            label,
            request: MapRequest {
                setup: car.setup,
                grid: grid.clone(),
                ax_pseudo: ax,
            },
        })
        .collect();
    Ok(ValidatedComparison { entries, wheels })
}

/// The error of a list of `n` entries, outside [`ENTRIES`].
fn entries_message(n: usize) -> String {
    format!(
        "must hold {} to {} entries (got {n})",
        ENTRIES.start(),
        ENTRIES.end()
    )
}
