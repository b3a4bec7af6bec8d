//! The hot paths allocate nothing per point or per step (counted with
//! `allocation_counter`, which counts this thread's allocations only).

use std::path::Path;

use setupbench::dynamics::model::Corner;
use setupbench::dynamics::time_domain::{RoadInputs, TimeOptions, simulate};
use setupbench::dynamics::{ModelKind, build_model};
use setupbench::setup::load_setup;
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

/// A 1 mm sine road keeps every damper below its knees and every tyre on
/// the ground, so it meets all its regimes (bump or rebound per damper)
/// within the first periods, so twice the steps must not cost a
/// single extra allocation: the steps themselves allocate nothing.
struct SineRoad;
impl RoadInputs for SineRoad {
    fn at(&self, corner: &Corner, t: f64) -> (f64, f64) {
        let (amplitude, k, speed) = (0.001, 2.0 * std::f64::consts::PI / 4.0, 15.0);
        let x = speed * t - corner.behind_front_axle;
        (amplitude * (k * x).sin(), amplitude * k * speed * (k * x).cos())
    }
}

#[test]
fn time_steps_do_not_allocate() {
    let setup = load_setup(&Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/fsae_2022.toml")).unwrap();
    let model = build_model(&setupbench::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
    let run = |duration: f64| {
        let options = TimeOptions { duration, max_step: 1e-3, warmup: 0.1 };
        allocations(|| {
            simulate(&model, &SineRoad, &options).unwrap();
        })
    };
    let (short, long) = (run(3.0), run(6.0));
    assert_eq!(short, long, "allocations for 3 s and 6 s runs");
}
