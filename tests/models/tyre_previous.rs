//! The evaluator against the outputs of its previous implementation
//! (`tests/data/tyre_evaluator_before.csv`, written by the evaluator of
//! commit 0a292f7 before the fast path of issue 22; see `tests/data/README.md`):
//! every shipped `.tir` file in modes 111, 121 (alpha*, gamma*), 011 (limits
//! off) and 112 (turn slip), on 64 random points over the file's operating
//! range and 28 edge points (zero slip and camber, signed zeros, no load,
//! loads outside [FZMIN, FZMAX], standstill, low and negative speed, the
//! locked wheel, inputs outside the ranges).
//!
//! Budget: the fast path rewrites transcendental compositions by exact
//! identities (cos(atan x) = 1/sqrt(1 + x^2), ...) and precomputes
//! coefficient products, each of which moves a result by a few ulp (about
//! 1e-16 relative); through the Magic Formula's nested atan/sin such an
//! error grows by at most the curve's condition number, a few hundred near
//! the peak. So every output must lie within 1e-12 of the largest magnitude
//! of that output over the file and mode (four orders above the expected
//! 1e-15, six below the 1e-6 agreement asked of mfeval), and the flags
//! (`re_converged`, `limited`) must be equal.

use std::collections::BTreeMap;
use std::path::Path;

use super::tyre_columns::value;
use setupbench::tyre::{EvalOptions, TyreInput, TyreModel};

/// Relative to the column's largest magnitude over one file and mode (see the module comment).
const BUDGET: f64 = 1e-12;

const OUTPUTS: [&str; 16] =
    ["Fx", "Fy", "Mz", "Mx", "My", "t", "Mzr", "mux", "muy", "Kya", "Kxk", "Re", "omega", "Fx0", "Fy0", "Mz0"];

fn options(mode: &str) -> EvalOptions {
    match mode {
        "111" => EvalOptions { apply_limits: true, alpha_star: false, turn_slip: false },
        "121" => EvalOptions { apply_limits: true, alpha_star: true, turn_slip: false },
        "011" => EvalOptions { apply_limits: false, alpha_star: false, turn_slip: false },
        "112" => EvalOptions { apply_limits: true, alpha_star: false, turn_slip: true },
        _ => unreachable!("unknown mode {mode}"),
    }
}

#[test]
fn the_evaluator_reproduces_its_previous_outputs_on_every_shipped_file_and_mode() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut reader = csv::Reader::from_path(root.join("tests/data/tyre_evaluator_before.csv")).unwrap();
    let headers = reader.headers().unwrap().clone();
    let col = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let num = |r: &csv::StringRecord, name: &str| r[col(name)].parse::<f64>().unwrap();
    let group = |r: &csv::StringRecord| (r[col("file")].to_string(), r[col("mode")].to_string());
    let mut scale: BTreeMap<(String, String, &str), f64> = BTreeMap::new();
    for r in &rows {
        let (file, mode) = group(r);
        for c in OUTPUTS {
            let s = scale.entry((file.clone(), mode.clone(), c)).or_insert(0.0);
            *s = s.max(num(r, c).abs());
        }
    }
    let mut models: BTreeMap<String, TyreModel> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut worst = 0.0_f64;
    for (i, r) in rows.iter().enumerate() {
        let (file, mode) = group(r);
        let model = models
            .entry(file.clone())
            .or_insert_with(|| TyreModel::from_file(&root.join("tire_files").join(format!("{file}.tir"))).unwrap());
        let p = &r[col("p")];
        let input = TyreInput {
            fz: num(r, "Fz"),
            kappa: num(r, "kappa"),
            alpha: num(r, "alpha"),
            gamma: num(r, "gamma"),
            vx: num(r, "Vx"),
            pressure: if p.is_empty() { None } else { Some(p.parse().unwrap()) },
            phit: num(r, "phit"),
        };
        let out = model.evaluate(&input, &options(&mode));
        let l = out.limited;
        let flags = format!(
            "{}{}{}{}{}",
            u8::from(l.fz),
            u8::from(l.kappa),
            u8::from(l.alpha),
            u8::from(l.gamma),
            u8::from(l.pressure)
        );
        if flags != r[col("limited")] || u8::from(out.re_converged).to_string() != r[col("re_converged")] {
            failures.push(format!("row {} ({file} {mode}): flags {flags} {}", i + 2, out.re_converged));
        }
        for c in OUTPUTS {
            let s = scale[&(file.clone(), mode.clone(), c)];
            let expected = num(r, c);
            let err = (value(&out, c) - expected).abs();
            if s > 0.0 {
                worst = worst.max(err / s);
            }
            if err.is_nan() || err > BUDGET * s {
                failures.push(format!(
                    "row {} ({file} {mode}) {c}: got {} expected {expected} (|err| {err:e}, scale {s:e})",
                    i + 2,
                    value(&out, c)
                ));
            }
        }
    }
    assert!(rows.len() > 2000, "{} rows", rows.len());
    assert!(failures.is_empty(), "{} of {} rows differ:\n{}", failures.len(), rows.len(), failures.join("\n"));
    eprintln!("worst difference {worst:e} of the column scale");
}
