//! `setupbench road`: generate an ISO 8608 road profile, or analyse one
//! from CSV. Flags, JSON keys and CSV columns are documented in
//! `docs/cli.md`.

use std::io::Write;
use std::path::PathBuf;

use serde::Serialize;

use super::format::{Table, write_csv, write_json};
use super::quantity_arg::{self, quantity};
use super::{CliError, OutputFormat};
use crate::road::analysis::{OctaveBand, TrackAnalysis, octave_band_levels};
use crate::road::csv_import::read_profile_csv;
use crate::road::iso8608::{ClassLevel, FrequencyBand, RoadClass, RoadPsd};
use crate::road::{
    AnalysisOptions, IsotropicCoherence, Method, Profile, RoadAnalysis, RoadError, RoadSpec, Tracks, analyze, generate,
};
use crate::units::{self, Length, dim};

/// Arguments of `setupbench road`.
#[derive(Debug, clap::Args)]
pub struct RoadArgs {
    /// ISO 8608 class A (smoothest) to H (roughest).
    #[arg(long, value_parser = parse_class, conflicts_with_all = ["gd0", "gd0_omega", "analyze"])]
    pub class: Option<RoadClass>,
    /// Which Gd(n0) of the class: its geometric mean or a limit.
    #[arg(long, value_enum, default_value_t = LimitArg::GeometricMean, requires = "class")]
    pub limit: LimitArg,
    /// Custom Gd(n0) in the n form: PSD at n0 = 0.1 cycles/m [m^3], e.g. 32e-6.
    #[arg(long, conflicts_with_all = ["gd0_omega", "analyze"])]
    pub gd0: Option<f64>,
    /// Custom Gd(Omega0) in the Omega form: PSD at Omega0 = 1 rad/m [m^3], e.g. 5.3e-6 (thesis Table 3.2).
    #[arg(long = "gd0-omega", conflicts_with = "analyze")]
    pub gd0_omega: Option<f64>,
    /// Waviness w (exponent of the PSD).
    #[arg(long, default_value_t = 2.0, allow_negative_numbers = true, conflicts_with = "analyze")]
    pub w: f64,
    /// Lowest spatial frequency of the band [cycles/m].
    #[arg(long = "n-min", default_value_t = FrequencyBand::ISO.n_min, allow_negative_numbers = true)]
    pub n_min: f64,
    /// Highest spatial frequency of the band [cycles/m].
    #[arg(long = "n-max", default_value_t = FrequencyBand::ISO.n_max, allow_negative_numbers = true)]
    pub n_max: f64,
    /// Road length, with its unit (256m, 1km).
    #[arg(long, default_value = "256m", allow_hyphen_values = true, conflicts_with = "analyze",
          value_parser = quantity::<dim::Length>(quantity_arg::ROAD_LENGTH))]
    pub length: Length,
    /// Sample spacing, with its unit (0.05m, 50mm).
    #[arg(long, default_value = "0.05m", allow_hyphen_values = true, conflicts_with = "analyze",
          value_parser = quantity::<dim::Length>(quantity_arg::ROAD_STEP))]
    pub dx: Length,
    /// Seed of the random phases (same seed, same road).
    #[arg(long, default_value_t = 1, conflicts_with = "analyze")]
    pub seed: u64,
    /// Number of wheel paths, 1 or 2.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u8).range(1..=2), conflicts_with = "analyze")]
    pub tracks: u8,
    /// Distance between the two wheel paths, with its unit (1.2m). With --analyze, adds the
    /// isotropic model's coherence for comparison.
    #[arg(long = "track-width", allow_hyphen_values = true, value_parser = quantity::<dim::Length>(quantity_arg::ROAD_LENGTH))]
    pub track_width: Option<Length>,
    /// Synthesis method (same road either way; ifft is O(N log N), cosines O(N M)).
    #[arg(long, value_enum, default_value_t = MethodArg::Ifft, conflicts_with = "analyze")]
    pub method: MethodArg,
    /// Analyse a measured profile from CSV (`x,z` or `x,z_left,z_right`, metres) instead of generating one.
    #[arg(long)]
    pub analyze: Option<PathBuf>,
    /// Welch segment length for --analyze [samples, even]; default: resolves n_min into 8 bins, at most a
    /// quarter of the profile.
    #[arg(long, requires = "analyze")]
    pub segment: Option<usize>,
    /// Output format: table (summary, engineering units), json (SI) or csv (samples or spectrum, SI).
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

/// `--limit` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum LimitArg {
    /// Geometric mean of the class limits.
    GeometricMean,
    /// Lower (smoother) limit.
    Lower,
    /// Upper (rougher) limit.
    Upper,
}

/// `--method` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    /// Direct sum of cosines (thesis eq. 2.111).
    Cosines,
    /// Inverse FFT of the same lines.
    Ifft,
}

pub(super) fn parse_class(text: &str) -> Result<RoadClass, String> {
    let mut chars = text.trim().chars();
    match (chars.next(), chars.next()) {
        (Some(c), None) => RoadClass::from_letter(c),
        _ => None,
    }
    .ok_or_else(|| format!("`{text}` is not an ISO 8608 class; use A (smoothest) to H (roughest)"))
}

impl From<RoadError> for CliError {
    fn from(e: RoadError) -> Self {
        // Every road error comes from the user's parameters or file.
        match e {
            RoadError::InvalidParameter { .. }
            | RoadError::NoClassLimit { .. }
            | RoadError::ProfileTooShort { .. }
            | RoadError::LengthMismatch { .. }
            | RoadError::NonUniformSpacing { .. }
            | RoadError::OutOfRange { .. }
            | RoadError::CsvRead { .. }
            | RoadError::CsvField { .. } => CliError::BadInput(e.to_string()),
        }
    }
}

/// Run `setupbench road`.
pub fn run(args: &RoadArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let band = FrequencyBand::new(args.n_min, args.n_max)?;
    match &args.analyze {
        Some(file) => run_analysis(args, file, band, out),
        None => run_generation(args, band, out),
    }
}

fn target_psd(args: &RoadArgs) -> Result<RoadPsd, CliError> {
    let level = match args.limit {
        LimitArg::GeometricMean => ClassLevel::GeometricMean,
        LimitArg::Lower => ClassLevel::Lower,
        LimitArg::Upper => ClassLevel::Upper,
    };
    Ok(match (args.class, args.gd0, args.gd0_omega) {
        (Some(class), _, _) => RoadPsd::from_class(class, level, args.w)?,
        (None, Some(gd0), _) => RoadPsd::new(gd0, args.w)?,
        (None, None, Some(gd0_omega)) => RoadPsd::from_omega_form(gd0_omega, args.w)?,
        (None, None, None) => {
            return Err(CliError::bad(
                "road: give --class A..H, --gd0 VALUE (m^3 at n0 = 0.1 cycles/m) or --gd0-omega VALUE \
                 (m^3 at Omega0 = 1 rad/m) to generate, or --analyze FILE.csv",
            ));
        }
    })
}

/// JSON of a generated road.
#[derive(Serialize)]
struct GeneratedJson<'a> {
    class: RoadClass,
    gd_n0: f64,
    gd_omega0: f64,
    w: f64,
    n_min: f64,
    n_max: f64,
    length: f64,
    dx: f64,
    samples: usize,
    seed: u64,
    method: Method,
    tracks: u8,
    track_width: Option<f64>,
    rms_target: f64,
    rms: Vec<f64>,
    x: &'a [f64],
    #[serde(skip_serializing_if = "Option::is_none")]
    z: Option<&'a [f64]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    z_left: Option<&'a [f64]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    z_right: Option<&'a [f64]>,
}

fn rms_of_period(z: &[f64]) -> f64 {
    // The last sample repeats the first: one period is all but the last.
    let period = &z[..z.len() - 1];
    let mean = period.iter().sum::<f64>() / period.len() as f64;
    (period.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / period.len() as f64).sqrt()
}

fn run_generation(args: &RoadArgs, band: FrequencyBand, out: &mut dyn Write) -> Result<(), CliError> {
    let psd = target_psd(args)?;
    let (length, dx) = (args.length.si(), args.dx.si());
    let tracks = match (args.tracks, args.track_width) {
        (2, width) => Tracks::Two { track_width: width.map_or(1.2, |w| w.si()) },
        (_, Some(_)) => return Err(CliError::bad("--track-width needs --tracks 2")),
        _ => Tracks::Single,
    };
    let method = match args.method {
        MethodArg::Cosines => Method::Cosines,
        MethodArg::Ifft => Method::Ifft,
    };
    let spec = RoadSpec { psd, band, length, dx, seed: args.seed, tracks };
    let profile = generate(&spec, method)?;
    let rms: Vec<f64> =
        std::iter::once(&profile.z_left).chain(profile.z_right.as_ref()).map(|z| rms_of_period(z)).collect();
    let track_width = match tracks {
        Tracks::Two { track_width } => Some(track_width),
        Tracks::Single => None,
    };
    match args.format {
        OutputFormat::Csv => write_profile_csv(out, &profile),
        OutputFormat::Json => {
            let two = profile.z_right.is_some();
            write_json(
                out,
                &GeneratedJson {
                    class: psd.class(),
                    gd_n0: psd.gd_n0,
                    gd_omega0: psd.gd_omega0(),
                    w: psd.w,
                    n_min: band.n_min,
                    n_max: band.n_max,
                    length: profile.length(),
                    dx: profile.dx(),
                    samples: profile.len(),
                    seed: args.seed,
                    method,
                    tracks: args.tracks,
                    track_width,
                    rms_target: psd.rms_in_band(&band),
                    rms,
                    x: &profile.x,
                    z: (!two).then_some(profile.z_left.as_slice()),
                    z_left: two.then_some(profile.z_left.as_slice()),
                    z_right: profile.z_right.as_deref(),
                },
            )
        }
        OutputFormat::Table => {
            let mut t = Table::new(["quantity", "value"]);
            t.row(["ISO 8608 class".to_string(), psd.class().to_string()]);
            t.row(["Gd(n0) at 0.1 cycles/m [1e-6 m^3]".to_string(), sig(psd.gd_n0 * 1e6)]);
            t.row(["Gd(Omega0) at 1 rad/m [1e-6 m^3]".to_string(), sig(psd.gd_omega0() * 1e6)]);
            t.row(["waviness w".to_string(), sig(psd.w)]);
            t.row(["band [cycles/m]".to_string(), format!("{} - {}", band.n_min, band.n_max)]);
            t.row(["length [m]".to_string(), sig(profile.length())]);
            t.row(["dx [mm]".to_string(), sig(profile.dx() * 1e3)]);
            t.row(["samples".to_string(), profile.len().to_string()]);
            t.row(["seed".to_string(), args.seed.to_string()]);
            t.row(["method".to_string(), format!("{method:?}").to_lowercase()]);
            if let Some(width) = track_width {
                t.row(["track width [mm]".to_string(), sig(width * 1e3)]);
            }
            t.row(["RMS target (band integral) [mm]".to_string(), sig(psd.rms_in_band(&band) * 1e3)]);
            let names = if rms.len() == 2 { ["RMS left [mm]", "RMS right [mm]"] } else { ["RMS [mm]", ""] };
            for (name, value) in names.iter().zip(&rms) {
                t.row([name.to_string(), sig(value * 1e3)]);
            }
            write!(out, "{}", t.render())?;
            writeln!(out, "(use --format csv for the samples)")?;
            Ok(())
        }
    }
}

/// Four significant digits for tables.
fn sig(value: f64) -> String {
    format!("{}", units::round_significant(value, 4))
}

fn write_profile_csv(out: &mut dyn Write, profile: &Profile) -> Result<(), CliError> {
    use crate::number_text::push_fixed;
    let header: &[&str] = if profile.z_right.is_some() { &["x", "z_left", "z_right"] } else { &["x", "z"] };
    write_csv(out, header, std::iter::empty())?;
    // Rows as `{:.6},{:.9}[,{:.9}]`: numbers never need CSV quoting.
    crate::text_output::write_rows(out, profile.len(), |j, row| {
        push_fixed(row, profile.x[j], 6);
        row.push(b',');
        push_fixed(row, profile.z_left[j], 9);
        if let Some(right) = &profile.z_right {
            row.push(b',');
            push_fixed(row, right[j], 9);
        }
        row.push(b'\n');
    })?;
    Ok(())
}

/// Per-track summary in the analysis JSON.
#[derive(Serialize)]
struct TrackJson {
    gd_n0: f64,
    w: f64,
    class: RoadClass,
    rms: f64,
}

impl From<&TrackAnalysis> for TrackJson {
    fn from(t: &TrackAnalysis) -> Self {
        TrackJson { gd_n0: t.fit.psd.gd_n0, w: t.fit.psd.w, class: t.class, rms: t.rms }
    }
}

#[derive(Serialize)]
struct SpectrumJson<'a> {
    n: &'a [f64],
    g: &'a [f64],
}

#[derive(Serialize)]
struct CoherenceJson<'a> {
    n: &'a [f64],
    gamma2: &'a [f64],
    #[serde(skip_serializing_if = "Option::is_none")]
    model_gamma2: Option<Vec<f64>>,
    segments: usize,
}

#[derive(Serialize)]
struct OctaveJson {
    n_centre: f64,
    level: f64,
    bins: usize,
}

/// JSON of an analysis.
#[derive(Serialize)]
struct AnalysisJson<'a> {
    file: String,
    samples: usize,
    dx: f64,
    length: f64,
    tracks: u8,
    gd_n0: f64,
    gd_omega0: f64,
    w: f64,
    class: RoadClass,
    rms: f64,
    fit_n_min: f64,
    fit_n_max: f64,
    fit_bins: usize,
    segment_len: usize,
    segments: usize,
    octave_bands: Vec<OctaveJson>,
    psd: SpectrumJson<'a>,
    left: Option<TrackJson>,
    right: Option<TrackJson>,
    coherence: Option<CoherenceJson<'a>>,
}

fn run_analysis(
    args: &RoadArgs,
    file: &std::path::Path,
    band: FrequencyBand,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let profile = read_profile_csv(file)?;
    let model = args.track_width.map(|w| w.si());
    let analysis = analyze(&profile, &AnalysisOptions { band, segment_len: args.segment })?;
    let summary = &analysis.summary;
    let octaves = octave_band_levels(&summary.spectrum, summary.fit.psd.w, &band);
    let model_gamma2 = |n: &[f64]| -> Result<Option<Vec<f64>>, CliError> {
        match model {
            Some(width) => {
                let m = IsotropicCoherence::new(width, summary.fit.psd.w)?;
                Ok(Some(n.iter().map(|n| m.gamma2(*n)).collect()))
            }
            None => Ok(None),
        }
    };
    match args.format {
        OutputFormat::Json => {
            let coherence = match &analysis.coherence {
                Some(c) => Some(CoherenceJson {
                    n: &c.n,
                    gamma2: &c.gamma2,
                    model_gamma2: model_gamma2(&c.n)?,
                    segments: c.segments,
                }),
                None => None,
            };
            let json = AnalysisJson {
                file: file.display().to_string(),
                samples: profile.len(),
                dx: profile.dx(),
                length: profile.length(),
                tracks: if profile.is_two_track() { 2 } else { 1 },
                gd_n0: summary.fit.psd.gd_n0,
                gd_omega0: summary.fit.psd.gd_omega0(),
                w: summary.fit.psd.w,
                class: summary.class,
                rms: summary.rms,
                fit_n_min: summary.fit.n_fit_min,
                fit_n_max: summary.fit.n_fit_max,
                fit_bins: summary.fit.bins,
                segment_len: summary.spectrum.segment_len,
                segments: summary.spectrum.segments,
                octave_bands: octaves
                    .iter()
                    .map(|o| OctaveJson { n_centre: o.n_centre, level: o.level, bins: o.bins })
                    .collect(),
                psd: SpectrumJson { n: &summary.spectrum.n, g: &summary.spectrum.g },
                left: analysis.right.as_ref().map(|_| TrackJson::from(&analysis.left)),
                right: analysis.right.as_ref().map(TrackJson::from),
                coherence,
            };
            write_json(out, &json)
        }
        OutputFormat::Csv => write_spectrum_csv(out, &analysis, model_gamma2),
        OutputFormat::Table => {
            let model = match &analysis.coherence {
                Some(c) => model_gamma2(&c.n)?,
                None => None,
            };
            write_analysis_table(out, file, &profile, &analysis, &octaves, model.as_deref())
        }
    }
}

fn write_spectrum_csv(
    out: &mut dyn Write,
    analysis: &RoadAnalysis,
    model_gamma2: impl Fn(&[f64]) -> Result<Option<Vec<f64>>, CliError>,
) -> Result<(), CliError> {
    let s = &analysis.summary.spectrum;
    match (&analysis.right, &analysis.coherence) {
        (Some(right), Some(coherence)) => {
            let model = model_gamma2(&coherence.n)?;
            let mut header = vec!["n", "g", "g_left", "g_right", "gamma2"];
            if model.is_some() {
                header.push("model_gamma2");
            }
            let rows = (0..s.n.len()).map(|k| {
                let mut row = vec![
                    format!("{:.6}", s.n[k]),
                    format!("{:e}", s.g[k]),
                    format!("{:e}", analysis.left.spectrum.g[k]),
                    format!("{:e}", right.spectrum.g[k]),
                    format!("{:.6}", coherence.gamma2[k]),
                ];
                if let Some(m) = &model {
                    row.push(format!("{:.6}", m[k]));
                }
                row
            });
            write_csv(out, &header, rows)
        }
        _ => {
            write_csv(out, &["n", "g"], (0..s.n.len()).map(|k| vec![format!("{:.6}", s.n[k]), format!("{:e}", s.g[k])]))
        }
    }
}

fn write_analysis_table(
    out: &mut dyn Write,
    file: &std::path::Path,
    profile: &Profile,
    analysis: &RoadAnalysis,
    octaves: &[OctaveBand],
    model_gamma2: Option<&[f64]>,
) -> Result<(), CliError> {
    let s = &analysis.summary;
    let mut t = Table::new(["quantity", "value"]);
    t.row(["file".to_string(), file.display().to_string()]);
    t.row(["samples".to_string(), profile.len().to_string()]);
    t.row(["length [m]".to_string(), sig(profile.length())]);
    t.row(["dx [mm]".to_string(), sig(profile.dx() * 1e3)]);
    t.row(["ISO 8608 class".to_string(), s.class.to_string()]);
    t.row(["Gd(n0) at 0.1 cycles/m [1e-6 m^3]".to_string(), sig(s.fit.psd.gd_n0 * 1e6)]);
    t.row(["Gd(Omega0) at 1 rad/m [1e-6 m^3]".to_string(), sig(s.fit.psd.gd_omega0() * 1e6)]);
    t.row(["waviness w".to_string(), format!("{:.3}", s.fit.psd.w)]);
    t.row(["fit band [cycles/m]".to_string(), format!("{:.4} - {:.4}", s.fit.n_fit_min, s.fit.n_fit_max)]);
    t.row(["RMS (detrended) [mm]".to_string(), sig(s.rms * 1e3)]);
    t.row(["Welch segments x samples".to_string(), format!("{} x {}", s.spectrum.segments, s.spectrum.segment_len)]);
    if let Some(right) = &analysis.right {
        for (name, track) in [("left", &analysis.left), ("right", right)] {
            t.row([
                format!("{name}: class, Gd(n0) [1e-6 m^3], w, RMS [mm]"),
                format!(
                    "{}, {}, {:.3}, {}",
                    track.class,
                    sig(track.fit.psd.gd_n0 * 1e6),
                    track.fit.psd.w,
                    sig(track.rms * 1e3)
                ),
            ]);
        }
    }
    write!(out, "{}", t.render())?;
    writeln!(out)?;
    let mut bands = Table::new(["octave centre [cycles/m]", "PSD (n/n0)^w [1e-6 m^3]", "bins"]);
    for o in octaves {
        bands.row([sig(o.n_centre), sig(o.level * 1e6), o.bins.to_string()]);
    }
    write!(out, "{}", bands.render())?;
    if let Some(c) = &analysis.coherence {
        writeln!(out)?;
        let mut headers = vec!["n [cycles/m]", "coherence gamma^2"];
        if model_gamma2.is_some() {
            headers.push("isotropic model gamma^2");
        }
        let mut coh = Table::new(headers);
        for target in [0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0] {
            if let Some(k) = c.n.iter().position(|n| *n >= target) {
                let mut row = vec![sig(c.n[k]), format!("{:.3}", c.gamma2[k])];
                if let Some(m) = model_gamma2 {
                    row.push(format!("{:.3}", m[k]));
                }
                coh.row(row);
            }
        }
        write!(out, "{}", coh.render())?;
    }
    Ok(())
}
