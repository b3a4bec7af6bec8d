//! The largest computation any input may ask for.
//!
//! Every input that sets the size of the work (a speed and a road length
//! set the number of time steps, a spacing the number of road samples, a
//! count the number of frequencies) is checked against a bound here before
//! anything is allocated, so that a typo such as `--speed 1e-12` or
//! `tyre_rate = "1e23 N/mm"` is refused at once, saying the size and the
//! bound, instead of running for hours or aborting on a failed allocation.
//! The bounds are generous for real work: the largest shipped study or run
//! uses well under a tenth of each.

/// Time steps of one time-domain run: the car over a road, or a vehicle
/// over a bridge. 5e6 steps are 83 min of driving at a 1 ms step, and hold
/// about 0.5 GB of a full car's histories (12 samples of 8 bytes a step);
/// with the road and the metrics' FFT scratch, a run at the bound peaks at
/// about 1.2 GB (measured: `simulate --dx 1e-4m` on the default 500 m).
pub const TIME_STEPS: usize = 5_000_000;

/// Samples of one generated road track (length / spacing): 2^26, a 670 km
/// road at 1 cm, 1 GiB of complex FFT buffer (a 10 km road at 1 cm has 1e6).
pub const ROAD_SAMPLES: usize = 1 << 26;

/// Frequencies of one response or spectral grid: 1e5, a hundred times the
/// analyses' default of 1,200.
pub const FREQUENCY_POINTS: usize = 100_000;

/// Points of one `FROM:TO:STEP` range in a command-line flag (a sweep, a
/// diagram axis, a speed list): 10,000.
pub const RANGE_POINTS: usize = 10_000;

/// Points of one parameter study (`study`: the grid's product of levels,
/// or the Latin hypercube's samples): 1e6, a hundred machines' worth of
/// shards of the largest shipped study, and 8 MB a parameter of design.
pub const STUDY_POINTS: usize = 1_000_000;

/// A computation larger than its bound, refused before it started.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{what} would be {}, more than the {bound} allowed; {hint}", size_text(*size))]
pub struct TooMuchWork {
    /// What is counted, with what sets it (`"time steps (duration / step)"`).
    pub what: String,
    /// The size asked for [count]; infinite or NaN when the inputs give no
    /// finite size.
    pub size: f64,
    /// The bound [count].
    pub bound: usize,
    /// Which inputs to change.
    pub hint: String,
}

/// A count as text: whole digits up to 1e16, short scientific form beyond
/// (`7.59e309`, not three hundred digits), `unbounded` when not finite.
fn size_text(size: f64) -> String {
    if !size.is_finite() {
        "unbounded".into()
    } else if size < 1e16 {
        format!("{size:.0}")
    } else {
        format!("{size:.3e}")
    }
}

/// `size` as a count when it is finite and at most `bound`; otherwise the
/// error naming `what` was counted and the `hint` to the user.
pub fn check(what: &str, size: f64, bound: usize, hint: &str) -> Result<usize, TooMuchWork> {
    if size.is_finite() && size >= 0.0 && size <= bound as f64 {
        Ok(size as usize)
    } else {
        Err(TooMuchWork { what: what.to_string(), size, bound, hint: hint.to_string() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn within_the_bound_is_the_count_beyond_it_or_unbounded_is_refused() {
        assert_eq!(check("points", 1000.0, 1000, "fewer"), Ok(1000));
        let e = check("time steps (duration / step)", 1e7, TIME_STEPS, "shorten the road").unwrap_err();
        assert_eq!(
            e.to_string(),
            "time steps (duration / step) would be 10000000, more than the 5000000 allowed; shorten the road"
        );
        for size in [f64::INFINITY, f64::NAN] {
            let e = check("samples", size, 10, "raise dx").unwrap_err();
            assert!(e.to_string().starts_with("samples would be unbounded"), "{e}");
        }
        assert!(check("samples", -1.0, 10, "").is_err());
    }
}
