//! A worker thread of the event loop: it takes jobs, each with a request
//! number, and works only the newest (newest wins). A job that stops being
//! the newest while it runs is told so through its [`Stop`] and its answer
//! is never sent. Answers go straight to the event loop as messages.
//!
//! The solver and the view worker are two of these ([`super::executor`]).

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
    /// [`Msg::JobLost`] of `kind` and ends.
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
                let _lost = Lost {
                    kind,
                    answer: Arc::clone(&answer),
                };
                while let Ok(mut job) = job_rx.recv() {
                    // only the newest job matters
                    while let Ok(newer) = job_rx.try_recv() {
                        job = newer;
                    }
                    let (id, job) = job;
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

/// Sends [`Msg::JobLost`] when the worker's thread unwinds from a panic.
struct Lost {
    kind: JobKind,
    answer: Answer,
}

impl Drop for Lost {
    fn drop(&mut self) {
        if std::thread::panicking() {
            (self.answer)(Msg::JobLost(self.kind));
        }
    }
}
