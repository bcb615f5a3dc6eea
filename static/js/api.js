// The JSON API of gripmap: plain requests, and the NDJSON streams of /v1/map/stream
// and /v1/compare/stream read line by line so progress shows while the server works.

/** An error answered by the service: `{"error": {"code", "message", "fields"}}`. */
export class ApiError extends Error {
  constructor(status, code, message, fields = []) {
    super(message);
    this.name = 'ApiError';
    this.status = status;
    this.code = code;
    this.fields = fields;
  }

  /** The error of a non-2xx response (JSON body if there is one). */
  static async from(response) {
    let body = null;
    try {
      body = await response.json();
    } catch {
      // not JSON: keep the status line
    }
    return ApiError.fromBody(response.status, body, response.statusText);
  }

  static fromBody(status, body, fallback = 'request failed') {
    const e = body && body.error;
    if (e) return new ApiError(status, e.code || 'error', e.message || fallback, e.fields || []);
    return new ApiError(status, 'http_' + status, `${status} ${fallback}`);
  }
}

// ---------- the set-up library ----------

const TOKEN_KEY = 'gripmap.libraryToken';

/** The library token of this tab (session storage: it goes with the tab), or ''. */
export function libraryToken() {
  try {
    return sessionStorage.getItem(TOKEN_KEY) || '';
  } catch {
    return '';
  }
}

/** Keeps (or, with '', forgets) the library token for this tab. */
export function setLibraryToken(token) {
  try {
    if (token) sessionStorage.setItem(TOKEN_KEY, token);
    else sessionStorage.removeItem(TOKEN_KEY);
  } catch {
    // storage refused (private mode): the token lasts until the page closes
  }
}

/**
 * Every request of the page: `fetch` with the tab's library token as `Authorization:
 * Bearer` when it holds one (the library needs it once it has tokens, and so does a
 * compute body naming a `saved` set-up, or any compute with
 * `--require-token-for-compute`; the server reads it nowhere else). A token the
 * server refuses (401) is forgotten, so it is asked for again, not sent again.
 * Answers the response and whether a token went with it.
 */
async function send(path, options = {}) {
  const headers = { ...options.headers };
  const token = libraryToken();
  if (token) headers.authorization = `Bearer ${token}`;
  const response = await fetch(path, { ...options, headers });
  // Only the token sent: another one given meanwhile stays.
  if (response.status === 401 && token && libraryToken() === token) setLibraryToken('');
  return { response, withToken: Boolean(token) };
}

/** The ApiError of a non-2xx answer, saying whether a token went with the request. */
async function failure(response, withToken) {
  const err = await ApiError.from(response);
  err.withToken = withToken;
  return err;
}

/**
 * A request of the library (`/v1/setups…`): JSON in and out, the tab's token,
 * `If-Match` when given. Answers `{body, etag, status}`; an error is an ApiError
 * whose `etag` is the answer's (a 412 names the latest version's).
 */
export async function library(path, { method = 'GET', body, ifMatch, signal } = {}) {
  const headers = { accept: 'application/json' };
  if (body !== undefined) headers['content-type'] = 'application/json';
  if (ifMatch) headers['if-match'] = ifMatch;
  const { response, withToken } = await send(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body), signal });
  const etag = response.headers.get('etag');
  if (!response.ok) {
    const err = await failure(response, withToken);
    err.etag = etag;
    throw err;
  }
  return { body: await response.json(), etag, status: response.status };
}

async function request(path, options) {
  const { response, withToken } = await send(path, options);
  if (!response.ok) throw await failure(response, withToken);
  return response.json();
}

/**
 * One request of a kind at a time: `run(request)` aborts the one before (it then
 * rejects with an AbortError, which `isAbort` tells) and calls `request(signal)`.
 */
export class Latest {
  constructor() {
    this.controller = null;
  }

  run(request) {
    this.abort();
    const controller = new AbortController();
    this.controller = controller;
    return request(controller.signal).finally(() => {
      if (this.controller === controller) this.controller = null;
    });
  }

  /** Takes over a request started elsewhere (its controller): the next `run` or `abort` aborts it. */
  adopt(controller) {
    this.abort();
    this.controller = controller;
  }

  abort() {
    if (this.controller) this.controller.abort();
  }
}

/** Whether `err` is the rejection of an aborted request. */
export const isAbort = (err) => err != null && err.name === 'AbortError';

/** POST a CSV body, answer the JSON response. */
export function postCSV(path, text, signal) {
  return request(path, {
    method: 'POST',
    headers: { 'content-type': 'text/csv', accept: 'application/json' },
    body: text,
    signal,
  });
}

/** GET a JSON document. */
export function getJSON(path, signal) {
  return request(path, { headers: { accept: 'application/json' }, signal });
}

/** POST a JSON body, answer the JSON response. */
export function postJSON(path, body, signal) {
  return request(path, {
    method: 'POST',
    headers: { 'content-type': 'application/json', accept: 'application/json' },
    body: JSON.stringify(body),
    signal,
  });
}

/**
 * POST to a streamed endpoint; calls `onProgress(done, total)` for each progress line
 * and resolves with the `result` line's value (rejects with an ApiError for an
 * `error` line, with an AbortError when `signal` aborts).
 */
export async function postStream(path, body, { signal, onProgress } = {}) {
  const { response, withToken } = await send(path, {
    method: 'POST',
    headers: { 'content-type': 'application/json', accept: 'application/x-ndjson' },
    body: JSON.stringify(body),
    signal,
  });
  if (!response.ok) throw await failure(response, withToken);
  let outcome = null;
  for await (const line of ndjsonLines(response.body)) {
    const message = JSON.parse(line);
    if (message.progress) {
      if (onProgress) onProgress(message.progress.done, message.progress.total);
    } else if (message.result !== undefined) {
      outcome = { result: message.result };
    } else if (message.error) {
      outcome = { error: ApiError.fromBody(response.status, message) };
    }
  }
  if (!outcome) throw new ApiError(0, 'truncated', 'the stream ended without a result');
  if (outcome.error) throw outcome.error;
  return outcome.result;
}

/**
 * The lines of an NDJSON body. A line may span many chunks (the result of a MAP is
 * megabytes long): only the new chunk is searched for newlines, the pieces of the
 * current line are joined once.
 */
async function* ndjsonLines(stream) {
  const reader = stream.getReader();
  const decoder = new TextDecoder();
  let pieces = [];
  try {
    for (;;) {
      const { value, done } = await reader.read();
      if (done) break;
      let text = decoder.decode(value, { stream: true });
      let newline = text.indexOf('\n');
      while (newline >= 0) {
        pieces.push(text.slice(0, newline));
        const line = pieces.join('');
        pieces = [];
        if (line.trim()) yield line;
        text = text.slice(newline + 1);
        newline = text.indexOf('\n');
      }
      if (text) pieces.push(text);
    }
    pieces.push(decoder.decode());
    const last = pieces.join('');
    if (last.trim()) yield last;
  } finally {
    reader.releaseLock();
  }
}
