//! Computation off the UI thread: tabs submit jobs keyed by (tab, setup
//! revision) to one worker thread; the UI polls for finished results and
//! draws the last finished one with a "computing" mark while a newer job
//! runs. When several jobs of a tab queue up, only the newest runs (an edit
//! made while a simulation runs supersedes the queued one).
//!
//! A job that panics (a bug) does not take the worker down: the panic is
//! caught, its message becomes the tab's result ([`JobPanicked`], read with
//! [`Worker::failure`]) so the tab that asked shows it, and the next job
//! runs as usual.

use std::any::Any;
use std::collections::HashMap;
use std::sync::mpsc::{Receiver, Sender, TryRecvError, channel};
use std::thread::JoinHandle;

/// Which result a job produces: the tab that asked and the setup revision
/// it was computed from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct JobKey {
    /// Title of the tab that submitted the job.
    pub tab: &'static str,
    /// Setup revision the job computes from.
    pub revision: u64,
}

/// The name of the worker thread (the interactive panic hook leaves its
/// panics to the worker, which catches them).
pub const THREAD_NAME: &str = "setupbench-worker";

/// The result of a job that panicked: the panic's message.
#[derive(Debug, Clone, PartialEq)]
pub struct JobPanicked {
    /// What the panic said (its payload, when it is text).
    pub message: String,
}

/// A finished job's value; the submitting tab downcasts it.
pub type JobOutput = Box<dyn Any + Send>;
/// A job: a closure run on the worker thread.
pub type Job = Box<dyn FnOnce() -> JobOutput + Send>;

/// The worker thread and the results it has delivered.
pub struct Worker {
    jobs: Option<Sender<(JobKey, Job)>>,
    results: Receiver<(JobKey, JobOutput)>,
    thread: Option<JoinHandle<()>>,
    /// Newest submitted revision per tab.
    pending: HashMap<&'static str, u64>,
    /// Newest finished result per tab.
    done: HashMap<&'static str, (u64, JobOutput)>,
}

impl std::fmt::Debug for Worker {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Worker").field("pending", &self.pending).finish_non_exhaustive()
    }
}

impl Default for Worker {
    fn default() -> Self {
        Self::new()
    }
}

impl Worker {
    /// Start the worker thread.
    pub fn new() -> Worker {
        let (job_tx, job_rx) = channel::<(JobKey, Job)>();
        let (result_tx, result_rx) = channel();
        let thread =
            std::thread::Builder::new().name(THREAD_NAME.into()).spawn(move || run_jobs(&job_rx, &result_tx)).ok();
        Worker { jobs: Some(job_tx), results: result_rx, thread, pending: HashMap::new(), done: HashMap::new() }
    }

    /// Queue `job`; it supersedes any queued job of the same tab.
    pub fn submit(&mut self, key: JobKey, job: Job) {
        self.pending.insert(key.tab, key.revision);
        let sent = self.jobs.as_ref().is_some_and(|tx| tx.send((key, job)).is_ok());
        if !sent {
            // No worker thread (it could not be spawned): nothing will come.
            self.pending.remove(key.tab);
        }
    }

    /// Take the results that have arrived; true if any did.
    pub fn poll(&mut self) -> bool {
        let mut changed = false;
        loop {
            match self.results.try_recv() {
                Ok((key, output)) => changed |= self.accept(key, output),
                Err(TryRecvError::Empty) => return changed,
                Err(TryRecvError::Disconnected) => {
                    self.pending.clear();
                    return changed;
                }
            }
        }
    }

    /// Block until every submitted job has finished (headless runs, so
    /// that a dump shows finished results deterministically).
    pub fn wait_idle(&mut self) {
        while !self.pending.is_empty() {
            match self.results.recv() {
                Ok((key, output)) => {
                    self.accept(key, output);
                }
                Err(_) => self.pending.clear(),
            }
        }
    }

    fn accept(&mut self, key: JobKey, output: JobOutput) -> bool {
        if self.done.get(key.tab).is_some_and(|(rev, _)| *rev > key.revision) {
            return false;
        }
        if self.pending.get(key.tab).is_some_and(|rev| *rev <= key.revision) {
            self.pending.remove(key.tab);
        }
        self.done.insert(key.tab, (key.revision, output));
        true
    }

    /// Whether a job of `tab` is queued or running.
    pub fn is_computing(&self, tab: &str) -> bool {
        self.pending.contains_key(tab)
    }

    /// Why the newest finished job of `tab` produced nothing: it panicked
    /// with this message. `None` when it finished normally (or none has).
    pub fn failure(&self, tab: &str) -> Option<&str> {
        self.result::<JobPanicked>(tab).map(|(_, p)| p.message.as_str())
    }

    /// The newest finished result of `tab` with its revision, if it is a `T`.
    pub fn result<T: 'static>(&self, tab: &str) -> Option<(u64, &T)> {
        self.done.get(tab).and_then(|(rev, out)| out.downcast_ref::<T>().map(|v| (*rev, v)))
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.jobs = None; // closes the channel: the thread ends after its job
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// Worker loop: take a job, let newer queued jobs of the same tab replace
/// it, run, send the result.
fn run_jobs(jobs: &Receiver<(JobKey, Job)>, results: &Sender<(JobKey, JobOutput)>) {
    while let Ok(first) = jobs.recv() {
        let mut batch: Vec<(JobKey, Job)> = vec![first];
        while let Ok(next) = jobs.try_recv() {
            match batch.iter().position(|(k, _)| k.tab == next.0.tab) {
                Some(i) => batch[i] = next,
                None => batch.push(next),
            }
        }
        for (key, job) in batch {
            // The job owns everything it touches (a boxed FnOnce + Send), so
            // nothing shared is left half-updated by an unwind.
            let output = std::panic::catch_unwind(std::panic::AssertUnwindSafe(job)).unwrap_or_else(|payload| {
                Box::new(JobPanicked { message: panic_message(payload.as_ref()) }) as JobOutput
            });
            if results.send((key, output)).is_err() {
                return;
            }
        }
    }
}

/// The text of a panic's payload (`panic!("...")` gives a `&str` or a
/// `String`).
fn panic_message(payload: &(dyn Any + Send)) -> String {
    match (payload.downcast_ref::<&str>(), payload.downcast_ref::<String>()) {
        (Some(s), _) => (*s).to_string(),
        (_, Some(s)) => s.clone(),
        _ => "a panic without a message".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Barrier};

    #[test]
    fn results_arrive_keyed_by_tab_and_revision() {
        let mut worker = Worker::new();
        worker.submit(JobKey { tab: "a", revision: 1 }, Box::new(|| Box::new(2.0_f64 * 21.0)));
        worker.submit(JobKey { tab: "b", revision: 7 }, Box::new(|| Box::new("done")));
        worker.wait_idle();
        assert_eq!(worker.result::<f64>("a"), Some((1, &42.0)));
        assert_eq!(worker.result::<&str>("b"), Some((7, &"done")));
        assert!(!worker.is_computing("a"));
        assert_eq!(worker.result::<u8>("a"), None, "wrong type is no result");
    }

    /// A panicking job is caught: its message is the tab's result, the
    /// mark clears, and the worker runs the next job (it used to die
    /// silently, and every tab waited forever).
    #[test]
    fn a_panicking_job_is_reported_and_the_worker_keeps_running() {
        let mut worker = Worker::new();
        worker.submit(JobKey { tab: "a", revision: 1 }, Box::new(|| panic!("injected failure {}", 42)));
        worker.wait_idle();
        assert_eq!(worker.failure("a"), Some("injected failure 42"));
        assert!(!worker.is_computing("a"));
        assert_eq!(worker.result::<u8>("a"), None);
        worker.submit(JobKey { tab: "a", revision: 2 }, Box::new(|| Box::new(7_u8)));
        worker.submit(JobKey { tab: "b", revision: 1 }, Box::new(|| panic!("static text")));
        worker.wait_idle();
        assert_eq!(worker.result::<u8>("a"), Some((2, &7)));
        assert_eq!(worker.failure("a"), None, "a later success replaces the failure");
        assert_eq!(worker.failure("b"), Some("static text"));
    }

    #[test]
    fn computing_mark_until_the_newest_job_finishes() {
        let mut worker = Worker::new();
        let gate = Arc::new(Barrier::new(2));
        let g = gate.clone();
        worker.submit(
            JobKey { tab: "sim", revision: 1 },
            Box::new(move || {
                g.wait();
                Box::new(1_u32)
            }),
        );
        assert!(worker.is_computing("sim"));
        assert!(!worker.poll());
        gate.wait();
        worker.wait_idle();
        assert_eq!(worker.result::<u32>("sim"), Some((1, &1)));
        // An older revision arriving late never replaces a newer result.
        assert!(!worker.accept(JobKey { tab: "sim", revision: 0 }, Box::new(9_u32)));
        assert_eq!(worker.result::<u32>("sim"), Some((1, &1)));
    }
}
