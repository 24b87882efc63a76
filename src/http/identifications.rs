//! Identification records: every `POST /v1/identify` is stored under an ID, runs as a
//! background task on the worker pool, and can be fetched later — its state, its answer, its
//! URDF and Xacro, and an overlay drawn on its stored photo.
//!
//! - Synchronous (the default): the request waits for the task and gets the answer with a
//!   `Location` header. A client that hangs up does not cancel it; the record is finished.
//! - Asynchronous (`Prefer: respond-async` or `async=true`): 202 at once with the record.
//! - `Idempotency-Key`: the same key with the same photo and options returns the first
//!   identification; with a different photo or options it is a 422.

use std::time::Instant;

use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use sha2::{Digest, Sha256};

use super::AppState;
use super::auth::Caller;
use super::error::{ApiError, ApiResult};
use super::extract::{ApiPath, ApiQuery};
use super::paging::{decode_cursor, encode_cursor, page_size};
use super::photo_job::{PhotoJob, Purpose, deadline};
use super::photo_request::PhotoRequest;
use crate::db::identifications::{
    self as records, Document, ListFilter, NewIdentification, Outcome, Record, State as JobState,
    Summary,
};
use crate::pipeline::{Identification, PhotoOptions, ms};

const MAX_IDEMPOTENCY_KEY: usize = 255;
pub const SERVICE_VERSION: &str = env!("CARGO_PKG_VERSION");

pub(super) fn url(id: &str) -> String {
    format!("/v1/identifications/{id}")
}

pub(super) fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// The options as stored and hashed: only those set, without the answer mode.
pub(super) fn stored_options(options: &PhotoOptions) -> Value {
    let mut options = options.clone();
    options.respond_async = None;
    let mut value = serde_json::to_value(&options).unwrap_or(Value::Null);
    if let Value::Object(map) = &mut value {
        map.retain(|_, v| !v.is_null());
    }
    value
}

/// The SHA-256 of the one photo; of several, the SHA-256 of their hashes one per line in order
/// (so a record of one photo keeps the plain hash a client can check).
pub(super) fn photos_sha256(images: &[axum::body::Bytes]) -> String {
    match images {
        [one] => hex(&Sha256::digest(one)),
        several => {
            let lines: Vec<String> = several.iter().map(|i| hex(&Sha256::digest(i))).collect();
            hex(&Sha256::digest(lines.join("\n")))
        }
    }
}

/// Whether the client asked for an asynchronous answer (RFC 7240 `Prefer: respond-async`).
fn prefers_async(headers: &HeaderMap) -> bool {
    headers
        .get_all("prefer")
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .any(|p| {
            p.split(';')
                .next()
                .unwrap_or("")
                .trim()
                .eq_ignore_ascii_case("respond-async")
        })
}

pub(super) fn idempotency_key(headers: &HeaderMap) -> ApiResult<Option<String>> {
    let Some(value) = headers.get("idempotency-key") else {
        return Ok(None);
    };
    let key = value
        .to_str()
        .ok()
        .map(str::trim)
        .filter(|k| !k.is_empty() && k.len() <= MAX_IDEMPOTENCY_KEY)
        .ok_or_else(|| {
            ApiError::BadHeader(format!(
                "Idempotency-Key must be 1 to {MAX_IDEMPOTENCY_KEY} visible ASCII characters"
            ))
        })?;
    Ok(Some(key.to_string()))
}

/// Identification `id`, if this caller may see it; a 404 as for one that does not exist
/// otherwise (its existence is not the caller's business either).
pub(super) async fn check_visible(state: &AppState, caller: &Caller, id: &str) -> ApiResult<()> {
    let owner = records::owner(&state.pool, id).await?;
    if caller.sees(owner.as_deref()) {
        Ok(())
    } else {
        Err(ApiError::NotFound(format!(
            "identification `{id}` not found"
        )))
    }
}

fn with_location(mut response: Response, id: &str) -> Response {
    if let Ok(value) = HeaderValue::from_str(&url(id)) {
        response.headers_mut().insert(header::LOCATION, value);
    }
    response
}

/// The 202 answer: the record as it stands, where to poll it.
async fn accepted(state: &AppState, id: &str) -> ApiResult<Response> {
    let record = records::get(&state.pool, id).await?;
    let mut response = (StatusCode::ACCEPTED, Json(RecordAnswer::of(record))).into_response();
    response.headers_mut().insert(
        "preference-applied",
        HeaderValue::from_static("respond-async"),
    );
    response
        .headers_mut()
        .insert(header::RETRY_AFTER, HeaderValue::from(1));
    Ok(with_location(response, id))
}

/// A repeated request: the first identification, as the mode asks — its answer (or problem)
/// when it has finished and the client waits, else the record.
async fn replay(state: &AppState, id: &str, respond_async: bool) -> ApiResult<Response> {
    let record = records::get(&state.pool, id).await?;
    if respond_async || !record.summary.state.finished() {
        return accepted(state, id).await;
    }
    let response = match (record.result, record.problem) {
        (Some(result), _) => Json(result).into_response(),
        (None, Some(problem)) => ApiError::Recorded(problem).into_response(),
        (None, None) => {
            ApiError::Internal(anyhow::anyhow!("finished without an outcome")).into_response()
        }
    };
    Ok(with_location(response, id))
}

/// `POST /v1/identify`: the photo is stored as an identification and run on the worker pool.
pub async fn submit(
    State(state): State<AppState>,
    caller: Caller,
    headers: HeaderMap,
    request: PhotoRequest,
) -> ApiResult<Response> {
    let headers = &headers;
    let respond_async = request.options.respond_async.unwrap_or(false) || prefers_async(headers);
    let key = idempotency_key(headers)?;
    let options = stored_options(&request.options);
    let photo_sha256 = photos_sha256(&request.images);
    let request_hash = hex(&Sha256::digest(format!("{photo_sha256}\n{options}")));
    if let Some(key) = &key
        && let Some(response) = repeated(&state, &caller, key, &request_hash, respond_async).await?
    {
        return Ok(response);
    }
    let images = request.images.clone();
    let job = PhotoJob::prepare(&state, request.images, request.options, Purpose::Identify).await?;
    // Admission before the record: a refused request leaves nothing behind.
    let reservation = state.workers.reserve()?;
    let id = uuid::Uuid::now_v7().to_string();
    let format = crate::pipeline::intake::sniff(&images[0]).map_or("unknown", |f| f.content_type());
    let photos: Vec<&[u8]> = images.iter().map(|b| b.as_ref()).collect();
    let new = NewIdentification {
        id: &id,
        photos: &photos,
        photo_sha256: &photo_sha256,
        photo_format: format,
        options: &options,
        is_async: respond_async,
        service_version: SERVICE_VERSION,
        idempotency_key: key.as_deref(),
        request_hash: &request_hash,
        photo_retention_s: state.settings.photo_retention_s,
        owner: caller.key.as_deref(),
    };
    if let Err(err) = records::insert(&state.writer, &new).await {
        // Two requests with one key at once: the loser answers like a repeat.
        if let (Some(key), crate::db::Error::Conflict { .. }) = (&key, &err)
            && let Some(response) =
                repeated(&state, &caller, key, &request_hash, respond_async).await?
        {
            return Ok(response);
        }
        return Err(err.into());
    }
    let (reply, answer) = tokio::sync::oneshot::channel();
    state.tasks.spawn(run_in_background(
        state.clone(),
        id.clone(),
        reservation,
        job,
        reply,
    ));
    if respond_async {
        return accepted(&state, &id).await;
    }
    let response = match answer.await {
        Ok(Ok(result)) => Json(result).into_response(),
        Ok(Err(problem)) => problem.into_response(),
        Err(_) => ApiError::Internal(anyhow::anyhow!("the identification task ended unanswered"))
            .into_response(),
    };
    Ok(with_location(response, &id))
}

/// The answer to a request whose key is stored already, or `None` if it is not (or its
/// identification failed transiently and the request is to run again).
async fn repeated(
    state: &AppState,
    caller: &Caller,
    key: &str,
    request_hash: &str,
    respond_async: bool,
) -> ApiResult<Option<Response>> {
    if records::release_transient_key(&state.writer, key, request_hash).await? {
        tracing::info!(
            key,
            "an idempotency key whose request failed transiently runs again"
        );
        return Ok(None);
    }
    let Some((id, stored_hash)) = records::by_idempotency_key(&state.pool, key).await? else {
        return Ok(None);
    };
    // Another key's identification under the same Idempotency-Key is not this caller's.
    if stored_hash != request_hash || check_visible(state, caller, &id).await.is_err() {
        return Err(ApiError::IdempotencyKeyReused(format!(
            "Idempotency-Key `{key}` was used for identification {id} with a different photo \
             or options; use a new key for a new request"
        )));
    }
    replay(state, &id, respond_async).await.map(Some)
}

/// Runs one identification on the pool and stores how it ended; `reply` gets the same.
async fn run_in_background(
    state: AppState,
    id: String,
    reservation: crate::workers::Reservation,
    job: PhotoJob,
    reply: tokio::sync::oneshot::Sender<Result<Value, ApiError>>,
) {
    let submitted = Instant::now();
    // The record is marked running here, on the runtime, when the worker says it has begun:
    // the worker goes on at once instead of waiting on the write (its core would sit idle).
    let (started, has_started) = tokio::sync::oneshot::channel::<()>();
    let marking = tokio::spawn({
        let (writer, id) = (state.writer.clone(), id.clone());
        async move {
            if has_started.await.is_ok()
                && let Err(e) = records::mark_running(&writer, &id).await
            {
                tracing::warn!(error = %e, "could not mark the identification running");
            }
        }
    });
    let ran = reservation
        .run(deadline(&state), move |worker, cancel| {
            let queued = ms(submitted);
            let _ = started.send(());
            let start = Instant::now();
            let result = job.identify(worker, cancel);
            (queued, ms(start), result)
        })
        .await;
    let (outcome, reply_value) = match ran {
        Ok((queued, worked, Ok(identified))) => {
            finished(&id, identified, queued, worked, ms(submitted))
        }
        Ok((_, _, Err(err))) => failed(err.into()),
        Err(err) => failed(err.into()),
    };
    super::metrics::stages(&outcome.timings);
    super::metrics::identification(outcome.state.as_str(), outcome.status);
    // Running is written before the end, so a record never goes back from done to running.
    let _ = marking.await;
    if let Err(e) = records::finish(&state.writer, &id, &outcome).await {
        tracing::error!(error = %e, id, "could not store the identification's outcome");
    }
    let _ = reply.send(reply_value);
}

fn finished(
    id: &str,
    identified: Identification,
    queued: f64,
    worked: f64,
    total: f64,
) -> (Outcome, Result<Value, ApiError>) {
    let Identification {
        mut answer,
        urdf,
        xacro,
        ..
    } = identified;
    answer.id = id.to_string();
    let mut timings = serde_json::to_value(&answer.timings_ms).unwrap_or(Value::Null);
    if let Value::Object(map) = &mut timings {
        map.insert("queue".into(), queued.into());
        map.insert("worker".into(), worked.into());
        map.insert("total".into(), total.into());
    }
    let status = answer.status.as_str();
    let result = match serde_json::to_value(&answer) {
        Ok(result) => result,
        Err(e) => return failed(ApiError::Internal(e.into())),
    };
    let outcome = Outcome {
        state: JobState::Done,
        status: Some(status),
        chain: answer.chain.clone(),
        serials: answer.serials.clone(),
        result: Some(result.clone()),
        problem: None,
        timings,
        urdf,
        xacro,
    };
    (outcome, Ok(result))
}

fn failed(err: ApiError) -> (Outcome, Result<Value, ApiError>) {
    let (_, problem) = err.problem();
    let outcome = Outcome {
        state: JobState::Failed,
        status: None,
        chain: None,
        serials: Vec::new(),
        result: None,
        problem: Some(problem),
        timings: Value::Object(Default::default()),
        urdf: None,
        xacro: None,
    };
    (outcome, Err(err))
}

#[derive(Debug, Serialize)]
pub struct PhotoInfo {
    sha256: String,
    /// All photos together.
    bytes: i64,
    count: i64,
    /// Of the first photo.
    format: String,
    /// When the stored photo (for the overlay) is deleted; `null` once it is gone or when
    /// photos are not kept.
    kept_until: Option<String>,
}

#[derive(Debug, Serialize)]
pub struct Links {
    #[serde(rename = "self")]
    this: String,
    urdf: String,
    xacro: String,
    overlay: String,
}

impl Links {
    fn of(id: &str) -> Self {
        let base = url(id);
        Links {
            urdf: format!("{base}/urdf"),
            xacro: format!("{base}/xacro"),
            overlay: format!("{base}/overlay.png"),
            this: base,
        }
    }
}

#[derive(Debug, Serialize)]
pub struct RecordAnswer {
    #[serde(flatten)]
    summary: Summary,
    photo: PhotoInfo,
    options: Value,
    /// The `/v1/identify` answer, once done.
    result: Option<Value>,
    /// The problem details, when failed.
    problem: Option<Value>,
    timings_ms: Value,
    service_version: String,
    idempotency_key: Option<String>,
    started_at: Option<String>,
    links: Links,
}

impl RecordAnswer {
    fn of(record: Record) -> Self {
        let links = Links::of(&record.summary.id);
        RecordAnswer {
            photo: PhotoInfo {
                sha256: record.summary.photo_sha256.clone(),
                bytes: record.photo_bytes,
                count: record.photo_count,
                format: record.photo_format,
                kept_until: record.photo_expires_at,
            },
            summary: record.summary,
            options: record.options,
            result: record.result,
            problem: record.problem,
            timings_ms: record.timings,
            service_version: record.service_version,
            idempotency_key: record.idempotency_key,
            started_at: record.started_at,
            links,
        }
    }
}

pub async fn get(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
) -> ApiResult<Json<RecordAnswer>> {
    check_visible(&state, &caller, &id).await?;
    Ok(Json(RecordAnswer::of(
        records::get(&state.pool, &id).await?,
    )))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListQuery {
    /// Created at or after this time (ISO 8601).
    since: Option<String>,
    /// Created before this time (ISO 8601).
    until: Option<String>,
    state: Option<JobState>,
    status: Option<crate::pipeline::chain::ChainStatus>,
    serial: Option<String>,
    limit: Option<u32>,
    cursor: Option<String>,
}

#[derive(Serialize)]
pub struct ListItem {
    #[serde(flatten)]
    summary: Summary,
    url: String,
}

#[derive(Serialize)]
pub struct IdentificationPage {
    items: Vec<ListItem>,
    /// Pass as `cursor` to get the next page; `null` on the last page.
    next_cursor: Option<String>,
}

pub(super) async fn time_bound(
    state: &AppState,
    name: &str,
    text: Option<String>,
) -> ApiResult<Option<String>> {
    let Some(text) = text else {
        return Ok(None);
    };
    records::normalize_time(&state.pool, &text)
        .await?
        .map(Some)
        .ok_or_else(|| {
            ApiError::BadQuery(format!(
                "{name} must be an ISO 8601 time such as 2026-12-14T08:30:00Z, got `{text}`"
            ))
        })
}

pub async fn list(
    State(state): State<AppState>,
    caller: Caller,
    ApiQuery(query): ApiQuery<ListQuery>,
) -> ApiResult<Json<IdentificationPage>> {
    let limit = page_size(query.limit, state.settings.default_page_size)?;
    let before = query
        .cursor
        .as_deref()
        .map(|cursor| decode_cursor("before", cursor))
        .transpose()?;
    let filter = ListFilter {
        since: time_bound(&state, "since", query.since).await?,
        until: time_bound(&state, "until", query.until).await?,
        state: query.state,
        status: query.status.map(|s| s.as_str().to_string()),
        serial: query.serial,
        owner: caller.owner_filter().map(str::to_string),
    };
    let (items, next) = records::list(&state.pool, &filter, before, limit).await?;
    Ok(Json(IdentificationPage {
        items: items
            .into_iter()
            .map(|summary| ListItem {
                url: url(&summary.id),
                summary,
            })
            .collect(),
        next_cursor: next.map(|row| encode_cursor("before", row)),
    }))
}

fn not_done(id: &str, state: JobState) -> ApiError {
    ApiError::NotReady(format!(
        "identification {id} is {}; it has no model until it is done",
        state.as_str()
    ))
}

async fn document(
    state: &AppState,
    caller: &Caller,
    id: &str,
    which: Document,
) -> ApiResult<Response> {
    check_visible(state, caller, id).await?;
    let (job_state, text) = records::document(&state.pool, id, which).await?;
    if job_state != JobState::Done {
        return Err(not_done(id, job_state));
    }
    let text = text.ok_or_else(|| {
        ApiError::NotReady(format!(
            "identification {id} placed no module, so there is no robot description"
        ))
    })?;
    Ok(([(header::CONTENT_TYPE, "application/xml")], text).into_response())
}

pub async fn urdf(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
) -> ApiResult<Response> {
    document(&state, &caller, &id, Document::Urdf).await
}

pub async fn xacro(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
) -> ApiResult<Response> {
    document(&state, &caller, &id, Document::Xacro).await
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OverlayQuery {
    /// Which photo, from 0 (default 0).
    pub photo: Option<u32>,
    /// Scale the drawing down so that its longer side is at most this many pixels (a phone
    /// need not fetch a 12 MP PNG); never scaled up.
    pub max_side: Option<u32>,
}

impl OverlayQuery {
    /// The longer side asked for, if it is a plausible one.
    pub fn max_side(&self) -> ApiResult<Option<u32>> {
        match self.max_side {
            Some(side) if !(16..=65_535).contains(&side) => Err(ApiError::BadQuery(format!(
                "max_side must be 16 to 65535 pixels, got {side}"
            ))),
            side => Ok(side),
        }
    }
}

/// `GET /v1/identifications/{id}/overlay.png[?photo=k]`: drawn on a worker from the stored
/// answer and the stored photo; nothing is identified again.
pub async fn overlay(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(query): ApiQuery<OverlayQuery>,
) -> ApiResult<Response> {
    check_visible(&state, &caller, &id).await?;
    let record = records::get(&state.pool, &id).await?;
    if record.summary.state != JobState::Done {
        return Err(not_done(&id, record.summary.state));
    }
    let index = query.photo.unwrap_or(0);
    let max_side = query.max_side()?;
    if i64::from(index) >= record.photo_count {
        return Err(ApiError::NotFound(format!(
            "identification {id} has {} photos; there is no photo {index}",
            record.photo_count
        )));
    }
    let result = record.result.unwrap_or(Value::Null);
    let photo = records::photo(&state.pool, &id, index)
        .await?
        .ok_or_else(|| {
            ApiError::PhotoExpired(format!(
                "the photo of identification {id} is no longer kept (photos are kept {} s)",
                state.settings.photo_retention_s
            ))
        })?;
    overlay_png(&state, photo, result, index, max_side).await
}

/// Photo `index` with `result` drawn on it, as a PNG answer, drawn on a worker.
pub(super) async fn overlay_png(
    state: &AppState,
    photo: Vec<u8>,
    result: Value,
    index: u32,
    max_side: Option<u32>,
) -> ApiResult<Response> {
    let png = state
        .workers
        .run(deadline(state), move |_, _| {
            draw_overlay(&photo, &result, index as usize, max_side)
        })
        .await??;
    Ok(([(header::CONTENT_TYPE, "image/png")], png).into_response())
}

fn draw_overlay(
    photo: &[u8],
    result: &Value,
    index: usize,
    max_side: Option<u32>,
) -> ApiResult<Vec<u8>> {
    let overlay = crate::overlay::Overlay::from_answer(result, index)
        .map_err(|e| ApiError::Internal(anyhow::anyhow!("stored answer: {e}")))?;
    let decoded = image::load_from_memory(photo)
        .map_err(|e| ApiError::Internal(anyhow::anyhow!("stored photo: {e}")))?
        .to_rgb8();
    // Answers stored before several photos were taken have only the top-level `image`.
    let image = match &result["photos"][index]["image"] {
        Value::Null => &result["image"],
        image => image,
    };
    let exif = image["orientation"].as_u64().unwrap_or(1) as u16;
    let mut upright = crate::pipeline::intake::Orientation::from_exif(exif).apply(&decoded);
    crate::overlay::draw(&mut upright, &overlay);
    let longer = upright.width().max(upright.height());
    if let Some(side) = max_side.filter(|&side| side < longer) {
        let scale = f64::from(side) / f64::from(longer);
        let (w, h) = (
            ((f64::from(upright.width()) * scale).round() as u32).max(1),
            ((f64::from(upright.height()) * scale).round() as u32).max(1),
        );
        upright = image::imageops::resize(&upright, w, h, image::imageops::FilterType::Triangle);
    }
    let mut png = Vec::new();
    image::DynamicImage::ImageRgb8(upright)
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| ApiError::Internal(e.into()))?;
    Ok(png)
}
