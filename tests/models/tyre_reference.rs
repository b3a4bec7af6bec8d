//! The evaluator against mfeval on the shipped files with a reference in
//! `tests/data/` (see its README): every row, every output column, in the
//! mode the reference was run in (111: combined slip, alpha not alpha*,
//! limits on; 121: alpha* = tan(alpha), gamma* = sin(gamma)).
//!
//! Tolerance: 1e-6 of the largest magnitude of that column within the
//! row's case (the acceptance criterion). The reference CSV carries
//! 10 significant digits, so its own rounding (5e-11 relative) is far below.

use std::collections::BTreeMap;
use std::path::Path;

use super::tyre_columns::value;
use setupbench::tyre::{EvalOptions, TyreInput, TyreModel};

const OUTPUTS: [&str; 13] = ["Fx", "Fy", "Mz", "Mx", "My", "t", "Mzr", "mux", "muy", "Kya", "Kxk", "Re", "omega"];
const RELATIVE_TOLERANCE: f64 = 1e-6;

fn check(tir: &str, csv: &str, options: EvalOptions) {
    check_columns(tir, csv, options, &OUTPUTS);
}

fn check_columns(tir: &str, csv: &str, options: EvalOptions, outputs: &[&str]) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let model = TyreModel::from_file(&root.join("tire_files").join(tir)).unwrap();
    let mut reader = csv::Reader::from_path(root.join("tests/data").join(csv)).unwrap();
    let headers = reader.headers().unwrap().clone();
    let col = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let num = |r: &csv::StringRecord, name: &str| r[col(name)].parse::<f64>().unwrap();
    let mut scale: BTreeMap<(String, &str), f64> = BTreeMap::new();
    for r in &rows {
        for &c in outputs {
            let s = scale.entry((r[0].to_string(), c)).or_insert(0.0);
            *s = s.max(num(r, c).abs());
        }
    }
    let mut failures = Vec::new();
    let mut worst: BTreeMap<&str, f64> = BTreeMap::new();
    for (i, r) in rows.iter().enumerate() {
        let input = TyreInput {
            fz: num(r, "Fz"),
            kappa: num(r, "kappa"),
            alpha: num(r, "alpha"),
            gamma: num(r, "gamma"),
            vx: num(r, "Vx"),
            pressure: Some(num(r, "p")),
            phit: num(r, "phit"),
        };
        let out = model.evaluate(&input, &options);
        for &c in outputs {
            let s = scale[&(r[0].to_string(), c)];
            let allowed = RELATIVE_TOLERANCE * s.max(f64::MIN_POSITIVE);
            let err = (value(&out, c) - num(r, c)).abs();
            let w = worst.entry(c).or_insert(0.0);
            *w = w.max(if s > 0.0 { err / s } else { err });
            if !(err <= allowed || (s == 0.0 && err == 0.0)) {
                failures.push(format!(
                    "row {} ({}) {c}: got {} expected {} (|err| {err:e}, allowed {allowed:e})",
                    i + 2,
                    &r[0],
                    value(&out, c),
                    num(r, c)
                ));
            }
        }
    }
    eprintln!("{tir}: worst relative error per column: {worst:?}");
    assert!(
        failures.is_empty(),
        "{} mismatches, first 20:\n{}",
        failures.len(),
        failures[..failures.len().min(20)].join("\n")
    );
}

#[test]
fn fsae_defaults_mf61_matches_mfeval_every_row() {
    check("FSAE_Defaults.tir", "reference_FSAE_Defaults_mode111.csv", EvalOptions::default());
}

#[test]
fn magic_formula_52_matches_mfeval_every_row() {
    check("MagicFormula52_Parameters.tir", "reference_MagicFormula52_Parameters_mode111.csv", EvalOptions::default());
}

#[test]
fn magic_formula_61_alpha_star_matches_mfeval_mode_121_every_row() {
    let options = EvalOptions { alpha_star: true, ..EvalOptions::default() };
    check("MagicFormula61_Parameters.tir", "reference_MagicFormula61_Parameters_mode121.csv", options);
}

/// Mode 112 (turn slip): Fx and Fy are the reference; its Mz (and t, Mzr)
/// and Mzr are not (NaN at phit = 0 and a QDZ8 * QDZ9 product where the book
/// has a sum, `tests/data/README.md`). The other columns are compared too
/// (t, Kya and Mx carry turn slip through zeta5, zeta3 and Fy).
#[test]
fn magic_formula_61_turn_slip_matches_mfeval_mode_112_fx_fy() {
    let options = EvalOptions { turn_slip: true, ..EvalOptions::default() };
    let columns = ["Fx", "Fy", "Mx", "My", "t", "mux", "muy", "Kya", "Kxk", "Re", "omega"];
    check_columns(
        "MagicFormula61_Parameters.tir",
        "reference_MagicFormula61_Parameters_mode112_turnslip.csv",
        options,
        &columns,
    );
}
