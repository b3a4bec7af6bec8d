//! Running a study's points on every core: a rayon pool of the asked size
//! evaluates the points (of one shard, less the rows a journal already
//! holds) and sends each row over a bounded channel to the caller's
//! thread as soon as it is done, so rows are written while the study runs
//! and memory stays flat whatever the number of points. Rows arrive in
//! completion order; `order` sorts them into design order at the end.

use std::collections::HashSet;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::sync_channel;

use rayon::prelude::*;

use super::StudyError;
use super::evaluate::{Row, evaluate_point};
use super::plan::Study;
use super::shard::Shard;

/// How to run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Worker threads (0: one per core).
    pub threads: usize,
    /// Only this shard's points.
    pub shard: Option<Shard>,
    /// Rows already done, as (point, scenario), from a journal.
    pub done: HashSet<(usize, usize)>,
}

impl RunOptions {
    fn wants(&self, point: usize) -> bool {
        self.shard.is_none_or(|s| s.contains(point))
    }

    fn missing(&self, study: &Study, point: usize) -> Vec<usize> {
        (0..study.scenarios.len()).filter(|&s| !self.done.contains(&(point, s))).collect()
    }
}

/// A rayon pool of `threads` threads (0: one per core).
pub(crate) fn pool(threads: usize) -> Result<rayon::ThreadPool, StudyError> {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| StudyError::Internal(e.to_string()))
}

/// Rows this run will compute (for a progress bar).
pub fn rows_to_compute(study: &Study, options: &RunOptions) -> usize {
    (0..study.points()).filter(|&p| options.wants(p)).map(|p| options.missing(study, p).len()).sum()
}

/// Evaluate the study's missing rows in parallel, handing each to
/// `on_row` on the calling thread as it finishes; an `Err` from `on_row`
/// stops the run (the points in flight finish) and is returned.
pub fn run<E>(
    study: &Study,
    options: &RunOptions,
    mut on_row: impl FnMut(Row) -> Result<(), E>,
) -> Result<Result<(), E>, StudyError> {
    let pool = pool(options.threads)?;
    let stop = AtomicBool::new(false);
    let (tx, rx) = sync_channel::<Row>(256);
    let mut result = Ok(());
    std::thread::scope(|scope| {
        let (pool, stop) = (&pool, &stop);
        scope.spawn(move || {
            pool.install(|| {
                (0..study.points()).into_par_iter().filter(|&p| options.wants(p)).for_each_with(tx, |tx, p| {
                    if stop.load(Ordering::Relaxed) {
                        return;
                    }
                    let missing = options.missing(study, p);
                    if missing.is_empty() {
                        return;
                    }
                    for row in evaluate_point(study, p, &missing) {
                        if tx.send(row).is_err() {
                            stop.store(true, Ordering::Relaxed);
                            return;
                        }
                    }
                })
            })
        });
        for row in rx {
            if let Err(e) = on_row(row) {
                result = Err(e);
                stop.store(true, Ordering::Relaxed);
                break;
            }
        }
    });
    Ok(result)
}

/// Sort rows into design order: by point, then scenario.
pub fn order(rows: &mut [Row]) {
    rows.sort_by_key(|r| (r.point, r.scenario));
}
