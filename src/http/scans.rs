//! Scans: a person with a phone starts a scan, adds photos of one robot one at a time, and
//! after each gets the robot as all photos so far show it, with what is still open and where
//! to take the next photo from (`result.next_photo`). Closing the scan makes an
//! identification record of its photos and its last answer, like any other.
//!
//! - `POST /v1/scans` (JSON `IdentifyOptions`: the scan's camera, base, expectation) → 201.
//! - `POST /v1/scans/{id}/photos` (a photo as for `/v1/identify`; its options, if any, are its
//!   own camera) → the scan with the new answer. A photo that does not fit the others (it
//!   shares no link with them, or they do not agree: another robot, or the robot moved) is a
//!   422 and is not added. `Idempotency-Key` makes a retried upload add nothing.
//! - `GET /v1/scans/{id}`, `POST /v1/scans/{id}/close`, `GET /v1/scans/{id}/overlay.png`.

use axum::Json;
use axum::body::Bytes;
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use serde_json::Value;
use sha2::{Digest, Sha256};

use super::AppState;
use super::auth::Caller;
use super::error::{ApiError, ApiResult};
use super::extract::{ApiJson, ApiPath, ApiQuery};
use super::identifications::{
    OverlayQuery, SERVICE_VERSION, hex, idempotency_key, overlay_png, photos_sha256, stored_options,
};
use super::photo_job::{PhotoJob, deadline};
use super::photo_request::PhotoRequest;
use crate::db::identifications::{self as records, NewIdentification, Outcome, State as JobState};
use crate::db::scans::{self, Added, Scan, ScanPhoto};
use crate::pipeline::PhotoOptions;
use crate::pipeline::fuse::Registration;

fn url(id: &str) -> String {
    format!("/v1/scans/{id}")
}

#[derive(Debug, Serialize)]
pub struct ScanLinks {
    #[serde(rename = "self")]
    this: String,
    photos: String,
    close: String,
    /// The identification made when the scan was closed.
    identification: Option<String>,
}

#[derive(Debug, Serialize)]
pub struct ScanAnswer {
    id: String,
    /// `open` (photos may be added) or `closed`.
    state: &'static str,
    photo_count: i64,
    /// Most photos the scan may take.
    max_photos: usize,
    options: Value,
    /// The `/v1/identify` answer for all photos so far; `null` before the first.
    result: Option<Value>,
    identification_id: Option<String>,
    created_at: String,
    updated_at: String,
    closed_at: Option<String>,
    links: ScanLinks,
}

impl ScanAnswer {
    fn of(scan: Scan, max_photos: usize) -> Self {
        let base = url(&scan.id);
        ScanAnswer {
            state: if scan.closed { "closed" } else { "open" },
            photo_count: scan.photo_count,
            max_photos,
            options: scan.options,
            result: scan.result,
            links: ScanLinks {
                photos: format!("{base}/photos"),
                close: format!("{base}/close"),
                identification: scan
                    .identification_id
                    .as_deref()
                    .map(super::identifications::url),
                this: base,
            },
            identification_id: scan.identification_id,
            created_at: scan.created_at,
            updated_at: scan.updated_at,
            closed_at: scan.closed_at,
            id: scan.id,
        }
    }
}

async fn answer(state: &AppState, id: &str) -> ApiResult<Json<ScanAnswer>> {
    let scan = scans::get(&state.pool, id).await?;
    Ok(Json(ScanAnswer::of(scan, state.settings.max_photos)))
}

/// The scan's options, as `/v1/identify` takes them; the answer mode has no meaning here.
fn scan_options(value: &Value) -> ApiResult<PhotoOptions> {
    serde_json::from_value(value.clone())
        .map_err(|e| ApiError::Internal(anyhow::anyhow!("stored scan options: {e}")))
}

/// `POST /v1/scans`.
pub async fn create(
    State(state): State<AppState>,
    caller: Caller,
    ApiJson(options): ApiJson<PhotoOptions>,
) -> ApiResult<Response> {
    options.validate().map_err(ApiError::BadQuery)?;
    super::photo_job::check_families(&state, &options)?;
    if options.respond_async.is_some() {
        return Err(ApiError::BadQuery(
            "`async` is an option of /v1/identify; a scan answers each photo as it comes".into(),
        ));
    }
    // Scans left idle are closed as each new one starts (and at start-up).
    let idle = scans::close_idle(&state.writer, state.settings.scan_idle_s).await?;
    if idle > 0 {
        tracing::info!(closed = idle, "idle scans closed and their photos deleted");
    }
    let id = uuid::Uuid::now_v7().to_string();
    let owner = caller.key.as_deref();
    scans::create(&state.writer, &id, &stored_options(&options), owner).await?;
    let Json(body) = answer(&state, &id).await?;
    let mut response = (StatusCode::CREATED, Json(body)).into_response();
    if let Ok(value) = HeaderValue::from_str(&url(&id)) {
        response.headers_mut().insert(header::LOCATION, value);
    }
    Ok(response)
}

/// Scan `id`'s owner, if this caller may see the scan (else a 404).
async fn visible_owner(state: &AppState, caller: &Caller, id: &str) -> ApiResult<Option<String>> {
    let owner = scans::owner(&state.pool, id).await?;
    caller.require_sees(owner.as_deref(), &format!("scan `{id}`"))?;
    Ok(owner)
}

/// `GET /v1/scans/{id}`.
pub async fn get(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
) -> ApiResult<Json<ScanAnswer>> {
    visible_owner(&state, &caller, &id).await?;
    answer(&state, &id).await
}

/// The options a photo of a scan may carry: its own camera.
const PHOTO_OPTIONS: [&str; 10] = [
    "fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "camera",
];

/// `POST /v1/scans/{id}/photos`.
pub async fn add_photo(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    headers: HeaderMap,
    request: PhotoRequest,
) -> ApiResult<Json<ScanAnswer>> {
    visible_owner(&state, &caller, &id).await?;
    let key = idempotency_key(&headers)?;
    let (image, own) = request.single("a scan photo upload")?;
    let own_options = stored_options(&own);
    if let Some(other) = own_options
        .as_object()
        .and_then(|m| m.keys().find(|k| !PHOTO_OPTIONS.contains(&k.as_str())))
    {
        return Err(ApiError::BadQuery(format!(
            "a scan photo carries only its own camera ({}); `{other}` is set on the scan",
            PHOTO_OPTIONS.join(", ")
        )));
    }
    let sha256 = hex(&Sha256::digest(&image));
    let scan = scans::get(&state.pool, &id).await?;
    if scan.closed {
        return Err(ApiError::Conflict {
            field: "scan".into(),
            detail: format!("scan {id} is closed; start a new scan for more photos"),
        });
    }
    let stored = scans::photos(&state.pool, &id).await?;
    if let Some(key) = &key
        && let Some(earlier) = stored
            .iter()
            .find(|p| p.idempotency_key.as_deref() == Some(key))
    {
        if earlier.sha256 != sha256 || earlier.options != own_options {
            return Err(ApiError::IdempotencyKeyReused(format!(
                "Idempotency-Key `{key}` was used in scan {id} for a different photo; use a new key for a new photo"
            )));
        }
        return answer(&state, &id).await;
    }
    let max = state.settings.max_photos;
    if stored.len() >= max {
        return Err(ApiError::PayloadTooLarge(format!(
            "scan {id} has {} photos, the limit is {max}; close it",
            stored.len()
        )));
    }
    let options = scan_options(&scan.options)?;
    let index = stored.len();
    let mut photos: Vec<(Bytes, PhotoOptions)> = stored
        .iter()
        .map(|p| {
            let own: PhotoOptions = serde_json::from_value(p.options.clone()).unwrap_or_default();
            (Bytes::from(p.bytes.clone()), own)
        })
        .collect();
    photos.push((image.clone(), own));
    let job = PhotoJob::prepare_scan(&state, photos, options).await?;
    let identified = state
        .workers
        .run(deadline(&state), move |worker, cancel| {
            job.identify(worker, cancel)
        })
        .await??;
    // The new photo must be placed, and every photo before it must stay placed.
    let placed = |r: &crate::pipeline::fuse::PhotoRegistration| {
        matches!(
            r.registration,
            Registration::Reference
                | Registration::Registered
                | Registration::OneLink
                | Registration::SettledByChain
        )
    };
    let registration = &identified.registrations[index];
    if !placed(registration) {
        return Err(ApiError::PhotoDoesNotFit(format!(
            "photo {index} is not added to scan {id}: {}",
            registration
                .reason
                .as_deref()
                .unwrap_or("it cannot be placed with the others")
        )));
    }
    if let Some(earlier) = identified.registrations[..index]
        .iter()
        .find(|r| !placed(r))
    {
        return Err(ApiError::PhotoDoesNotFit(format!(
            "photo {index} is not added to scan {id}: with it, photo {} no longer fits the others (the new photo may show another robot, or the robot moved)",
            earlier.photo
        )));
    }
    let mut result = identified.answer;
    result.id = id.clone();
    let result = serde_json::to_value(&result).map_err(|e| ApiError::Internal(e.into()))?;
    let photo = ScanPhoto {
        bytes: image.to_vec(),
        sha256,
        options: own_options,
        idempotency_key: key,
    };
    let added = Added {
        photo: &photo,
        result: &result,
        urdf: identified.urdf.as_deref(),
        xacro: identified.xacro.as_deref(),
    };
    scans::add_photo(&state.writer, &id, index as i64, &added).await?;
    answer(&state, &id).await
}

/// `POST /v1/scans/{id}/close`: the scan's photos and last answer become an identification.
pub async fn close(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
) -> ApiResult<Json<ScanAnswer>> {
    let owner = visible_owner(&state, &caller, &id).await?;
    let scan = scans::get(&state.pool, &id).await?;
    if !scan.closed && scan.photo_count == 0 {
        return Err(ApiError::NotReady(format!(
            "scan {id} has no photo yet; add one before closing it"
        )));
    }
    let photos = scans::photos(&state.pool, &id).await?;
    scans::claim_close(&state.writer, &id).await?;
    let identification = uuid::Uuid::now_v7().to_string();
    let bytes: Vec<Bytes> = photos
        .iter()
        .map(|p| Bytes::from(p.bytes.clone()))
        .collect();
    let photo_sha256 = photos_sha256(&bytes);
    let request_hash = hex(&Sha256::digest(format!("{photo_sha256}\n{}", scan.options)));
    let format = bytes
        .first()
        .and_then(|b| crate::pipeline::intake::sniff(b))
        .map_or("unknown", |f| f.content_type());
    let refs: Vec<&[u8]> = bytes.iter().map(|b| b.as_ref()).collect();
    records::insert(
        &state.writer,
        &NewIdentification {
            id: &identification,
            photos: &refs,
            photo_sha256: &photo_sha256,
            photo_format: format,
            options: &scan.options,
            is_async: false,
            service_version: SERVICE_VERSION,
            idempotency_key: None,
            request_hash: &request_hash,
            photo_retention_s: state.settings.photo_retention_s,
            owner: owner.as_deref(),
        },
    )
    .await?;
    let mut result = scan.result.unwrap_or(Value::Null);
    result["id"] = Value::String(identification.clone());
    let (urdf, xacro) = scans::documents(&state.pool, &id).await?;
    let outcome = Outcome {
        state: JobState::Done,
        status: match result["status"].as_str() {
            Some("complete") => Some("complete"),
            Some("ambiguous") => Some("ambiguous"),
            _ => Some("partial"),
        },
        chain: result["chain"].as_str().map(str::to_string),
        serials: serde_json::from_value(result["serials"].clone()).unwrap_or_default(),
        timings: result["timings_ms"].clone(),
        result: Some(result),
        problem: None,
        urdf,
        xacro,
    };
    records::finish(&state.writer, &identification, &outcome).await?;
    scans::link_identification(&state.writer, &id, &identification).await?;
    answer(&state, &id).await
}

/// `GET /v1/scans/{id}/overlay.png[?photo=k]`: photo k of an open scan with the scan's
/// current answer drawn on it, as an identification's overlay. A closed scan's photos belong
/// to its identification (410 names it).
pub async fn overlay(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(query): ApiQuery<OverlayQuery>,
) -> ApiResult<Response> {
    visible_owner(&state, &caller, &id).await?;
    let scan = scans::get(&state.pool, &id).await?;
    let index = query.photo.unwrap_or(0);
    let max_side = query.max_side()?;
    if let Some(identification) = scan.identification_id.as_deref() {
        return Err(ApiError::PhotoExpired(format!(
            "scan {id} is closed: its photos are under {}/overlay.png",
            super::identifications::url(identification)
        )));
    }
    if scan.closed {
        return Err(ApiError::PhotoExpired(format!(
            "scan {id} was closed after {} s without a new photo; its photos are deleted",
            state.settings.scan_idle_s
        )));
    }
    let Some(result) = scan.result.filter(|_| i64::from(index) < scan.photo_count) else {
        return Err(ApiError::NotFound(format!(
            "scan {id} has {} photos; there is no photo {index}",
            scan.photo_count
        )));
    };
    let photo = scans::photo(&state.pool, &id, index)
        .await?
        .ok_or_else(|| ApiError::NotFound(format!("scan {id} has no photo {index}")))?;
    overlay_png(&state, photo, result, index, max_side).await
}
