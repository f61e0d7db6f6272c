//! A worker thread of the event loop: it takes jobs and sends answers
//! back, working only the newest of the jobs waiting when it comes to take
//! one (the older ones are for parameters that are no longer current).

use std::io;
use std::sync::mpsc;

/// The event loop's end of a worker thread.
pub(crate) struct Worker<J, A> {
    jobs: mpsc::Sender<J>,
    answers: mpsc::Receiver<A>,
}

impl<J: Send + 'static, A: Send + 'static> Worker<J, A> {
    /// Start thread `name`, which answers each job it takes with `work`
    /// (None: no answer), and calls `notify` after each answer (to wake the
    /// event loop).
    pub(crate) fn spawn(
        name: &str,
        mut work: impl FnMut(J) -> Option<A> + Send + 'static,
        notify: impl Fn() + Send + 'static,
    ) -> io::Result<Self> {
        let (jobs, job_rx) = mpsc::channel::<J>();
        let (done_tx, answers) = mpsc::channel();
        std::thread::Builder::new()
            .name(name.to_string())
            .spawn(move || {
                while let Ok(mut job) = job_rx.recv() {
                    // only the newest job matters
                    while let Ok(newer) = job_rx.try_recv() {
                        job = newer;
                    }
                    if let Some(answer) = work(job) {
                        if done_tx.send(answer).is_err() {
                            break;
                        }
                        notify();
                    }
                }
            })?;
        Ok(Worker { jobs, answers })
    }

    /// Hand it `job`; false when the thread is gone.
    pub(crate) fn send(&self, job: J) -> bool {
        self.jobs.send(job).is_ok()
    }

    /// The answers that have come in, without waiting, and whether the
    /// thread is gone (it panicked).
    pub(crate) fn answers(&self) -> (Vec<A>, bool) {
        let mut out = Vec::new();
        loop {
            match self.answers.try_recv() {
                Ok(a) => out.push(a),
                Err(mpsc::TryRecvError::Empty) => return (out, false),
                Err(mpsc::TryRecvError::Disconnected) => return (out, true),
            }
        }
    }
}
