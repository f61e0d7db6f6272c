//! The view worker: a thread that computes what the compare views and the
//! heat map wait for ([`app::Pending`]), off the input path. Only the newest
//! request matters: the event loop says which one that is
//! ([`ViewWorker::send`], [`ViewWorker::cancel`]) and a request that stops
//! being the newest stops between two cases, its answer never sent. The
//! cases done so far are shared for the progress shown.

use super::app::{self, Work};
use crate::engine::Workspace;
use std::io;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{mpsc, Arc, Mutex, PoisonError};

struct Job {
    id: u64,
    work: Work,
}

/// The event loop's end of the view worker.
pub(crate) struct ViewWorker {
    jobs: mpsc::Sender<Job>,
    /// The answers, as messages for the state.
    pub(crate) done: mpsc::Receiver<app::ViewsDone>,
    /// The id of the request that is wanted (0: none).
    newest: Arc<AtomicU64>,
    /// The request being computed and how many of its cases are done.
    progress: Arc<Mutex<(u64, usize)>>,
}

impl ViewWorker {
    /// Start the thread.
    pub(crate) fn spawn() -> io::Result<ViewWorker> {
        let (jobs, job_rx) = mpsc::channel::<Job>();
        let (done_tx, done) = mpsc::channel();
        let newest = Arc::new(AtomicU64::new(0));
        let progress = Arc::new(Mutex::new((0, 0)));
        let (want, shared) = (Arc::clone(&newest), Arc::clone(&progress));
        std::thread::Builder::new()
            .name("views".to_string())
            .spawn(move || {
                let mut ws = Workspace::default();
                while let Ok(mut job) = job_rx.recv() {
                    while let Ok(newer) = job_rx.try_recv() {
                        job = newer;
                    }
                    let id = job.id;
                    let go_on = |n: usize| {
                        *shared.lock().unwrap_or_else(PoisonError::into_inner) = (id, n);
                        want.load(Ordering::Relaxed) == id
                    };
                    if !go_on(0) {
                        continue;
                    }
                    let Some(answer) = app::compute(&job.work, &mut ws, &go_on) else {
                        continue;
                    };
                    if done_tx.send(app::ViewsDone { id, answer }).is_err() {
                        break;
                    }
                }
            })?;
        Ok(ViewWorker {
            jobs,
            done,
            newest,
            progress,
        })
    }

    /// Compute `work` for request `id`, stopping any older one. False when
    /// the thread is gone.
    pub(crate) fn send(&self, id: u64, work: Work) -> bool {
        self.newest.store(id, Ordering::Relaxed);
        self.jobs.send(Job { id, work }).is_ok()
    }

    /// Stop whatever is being computed: nothing is wanted.
    pub(crate) fn cancel(&self) {
        self.newest.store(0, Ordering::Relaxed);
    }

    /// How many cases of request `id` are done, if it is the one being
    /// computed.
    pub(crate) fn progress(&self, id: u64) -> Option<usize> {
        let (at, n) = *self.progress.lock().unwrap_or_else(PoisonError::into_inner);
        (at == id).then_some(n)
    }
}
