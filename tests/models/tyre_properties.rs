//! Properties of the reader and the evaluator checked against closed forms
//! and limit cases, independent of the mfeval reference rows.

use std::path::Path;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use setupbench::tyre::ABSENT_COEFFICIENTS;
use setupbench::tyre::curves::{self, CurveConditions, linspace};
use setupbench::tyre::{EvalOptions, MfVersion, TyreInput, TyreModel};

const FILES: [&str; 6] = [
    "FSAE_Defaults.tir",
    "MagicFormula52_Parameters.tir",
    "MagicFormula61_Parameters.tir",
    "MagicFormula62_Parameters.tir",
    "PacejkaBook_Defaults.tir",
    "Sedan_Pac02Tire.tir",
];

fn text(name: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("tire_files").join(name)).unwrap()
}

fn model(name: &str) -> TyreModel {
    TyreModel::from_text(&text(name), name).unwrap()
}

fn point(fz: f64, kappa: f64, alpha: f64, gamma: f64, vx: f64) -> TyreInput {
    TyreInput { fz, kappa, alpha, gamma, vx, pressure: None, phit: 0.0 }
}

#[test]
fn every_shipped_file_reads_with_its_version_and_only_the_absent_coefficient_warning() {
    let versions =
        [MfVersion::Mf61, MfVersion::Mf52, MfVersion::Mf61, MfVersion::Mf62, MfVersion::Mf61, MfVersion::Mf52];
    for (name, version) in FILES.iter().zip(versions) {
        let m = model(name);
        assert_eq!(m.version, version, "{name}");
        // LMUV is in none of the six files: each warns once, about absent coefficients only.
        assert_eq!(m.warnings.len(), 1, "{name}: {:?}", m.warnings);
        assert_eq!(m.warnings[0].key, ABSENT_COEFFICIENTS, "{name}");
        assert!(m.defaulted.iter().any(|d| d.key == "LMUV" && d.value == 0.0), "{name}");
        if name.starts_with("Sedan") {
            let keys: Vec<&str> = m.defaulted.iter().map(|d| d.key.as_str()).collect();
            for key in ["RBX1", "RBX2", "RCX1", "RBY1", "RBY2", "RCY1", "QSY1", "QSY3", "QSY4"] {
                assert!(keys.contains(&key), "{name}: {key} not listed in {keys:?}");
                assert!(m.warnings[0].message.contains(&format!("{key} = ")), "{name}: {key}");
            }
        } else if version.is_mf6() {
            assert_eq!(m.defaulted.len(), 1, "{name}: {:?}", m.defaulted);
        }
        let o = m.evaluate(&point(m.coefficients.fnomin, 0.05, 0.05, 0.01, 15.0), &EvalOptions::default());
        assert!(o.fx.is_finite() && o.fy.is_finite() && o.mz.is_finite(), "{name}: {o:?}");
    }
}

/// Mutations of a shipped file: truncate, drop a line, duplicate a line, or
/// overwrite a byte with a printable character. Seeded (ChaCha, fixed seed).
#[test]
fn mutated_and_truncated_files_never_panic() {
    let config = Config { cases: 600, failure_persistence: None, ..Config::default() };
    let seed = [7u8; 32];
    let mut runner = TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &seed));
    let texts: Vec<String> = FILES.iter().map(|f| text(f)).collect();
    let strategy = (0..FILES.len(), 0u8..4, any::<prop::sample::Index>(), 32u8..127);
    runner
        .run(&strategy, |(file, kind, at, byte)| {
            let original = &texts[file];
            let lines: Vec<&str> = original.lines().collect();
            let line = at.index(lines.len());
            let mutated = match kind {
                0 => {
                    let mut cut = at.index(original.len() + 1);
                    while !original.is_char_boundary(cut) {
                        cut -= 1;
                    }
                    original[..cut].to_string()
                }
                1 => {
                    lines.iter().enumerate().filter(|(i, _)| *i != line).map(|(_, l)| *l).collect::<Vec<_>>().join("\n")
                }
                2 => {
                    let mut l = lines.clone();
                    l.insert(line, lines[line]);
                    l.join("\n")
                }
                _ => {
                    let mut bytes = original.clone().into_bytes();
                    let i = at.index(bytes.len());
                    bytes[i] = byte;
                    String::from_utf8_lossy(&bytes).into_owned()
                }
            };
            if let Ok(m) = TyreModel::from_text(&mutated, "mutated.tir") {
                for vx in [0.0, 0.3, 15.0, -5.0] {
                    let _ = m.evaluate(&point(m.coefficients.fnomin, -0.2, 0.1, 0.02, vx), &EvalOptions::default());
                    let _ = m.info();
                }
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn cornering_and_slip_stiffness_are_the_slopes_at_zero_slip() {
    // FSAE_Defaults has no shifts (PHX*, PVX*, PHY*, PVY* = 0), so the slope
    // at the origin is Kya (Kxk). Central difference with h = 1e-6: truncation
    // error h^2 Fy'''/6 ~ 1e-12 Fz and rounding ~1e-16 Fz / h ~ 1e-10 Fz,
    // so 1e-7 relative is well clear of both.
    let m = model("FSAE_Defaults.tir");
    let opts = EvalOptions { apply_limits: false, ..EvalOptions::default() };
    for fz in [500.0, 1000.0, 1500.0] {
        let h = 1e-6;
        let fy = |a: f64| m.evaluate(&point(fz, 0.0, a, 0.0, 11.1), &opts).fy;
        let fx = |k: f64| m.evaluate(&point(fz, k, 0.0, 0.0, 11.1), &opts).fx;
        let o = m.evaluate(&point(fz, 0.0, 0.0, 0.0, 11.1), &opts);
        let kya = (fy(h) - fy(-h)) / (2.0 * h);
        let kxk = (fx(h) - fx(-h)) / (2.0 * h);
        assert!((kya - o.kya).abs() < 1e-7 * o.kya.abs(), "Fz {fz}: slope {kya} vs Kya {}", o.kya);
        assert!((kxk - o.kxk).abs() < 1e-7 * o.kxk.abs(), "Fz {fz}: slope {kxk} vs Kxk {}", o.kxk);
    }
}

#[test]
fn peak_lateral_force_is_muy_times_load_without_curvature() {
    // FSAE_Defaults: PEY* = 0 (E = 0), Cy = 1.3 > 1, no shifts: max |Fy0| = Dy = muy Fz.
    // The grid step 1e-4 rad near the peak (where dFy/dalpha = 0) misses the
    // maximum by O(By^2 step^2) ~ 1e-7 relative; 1e-6 covers it.
    let m = model("FSAE_Defaults.tir");
    let opts = EvalOptions { apply_limits: false, ..EvalOptions::default() };
    let fz = 1000.0;
    let peak = linspace(0.0, 1.0, 10001)
        .into_iter()
        .map(|a| m.evaluate(&point(fz, 0.0, a, 0.0, 11.1), &opts).fy.abs())
        .fold(0.0, f64::max);
    let muy = m.evaluate(&point(fz, 0.0, 0.0, 0.0, 11.1), &opts).muy;
    assert!((peak - muy * fz).abs() < 1e-6 * muy * fz, "peak {peak} vs muy Fz {}", muy * fz);
}

#[test]
fn combined_slip_reduces_to_pure_slip_and_shrinks_forces() {
    let m = model("MagicFormula61_Parameters.tir");
    let opts = EvalOptions::default();
    for kappa in [-0.2, -0.05, 0.0, 0.05, 0.2] {
        let o = m.evaluate(&point(4000.0, kappa, 0.0, 0.0, 16.6), &opts);
        // Gxa(alpha = 0) = 1 exactly by construction of (4.E51)/(4.E52): SHxa cancels.
        assert!((o.fx - o.fx0).abs() <= 1e-12 * o.fx0.abs().max(1.0), "kappa {kappa}");
    }
    // At a fixed slip ratio more slip angle means less longitudinal force (friction ellipse).
    let fx = |a: f64| m.evaluate(&point(4000.0, 0.1, a, 0.0, 16.6), &opts).fx.abs();
    assert!(fx(0.0) > fx(0.05) && fx(0.05) > fx(0.1) && fx(0.1) > fx(0.2));
    let fy = |k: f64| m.evaluate(&point(4000.0, k, 0.1, 0.0, 16.6), &opts).fy.abs();
    assert!(fy(0.0) > fy(0.1) && fy(0.1) > fy(0.3));
}

#[test]
fn standstill_gives_no_slip_forces_and_full_speed_is_unreduced() {
    let m = model("MagicFormula61_Parameters.tir");
    let opts = EvalOptions::default();
    let o = m.evaluate(&point(4000.0, 0.1, 0.1, 0.0, 0.0), &opts);
    // Below VXLOW kappa, alpha and the shifts scale to zero at Vx = 0 (smooth
    // factor 1 - 0.5(1 + cos 0) = 0), so both slip forces vanish.
    assert_eq!((o.fx, o.fy), (0.0, 0.0));
    assert_eq!(o.my, 0.0);
    let no_limits = EvalOptions { apply_limits: false, ..opts };
    let fast = m.evaluate(&point(4000.0, 0.1, 0.1, 0.0, 20.0), &opts);
    let fast_free = m.evaluate(&point(4000.0, 0.1, 0.1, 0.0, 20.0), &no_limits);
    assert_eq!(fast.fy, fast_free.fy, "inside the ranges and above VXLOW the limits change nothing");
}

#[test]
fn load_above_fzmax_is_clipped_only_with_limits_on() {
    let m = model("FSAE_Defaults.tir");
    let on = EvalOptions::default();
    let off = EvalOptions { apply_limits: false, ..on };
    let at = |fz: f64, o: &EvalOptions| m.evaluate(&point(fz, 0.0, -0.1, 0.0, 11.1), o).fy;
    assert_eq!(at(3000.0, &on), at(2000.0, &on));
    assert_ne!(at(3000.0, &off), at(2000.0, &off));
}

#[test]
fn alpha_star_option_equals_plain_evaluation_at_tan_alpha() {
    // With alpha* = tan(alpha) and gamma = 0, Fx and Fy depend on the slip angle
    // only through alpha*, so they equal the plain evaluation at alpha = tan(alpha)
    // (the speeds stay above VXLOW, so the low-speed alpha reduction is inactive).
    let m = model("MagicFormula61_Parameters.tir");
    let star = EvalOptions { alpha_star: true, ..EvalOptions::default() };
    for alpha in [-0.3_f64, 0.1, 0.25] {
        let a = m.evaluate(&point(4000.0, 0.05, alpha, 0.0, 16.6), &star);
        let b = m.evaluate(&point(4000.0, 0.05, alpha.tan(), 0.0, 16.6), &EvalOptions::default());
        assert!((a.fy - b.fy).abs() < 1e-9 * b.fy.abs(), "alpha {alpha}");
        assert!((a.fx - b.fx).abs() < 1e-9 * b.fx.abs().max(1.0), "alpha {alpha}");
    }
}

#[test]
fn pressure_coefficients_have_no_effect_at_nominal_pressure() {
    // dpi = 0 at NOMPRES, so any PP* value must leave the forces unchanged;
    // away from NOMPRES a larger PPY3 (friction gain with pressure) raises |Fy| at the peak.
    let base = text("MagicFormula61_Parameters.tir");
    let changed = base.replace("PPY3                     =    0.098508", "PPY3                     =    0.5");
    assert_ne!(base, changed);
    let a = TyreModel::from_text(&base, "a").unwrap();
    let b = TyreModel::from_text(&changed, "b").unwrap();
    let at = |m: &TyreModel, p: f64| {
        m.evaluate(&TyreInput { pressure: Some(p), ..point(4000.0, 0.0, 0.3, 0.0, 16.6) }, &EvalOptions::default()).fy
    };
    assert_eq!(at(&a, 260_000.0), at(&b, 260_000.0));
    assert!(at(&b, 300_000.0).abs() > at(&a, 300_000.0).abs());
}

#[test]
fn vertical_rate_is_the_file_stiffness_at_nominal_load() {
    // Q_FZ1 is defined so that dFz/drho = VERTICAL_STIFFNESS at FNOMIN and NOMPRES.
    let m = model("MagicFormula61_Parameters.tir");
    let v = m.vertical_stiffness();
    let rate = v.rate_at(v.nominal_load, v.nominal_pressure);
    assert!((rate - v.nominal_rate).abs() < 1e-9 * v.nominal_rate, "{rate} vs {}", v.nominal_rate);
    // Q_FZ2 > 0 stiffens with load.
    assert!(v.rate_at(2.0 * v.nominal_load, v.nominal_pressure) > rate);
    // A file without Q_FZ2 is a linear spring: deflection = Fz / Cz.
    let lin = model("Sedan_Pac02Tire.tir").vertical_stiffness();
    assert!((lin.deflection(4850.0, 0.0) - 4850.0 / lin.nominal_rate).abs() < 1e-15);
}

#[test]
fn curves_have_one_series_per_load_and_the_ellipse_meets_the_pure_curve() {
    let m = model("FSAE_Defaults.tir");
    let cond = CurveConditions::nominal(&m);
    let loads = [500.0, 1000.0, 1500.0];
    let alphas = linspace(-0.2, 0.2, 41);
    let kappas = linspace(-0.2, 0.2, 21);
    let fy = curves::fy_alpha(&m, &loads, &alphas, &cond);
    assert_eq!(fy.len(), 3);
    assert!(fy.iter().all(|c| c.points.len() == 41));
    assert_eq!(curves::mz_alpha(&m, &loads, &alphas, &cond)[1].points.len(), 41);
    let fx = curves::fx_kappa(&m, &[1000.0], &kappas, &cond);
    let ellipse = curves::friction_ellipse(&m, 1000.0, &[0.0, 0.1], &kappas, &cond);
    for (e, p) in ellipse[0].points.iter().zip(&fx[0].points) {
        assert_eq!(e.0, p.1, "the alpha = 0 ellipse branch is the pure Fx-kappa curve");
    }
    let info = m.info();
    assert_eq!(info.model_version, "MF6.1");
    assert_eq!(info.nominal_load, 1000.0);
}

/// The Sedan PAC2002 file has no combined-slip coefficients: with mfeval's
/// defaults (RBX1 = 20, RBX2 = 15, RCX1 = 1, REX1 = REX2 = RHX1 = RBX3 = 0)
/// the weight is Gxa = cos(atan(Bxa alpha)), Bxa = 20 cos(atan(15 kappa))
/// (Pacejka 2012, 4.E51-4.E57 with those values), so the combined Fx is the
/// pure Fx times that closed form. Likewise Gyk with RBY1 = RBY2 = 10,
/// RCY1 = 1, RBY3 = RHY* = REY* = 0: Gyk = cos(atan(10 cos(atan(10 alpha)) kappa)),
/// and RVY1..3 = 0 make SVyk = 0. Tolerance 1e-12 relative: the two paths
/// differ only in rounding of a few operations.
#[test]
fn sedan_combined_slip_uses_mfevals_default_weights() {
    let m = model("Sedan_Pac02Tire.tir");
    let o = EvalOptions::default();
    let fz = m.coefficients.fnomin;
    for (kappa, alpha) in [(0.05, 0.05), (-0.1, 0.1), (0.2, -0.15), (0.02, 0.2)] {
        let comb = m.evaluate(&point(fz, kappa, alpha, 0.0, 20.0), &o);
        let gxa = (20.0 * (15.0_f64 * kappa).atan().cos() * alpha).atan().cos();
        let gyk = (10.0 * (10.0_f64 * alpha).atan().cos() * kappa).atan().cos();
        assert!((comb.fx - gxa * comb.fx0).abs() <= 1e-12 * comb.fx0.abs(), "{kappa} {alpha}: {comb:?}");
        assert!((comb.fy - gyk * comb.fy0).abs() <= 1e-12 * comb.fy0.abs(), "{kappa} {alpha}: {comb:?}");
        assert!(comb.fx.abs() < 0.9 * comb.fx0.abs(), "combined slip reduces Fx: {comb:?}");
    }
}

/// Rolling resistance of the Sedan file with mfeval's QSY defaults (MF 5.2
/// form): My = -R0 Fz LMY (QSY1 + QSY3 |Vx/V0| + QSY4 (Vx/V0)^4) with
/// QSY1 = 0.01, QSY3 = 4e-4, QSY4 = 4e-5 and QSY2 = 0 (Fx plays no part).
/// At Vx = LONGVL and kappa = 0 the near-lock interpolation is inactive.
/// Tolerance 1e-12 relative (rounding only).
#[test]
fn sedan_rolling_resistance_uses_mfevals_defaults() {
    let m = model("Sedan_Pac02Tire.tir");
    let c = &m.coefficients;
    let o = m.evaluate(&point(c.fnomin, 0.0, 0.0, 0.0, c.longvl), &EvalOptions::default());
    let expected = -c.unloaded_radius * c.fnomin * c.lmy * (0.01 + 4e-4 + 4e-5);
    assert!((o.my - expected).abs() <= 1e-12 * expected.abs(), "{} {expected}", o.my);
}

/// Loads past FZMAX are evaluated at FZMAX and flagged; inside the ranges
/// nothing is flagged; with limits off nothing is clipped nor flagged.
#[test]
fn limited_inputs_are_flagged() {
    let m = model("FSAE_Defaults.tir");
    let fzmax = m.coefficients.fzmax;
    let on = EvalOptions::default();
    let over = m.evaluate(&point(5000.0, 0.05, 0.05, 0.0, 11.1), &on);
    let at = m.evaluate(&point(fzmax, 0.05, 0.05, 0.0, 11.1), &on);
    assert_eq!(over.fx, at.fx);
    assert!(over.limited.fz && !over.limited.kappa && !over.limited.alpha);
    assert_eq!(over.limited.names(), "Fz");
    assert!(!at.limited.any());
    let wide = m.evaluate(&point(800.0, 2.0, 2.0, 0.0, 11.1), &on);
    assert_eq!(wide.limited.list(), vec!["kappa", "alpha"]);
    let off = m.evaluate(&point(5000.0, 0.05, 0.05, 0.0, 11.1), &EvalOptions { apply_limits: false, ..on });
    assert!(!off.limited.any());
    assert_ne!(off.fx, at.fx);
}

/// Turn slip at zero spin is no turn slip: with phit = 0 and gamma = 0,
/// phi = 0, every zeta is 1 (cos(atan(0))) and zeta4 - 1 = SHyp(0) - SVyg/Kya = 0,
/// so the forces equal mode 111's exactly, on every shipped file.
#[test]
fn turn_slip_with_no_spin_is_the_plain_evaluation() {
    let ts = EvalOptions { turn_slip: true, ..EvalOptions::default() };
    for name in FILES {
        let m = model(name);
        for (kappa, alpha) in [(0.0, 0.1), (0.05, -0.05), (-0.1, 0.0)] {
            let p = point(m.coefficients.fnomin, kappa, alpha, 0.0, m.coefficients.longvl);
            let (a, b) = (m.evaluate(&p, &ts), m.evaluate(&p, &EvalOptions::default()));
            assert_eq!((a.fx, a.fy, a.mx, a.my), (b.fx, b.fy, b.mx, b.my), "{name} {kappa} {alpha}");
            assert!((a.mz - b.mz).abs() <= 1e-12 * b.mz.abs().max(1.0), "{name}: {} {}", a.mz, b.mz);
        }
    }
}

/// Turn slip on a file without lateral shifts (FSAE_Defaults: PHY*, PVY* = 0,
/// mfeval's default turn-slip coefficients, all odd or even in phi as the
/// book has them): Fy(-alpha, -phit) = -Fy(alpha, phit) and Fx(alpha, phit) =
/// Fx(-alpha, -phit), at zero camber.
/// Tolerance 1e-9 relative (rounding of the mirrored evaluation).
#[test]
fn turn_slip_is_odd_in_spin() {
    let m = model("FSAE_Defaults.tir");
    let ts = EvalOptions { turn_slip: true, ..EvalOptions::default() };
    let fz = m.coefficients.fnomin;
    let at = |alpha: f64, phit: f64| TyreInput { phit, ..point(fz, 0.05, alpha, 0.0, 11.1) };
    for (alpha, phit) in [(0.05, 0.1), (-0.1, 0.05), (0.15, -0.2)] {
        let (p, q) = (m.evaluate(&at(alpha, phit), &ts), m.evaluate(&at(-alpha, -phit), &ts));
        assert!((p.fy + q.fy).abs() <= 1e-9 * p.fy.abs(), "{alpha} {phit}: {} {}", p.fy, q.fy);
        assert!((p.fx - q.fx).abs() <= 1e-9 * p.fx.abs(), "{alpha} {phit}: {} {}", p.fx, q.fx);
    }
}

/// Scaling LMUY by 0.6 scales the peak of the pure lateral force by 0.6:
/// on a file without vertical shifts (FSAE_Defaults) the peak of
/// Dy sin(Cy atan(...)) is Dy = muy Fz whatever By and Ey (4.E19), and muy
/// is proportional to LMUY (4.E23). Peaks found on a 0.01 deg grid over
/// 0..25 deg: the grid error of a peak is of order (step/width)^2, about
/// 1e-7 relative, so the tolerance is 1e-5.
#[test]
fn lmuy_scaling_scales_the_lateral_peak() {
    let base = model("FSAE_Defaults.tir");
    let mut scaled = base.clone();
    assert!(scaled.coefficients.scale("LMUY", 0.6));
    assert!(!scaled.coefficients.scale("PDY1", 0.6), "only L* factors scale");
    let peak = |m: &TyreModel| {
        (0..2500)
            .map(|i| {
                let alpha = (i as f64 * 0.01).to_radians();
                m.evaluate(
                    &point(700.0, 0.0, alpha, 0.0, 11.1),
                    &EvalOptions { apply_limits: false, ..EvalOptions::default() },
                )
                .fy
                .abs()
            })
            .fold(0.0, f64::max)
    };
    let (p0, p1) = (peak(&base), peak(&scaled));
    assert!((p1 / p0 - 0.6).abs() < 1e-5, "{p0} {p1}");
}

/// Zero camber reuses the cambered pure-slip Fy0 as the Fy0' of the
/// aligning moment (MF 6.x evaluates Fy0 at zero camber for it; at
/// gamma = +0 that is the same call). At gamma = -0 the shortcut is not
/// taken and Fy0' is evaluated again, at +0: every output must be the same
/// bits (up to the sign of a zero, which the CLI prints as 0 either way), on
/// every shipped file, with limits on and off, over load, slip, speed and
/// pressure.
#[test]
fn zero_camber_shortcut_gives_the_general_path_bits() {
    let bits = |o: &setupbench::tyre::TyreOutput| {
        [o.fx, o.fy, o.mz, o.mx, o.my, o.trail, o.mzr, o.mux, o.muy, o.kya, o.kxk, o.re, o.omega, o.fx0, o.fy0, o.mz0]
            .map(|x| (x + 0.0).to_bits())
    };
    for name in FILES {
        let m = model(name);
        for apply_limits in [true, false] {
            let options = EvalOptions { apply_limits, ..EvalOptions::default() };
            for j in 0..400 {
                let s = j as f64 / 400.0;
                let mut input = point(300.0 + 6500.0 * s, -0.3 + 0.6 * ((7 * j) % 400) as f64 / 400.0, 0.0, 0.0, 0.0);
                input.alpha = -0.25 + 0.5 * ((13 * j) % 400) as f64 / 400.0;
                input.vx = 0.2 + 40.0 * ((29 * j) % 400) as f64 / 400.0;
                input.pressure = (j % 3 == 0).then_some(1.6e5 + 1e5 * s);
                let positive = m.evaluate(&input, &options);
                let negative = m.evaluate(&TyreInput { gamma: -0.0, ..input }, &options);
                assert_eq!(bits(&positive), bits(&negative), "{name}, limits {apply_limits}, {input:?}");
            }
        }
    }
}
