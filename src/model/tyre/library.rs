//! The tyres built into the binary (model.md section 12): `.tir` files embedded at
//! compile time, each with an id, a display name and its attribution. Pure: the texts
//! are constants; reading one is [`TirFile::parse`]'s job.

use super::tir::{TirError, TirFile, TyreSide};

/// A built-in tyre.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BuiltinTyre {
    /// Identifier used as `tir_id` and in URLs: `mf61_sample`, `race_slick`, ….
    pub id: &'static str,
    /// Display name.
    pub name: &'static str,
    /// Where the file comes from and under which licence.
    pub attribution: &'static str,
    /// The text of the `.tir` file.
    pub tir: &'static str,
}

/// What a list of the built-in tyres shows of each (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct TyreSummary {
    /// The tyre's id.
    pub id: &'static str,
    /// Display name.
    pub name: &'static str,
    /// FITTYP (61 or 62).
    pub fittyp: u32,
    /// FNOMIN, N.
    pub fnomin: f64,
    /// TYRESIDE.
    pub side: TyreSide,
}

/// The attribution the MFeval sample files ask for (tyres/NOTICE).
const MFEVAL: &str = "Sample Magic Formula property file of a 255/55 R20 passenger-car \
                      tyre distributed with the MFeval tyre-model toolbox by Marco Furlan \
                      and its Julia port MFeval.jl, under the MIT licence. Original author: \
                      Marco Furlan (MFeval). Copied unchanged. Not a race tyre.";

/// Every built-in tyre, in the order of [`list`].
pub static BUILTIN: &[BuiltinTyre] = &[
    BuiltinTyre {
        id: "mf61_sample",
        name: "MF 6.1 sample, 255/55 R20 passenger-car tyre (MFeval)",
        attribution: MFEVAL,
        tir: include_str!("../../../tyres/MagicFormula61_Parameters.tir"),
    },
    BuiltinTyre {
        id: "mf62_sample",
        name: "MF 6.2 sample, 255/55 R20 passenger-car tyre (MFeval)",
        attribution: MFEVAL,
        tir: include_str!("../../../tyres/MagicFormula62_Parameters.tir"),
    },
    BuiltinTyre {
        id: "race_slick",
        name: "Racing slick, FNOMIN 3700 N (gripmap, authored)",
        attribution: AUTHORED,
        tir: include_str!("../../../tyres/race_slick.tir"),
    },
    BuiltinTyre {
        id: "fsae_slick",
        name: "Formula Student slick, FNOMIN 1000 N (gripmap, authored)",
        attribution: AUTHORED,
        tir: include_str!("../../../tyres/fsae_slick.tir"),
    },
];

/// The attribution of the tyres written for gripmap.
const AUTHORED: &str = "Authored for gripmap under the project's MIT licence, not fitted \
                        to a measured tyre; how its coefficients were chosen is in \
                        docs/tyres.md.";

/// The built-in tyre with this id (case-sensitive), if any.
pub fn get(id: &str) -> Option<&'static BuiltinTyre> {
    BUILTIN.iter().find(|t| t.id == id)
}

/// The ids of the built-in tyres, in order.
pub fn ids() -> impl Iterator<Item = &'static str> {
    BUILTIN.iter().map(|t| t.id)
}

impl BuiltinTyre {
    /// Its file, read.
    ///
    /// # Errors
    /// None for the embedded files (the test `every_builtin_reads` reads each); the
    /// type says what a reader can say.
    pub fn file(&self) -> Result<TirFile, TirError> {
        TirFile::parse(self.tir)
    }

    /// Its summary.
    ///
    /// # Errors
    /// As [`Self::file`].
    pub fn summary(&self) -> Result<TyreSummary, TirError> {
        let file = self.file()?;
        Ok(TyreSummary {
            id: self.id,
            name: self.name,
            fittyp: file.fittyp,
            fnomin: file.fnomin,
            side: file.side,
        })
    }
}

/// The summaries of every built-in tyre, in order.
///
/// # Errors
/// As [`BuiltinTyre::file`].
pub fn list() -> Result<Vec<TyreSummary>, TirError> {
    BUILTIN.iter().map(BuiltinTyre::summary).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_reads() {
        for tyre in BUILTIN {
            let file = tyre.file().unwrap_or_else(|e| panic!("{}: {e}", tyre.id));
            assert!(file.fnomin > 0.0, "{}", tyre.id);
            assert!(!tyre.name.is_empty() && !tyre.attribution.is_empty());
        }
    }

    #[test]
    fn ids_are_unique_and_found() {
        for (k, tyre) in BUILTIN.iter().enumerate() {
            assert!(std::ptr::eq(get(tyre.id).expect("found"), &BUILTIN[k]));
        }
        assert_eq!(ids().count(), BUILTIN.len());
        assert!(get("MF61_SAMPLE").is_none(), "ids are case-sensitive");
    }

    #[test]
    fn the_samples_are_listed_as_the_files_say() {
        let list = list().expect("reads");
        let mf61 = &list[0];
        assert_eq!(
            (mf61.id, mf61.fittyp, mf61.fnomin, mf61.side),
            ("mf61_sample", 61, 6752.0, TyreSide::Right)
        );
        assert_eq!((list[1].id, list[1].fittyp), ("mf62_sample", 62));
    }
}
