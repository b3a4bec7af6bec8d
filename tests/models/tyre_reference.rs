//! The evaluator against mfeval (use mode 111: combined slip, alpha not
//! alpha*, limits on) on two shipped files: every row, every output column.
//!
//! Tolerance: 1e-6 of the largest magnitude of that column within the
//! row's case (the acceptance criterion). The reference CSV carries
//! 10 significant digits, so its own rounding (5e-11 relative) is far below.

use std::collections::BTreeMap;
use std::path::Path;

use setupbench::tyre::{EvalOptions, TyreInput, TyreModel, TyreOutput};

const OUTPUTS: [&str; 13] = ["Fx", "Fy", "Mz", "Mx", "My", "t", "Mzr", "mux", "muy", "Kya", "Kxk", "Re", "omega"];
const RELATIVE_TOLERANCE: f64 = 1e-6;

fn value(o: &TyreOutput, column: &str) -> f64 {
    match column {
        "Fx" => o.fx,
        "Fy" => o.fy,
        "Mz" => o.mz,
        "Mx" => o.mx,
        "My" => o.my,
        "t" => o.trail,
        "Mzr" => o.mzr,
        "mux" => o.mux,
        "muy" => o.muy,
        "Kya" => o.kya,
        "Kxk" => o.kxk,
        "Re" => o.re,
        "omega" => o.omega,
        _ => unreachable!("unknown column {column}"),
    }
}

fn check(tir: &str, csv: &str) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let model = TyreModel::from_file(&root.join("tire_files").join(tir)).unwrap();
    let mut reader = csv::Reader::from_path(root.join("tests/data").join(csv)).unwrap();
    let headers = reader.headers().unwrap().clone();
    let col = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let num = |r: &csv::StringRecord, name: &str| r[col(name)].parse::<f64>().unwrap();
    let mut scale: BTreeMap<(String, &str), f64> = BTreeMap::new();
    for r in &rows {
        for c in OUTPUTS {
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
        };
        let out = model.evaluate(&input, &EvalOptions::default());
        for c in OUTPUTS {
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
    check("FSAE_Defaults.tir", "reference_FSAE_Defaults_mode111.csv");
}

#[test]
fn magic_formula_52_matches_mfeval_every_row() {
    check("MagicFormula52_Parameters.tir", "reference_MagicFormula52_Parameters_mode111.csv");
}
