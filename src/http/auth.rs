//! Who is calling and what they may do: API keys with roles, checked on every route but the
//! probes and the spec, and a request-rate limit per key.
//!
//! A key comes as `X-API-Key: <key>` or `Authorization: Bearer <key>`. With no key made yet
//! and listening on loopback the service runs open (every request acts as admin), for the
//! first-run demo; the first key made ends that, for good. Listening on any other address it
//! is never open: without keys every request is a 401 that says how to make the first one.

use std::num::NonZeroU32;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use axum::extract::{FromRequestParts, MatchedPath, Request, State};
use axum::http::request::Parts;
use axum::http::{HeaderMap, Method, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use governor::clock::{Clock, DefaultClock};

use super::AppState;
use super::error::ApiError;
use crate::db::keys::{self, Role};

/// The caller of a request, once authenticated.
#[derive(Debug, Clone)]
pub struct Caller {
    /// The key's name; `None` while the service runs open.
    pub key: Option<String>,
    pub role: Role,
}

impl Caller {
    /// Whose identifications and scans this caller sees: `None` for all (admin and reader
    /// roles, or an open service), else only those its own key made.
    pub fn owner_filter(&self) -> Option<&str> {
        match self.role {
            Role::Admin | Role::Reader => None,
            Role::Operator | Role::Inventory => self.key.as_deref(),
        }
    }

    /// Whether a record made by `owner` is visible to this caller.
    pub fn sees(&self, owner: Option<&str>) -> bool {
        self.owner_filter().is_none_or(|me| owner == Some(me))
    }

    /// A record made by `owner`, if visible; a 404 as for one that does not exist otherwise
    /// (its existence is not this caller's business either). `what` names it: "scan `…`".
    pub fn require_sees(&self, owner: Option<&str>, what: &str) -> Result<(), ApiError> {
        if self.sees(owner) {
            Ok(())
        } else {
            Err(ApiError::NotFound(format!("{what} not found")))
        }
    }
}

impl<S: Send + Sync> FromRequestParts<S> for Caller {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _: &S) -> Result<Self, ApiError> {
        parts
            .extensions
            .get::<Caller>()
            .cloned()
            .ok_or_else(|| ApiError::Unauthorized("this request needs an API key".into()))
    }
}

/// The role a route needs; `None` for the public ones.
pub fn needed_role(method: &Method, route: &str) -> Option<Role> {
    if matches!(
        route,
        "/healthz" | "/readyz" | "/openapi.yaml" | "/v1/access"
    ) {
        return None;
    }
    Some(if route.starts_with("/v1/keys") {
        Role::Admin
    } else if method == Method::GET || method == Method::HEAD || route == "/v1/robots/describe" {
        Role::Reader
    } else if route.starts_with("/v1/modules") || route.starts_with("/v1/module-types") {
        Role::Inventory
    } else {
        // identify, detections, scans, cameras
        Role::Operator
    })
}

/// Authentication state shared by all requests.
pub struct Gate {
    /// True while no key exists and the service listens on loopback.
    open: AtomicBool,
    /// How to make the first key, for the 401 of a service with none.
    first_key_hint: String,
    limiter: Option<governor::DefaultKeyedRateLimiter<String>>,
}

impl Gate {
    pub fn new(open: bool, first_key_hint: String, per_second: u32, burst: u32) -> Self {
        let limiter = NonZeroU32::new(per_second).map(|rate| {
            let burst = NonZeroU32::new(burst).unwrap_or(rate);
            governor::RateLimiter::keyed(governor::Quota::per_second(rate).allow_burst(burst))
        });
        Gate {
            open: AtomicBool::new(open),
            first_key_hint,
            limiter,
        }
    }

    /// Still open? A key made meanwhile (by the CLI, say) closes the service for good.
    async fn is_open(&self, pool: &sqlx::SqlitePool) -> Result<bool, ApiError> {
        if !self.open.load(Ordering::Acquire) {
            return Ok(false);
        }
        if keys::any(pool).await? {
            self.open.store(false, Ordering::Release);
            tracing::info!("an API key exists: every request now needs one");
            return Ok(false);
        }
        Ok(true)
    }

    /// Marks the service closed (a key was just made through the API).
    pub fn close(&self) {
        self.open.store(false, Ordering::Release);
    }

    fn check_rate(&self, caller: &Caller) -> Result<(), ApiError> {
        let Some(limiter) = &self.limiter else {
            return Ok(());
        };
        let bucket = caller.key.clone().unwrap_or_default();
        limiter.check_key(&bucket).map_err(|not_until| {
            let wait = not_until.wait_time_from(DefaultClock::default().now());
            ApiError::RateLimited {
                retry_after_s: wait.as_secs_f64().ceil().max(1.0) as u64,
            }
        })
    }
}

fn presented_key(headers: &HeaderMap) -> Result<Option<&str>, ApiError> {
    if let Some(value) = headers.get("x-api-key") {
        return value
            .to_str()
            .map(|k| Some(k.trim()))
            .map_err(|_| ApiError::Unauthorized("X-API-Key is not a key".into()));
    }
    let Some(value) = headers.get(header::AUTHORIZATION) else {
        return Ok(None);
    };
    let text = value.to_str().unwrap_or("");
    match text.split_once(' ') {
        Some((scheme, key)) if scheme.eq_ignore_ascii_case("bearer") => Ok(Some(key.trim())),
        _ => Err(ApiError::Unauthorized(
            "Authorization must be `Bearer <API key>`".into(),
        )),
    }
}

async fn caller(state: &AppState, headers: &HeaderMap) -> Result<Caller, ApiError> {
    let gate = &state.gate;
    match presented_key(headers)? {
        Some(secret) => {
            let key = keys::authenticate(&state.pool, secret)
                .await?
                .ok_or_else(|| ApiError::Unauthorized("unknown or revoked API key".into()))?;
            Ok(Caller {
                key: Some(key.name),
                role: key.role,
            })
        }
        None if gate.is_open(&state.pool).await? => Ok(Caller {
            key: None,
            role: Role::Admin,
        }),
        None => Err(ApiError::Unauthorized(format!(
            "this request needs an API key: send `X-API-Key: <key>` or `Authorization: Bearer <key>`{}",
            gate.first_key_hint
        ))),
    }
}

/// `GET /v1/access`: whether this service needs a key, and which key (if any) the request
/// names. Public, and never a 401: a client (the web app) asks here before it calls anything
/// else, and checks a key a person typed in, without a failed request.
pub async fn access(
    State(state): State<AppState>,
    headers: HeaderMap,
) -> Result<axum::Json<serde_json::Value>, ApiError> {
    let key = match presented_key(&headers) {
        Ok(Some(secret)) => keys::authenticate(&state.pool, secret).await?,
        _ => None,
    };
    let open = state.gate.is_open(&state.pool).await?;
    Ok(axum::Json(serde_json::json!({
        "keys_required": !open,
        "key": key.map(|k| serde_json::json!({ "name": k.name, "role": k.role.as_str() })),
    })))
}

/// The middleware: authenticate, authorise by route, limit the rate, and hand the caller on.
pub async fn authorize(
    State(state): State<AppState>,
    matched: Option<MatchedPath>,
    mut request: Request,
    next: Next,
) -> Response {
    let route = matched.as_ref().map_or("", |m| m.as_str());
    let Some(needed) = needed_role(request.method(), route) else {
        return next.run(request).await;
    };
    let caller = match caller(&state, request.headers()).await {
        Ok(caller) => caller,
        Err(e) => return e.into_response(),
    };
    if !caller.role.allows(needed) {
        return ApiError::Forbidden(format!(
            "a {} key may not {} {route}; it needs a {} key",
            caller.role.as_str(),
            request.method(),
            needed.as_str()
        ))
        .into_response();
    }
    if let Err(e) = state.gate.check_rate(&caller) {
        return e.into_response();
    }
    request.extensions_mut().insert(caller);
    next.run(request).await
}

pub type SharedGate = Arc<Gate>;
