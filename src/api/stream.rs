//! NDJSON streaming of a long computation: progress lines while it runs, then the
//! result or the error.
//!
//! Memory stays bounded whatever the reader does: the lines go through a bounded
//! channel, and the result is serialised straight into it in [`CHUNK`]-sized pieces
//! (never as one buffer), so a reader that stops reading stops the job's writing
//! (backpressure) instead of growing a buffer. Progress lines are dropped while the
//! channel is full. A stalled reader is ended by the server's write timeout, which
//! drops the body, the channel's receiver and so the job (cancelled). At most
//! `max_streams` streams are open at once.

use std::convert::Infallible;
use std::io::Write;

use axum::body::{Body, Bytes};
use axum::http::header;
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use tokio::sync::mpsc;
use tokio_stream::StreamExt;
use tokio_stream::wrappers::ReceiverStream;

use super::error::AppError;
use super::{AppState, JobContext, Solves};

/// The content type of the streamed endpoints.
pub const NDJSON: &str = "application/x-ndjson";

/// Size of a piece of the result line, bytes.
pub const CHUNK: usize = 64 * 1024;

/// Pieces the channel holds before the job waits for the reader (with hyper's write
/// buffer and the socket's, what a stalled reader can pin: well under 1 MiB).
const CHANNEL_PIECES: usize = 4;

/// Where a job writes its result: the bytes go to the client in [`CHUNK`]s, after
/// the `{"result":` prefix, which is sent with the first byte.
pub struct ResultWriter {
    sender: mpsc::Sender<Bytes>,
    buffer: Vec<u8>,
    started: bool,
}

impl ResultWriter {
    fn send(&mut self, piece: Vec<u8>) -> std::io::Result<()> {
        // Blocks this pool thread while the reader is slow; fails once it is gone.
        self.sender
            .blocking_send(Bytes::from(piece))
            .map_err(|_| std::io::Error::new(std::io::ErrorKind::BrokenPipe, "client gone"))
    }
}

impl Write for ResultWriter {
    fn write(&mut self, bytes: &[u8]) -> std::io::Result<usize> {
        if !self.started {
            self.started = true;
            self.buffer.extend_from_slice(b"{\"result\":");
        }
        self.buffer.extend_from_slice(bytes);
        if self.buffer.len() >= CHUNK {
            let piece = std::mem::replace(&mut self.buffer, Vec::with_capacity(CHUNK + 1024));
            self.send(piece)?;
        }
        Ok(bytes.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// Serialises `value` as the stream's result.
pub fn write_json<T: Serialize>(out: &mut ResultWriter, value: &T) -> Result<(), AppError> {
    serde_json::to_writer(&mut *out, value).map_err(|e| {
        if e.is_io() {
            AppError::cancelled()
        } else {
            AppError::internal(format!("serialising the result: {e}"))
        }
    })
}

/// Admits a job to the pool (a full queue, or `max_streams` streams already open, is
/// a plain 503 `queue_full` before any streaming) that first runs `prepare` (reading
/// and validating the request, in the pool: its error is the plain answer, before any
/// streaming; its value comes with the solves it plans, reported in the response's
/// extensions), then streams the progress and the result of `work`, which writes it
/// with [`write_json`] into the [`ResultWriter`] it gets.
pub async fn respond<T, P, F>(state: &AppState, prepare: P, work: F) -> Result<Response, AppError>
where
    T: Send + 'static,
    P: FnOnce() -> Result<(T, u64), AppError> + Send + 'static,
    F: FnOnce(
            T,
            &JobContext,
            &(dyn Fn(usize, usize) + Sync),
            &mut ResultWriter,
        ) -> Result<(), AppError>
        + Send
        + 'static,
{
    let permit = std::sync::Arc::clone(&state.streams)
        .try_acquire_owned()
        .map_err(|_| too_many_streams(state.config.max_streams))?;
    let slot = state.pool.admit().await?;
    let (sender, receiver) = mpsc::channel::<Bytes>(CHANNEL_PIECES);
    let (prepared, ready) = tokio::sync::oneshot::channel::<Result<u64, AppError>>();
    let handle = state.pool.spawn(slot, move |job| {
        let input = match prepare() {
            Ok((input, solves)) => {
                // The handler may have gone (client gone): then so is the stream.
                if prepared.send(Ok(solves)).is_err() {
                    return;
                }
                input
            }
            Err(e) => {
                let _ = prepared.send(Err(e));
                return;
            }
        };
        let progress_sender = sender.clone();
        let progress = move |done: usize, total: usize| {
            let line = format!("{{\"progress\":{{\"done\":{done},\"total\":{total}}}}}\n");
            // Progress is advisory: dropped while the reader is behind (or gone).
            let _ = progress_sender.try_send(Bytes::from(line));
        };
        let mut out = ResultWriter {
            sender,
            buffer: Vec::with_capacity(CHUNK + 1024),
            started: false,
        };
        let outcome = work(input, job, &progress, &mut out);
        let last = match outcome {
            Ok(()) if out.started => {
                out.buffer.extend_from_slice(b"}\n");
                std::mem::take(&mut out.buffer)
            }
            Ok(()) => error_line(&AppError::internal("the job wrote no result")),
            Err(e) => {
                // A half-written result line is closed before the error line, so
                // the stream stays one JSON value per line.
                let mut last = if out.started {
                    std::mem::take(&mut out.buffer)
                } else {
                    Vec::new()
                };
                if out.started {
                    last.push(b'\n');
                }
                last.extend_from_slice(&error_line(&e));
                last
            }
        };
        // The reader may have gone; then nobody wants the line.
        let _ = out.send(last);
    });
    let solves = match ready.await {
        Ok(Ok(solves)) => solves,
        Ok(Err(e)) => return Err(e),
        // The job ended without a word: it panicked (the pool logs it).
        Err(_) => return Err(AppError::internal("the computation failed unexpectedly")),
    };
    // The job's handle and the stream permit live as long as the body stream:
    // dropping it (client gone, write timeout) cancels the job and frees the permit.
    let body = ReceiverStream::new(receiver)
        .map(move |piece| {
            let _alive = (&handle, &permit);
            Ok::<_, Infallible>(piece)
        })
        // tower-http's compression truncates non-fused streams (upstream #732).
        .fuse();
    let mut response = ([(header::CONTENT_TYPE, NDJSON)], Body::from_stream(body)).into_response();
    response.extensions_mut().insert(Solves(solves));
    Ok(response)
}

/// 503 `queue_full` for a stream beyond `max_streams`.
fn too_many_streams(max: usize) -> AppError {
    AppError::new(
        super::error::ErrorCode::QueueFull,
        format!("{max} streams are open, the most allowed; retry shortly"),
    )
    .with_retry_after(1)
}

fn error_line(e: &AppError) -> Vec<u8> {
    let mut line = e.body().to_string().into_bytes();
    line.push(b'\n');
    line
}
