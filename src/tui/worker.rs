//! A worker thread of the event loop: it takes jobs, each with a request
//! number, and works only the newest (newest wins). A job that stops being
//! the newest while it runs is told so through its [`Stop`] and its answer
//! is never sent. Answers go straight to the event loop as messages.
//!
//! The solver and the view worker are two of these (`program.rs`).

use super::app::{JobKind, Msg};
use crate::engine::Stop;
use std::io;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{mpsc, Arc};

/// Where a worker's messages go: the event loop's channel.
pub(crate) type Answer = Arc<dyn Fn(Msg) + Send + Sync>;

/// The event loop's end of a worker thread.
pub(crate) struct Worker<J> {
    jobs: mpsc::Sender<(u64, J)>,
    /// The number of the newest request (0: none is wanted).
    newest: Arc<AtomicU64>,
}

impl<J: Send + 'static> Worker<J> {
    /// Start thread `name`, which does each job it takes with `work` (given
    /// the job's number, the job, its [`Stop`] and where to send messages,
    /// such as progress) and sends the message `work` returns, unless the
    /// job was stopped. If `work` panics, the thread sends
    /// [`Msg::JobLost`] of `kind` with the job's number and ends; a job
    /// sent after that is refused ([`Worker::send_or_return`]).
    pub(crate) fn spawn(
        name: &str,
        kind: JobKind,
        mut work: impl FnMut(u64, J, &Stop, &Answer) -> Option<Msg> + Send + 'static,
        answer: Answer,
    ) -> io::Result<Self> {
        let (jobs, job_rx) = mpsc::channel::<(u64, J)>();
        let newest = Arc::new(AtomicU64::new(0));
        let wanted = Arc::clone(&newest);
        std::thread::Builder::new()
            .name(name.to_string())
            .spawn(move || {
                let mut lost = Lost {
                    kind,
                    id: 0,
                    answer: Arc::clone(&answer),
                };
                // declared after the guard, so dropped before it: once the
                // guard says the job is lost, a job sent after is refused
                // (the sender sees the thread gone and starts a new one)
                let job_rx = job_rx;
                while let Ok(mut job) = job_rx.recv() {
                    // only the newest job matters
                    while let Ok(newer) = job_rx.try_recv() {
                        job = newer;
                    }
                    let (id, job) = job;
                    lost.id = id;
                    let stop = Stop::unless_newest(Arc::clone(&wanted), id);
                    if stop.requested() {
                        continue;
                    }
                    if let Some(msg) = work(id, job, &stop, &answer) {
                        if !stop.requested() {
                            answer(msg);
                        }
                    }
                }
            })?;
        Ok(Worker { jobs, newest })
    }

    /// Hand it `job`, request `id`, stopping any older one; the job given
    /// back when the thread is gone.
    pub(crate) fn send_or_return(&self, id: u64, job: J) -> Result<(), J> {
        self.newest.store(id, Ordering::Relaxed);
        self.jobs.send((id, job)).map_err(|e| e.0 .1)
    }

    /// Stop whatever it is doing: nothing is wanted.
    pub(crate) fn cancel(&self) {
        self.newest.store(0, Ordering::Relaxed);
    }
}

/// Sends [`Msg::JobLost`] with the job it was doing when the worker's
/// thread unwinds from a panic.
struct Lost {
    kind: JobKind,
    /// The job being done.
    id: u64,
    answer: Answer,
}

impl Drop for Lost {
    fn drop(&mut self) {
        if std::thread::panicking() {
            (self.answer)(Msg::JobLost(self.kind, self.id));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::{self, Solution, SolveError, Workspace};
    use std::time::{Duration, Instant};

    /// The messages sent to `rx` within `limit`, until one is `done`.
    fn until(rx: &mpsc::Receiver<Msg>, limit: Duration, done: impl Fn(&Msg) -> bool) -> Vec<Msg> {
        let start = Instant::now();
        let mut got = Vec::new();
        while start.elapsed() < limit {
            if let Ok(m) = rx.recv_timeout(Duration::from_millis(20)) {
                let last = done(&m);
                got.push(m);
                if last {
                    break;
                }
            }
        }
        got
    }

    #[test]
    fn a_newer_job_stops_the_one_running_whose_answer_is_never_sent() {
        let (tx, rx) = mpsc::channel();
        let answer: Answer = Arc::new(move |m| {
            let _ = tx.send(m);
        });
        // a job that runs until it is told to stop (or 30 s), then answers
        let worker = Worker::spawn(
            "test",
            JobKind::View,
            |id, (), stop: &Stop, _: &Answer| {
                let start = Instant::now();
                while id == 1 && !stop.requested() && start.elapsed() < Duration::from_secs(30) {
                    std::thread::sleep(Duration::from_millis(1));
                }
                Some(Msg::ViewsProgress(id, 0))
            },
            answer,
        )
        .expect("thread");
        assert!(worker.send_or_return(1, ()).is_ok());
        std::thread::sleep(Duration::from_millis(30));
        let asked = Instant::now();
        assert!(worker.send_or_return(2, ()).is_ok());
        let got = until(&rx, Duration::from_secs(10), |m| {
            matches!(m, Msg::ViewsProgress(2, _))
        });
        assert!(
            asked.elapsed() < Duration::from_secs(5),
            "the first job stopped"
        );
        let ids: Vec<u64> = got
            .iter()
            .filter_map(|m| match m {
                Msg::ViewsProgress(id, _) => Some(*id),
                _ => None,
            })
            .collect();
        assert_eq!(ids, [2], "only the newest is answered");
    }

    #[test]
    fn a_worker_that_panics_says_its_job_is_lost_and_a_new_one_takes_the_next() {
        let (tx, rx) = mpsc::channel();
        let answer: Answer = Arc::new(move |m| {
            let _ = tx.send(m);
        });
        let spawn = || {
            Worker::spawn(
                "test",
                JobKind::Solve,
                |id, fail: bool, _: &Stop, _: &Answer| {
                    assert!(!fail, "a fault");
                    Some(Msg::ViewsProgress(id, 0))
                },
                Arc::clone(&answer),
            )
        };
        let worker = spawn().expect("thread");
        assert!(worker.send_or_return(1, true).is_ok());
        let got = until(&rx, Duration::from_secs(10), |m| {
            matches!(m, Msg::JobLost(..))
        });
        assert!(
            matches!(got.last(), Some(Msg::JobLost(JobKind::Solve, 1))),
            "{got:?}"
        );
        // the thread is gone once it has said so: the job comes back, and a
        // new worker does it
        assert!(worker.send_or_return(2, false).is_err());
        let fresh = spawn().expect("thread");
        assert!(fresh.send_or_return(2, false).is_ok());
        let got = until(&rx, Duration::from_secs(10), |m| {
            matches!(m, Msg::ViewsProgress(2, _))
        });
        assert!(
            matches!(got.last(), Some(Msg::ViewsProgress(2, _))),
            "{got:?}"
        );
    }

    #[test]
    fn an_exact_inverse_solve_stops_part_way_when_replaced() {
        // the exact inverse over a long window: many iterations of a long pass
        let mut p = crate::presets::load_embedded("gentle-contact").expect("preset");
        for (k, v) in [
            ("flex.hub", "root"),
            ("flex.inverse", "exact"),
            ("trajectory.joint1.profile", "quintic"),
            ("trajectory.joint2.profile", "quintic"),
            ("flex.damping_ratio", "0"),
            ("trajectory.samples", "20001"),
        ] {
            p.set_text(k, v).expect(k);
        }
        let p = p.check().expect("checked");
        let mut ws = Workspace::default();
        let mut sol = Solution::default();
        let start = Instant::now();
        engine::solve_with(&p, &mut ws, &mut sol).expect("solved");
        let whole = start.elapsed();
        // replaced at once: it stops before its first stage
        let newest = Arc::new(AtomicU64::new(2));
        ws.stop = Stop::unless_newest(Arc::clone(&newest), 1);
        let start = Instant::now();
        let r = engine::solve_with(&p, &mut ws, &mut sol);
        assert_eq!(r, Err(SolveError::Stopped));
        assert!(
            start.elapsed() < whole / 4,
            "{:?} of {whole:?}",
            start.elapsed()
        );
        // replaced while it runs: it stops soon after
        newest.store(1, Ordering::Relaxed);
        let flip = {
            let newest = Arc::clone(&newest);
            std::thread::spawn(move || {
                std::thread::sleep(whole / 3);
                newest.store(2, Ordering::Relaxed);
            })
        };
        let start = Instant::now();
        let r = engine::solve_with(&p, &mut ws, &mut sol);
        let took = start.elapsed();
        let _ = flip.join();
        assert_eq!(r, Err(SolveError::Stopped), "{took:?} of {whole:?}");
        assert!(took < whole * 9 / 10, "{took:?} of {whole:?}");
    }
}
