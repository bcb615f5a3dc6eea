//! The compute pool: CPU-bound work runs on a rayon pool of its own, never on the
//! async workers. At most `threads` jobs run and at most `queue` wait; past that a
//! request gets 503 with `Retry-After`. Each job has a deadline, and a job whose
//! requester went away (its [`JobHandle`] dropped) is cancelled.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use serde::Serialize;
use tokio::sync::{OwnedSemaphorePermit, Semaphore, oneshot};

use super::error::{AppError, ErrorCode};

/// Sizes and deadline of the pool.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PoolConfig {
    /// Rayon threads, and the number of jobs that run at once.
    pub threads: usize,
    /// Jobs that may wait for a free slot; more get 503 `queue_full`.
    pub queue: usize,
    /// Longest a job may take, queueing included; then 503 `deadline_exceeded`.
    pub deadline: Duration,
}

impl Default for PoolConfig {
    /// One thread per core, 16 waiting jobs, 30 s.
    fn default() -> Self {
        Self {
            threads: std::thread::available_parallelism().map_or(2, usize::from),
            queue: 16,
            deadline: Duration::from_secs(30),
        }
    }
}

/// Counters reported by `/healthz`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct PoolStatus {
    /// Jobs running now.
    pub in_flight: usize,
    /// Jobs waiting for a slot now.
    pub queued: usize,
    /// Jobs stopped because their client went away or their deadline passed, since
    /// start.
    pub cancelled_total: u64,
}

/// The pool and its counters.
#[derive(Debug)]
pub struct ComputePool {
    pool: rayon::ThreadPool,
    slots: Arc<Semaphore>,
    config: PoolConfig,
    in_flight: Arc<AtomicUsize>,
    queued: AtomicUsize,
    cancelled_total: Arc<AtomicU64>,
}

/// What a running job sees: whether to stop, and why.
#[derive(Clone, Debug)]
pub struct JobContext {
    cancel: Arc<AtomicBool>,
    deadline: Instant,
    budget: Duration,
    cancelled_total: Arc<AtomicU64>,
}

impl JobContext {
    /// Whether the job should stop: its client went away or its deadline passed.
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed) || Instant::now() >= self.deadline
    }

    /// The error of a job that stopped early: 503 `deadline_exceeded` (counted in
    /// `cancelled_total`) if its deadline passed, else 503 `cancelled` (its client went
    /// away; the handle counted it).
    pub fn stop_reason(&self) -> AppError {
        if Instant::now() >= self.deadline {
            self.cancelled_total.fetch_add(1, Ordering::Relaxed);
            deadline_exceeded(self.budget)
        } else {
            AppError::cancelled()
        }
    }
}

/// A submitted job. Awaiting [`JobHandle::result`] gives its value; dropping the
/// handle first cancels the job.
#[derive(Debug)]
pub struct JobHandle<T> {
    receiver: Option<oneshot::Receiver<std::thread::Result<T>>>,
    /// Held for its `Drop`.
    _cancel: CancelGuard,
}

/// Cancels its job when dropped before the job finished, and counts it.
#[derive(Debug)]
struct CancelGuard {
    cancel: Arc<AtomicBool>,
    finished: Arc<AtomicBool>,
    cancelled_total: Arc<AtomicU64>,
}

impl Drop for CancelGuard {
    fn drop(&mut self) {
        if !self.finished.load(Ordering::Acquire) && !self.cancel.swap(true, Ordering::AcqRel) {
            self.cancelled_total.fetch_add(1, Ordering::Relaxed);
        }
    }
}

impl<T> JobHandle<T> {
    /// The job's value; `Err` if it panicked.
    pub async fn result(mut self) -> Result<T, AppError> {
        let receiver = self
            .receiver
            .take()
            .ok_or_else(|| AppError::internal("job awaited twice"))?;
        match receiver.await {
            Ok(Ok(value)) => Ok(value),
            Ok(Err(_)) => Err(AppError::internal("the computation failed unexpectedly")),
            Err(_) => Err(AppError::internal("the computation was dropped")),
        }
    }
}

/// A slot in the pool, held from admission until the job ends.
#[derive(Debug)]
pub struct Slot {
    permit: OwnedSemaphorePermit,
    deadline: Instant,
}

impl ComputePool {
    /// A pool of `config.threads` rayon threads.
    pub fn new(config: PoolConfig) -> std::io::Result<Self> {
        let threads = config.threads.max(1);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|k| format!("gripmap-compute-{k}"))
            // Jobs catch their own panics; this keeps a stray one from aborting.
            .panic_handler(|_| tracing::error!("a compute thread panicked"))
            .build()
            .map_err(std::io::Error::other)?;
        Ok(Self {
            pool,
            slots: Arc::new(Semaphore::new(threads)),
            config: PoolConfig { threads, ..config },
            in_flight: Arc::new(AtomicUsize::new(0)),
            queued: AtomicUsize::new(0),
            cancelled_total: Arc::new(AtomicU64::new(0)),
        })
    }

    /// The counters.
    pub fn status(&self) -> PoolStatus {
        PoolStatus {
            in_flight: self.in_flight.load(Ordering::Relaxed),
            queued: self.queued.load(Ordering::Relaxed),
            cancelled_total: self.cancelled_total.load(Ordering::Relaxed),
        }
    }

    /// Whether a new job would be refused now: every slot taken and the queue full. A
    /// cheap check (two atomic loads) to shed load before reading a request body.
    pub fn is_full(&self) -> bool {
        self.slots.available_permits() == 0
            && self.queued.load(Ordering::Acquire) >= self.config.queue
    }

    /// 503 `queue_full`, as [`ComputePool::admit`] answers when the queue is full.
    pub fn full_error(&self) -> AppError {
        queue_full(self.config.queue)
    }

    /// Waits for a slot: at once if one is free, in the queue if it has room (503
    /// `queue_full` if not), until the deadline (503 `deadline_exceeded`).
    pub async fn admit(&self) -> Result<Slot, AppError> {
        let deadline = Instant::now() + self.config.deadline;
        if let Ok(permit) = Arc::clone(&self.slots).try_acquire_owned() {
            return Ok(Slot { permit, deadline });
        }
        if self.queued.fetch_add(1, Ordering::AcqRel) >= self.config.queue {
            self.queued.fetch_sub(1, Ordering::AcqRel);
            return Err(queue_full(self.config.queue));
        }
        // Leaves the queue however this future ends (granted, timed out, dropped).
        let _waiting = Decrement(&self.queued);
        let wait =
            tokio::time::timeout_at(deadline.into(), Arc::clone(&self.slots).acquire_owned());
        match wait.await {
            Ok(Ok(permit)) => Ok(Slot { permit, deadline }),
            Ok(Err(_)) => Err(AppError::internal("the compute pool is closed")),
            Err(_) => Err(deadline_exceeded(self.config.deadline)),
        }
    }

    /// Runs `work` in `slot`. The slot is released when `work` returns, so the counts
    /// reflect work really running even after the requester went away.
    pub fn spawn<T, F>(&self, slot: Slot, work: F) -> JobHandle<T>
    where
        T: Send + 'static,
        F: FnOnce(&JobContext) -> T + Send + 'static,
    {
        let (sender, receiver) = oneshot::channel();
        let cancel = Arc::new(AtomicBool::new(false));
        let finished = Arc::new(AtomicBool::new(false));
        let context = JobContext {
            cancel: Arc::clone(&cancel),
            deadline: slot.deadline,
            budget: self.config.deadline,
            cancelled_total: Arc::clone(&self.cancelled_total),
        };
        let in_flight = Arc::clone(&self.in_flight);
        let done = Arc::clone(&finished);
        in_flight.fetch_add(1, Ordering::AcqRel);
        self.pool.spawn(move || {
            let permit = slot.permit;
            let result = catch_unwind(AssertUnwindSafe(|| work(&context)));
            done.store(true, Ordering::Release);
            // The slot is free before the count drops: `in_flight` 0 means a job
            // admitted now runs at once (and is not shed as if the pool were full).
            drop(permit);
            in_flight.fetch_sub(1, Ordering::AcqRel);
            // The requester may have gone; then nobody wants the value.
            let _ = sender.send(result);
        });
        JobHandle {
            receiver: Some(receiver),
            _cancel: CancelGuard {
                cancel,
                finished,
                cancelled_total: Arc::clone(&self.cancelled_total),
            },
        }
    }
}

struct Decrement<'a>(&'a AtomicUsize);

impl Drop for Decrement<'_> {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
    }
}

/// 503 `queue_full`, with `Retry-After`.
fn queue_full(queue: usize) -> AppError {
    AppError::new(
        ErrorCode::QueueFull,
        format!("the compute queue is full ({queue} waiting jobs at most); retry shortly"),
    )
    .with_retry_after(1)
}

/// 503 `deadline_exceeded`.
pub fn deadline_exceeded(deadline: Duration) -> AppError {
    AppError::new(
        ErrorCode::DeadlineExceeded,
        format!(
            "the computation took longer than the deadline of {} ms and was stopped",
            deadline.as_millis()
        ),
    )
}
