//! The view worker: a thread that computes what the compare views and the
//! heat map wait for ([`app::Pending`]), off the input path. Only the newest
//! request matters: the event loop says which one that is
//! ([`ViewWorker::send`], [`ViewWorker::cancel`]) and a request that stops
//! being the newest stops between two cases, its answer never sent. The
//! cases done so far are shared for the progress shown.

use super::app::{self, Work};
use super::worker::Worker;
use crate::engine::Workspace;
use std::io;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, PoisonError};

struct Job {
    id: u64,
    work: Work,
}

/// The event loop's end of the view worker.
pub(crate) struct ViewWorker {
    worker: Worker<Job, app::ViewsDone>,
    /// The id of the request that is wanted (0: none).
    newest: Arc<AtomicU64>,
    /// The request being computed and how many of its cases are done.
    progress: Arc<Mutex<(u64, usize)>>,
}

impl ViewWorker {
    /// Start the thread; `notify` is called after each answer.
    pub(crate) fn spawn(notify: impl Fn() + Send + 'static) -> io::Result<ViewWorker> {
        let newest = Arc::new(AtomicU64::new(0));
        let progress = Arc::new(Mutex::new((0, 0)));
        let (want, shared) = (Arc::clone(&newest), Arc::clone(&progress));
        let mut ws = Workspace::default();
        let worker = Worker::spawn(
            "views",
            move |job: Job| {
                let id = job.id;
                let go_on = |n: usize| {
                    *shared.lock().unwrap_or_else(PoisonError::into_inner) = (id, n);
                    want.load(Ordering::Relaxed) == id
                };
                if !go_on(0) {
                    return None;
                }
                let answer = app::compute(&job.work, &mut ws, &go_on)?;
                Some(app::ViewsDone { id, answer })
            },
            notify,
        )?;
        Ok(ViewWorker {
            worker,
            newest,
            progress,
        })
    }

    /// Compute `work` for request `id`, stopping any older one. False when
    /// the thread is gone.
    pub(crate) fn send(&self, id: u64, work: Work) -> bool {
        self.newest.store(id, Ordering::Relaxed);
        self.worker.send(Job { id, work })
    }

    /// Stop whatever is being computed: nothing is wanted.
    pub(crate) fn cancel(&self) {
        self.newest.store(0, Ordering::Relaxed);
    }

    /// The answers in so far, and whether the thread is gone.
    pub(crate) fn answers(&self) -> (Vec<app::ViewsDone>, bool) {
        self.worker.answers()
    }

    /// How many cases of request `id` are done, if it is the one being
    /// computed.
    pub(crate) fn progress(&self, id: u64) -> Option<usize> {
        let (at, n) = *self.progress.lock().unwrap_or_else(PoisonError::into_inner);
        (at == id).then_some(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::app::Answer;
    use std::time::{Duration, Instant};

    #[test]
    fn a_newer_forward_check_replaces_the_one_asked_before_and_is_answered() {
        let worker = ViewWorker::spawn(|| {}).expect("thread");
        let p = crate::presets::load_embedded("gentle-contact").expect("preset");
        let mut q = p.clone();
        q.surface.rx = 1.35;
        assert!(worker.send(1, Work::Forward(Box::new(p.check().expect("checked")))));
        // an edit at once: the first simulation stops after its first
        // torque set (if the worker took it at all), the second is done
        assert!(worker.send(2, Work::Forward(Box::new(q.check().expect("checked")))));
        let start = Instant::now();
        let mut got = Vec::new();
        while !got.iter().any(|d: &app::ViewsDone| d.id == 2) {
            assert!(start.elapsed() < Duration::from_secs(300), "no answer");
            let (answers, gone) = worker.answers();
            assert!(!gone, "the worker died");
            got.extend(answers);
            std::thread::sleep(Duration::from_millis(20));
        }
        let newest = got.iter().find(|d| d.id == 2).expect("answered");
        let Answer::Forward(run) = &newest.answer else {
            panic!("a forward check")
        };
        let sim = run.as_ref().as_ref().expect("simulated");
        assert_eq!(sim.runs.len(), 2);
        // an answer to the first request, if any came, came before
        assert!(got.iter().all(|d| d.id == 1 || d.id == 2));
        assert_eq!(got.last().map(|d| d.id), Some(2));
        assert_eq!(worker.progress(2), Some(2));
    }
}
