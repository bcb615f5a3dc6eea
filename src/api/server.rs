//! The HTTP/1.1 server around the router: an accept loop with the timeouts axum's
//! `serve` lacks (header read, idle keep-alive, write) and a graceful shutdown bounded
//! by a grace period.
//!
//! - **Header read**: a connection that has sent part of a request head gets
//!   `header_timeout` from its first byte to finish it (slowloris), else it is closed.
//! - **Idle**: a connection waiting for a request and sending nothing is closed after
//!   `idle_timeout` (a new connection before its first request, too).
//! - **Write**: a write that makes no progress for `write_timeout` (a client that
//!   stopped reading) ends the connection, which drops the response body and so cancels
//!   a streamed job.
//! - **Shutdown**: on the shutdown signal the listener closes, idle connections close,
//!   open requests get `shutdown_grace` to finish; then [`serve`] returns anyway.
//!
//! hyper's own `header_read_timeout` starts when the server waits for a request head,
//! so alone it would close idle keep-alive connections after the (short) header
//! timeout. A per-connection [`hyper::rt::Timer`] stretches that wait to the idle
//! timeout until the first byte of the head arrives, as counted by [`Activity`].

use std::future::Future;
use std::pin::Pin;
use std::sync::{Arc, Mutex, PoisonError};
use std::task::{Context, Poll};
use std::time::{Duration, Instant};

use axum::Router;
use hyper::rt::{Sleep, Timer};
use hyper_util::rt::TokioIo;
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::{TcpListener, TcpStream};
use tokio_io_timeout::TimeoutStream;

/// The connection timeouts and the shutdown grace period.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ServerConfig {
    /// Longest time from the first byte of a request head to its end.
    pub header_timeout: Duration,
    /// Longest time a connection may wait for a request without sending a byte.
    pub idle_timeout: Duration,
    /// Longest time a write may make no progress (the client stopped reading).
    pub write_timeout: Duration,
    /// How long open requests may run on after the shutdown signal.
    pub shutdown_grace: Duration,
}

impl Default for ServerConfig {
    /// 10 s header read, 60 s idle, 30 s write, 30 s grace.
    fn default() -> Self {
        Self {
            header_timeout: Duration::from_secs(10),
            idle_timeout: Duration::from_secs(60),
            write_timeout: Duration::from_secs(30),
            shutdown_grace: Duration::from_secs(30),
        }
    }
}

/// Serves `router` on `listener` until `shutdown` resolves, then lets open requests
/// finish for at most `config.shutdown_grace` and returns (connections still open are
/// dropped with the runtime). Accept errors (out of file descriptors) are logged and
/// retried after a pause, never fatal.
pub async fn serve(
    listener: TcpListener,
    router: Router,
    config: ServerConfig,
    shutdown: impl Future<Output = ()>,
) {
    let graceful = GracefulShutdown::new();
    let mut shutdown = std::pin::pin!(shutdown);
    loop {
        let stream = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok(accepted) => accepted,
                Err(error) => {
                    tracing::warn!(%error, "accept failed; retrying");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            () = &mut shutdown => break,
        };
        let (stream, peer) = stream;
        // The peer address, for what counts per client (failed authentications).
        let router = router
            .clone()
            .layer(axum::Extension(axum::extract::ConnectInfo(peer)));
        let connection = connection(stream, router, &config);
        let watched = graceful.watch(connection);
        tokio::spawn(async move {
            if let Err(error) = watched.await {
                // Timeouts and clients that hang up end up here: routine.
                tracing::debug!(%error, "connection ended with an error");
            }
        });
    }
    drop(listener);
    if tokio::time::timeout(config.shutdown_grace, graceful.shutdown())
        .await
        .is_err()
    {
        tracing::warn!(
            grace_ms = config.shutdown_grace.as_millis() as u64,
            "shutdown grace period over; closing the connections still open"
        );
    }
}

/// One HTTP/1.1 connection with the write timeout on its socket and the header/idle
/// timer.
fn connection(
    stream: TcpStream,
    router: Router,
    config: &ServerConfig,
) -> hyper::server::conn::http1::Connection<TokioIo<Tracked>, TowerToHyperService<Router>> {
    // Nagle would delay the small JSON answers by up to 40 ms behind delayed ACKs.
    let _ = stream.set_nodelay(true);
    let activity = Arc::new(Activity::default());
    let mut timed = TimeoutStream::new(stream);
    timed.set_write_timeout(Some(config.write_timeout));
    let io = Tracked {
        inner: Box::pin(timed),
        activity: Arc::clone(&activity),
    };
    let timer = HeadTimer {
        activity,
        header_timeout: config.header_timeout,
        idle_timeout: config.idle_timeout,
    };
    hyper::server::conn::http1::Builder::new()
        .timer(timer)
        .header_read_timeout(config.header_timeout)
        .serve_connection(TokioIo::new(io), TowerToHyperService::new(router))
}

/// When the connection started waiting for a request head, and when the first byte of
/// that head arrived.
#[derive(Debug, Default)]
struct Activity {
    state: Mutex<Wait>,
}

#[derive(Clone, Copy, Debug, Default)]
struct Wait {
    /// Set while waiting for a head; the byte clock restarts with each wait.
    waiting_since: Option<Instant>,
    first_byte: Option<Instant>,
}

impl Activity {
    fn lock(&self) -> std::sync::MutexGuard<'_, Wait> {
        // The state is two instants; a panic elsewhere cannot leave it inconsistent.
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn start_waiting(&self, now: Instant) {
        *self.lock() = Wait {
            waiting_since: Some(now),
            first_byte: None,
        };
    }

    fn bytes_read(&self) {
        let mut wait = self.lock();
        if wait.waiting_since.is_some() && wait.first_byte.is_none() {
            wait.first_byte = Some(Instant::now());
        }
    }

    /// The instant the wait ends: idle timeout after its start until a byte arrives,
    /// then header timeout after that byte.
    fn deadline(&self, header: Duration, idle: Duration, fallback: Instant) -> Instant {
        let wait = *self.lock();
        match (wait.first_byte, wait.waiting_since) {
            (Some(byte), _) => byte + header,
            (None, Some(since)) => since + idle,
            (None, None) => fallback,
        }
    }
}

/// The socket, noting reads for the head timer.
struct Tracked {
    inner: Pin<Box<TimeoutStream<TcpStream>>>,
    activity: Arc<Activity>,
}

impl AsyncRead for Tracked {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<std::io::Result<()>> {
        let before = buf.filled().len();
        let poll = self.inner.as_mut().poll_read(cx, buf);
        if matches!(poll, Poll::Ready(Ok(()))) && buf.filled().len() > before {
            self.activity.bytes_read();
        }
        poll
    }
}

impl AsyncWrite for Tracked {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<std::io::Result<usize>> {
        self.inner.as_mut().poll_write(cx, buf)
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<std::io::Result<()>> {
        self.inner.as_mut().poll_flush(cx)
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<std::io::Result<()>> {
        self.inner.as_mut().poll_shutdown(cx)
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[std::io::IoSlice<'_>],
    ) -> Poll<std::io::Result<usize>> {
        self.inner.as_mut().poll_write_vectored(cx, bufs)
    }

    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }
}

/// hyper's header-read timer for one connection. hyper arms it (`sleep_until(now +
/// header_timeout)`) each time it starts waiting for a request head; the sleep then
/// ends at the [`Activity::deadline`], re-read on every poll (hyper polls it after
/// every read that left the head incomplete).
#[derive(Clone, Debug)]
struct HeadTimer {
    activity: Arc<Activity>,
    header_timeout: Duration,
    idle_timeout: Duration,
}

impl Timer for HeadTimer {
    fn sleep(&self, duration: Duration) -> Pin<Box<dyn Sleep>> {
        self.sleep_until(Instant::now() + duration)
    }

    fn sleep_until(&self, deadline: Instant) -> Pin<Box<dyn Sleep>> {
        let now = Instant::now();
        self.activity.start_waiting(now);
        let end = self
            .activity
            .deadline(self.header_timeout, self.idle_timeout, deadline);
        Box::pin(HeadSleep {
            activity: Arc::clone(&self.activity),
            header_timeout: self.header_timeout,
            idle_timeout: self.idle_timeout,
            fallback: deadline,
            sleep: Box::pin(tokio::time::sleep_until(end.into())),
        })
    }
}

/// The sleep of [`HeadTimer`]: follows the deadline as the first byte arrives.
struct HeadSleep {
    activity: Arc<Activity>,
    header_timeout: Duration,
    idle_timeout: Duration,
    fallback: Instant,
    sleep: Pin<Box<tokio::time::Sleep>>,
}

impl Future for HeadSleep {
    type Output = ();

    fn poll(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<()> {
        let end = self
            .activity
            .deadline(self.header_timeout, self.idle_timeout, self.fallback);
        let end = tokio::time::Instant::from_std(end);
        if self.sleep.deadline() != end {
            self.sleep.as_mut().reset(end);
        }
        self.sleep.as_mut().poll(cx)
    }
}

impl Sleep for HeadSleep {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wait_ends_at_the_idle_timeout_until_a_byte_then_at_the_header_timeout() {
        let activity = Activity::default();
        let (header, idle) = (Duration::from_secs(10), Duration::from_secs(60));
        let start = Instant::now();
        activity.start_waiting(start);
        assert_eq!(activity.deadline(header, idle, start), start + idle);
        activity.bytes_read();
        let byte = activity.lock().first_byte.expect("first byte noted");
        assert_eq!(activity.deadline(header, idle, start), byte + header);
        // Later bytes do not push the deadline (a byte every 9 s is still cut off).
        activity.bytes_read();
        assert_eq!(activity.deadline(header, idle, start), byte + header);
        // The next wait restarts the clock.
        let next = Instant::now();
        activity.start_waiting(next);
        assert_eq!(activity.deadline(header, idle, start), next + idle);
    }
}
