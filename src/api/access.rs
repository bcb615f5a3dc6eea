//! Who may use the set-up library (issue 13 item 4). With at least one live token in
//! the database every library request needs `Authorization: Bearer <token>` with a
//! sufficient role (401 without or with an unknown token, 403 `insufficient_role`
//! with too little); without any, the library is open (as `local`, admin) while the
//! server listens on a loopback address and answers 403 `library_locked` on any other.
//! Failed authentications are counted per client address (the `X-Forwarded-For`
//! client with `--trust-proxy`) and refused with 429 past
//! [`MAX_FAILURES`] a [`FAILURE_WINDOW`]. Tokens are never logged: only the token's
//! name is.

use std::collections::HashMap;
use std::net::{IpAddr, SocketAddr};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use axum::extract::FromRequestParts;
use axum::extract::connect_info::ConnectInfo;
use axum::http::header;
use axum::http::request::Parts;

use super::AppState;
use super::error::{AppError, ErrorCode};
use crate::library::{Caller, Library, Role};

/// Failed authentications allowed per client address in [`FAILURE_WINDOW`].
pub const MAX_FAILURES: u32 = 10;
/// The window of [`MAX_FAILURES`].
pub const FAILURE_WINDOW: Duration = Duration::from_secs(60);
/// Client addresses remembered at most (the oldest windows are dropped first).
const MAX_TRACKED: usize = 10_000;

/// The library as the service runs it: the store and its access rules.
#[derive(Debug)]
pub struct LibraryService {
    /// The store.
    pub library: Library,
    /// Whether the server listens on a loopback address (open without tokens).
    pub loopback: bool,
    /// Whether every compute request needs a token (`--require-token-for-compute`).
    pub require_token_for_compute: bool,
    /// Whether the client address is the last of `X-Forwarded-For` (`--trust-proxy`).
    pub trust_proxy: bool,
    failures: Mutex<HashMap<IpAddr, (Instant, u32)>>,
}

impl LibraryService {
    /// The library served with these rules.
    pub fn new(
        library: Library,
        loopback: bool,
        require_token_for_compute: bool,
        trust_proxy: bool,
    ) -> Self {
        Self {
            library,
            loopback,
            require_token_for_compute,
            trust_proxy,
            failures: Mutex::new(HashMap::new()),
        }
    }

    /// The caller of a library request needing `need`, or the refusal.
    ///
    /// # Errors
    /// 401 `unauthorized`, 403 `insufficient_role` / `library_locked`, 429
    /// `too_many_failed_authentications`, 503 `library_unavailable`.
    pub async fn authorize(
        &self,
        credentials: &Credentials,
        need: Role,
    ) -> Result<Caller, AppError> {
        if self.library.live_tokens().await.map_err(AppError::from)? == 0 {
            return if self.loopback {
                Ok(Caller {
                    name: "local".to_owned(),
                    role: Role::Admin,
                })
            } else {
                Err(AppError::new(
                    ErrorCode::LibraryLocked,
                    "the library has no access token yet and this server is not on a loopback \
                     address: add one with `gripmap token add NAME --role admin` (with the same \
                     --db or --database-url), or start with GRIPMAP_BOOTSTRAP_ADMIN_TOKEN set",
                ))
            };
        }
        let client = credentials.client(self.trust_proxy);
        self.check_not_throttled(client)?;
        let token = match &credentials.bearer {
            Bearer::Missing => {
                return Err(AppError::new(
                    ErrorCode::Unauthorized,
                    "the library needs `Authorization: Bearer <token>`",
                ));
            }
            Bearer::Malformed => None,
            Bearer::Token(token) => Some(token.as_str()),
        };
        let caller = match token {
            Some(token) => self
                .library
                .authenticate(token)
                .await
                .map_err(AppError::from)?,
            None => None,
        };
        let Some(caller) = caller else {
            self.record_failure(client);
            tracing::warn!(client = ?client, "library authentication failed");
            return Err(AppError::new(
                ErrorCode::Unauthorized,
                "the bearer token is not a live token of this library",
            ));
        };
        if caller.role < need {
            return Err(AppError::new(
                ErrorCode::InsufficientRole,
                format!(
                    "token {:?} has role {}; this needs {need}",
                    caller.name, caller.role
                ),
            ));
        }
        Ok(caller)
    }

    fn check_not_throttled(&self, client: Option<IpAddr>) -> Result<(), AppError> {
        let Some(client) = client else { return Ok(()) };
        let failures = self
            .failures
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some((start, count)) = failures.get(&client)
            && start.elapsed() < FAILURE_WINDOW
            && *count >= MAX_FAILURES
        {
            let wait = FAILURE_WINDOW
                .saturating_sub(start.elapsed())
                .as_secs()
                .max(1);
            return Err(AppError::new(
                ErrorCode::TooManyFailedAuthentications,
                format!(
                    "{MAX_FAILURES} failed authentications from this address in {} s; retry later",
                    FAILURE_WINDOW.as_secs()
                ),
            )
            .with_retry_after(u32::try_from(wait).unwrap_or(u32::MAX)));
        }
        Ok(())
    }

    fn record_failure(&self, client: Option<IpAddr>) {
        let Some(client) = client else { return };
        let mut failures = self
            .failures
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if failures.len() >= MAX_TRACKED {
            failures.retain(|_, (start, _)| start.elapsed() < FAILURE_WINDOW);
            if failures.len() >= MAX_TRACKED {
                failures.clear();
            }
        }
        let entry = failures.entry(client).or_insert((Instant::now(), 0));
        if entry.0.elapsed() >= FAILURE_WINDOW {
            *entry = (Instant::now(), 0);
        }
        entry.1 += 1;
    }
}

/// The `Authorization` header of a request.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Bearer {
    /// No `Authorization` header.
    Missing,
    /// One that is not `Bearer <token>` in visible ASCII.
    Malformed,
    /// The token.
    Token(String),
}

/// What a request says about who sends it: its bearer token and client addresses.
/// Its `Debug` never shows the token.
#[derive(Clone)]
pub struct Credentials {
    bearer: Bearer,
    peer: Option<IpAddr>,
    forwarded: Option<IpAddr>,
}

impl std::fmt::Debug for Credentials {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Credentials")
            .field("bearer", &matches!(self.bearer, Bearer::Token(_)))
            .field("peer", &self.peer)
            .finish()
    }
}

impl Credentials {
    /// The address failures are counted against.
    fn client(&self, trust_proxy: bool) -> Option<IpAddr> {
        if trust_proxy {
            self.forwarded.or(self.peer)
        } else {
            self.peer
        }
    }

    /// Whether a bearer token was sent.
    pub fn has_token(&self) -> bool {
        !matches!(self.bearer, Bearer::Missing)
    }
}

impl FromRequestParts<AppState> for Credentials {
    type Rejection = AppError;

    async fn from_request_parts(
        parts: &mut Parts,
        _state: &AppState,
    ) -> Result<Self, Self::Rejection> {
        let peer = parts
            .extensions
            .get::<ConnectInfo<SocketAddr>>()
            .map(|ConnectInfo(addr)| addr.ip());
        Ok(Self::from_headers(&parts.headers, peer))
    }
}

impl Credentials {
    /// The credentials in `headers`, from a client at `peer`.
    pub fn from_headers(headers: &axum::http::HeaderMap, peer: Option<IpAddr>) -> Self {
        let bearer = match headers.get(header::AUTHORIZATION) {
            None => Bearer::Missing,
            Some(value) => match value.to_str().ok().and_then(|v| v.strip_prefix("Bearer ")) {
                Some(token) if !token.is_empty() && !token.contains(' ') => {
                    Bearer::Token(token.to_owned())
                }
                _ => Bearer::Malformed,
            },
        };
        // The last address: the one the trusted proxy (one hop) saw. The first is the
        // client's own word when a proxy appends to the header, and would let it
        // escape the failure limit by writing another address there.
        let forwarded = headers
            .get("x-forwarded-for")
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.rsplit(',').next())
            .and_then(|v| v.trim().parse().ok());
        Self {
            bearer,
            peer,
            forwarded,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn credentials_debug_hides_the_token() {
        let c = Credentials {
            bearer: Bearer::Token("gm_secret".into()),
            peer: None,
            forwarded: None,
        };
        assert!(!format!("{c:?}").contains("gm_secret"));
    }

    #[test]
    fn behind_a_proxy_failures_count_against_the_address_it_saw() {
        let peer: IpAddr = "10.0.0.5".parse().unwrap();
        let mut headers = axum::http::HeaderMap::new();
        // A client's own X-Forwarded-For, appended to by the proxy in front.
        headers.insert("x-forwarded-for", "1.2.3.4, 203.0.113.7".parse().unwrap());
        let c = Credentials::from_headers(&headers, Some(peer));
        assert_eq!(c.client(true), Some("203.0.113.7".parse().unwrap()));
        assert_eq!(c.client(false), Some(peer));
        // A proxy that sets the header: one address.
        headers.insert("x-forwarded-for", "198.51.100.2".parse().unwrap());
        let c = Credentials::from_headers(&headers, Some(peer));
        assert_eq!(c.client(true), Some("198.51.100.2".parse().unwrap()));
        // Unreadable: the peer.
        headers.insert("x-forwarded-for", "not an address".parse().unwrap());
        assert_eq!(
            Credentials::from_headers(&headers, Some(peer)).client(true),
            Some(peer)
        );
    }
}
