//! ISO 8608 road descriptions: the displacement PSD, its two forms, the
//! road classes A–H and the spatial frequency band.
//!
//! Model (ISO 8608:2016 §5; thesis §2.5, Tables 2.1, 2.2 and 3.2):
//!
//! ```text
//! Gd(n)     = Gd(n0) (n / n0)^-w            n  [cycles/m], n0 = 0.1 cycles/m
//! Gd(Omega) = Gd(Omega0) (Omega / Omega0)^-w  Omega [rad/m], Omega0 = 1 rad/m
//! ```
//!
//! The thesis prints n0 = 0.01 cycles/m in the text; ISO 8608 and the
//! thesis's own Table 2.1 use 0.1 (see `docs/thesis-corrections.md`).
//!
//! **Converting the two forms.** The variance in a frequency interval is the
//! same whichever variable measures it, `Gd(Omega) dOmega = Gd(n) dn`, and
//! `Omega = 2 pi n`, so `Gd(Omega) = Gd(n = Omega / 2 pi) / (2 pi)`. At
//! `Omega0`:
//!
//! ```text
//! Gd(Omega0) = Gd(n0) (Omega0 / (2 pi n0))^-w / (2 pi) = Gd(n0) (2 pi n0 / Omega0)^w / (2 pi)
//! ```
//!
//! For w = 2 and Omega0 = 1 rad/m this is `Gd(n0) 2 pi n0^2` (thesis corrections: 32e-6 m^3
//! becomes 2.01e-6 m^3), the exponent w is the same in both forms. The thesis's
//! Table 3.2 (Gd(Omega0) = 5.3, 2.1, 0.7 e-6 m^3 with w = 2.4, 2.3, 1.8) is in
//! the Omega form; converted, Gd(n0) = 101.6, 38.4 and 10.2 e-6 m^3, i.e. ISO
//! classes B, B and A, although the thesis labels them A, B and C.
//!
//! **Classes.** ISO 8608 Table 1 gives the class limits of Gd(n0) as
//! `2^(2k-1) 1e-6 m^3`, k = 3..9 (thesis Table 2.2: these are the class
//! *boundaries*), with the geometric mean of class c (A = 0) at
//! `16e-6 4^c m^3`. Class A is the smoothest road and has no lower limit; H
//! the roughest and has no upper limit. A value on a boundary belongs to the
//! rougher class (classes are `[lower, upper)`).
//!
//! **Band.** ISO 8608 classifies over 0.011–2.83 cycles/m: the eight octave
//! bands centred on 2^-6 ... 2^1 cycles/m (edges centre / sqrt 2 ... centre
//! sqrt 2), wavelengths 91 m to 0.35 m. Longer waves are the road's vertical
//! alignment (grades, crests), not roughness, and a vehicle follows them
//! quasi-statically; shorter waves are filtered by the tyre contact patch
//! (about 0.1–0.2 m long) and are texture rather than ride input.

use super::RoadError;

/// Reference spatial frequency n0 of the n form [cycles/m] (ISO 8608).
pub const N0: f64 = 0.1;
/// Reference angular spatial frequency Omega0 of the Omega form [rad/m] (ISO 8608).
pub const OMEGA0: f64 = 1.0;

/// Class boundaries of Gd(n0) [m^3]: A|B, B|C, ..., G|H (ISO 8608 Table 1).
const BOUNDARIES: [f64; 7] = [32e-6, 128e-6, 512e-6, 2048e-6, 8192e-6, 32768e-6, 131072e-6];

/// ISO 8608 road class, A the smoothest, H the roughest.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
pub enum RoadClass {
    /// Gd(n0) geometric mean 16e-6 m^3, below 32e-6 m^3.
    A,
    /// Gd(n0) geometric mean 64e-6 m^3.
    B,
    /// Gd(n0) geometric mean 256e-6 m^3.
    C,
    /// Gd(n0) geometric mean 1024e-6 m^3.
    D,
    /// Gd(n0) geometric mean 4096e-6 m^3.
    E,
    /// Gd(n0) geometric mean 16384e-6 m^3.
    F,
    /// Gd(n0) geometric mean 65536e-6 m^3.
    G,
    /// Gd(n0) geometric mean 262144e-6 m^3, above 131072e-6 m^3.
    H,
}

/// Which value of a class to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ClassLevel {
    /// The geometric mean of the class limits (ISO 8608 Table 1).
    #[default]
    GeometricMean,
    /// The lower (smoother) limit; class A has none.
    Lower,
    /// The upper (rougher) limit; class H has none.
    Upper,
}

/// Gd(n0) limits of one class [m^3].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ClassBand {
    /// The class.
    pub class: RoadClass,
    /// Lower limit of Gd(n0) [m^3]; `None` for class A.
    pub lower: Option<f64>,
    /// Geometric mean of Gd(n0) [m^3].
    pub geometric_mean: f64,
    /// Upper limit of Gd(n0) [m^3]; `None` for class H.
    pub upper: Option<f64>,
}

impl RoadClass {
    /// All classes, smoothest first.
    pub const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];

    /// Class letter.
    pub fn letter(self) -> char {
        (b'A' + self.index() as u8) as char
    }

    /// Class from its letter (either case).
    pub fn from_letter(letter: char) -> Option<RoadClass> {
        let i = (letter.to_ascii_uppercase() as u32).checked_sub('A' as u32)? as usize;
        RoadClass::ALL.get(i).copied()
    }

    fn index(self) -> usize {
        self as usize
    }

    /// The class's limits and geometric mean of Gd(n0).
    pub fn band(self) -> ClassBand {
        let i = self.index();
        ClassBand {
            class: self,
            lower: i.checked_sub(1).map(|j| BOUNDARIES[j]),
            geometric_mean: 16e-6 * 4f64.powi(i as i32),
            upper: BOUNDARIES.get(i).copied(),
        }
    }

    /// Gd(n0) of this class at `level` [m^3].
    pub fn gd_n0(self, level: ClassLevel) -> Result<f64, RoadError> {
        let band = self.band();
        match level {
            ClassLevel::GeometricMean => Ok(band.geometric_mean),
            ClassLevel::Lower => band.lower.ok_or(RoadError::NoClassLimit { class: self.letter(), limit: "lower" }),
            ClassLevel::Upper => band.upper.ok_or(RoadError::NoClassLimit { class: self.letter(), limit: "upper" }),
        }
    }

    /// The class a Gd(n0) [m^3] falls in; a boundary value belongs to the rougher class.
    pub fn classify(gd_n0: f64) -> RoadClass {
        let i = BOUNDARIES.iter().take_while(|&&b| gd_n0 >= b).count();
        RoadClass::ALL[i]
    }
}

impl std::fmt::Display for RoadClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.letter())
    }
}

/// Limits of every class, smoothest first (for plotting the ISO bands).
pub fn class_bands() -> [ClassBand; 8] {
    RoadClass::ALL.map(RoadClass::band)
}

/// A spatial frequency band [cycles/m].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FrequencyBand {
    /// Lowest spatial frequency [cycles/m].
    pub n_min: f64,
    /// Highest spatial frequency [cycles/m].
    pub n_max: f64,
}

impl FrequencyBand {
    /// The ISO 8608 classification band, 0.011–2.83 cycles/m.
    pub const ISO: FrequencyBand = FrequencyBand { n_min: 0.011, n_max: 2.83 };

    /// A checked band: 0 < n_min < n_max, both finite.
    pub fn new(n_min: f64, n_max: f64) -> Result<FrequencyBand, RoadError> {
        if !(n_min.is_finite() && n_min > 0.0) {
            return Err(RoadError::InvalidParameter {
                name: "n_min",
                value: n_min,
                allowed: "lowest spatial frequency must be a positive number of cycles/m".into(),
            });
        }
        if !(n_max.is_finite() && n_max > n_min) {
            return Err(RoadError::InvalidParameter {
                name: "n_max",
                value: n_max,
                allowed: format!("highest spatial frequency must exceed n_min = {n_min} cycles/m"),
            });
        }
        Ok(FrequencyBand { n_min, n_max })
    }

    /// Longest wavelength of the band, 1 / n_min [m].
    pub fn longest_wavelength(&self) -> f64 {
        1.0 / self.n_min
    }

    /// Shortest wavelength of the band, 1 / n_max [m].
    pub fn shortest_wavelength(&self) -> f64 {
        1.0 / self.n_max
    }
}

impl Default for FrequencyBand {
    fn default() -> Self {
        FrequencyBand::ISO
    }
}

/// The largest waviness w [-]: 5, well past the 1.5 to 3.5 of measured
/// roads (ISO 8608 takes 2). Past it (n / n0)^-w overflows at the band's
/// ends (w = 1e12 printed a NaN RMS).
pub const MAX_WAVINESS: f64 = 5.0;

/// A road's displacement PSD `Gd(n) = gd_n0 (n / n0)^-w`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RoadPsd {
    /// Gd(n0), the PSD at n0 = 0.1 cycles/m [m^3] (m^2 per cycle/m).
    pub gd_n0: f64,
    /// Waviness, the exponent w of the power law [-].
    pub w: f64,
}

impl RoadPsd {
    /// A checked PSD from the n form: Gd(n0) [m^3] > 0 and w [-] > 0.
    pub fn new(gd_n0: f64, w: f64) -> Result<RoadPsd, RoadError> {
        if !(gd_n0.is_finite() && gd_n0 > 0.0) {
            return Err(RoadError::InvalidParameter {
                name: "gd_n0",
                value: gd_n0,
                allowed: "Gd(n0) must be a positive number of m^3 (e.g. 32e-6)".into(),
            });
        }
        if !(w > 0.0 && w <= MAX_WAVINESS) {
            return Err(RoadError::InvalidParameter {
                name: "w",
                value: w,
                allowed:
                    "waviness w must be above 0 and at most 5 (ISO 8608 uses 2; measured roads lie near 1.5 to 3.5)"
                        .into(),
            });
        }
        Ok(RoadPsd { gd_n0, w })
    }

    /// The ISO 8608 road of `class` at its class's geometric mean, with the
    /// standard's waviness w = 2 (ISO 8608 Table 1): the road of the
    /// thesis's examples and of every default scenario.
    pub fn iso_class(class: RoadClass) -> RoadPsd {
        RoadPsd { gd_n0: class.band().geometric_mean, w: 2.0 }
    }

    /// ISO 8608 class at `level` with waviness w [-] (ISO 8608: 2).
    pub fn from_class(class: RoadClass, level: ClassLevel, w: f64) -> Result<RoadPsd, RoadError> {
        RoadPsd::new(class.gd_n0(level)?, w)
    }

    /// From the Omega form: Gd(Omega0) at Omega0 = 1 rad/m [m^3] and w [-]
    /// (e.g. the thesis's Table 3.2).
    pub fn from_omega_form(gd_omega0: f64, w: f64) -> Result<RoadPsd, RoadError> {
        if !(gd_omega0.is_finite() && gd_omega0 > 0.0) {
            return Err(RoadError::InvalidParameter {
                name: "gd_omega0",
                value: gd_omega0,
                allowed: "Gd(Omega0) must be a positive number of m^3 (e.g. 2e-6)".into(),
            });
        }
        let probe = RoadPsd::new(1.0, w)?;
        RoadPsd::new(gd_omega0 / probe.omega_factor(), w)
    }

    /// Gd(Omega0) / Gd(n0) = (2 pi n0 / Omega0)^w / (2 pi).
    fn omega_factor(&self) -> f64 {
        let two_pi = 2.0 * std::f64::consts::PI;
        (two_pi * N0 / OMEGA0).powf(self.w) / two_pi
    }

    /// Gd(Omega0), the Omega-form PSD at Omega0 = 1 rad/m [m^3] (m^2 per rad/m).
    pub fn gd_omega0(&self) -> f64 {
        self.gd_n0 * self.omega_factor()
    }

    /// Gd(n) at spatial frequency `n` [cycles/m], in [m^3].
    pub fn gd(&self, n: f64) -> f64 {
        self.gd_n0 * (n / N0).powf(-self.w)
    }

    /// Gd(Omega) at angular spatial frequency `omega` [rad/m], in [m^3].
    pub fn gd_omega(&self, omega: f64) -> f64 {
        self.gd_omega0() * (omega / OMEGA0).powf(-self.w)
    }

    /// ISO class of this PSD's Gd(n0).
    pub fn class(&self) -> RoadClass {
        RoadClass::classify(self.gd_n0)
    }

    /// Variance of the profile between `a` and `b` [cycles/m], the integral
    /// of Gd(n) dn [m^2] (closed form; `a <= b`).
    pub fn variance_between(&self, a: f64, b: f64) -> f64 {
        // integral of n^-w from a to b = a^(1-w) (1 - (b/a)^(1-w)) / (w - 1), written
        // with expm1 so that it stays accurate as w -> 1 (the limit is ln(b/a)).
        let log_ratio = (b / a).ln();
        let s = 1.0 - self.w;
        let integral = if (s * log_ratio).abs() < 1e-12 {
            a.powf(s) * log_ratio
        } else {
            a.powf(s) * (s * log_ratio).exp_m1() / s
        };
        self.gd_n0 * N0.powf(self.w) * integral
    }

    /// RMS height of the profile over `band` [m].
    pub fn rms_in_band(&self, band: &FrequencyBand) -> f64 {
        self.variance_between(band.n_min, band.n_max).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corrected_conversion_for_w_2() {
        // docs/thesis-corrections.md: Gd(Omega0 = 1) = Gd(n0) 2 pi n0^2 for w = 2: 32e-6 -> 2.0e-6 m^3
        // (Table 2.1 rounds 2.01e-6 to 2).
        let psd = RoadPsd::new(32e-6, 2.0).unwrap();
        let expected = 32e-6 * 2.0 * std::f64::consts::PI * 0.01;
        assert!((psd.gd_omega0() - expected).abs() < 1e-18, "{}", psd.gd_omega0());
        assert!((psd.gd_omega0() - 2.0e-6).abs() < 0.02e-6);
    }

    #[test]
    fn table_2_1_columns_agree_at_every_boundary() {
        // Table 2.1: Omega-form boundaries 2, 8, 32, ... 8192 e-6 m^3 (rounded to 1 %).
        let omega_limits = [2.0, 8.0, 32.0, 128.0, 512.0, 2048.0, 8192.0];
        for (b, omega) in BOUNDARIES.iter().zip(omega_limits) {
            let psd = RoadPsd::new(*b, 2.0).unwrap();
            let rel = psd.gd_omega0() / (omega * 1e-6) - 1.0;
            // 2 pi 0.01 * 32 = 2.0106: the table rounds to whole numbers, 0.53 % high.
            assert!(rel.abs() < 0.006, "{b}: {rel}");
        }
    }

    /// The variance in corresponding frequency intervals must be the same in
    /// both forms, for any w: integrate each form numerically (Simpson) over
    /// n in [0.05, 1] cycles/m, Omega in [2 pi 0.05, 2 pi 1] rad/m.
    #[test]
    fn omega_form_conversion_conserves_variance_for_general_w() {
        // Table 3.2's three roads and two extra exponents.
        for (gd_omega0, w) in [(5.3e-6, 2.4), (2.1e-6, 2.3), (0.7e-6, 1.8), (1e-6, 1.0), (3e-6, 3.1)] {
            let psd = RoadPsd::from_omega_form(gd_omega0, w).unwrap();
            let omega_form = |omega: f64| gd_omega0 * omega.powf(-w);
            let n_form = |n: f64| psd.gd(n);
            let two_pi = 2.0 * std::f64::consts::PI;
            let var_n = simpson(n_form, 0.05, 1.0);
            let var_omega = simpson(omega_form, two_pi * 0.05, two_pi * 1.0);
            // Simpson with 20000 panels on a smooth integrand: error far below 1e-9.
            assert!((var_n / var_omega - 1.0).abs() < 1e-9, "w {w}: {var_n} vs {var_omega}");
        }
    }

    #[test]
    fn table_3_2_roads_convert_to_iso_classes_b_b_a() {
        // Gd(n0) = Gd(Omega0) 2 pi (2 pi n0)^-w, evaluated independently (Python, double
        // precision): 101.58e-6, 38.422e-6, 10.152e-6 m^3.
        let expected = [
            (5.3e-6, 2.4, 101.583_706e-6, RoadClass::B),
            (2.1e-6, 2.3, 38.422_486e-6, RoadClass::B),
            (0.7e-6, 1.8, 10.152_059e-6, RoadClass::A),
        ];
        for (gd_omega0, w, gd_n0, class) in expected {
            let psd = RoadPsd::from_omega_form(gd_omega0, w).unwrap();
            // 8 significant digits quoted: 1e-7 relative.
            assert!((psd.gd_n0 / gd_n0 - 1.0).abs() < 1e-7, "{psd:?}");
            assert_eq!(psd.class(), class);
            assert!((psd.gd_omega0() / gd_omega0 - 1.0).abs() < 1e-14, "round trip");
        }
    }

    fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
        let panels = 20_000;
        let h = (b - a) / panels as f64;
        let mut sum = f(a) + f(b);
        for i in 1..panels {
            let weight = if i % 2 == 1 { 4.0 } else { 2.0 };
            sum += weight * f(a + i as f64 * h);
        }
        sum * h / 3.0
    }

    #[test]
    fn closed_form_variance_matches_quadrature() {
        for w in [0.5, 1.0, 1.0 + 1e-13, 2.0, 2.7] {
            let psd = RoadPsd::new(64e-6, w).unwrap();
            let exact = psd.variance_between(0.011, 2.83);
            // Simpson in log n (substitute n = e^u) is accurate for the steep power law.
            let numeric = simpson(|u: f64| psd.gd(u.exp()) * u.exp(), 0.011f64.ln(), 2.83f64.ln());
            assert!((exact / numeric - 1.0).abs() < 1e-9, "w {w}: {exact} vs {numeric}");
        }
        // w = 2 by hand: Gd(n0) n0^2 (1/a - 1/b).
        let psd = RoadPsd::new(64e-6, 2.0).unwrap();
        let by_hand = 64e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83);
        assert!((psd.variance_between(0.011, 2.83) / by_hand - 1.0).abs() < 1e-12);
    }

    #[test]
    fn class_limits_follow_iso_table() {
        // Thesis Table 2.2 / thesis corrections: boundaries 2^(2k-1) 1e-6 m^3 for k = 3..9.
        for (k, b) in (3..=9).zip(BOUNDARIES) {
            assert_eq!(b, 2f64.powi(2 * k - 1) * 1e-6);
        }
        let c = RoadClass::C.band();
        assert_eq!((c.lower, c.geometric_mean, c.upper), (Some(128e-6), 256e-6, Some(512e-6)));
        assert_eq!(RoadClass::A.band().lower, None);
        assert_eq!(RoadClass::H.band().upper, None);
        assert_eq!(RoadClass::H.band().geometric_mean, 262144e-6);
        for band in class_bands().iter().filter(|b| b.lower.is_some() && b.upper.is_some()) {
            // The geometric mean is the geometric mean of the limits.
            let gm = (band.lower.unwrap() * band.upper.unwrap()).sqrt();
            assert!((gm / band.geometric_mean - 1.0).abs() < 1e-15);
        }
        assert!(matches!(RoadClass::A.gd_n0(ClassLevel::Lower), Err(RoadError::NoClassLimit { class: 'A', .. })));
        assert!(matches!(RoadClass::H.gd_n0(ClassLevel::Upper), Err(RoadError::NoClassLimit { class: 'H', .. })));
    }

    #[test]
    fn classify_at_and_around_boundaries() {
        for (i, &b) in BOUNDARIES.iter().enumerate() {
            assert_eq!(RoadClass::classify(b * (1.0 - 1e-12)), RoadClass::ALL[i]);
            assert_eq!(RoadClass::classify(b), RoadClass::ALL[i + 1]);
        }
        for class in RoadClass::ALL {
            assert_eq!(RoadClass::classify(class.band().geometric_mean), class);
            assert_eq!(RoadClass::from_letter(class.letter().to_ascii_lowercase()), Some(class));
        }
        assert_eq!(RoadClass::classify(1e-9), RoadClass::A);
        assert_eq!(RoadClass::classify(1.0), RoadClass::H);
        assert_eq!(RoadClass::from_letter('I'), None);
    }

    #[test]
    fn rejects_non_positive_w_and_gd() {
        assert!(matches!(RoadPsd::new(1e-6, 0.0), Err(RoadError::InvalidParameter { name: "w", .. })));
        assert!(matches!(RoadPsd::new(1e-6, -2.0), Err(RoadError::InvalidParameter { name: "w", .. })));
        assert!(matches!(RoadPsd::new(1e-6, f64::NAN), Err(RoadError::InvalidParameter { name: "w", .. })));
        assert!(matches!(RoadPsd::new(0.0, 2.0), Err(RoadError::InvalidParameter { name: "gd_n0", .. })));
        assert!(FrequencyBand::new(0.5, 0.1).is_err());
        assert!(FrequencyBand::new(-0.1, 1.0).is_err());
    }

    #[test]
    fn iso_class_is_the_geometric_mean_at_waviness_two() {
        // ISO 8608 Table 1: class A's geometric mean is 16e-6 m^3 and each
        // class is four times the one before.
        let mut expected = 16e-6;
        for class in RoadClass::ALL {
            let psd = RoadPsd::iso_class(class);
            assert_eq!(psd.w, 2.0);
            assert!((psd.gd_n0 / expected - 1.0).abs() < 1e-12, "{class}: {} vs {expected}", psd.gd_n0);
            assert_eq!(Ok(psd), RoadPsd::from_class(class, ClassLevel::GeometricMean, 2.0));
            expected *= 4.0;
        }
    }
}
