//! The worker pool: OS threads that run detection and solving, so the async runtime never does.
//!
//! Each thread owns its AprilTag detector (the C detector is neither `Send` nor `Sync`). In
//! front of the threads sits a bounded admission count: workers + queue depth jobs at most;
//! past that a request is refused at once (503 with `Retry-After`) instead of waiting. Every
//! job has a deadline: a job still queued at its deadline is skipped, and a request that gave up
//! waiting frees its admission slot at once and tells its job to stop at the next stage.
//! Shutting down closes the queue and lets the threads finish what is in it.

use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::pipeline::Cancel;
use crate::pipeline::detect::{Detectors, FamilyLimits};

type Job = Box<dyn FnOnce(&mut Worker) + Send>;

/// What a worker thread owns across jobs.
pub struct Worker {
    pub detectors: Detectors,
}

struct CancelOnDrop(Cancel);

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        self.0.cancel();
    }
}

#[derive(Debug, thiserror::Error)]
pub enum PoolError {
    #[error("every worker is busy and the queue is full")]
    Busy { retry_after_s: u64 },
    #[error("the job did not finish within its deadline of {0:?}")]
    Deadline(Duration),
    #[error("the service is shutting down")]
    ShuttingDown,
    #[error("a worker failed while running the job")]
    Panicked,
}

/// An admission slot, given back when the request is done with it (or gives up).
struct Slot(Arc<AtomicUsize>);

impl Drop for Slot {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
    }
}

pub struct WorkerPool {
    sender: Mutex<Option<crossbeam_channel::Sender<Job>>>,
    threads: Mutex<Vec<JoinHandle<()>>>,
    admitted: Arc<AtomicUsize>,
    workers: usize,
    capacity: usize,
    /// Mean job time, microseconds (exponential average), for `Retry-After`.
    mean_us: Arc<AtomicU64>,
    /// Jobs a worker is running now.
    running: Arc<AtomicUsize>,
}

impl WorkerPool {
    /// `workers` threads (at least one) and room for `queue` more jobs waiting; each thread
    /// decodes the families `families` allows.
    pub fn new(workers: usize, queue: usize, families: &FamilyLimits) -> Self {
        let workers = workers.max(1);
        let (sender, receiver) = crossbeam_channel::unbounded::<Job>();
        let threads = (0..workers)
            .map(|k| {
                let receiver = receiver.clone();
                let families = families.clone();
                std::thread::Builder::new()
                    .name(format!("chainsight-worker-{k}"))
                    .spawn(move || {
                        let mut worker = Worker {
                            detectors: Detectors::new(families),
                        };
                        while let Ok(job) = receiver.recv() {
                            job(&mut worker);
                        }
                    })
                    .expect("spawning a worker thread")
            })
            .collect();
        WorkerPool {
            sender: Mutex::new(Some(sender)),
            threads: Mutex::new(threads),
            admitted: Arc::new(AtomicUsize::new(0)),
            workers,
            capacity: workers + queue,
            mean_us: Arc::new(AtomicU64::new(500_000)),
            running: Arc::new(AtomicUsize::new(0)),
        }
    }

    pub fn workers(&self) -> usize {
        self.workers
    }

    /// Jobs admitted and not yet answered.
    pub fn in_flight(&self) -> usize {
        self.admitted.load(Ordering::Acquire)
    }

    /// Jobs a worker is running now (the rest of those in flight wait in the queue).
    pub fn running(&self) -> usize {
        self.running.load(Ordering::Acquire)
    }

    fn admit(&self) -> Result<Slot, PoolError> {
        let mut current = self.admitted.load(Ordering::Acquire);
        loop {
            if current >= self.capacity {
                let waiting = (current + 1).saturating_sub(self.workers) as u64;
                let mean = self.mean_us.load(Ordering::Relaxed);
                let wait_us = waiting * mean / self.workers as u64;
                return Err(PoolError::Busy {
                    retry_after_s: wait_us.div_ceil(1_000_000).max(1),
                });
            }
            match self.admitted.compare_exchange(
                current,
                current + 1,
                Ordering::AcqRel,
                Ordering::Acquire,
            ) {
                Ok(_) => return Ok(Slot(self.admitted.clone())),
                Err(now) => current = now,
            }
        }
    }

    /// Runs `job` on a worker within `deadline`, or refuses at once when the pool is full.
    pub async fn run<T, F>(&self, deadline: Duration, job: F) -> Result<T, PoolError>
    where
        T: Send + 'static,
        F: FnOnce(&mut Worker, &Cancel) -> T + Send + 'static,
    {
        self.reserve()?.run(deadline, job).await
    }

    /// Takes an admission slot now, for a job given later (after its record is stored), or
    /// refuses at once when the pool is full.
    pub fn reserve(&self) -> Result<Reservation, PoolError> {
        let slot = self.admit()?;
        let sender = self
            .sender
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
            .ok_or(PoolError::ShuttingDown)?;
        Ok(Reservation {
            slot,
            sender,
            mean_us: self.mean_us.clone(),
            running: self.running.clone(),
        })
    }
    /// Closes the queue and waits for the threads to finish every job already in it.
    pub fn shutdown(&self) {
        self.sender.lock().unwrap_or_else(|e| e.into_inner()).take();
        let threads: Vec<JoinHandle<()>> = self
            .threads
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .drain(..)
            .collect();
        for t in threads {
            let _ = t.join();
        }
    }
}

/// An admission slot held for one job.
pub struct Reservation {
    slot: Slot,
    sender: crossbeam_channel::Sender<Job>,
    mean_us: Arc<AtomicU64>,
    running: Arc<AtomicUsize>,
}

impl Reservation {
    /// Queues `job` and waits for it, at most `deadline` from now. Dropping the future
    /// cancels the job and frees the slot.
    pub async fn run<T, F>(self, deadline: Duration, job: F) -> Result<T, PoolError>
    where
        T: Send + 'static,
        F: FnOnce(&mut Worker, &Cancel) -> T + Send + 'static,
    {
        let Reservation {
            slot,
            sender,
            mean_us,
            running,
        } = self;
        let cancel = Cancel::default();
        let guard = CancelOnDrop(cancel.clone());
        let (reply, answer) = tokio::sync::oneshot::channel();
        let expires = Instant::now() + deadline;
        let boxed: Job = Box::new(move |worker: &mut Worker| {
            if cancel.check().is_err() || Instant::now() >= expires {
                return;
            }
            let start = Instant::now();
            running.fetch_add(1, Ordering::AcqRel);
            let outcome = std::panic::catch_unwind(AssertUnwindSafe(|| job(worker, &cancel)));
            running.fetch_sub(1, Ordering::AcqRel);
            if outcome.is_err() {
                // Whatever the detector held may be broken: start again with a fresh one.
                worker.detectors = worker.detectors.fresh();
            }
            let took = start.elapsed().as_micros() as u64;
            let old = mean_us.load(Ordering::Relaxed);
            mean_us.store((old * 7 + took) / 8, Ordering::Relaxed);
            let _ = reply.send(outcome.map_err(|_| ()));
        });
        sender.send(boxed).map_err(|_| PoolError::ShuttingDown)?;
        drop(sender);
        let result = match tokio::time::timeout(deadline, answer).await {
            Ok(Ok(Ok(value))) => Ok(value),
            Ok(Ok(Err(()))) => Err(PoolError::Panicked),
            // Dropped unanswered: it waited past its deadline in the queue.
            Ok(Err(_)) | Err(_) => Err(PoolError::Deadline(deadline)),
        };
        drop(guard);
        drop(slot);
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn a_full_pool_refuses_at_once_and_a_late_job_frees_its_slot() {
        let pool = Arc::new(WorkerPool::new(1, 1, &FamilyLimits::default()));
        let slow = |ms: u64| {
            move |_: &mut Worker, _: &Cancel| {
                std::thread::sleep(Duration::from_millis(ms));
                ms
            }
        };
        let a = tokio::spawn({
            let pool = pool.clone();
            async move { pool.run(Duration::from_secs(5), slow(300)).await }
        });
        let b = tokio::spawn({
            let pool = pool.clone();
            async move { pool.run(Duration::from_secs(5), slow(10)).await }
        });
        tokio::time::sleep(Duration::from_millis(50)).await;
        assert_eq!(pool.in_flight(), 2);
        let refused = pool.run(Duration::from_secs(5), slow(1)).await;
        assert!(matches!(refused, Err(PoolError::Busy { retry_after_s }) if retry_after_s >= 1));
        assert_eq!(a.await.unwrap().unwrap(), 300);
        assert_eq!(b.await.unwrap().unwrap(), 10);
        assert_eq!(pool.in_flight(), 0);

        // A deadline shorter than the job: the request gives up and its slot is free at once.
        let late = pool.run(Duration::from_millis(20), slow(200)).await;
        assert!(matches!(late, Err(PoolError::Deadline(_))));
        assert_eq!(pool.in_flight(), 0);
        pool.shutdown();
        assert!(matches!(
            pool.run(Duration::from_secs(1), slow(1)).await,
            Err(PoolError::ShuttingDown)
        ));
    }
}
