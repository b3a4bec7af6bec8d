//! The Magic Formula evaluation allocates nothing per point (counted with
//! `allocation_counter`, which counts this thread's allocations only).

use std::path::Path;

use setupbench::tyre::{EvalOptions, TyreInput, TyreModel};

fn allocations(f: impl FnOnce()) -> u64 {
    allocation_counter::measure(f).count_total
}

#[test]
fn a_magic_formula_point_does_not_allocate() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tire_files/MagicFormula61_Parameters.tir");
    let model = TyreModel::from_file(&path).unwrap();
    let inputs: Vec<TyreInput> = (0..1000)
        .map(|j| {
            let s = j as f64 / 1000.0;
            TyreInput {
                fz: 500.0 + 6000.0 * s,
                kappa: -0.3 + 0.6 * s,
                alpha: 0.25 - 0.5 * s,
                gamma: 0.05 - 0.1 * s,
                vx: 1.0 + 30.0 * s,
                pressure: if j % 2 == 0 { None } else { Some(2e5 + 5e4 * s) },
                phit: 0.0,
            }
        })
        .collect();
    let mut outputs = Vec::with_capacity(inputs.len());
    let count = allocations(|| {
        for i in &inputs {
            outputs.push(model.evaluate(i, &EvalOptions::default()));
        }
    });
    assert_eq!(count, 0);
    assert_eq!(outputs.len(), inputs.len());
}
