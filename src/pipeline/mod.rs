//! The pipeline from photo bytes to a kinematic model, as a worker thread runs it:
//!
//! 1. intake — sniff, size limits, EXIF orientation, decode to gray (`intake`)
//! 2. detect — AprilTags in the gray image (`detect`)
//! 3. lookup — every tag ID through the inventory to its module, link and slot (`lookup`)
//! 4. camera — which intrinsics the photo is measured with (`camera`)
//! 5. pose — every link's pose from all its tags (`pose`)
//! 6. fuse — several photos' cameras registered through the links they share, and their links
//!    in one frame (`fuse`; the identity for one photo)
//! 7. chain — which module bolts to which, joint angles, refinement over every photo (`chain`);
//!    readings the detected tags fit equally told apart by the pixels (`discern`)
//! 8. guide — where to take the next photo from, for whatever is left open (`guide`)
//! 9. answer — the JSON, the URDF and the Xacro (`answer`)
//!
//! [`identify`] runs them all, [`examine`] the first five on one photo (what `/v1/detections`
//! answers).
//! Each stage's time is stamped as it ends. Nothing here knows HTTP or SQL: the inventory comes
//! in as a [`lookup::TagInventory`], the catalog and limits in the [`Context`].

pub mod answer;
pub mod camera;
pub mod chain;
pub mod detect;
pub mod discern;
pub mod fuse;
pub mod guide;
pub mod intake;
pub mod lookup;
pub mod options;
pub mod pose;

use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

pub use answer::{DetectionAnswer, IdentifyAnswer};
pub use options::PhotoOptions;

use camera::{CameraUsed, Intrinsics, NamedCamera};
use chain::{ChainResult, LinkTag, ObservedLink, ObservedModule};
use detect::{DetectionPass, DetectorError, Detectors, Region, TagDetector, TagScale};
use intake::{Intake, IntakeError, Limits};
use lookup::{LocatedTag, ModuleStatus, RejectedTag, Resolved, TagInventory};
use pose::{LinkEstimate, TagObservation};

use crate::model::Catalog;

/// One photo with what is known of its camera.
#[derive(Debug, Clone, Copy)]
pub struct View<'a> {
    pub image: &'a [u8],
    /// Intrinsics given with the photo, for the image as stored.
    pub intrinsics: Intrinsics,
    /// The stored camera profile named for the photo, already fetched.
    pub profile: Option<&'a NamedCamera>,
}

impl<'a> View<'a> {
    /// A photo with the intrinsics its options give and the profile fetched for it.
    pub fn new(image: &'a [u8], options: &PhotoOptions, profile: Option<&'a NamedCamera>) -> Self {
        View {
            image,
            intrinsics: options.intrinsics(),
            profile,
        }
    }
}

/// What the stages need besides the photos and the options.
pub struct Context<'a> {
    pub catalog: &'a Catalog,
    pub inventory: &'a dyn TagInventory,
    pub limits: Limits,
    /// This thread's detectors (the C detector is not `Send`).
    pub detectors: &'a mut Detectors,
    /// Checked between stages: a job whose request gave up stops at the next one.
    pub cancel: &'a Cancel,
}

/// Set when the request behind a job has stopped waiting for it.
#[derive(Debug, Clone, Default)]
pub struct Cancel(Arc<AtomicBool>);

#[derive(Debug, thiserror::Error)]
#[error("the request was cancelled or ran past its deadline")]
pub struct Cancelled;

impl Cancel {
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    pub fn check(&self) -> Result<(), Cancelled> {
        if self.0.load(Ordering::Relaxed) {
            Err(Cancelled)
        } else {
            Ok(())
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    #[error(transparent)]
    Intake(#[from] IntakeError),
    #[error("{0}")]
    Options(String),
    #[error(transparent)]
    Detector(#[from] DetectorError),
    #[error(
        "camera profile `{name}` is for {pw} × {ph} images; this image is {w} × {h}, another shape"
    )]
    ProfileShape {
        name: String,
        pw: u32,
        ph: u32,
        w: u32,
        h: u32,
    },
    #[error("inventory lookup failed: {0}")]
    Lookup(String),
    #[error("an identification takes one photo or more; {0} were given")]
    ViewCount(usize),
    #[error(
        "photo {photo} is {w} × {h} and photo 0 is {w0} × {h0}: photos given one camera (fx, cx, cy in pixels) must be of one size"
    )]
    PhotoSizes {
        photo: usize,
        w: u32,
        h: u32,
        w0: u32,
        h0: u32,
    },
    #[error(transparent)]
    Cancelled(#[from] Cancelled),
}

/// Stage name → milliseconds.
pub type Timings = BTreeMap<&'static str, f64>;

/// Milliseconds since `since`, to the microsecond.
pub fn ms(since: Instant) -> f64 {
    (since.elapsed().as_secs_f64() * 1e6).round() / 1e3
}

/// What the first five stages make of a photo: tags, where they are in the inventory, the
/// camera and every link's pose.
pub struct Photo {
    pub intake: Intake,
    pub camera: Option<CameraUsed>,
    /// Why there are no link poses, when there are none.
    pub poses_unavailable: Option<String>,
    /// How the detector read the image (one pass, or the automatic coarse and fine ones).
    pub detection_passes: Vec<DetectionPass>,
    pub located: Vec<LocatedTag>,
    pub rejected: Vec<RejectedTag>,
    pub estimates: Vec<LinkEstimate>,
    pub warnings: Vec<String>,
    pub timings: Timings,
}

/// The whole job's result.
pub struct Identification {
    /// How each photo took part (registered, left out and why).
    pub registrations: Vec<fuse::PhotoRegistration>,
    /// With the URDF and Xacro as the options ask.
    pub answer: IdentifyAnswer,
    /// Always made when a module was placed, whatever the options ask, so a record can serve
    /// them later.
    pub urdf: Option<String>,
    pub xacro: Option<String>,
    /// What the stages found, for benchmarks and diagnostics.
    pub photos: Vec<Photo>,
    pub chain: Option<ChainResult>,
}

/// Stages 1–5 on one photo: intake, detect, lookup, camera, pose.
pub fn examine(
    view: &View,
    options: &PhotoOptions,
    context: &mut Context,
) -> Result<Photo, PipelineError> {
    let mut timings = Timings::new();
    let start = Instant::now();
    let intake = intake::intake(view.image, context.limits)?;
    timings.insert("decode", ms(start));
    context.cancel.check()?;
    examine_decoded(intake, timings, None, view, options, context)
}

/// Stages 2–5 on a decoded photo, its decoding's time in `timings`; with `blur`, detection
/// reads it deconvolved by that σ (see [`detect::auto::detect_deblurred`]).
fn examine_decoded(
    intake: Intake,
    mut timings: Timings,
    blur: Option<f64>,
    view: &View,
    options: &PhotoOptions,
    context: &mut Context,
) -> Result<Photo, PipelineError> {
    let config = options.detector();
    let start = Instant::now();
    let detector = context.detectors.get(&config)?;
    let inventory = context.inventory;
    // What the automatic decimation asked the inventory, kept so the lookup asks only the rest.
    let mut resolved: HashMap<u32, Resolved> = HashMap::new();
    let (detections, detection_passes) = match options.decimate {
        Some(decimate) => {
            let read = Instant::now();
            let found = detector.detect(&intake.gray);
            let pass = DetectionPass::timed(
                (decimate, detect::LIBRARY_CONTRAST),
                vec![Region::whole(&intake.gray)],
                found.len(),
                read,
            );
            (found, vec![pass])
        }
        // The inventory's tag sizes scale the choice; an ID it cannot resolve here is left
        // unscaled (the lookup below reports a failing inventory).
        None => {
            let scale = TagScale::of(context.catalog);
            let mut sizes = |ids: &[u32]| {
                resolved = inventory.resolve(&config.family, ids).unwrap_or_default();
                resolved.iter().map(|(id, r)| (*id, r.slot.size)).collect()
            };
            match blur {
                None => detect::auto::detect(detector, &intake.gray, scale, &mut sizes),
                Some(sigma) => {
                    detect::auto::detect_deblurred(detector, &intake.gray, sigma, scale, &mut sizes)
                }
            }
        }
    };
    timings.insert("detect", ms(start));
    context.cancel.check()?;

    let start = Instant::now();
    let unasked: Vec<u32> = detections
        .iter()
        .map(|d| d.id)
        .filter(|id| !resolved.contains_key(id))
        .collect();
    if !unasked.is_empty() || resolved.is_empty() {
        let rest = context
            .inventory
            .resolve(&config.family, &unasked)
            .map_err(PipelineError::Lookup)?;
        resolved.extend(rest);
    }
    let (located, mut rejected) = lookup::lookup(&detections, &resolved);
    timings.insert("lookup", ms(start));
    let warnings = status_warnings(&located);

    let camera = camera::choose(&intake, &view.intrinsics, view.profile)?;
    let poses_unavailable = camera.is_none().then(|| camera::NO_CAMERA.to_string());

    let mut estimates = Vec::new();
    if let Some(used) = &camera {
        let start = Instant::now();
        estimates = pose::estimate_links(&used.camera, &located);
        timings.insert("pose", ms(start));
        rejected.extend(disagreeing_tags(&estimates, &located));
    }
    context.cancel.check()?;
    Ok(Photo {
        intake,
        camera,
        poses_unavailable,
        detection_passes,
        located,
        rejected,
        estimates,
        warnings,
        timings,
    })
}

/// The photos' pixels and every tag of the modules they show, for telling apart readings the
/// detected tags fit equally (`discern`); `None` where the inventory cannot list the tags.
fn pixel_evidence<'p>(
    photos: &'p [Photo],
    fused: &fuse::Fused,
    options: &PhotoOptions,
    context: &Context,
) -> Option<discern::Evidence<'p>> {
    let family = options.detector().family;
    let serials: Vec<&str> = fused.modules.iter().map(|m| m.serial.as_str()).collect();
    let tags = context.inventory.tags_of(&family, &serials).ok()?;
    let read = photos
        .iter()
        .map(|p| {
            let ids = p.located.iter().map(|t| t.detection.id);
            let ids = ids.chain(p.rejected.iter().map(|t| t.id)).collect();
            (&p.intake.gray, ids)
        })
        .collect();
    discern::Evidence::new(&family, read, &tags)
}

/// The `/v1/detections` answer for one photo.
pub fn detections(
    view: &View,
    options: &PhotoOptions,
    context: &mut Context,
) -> Result<DetectionAnswer, PipelineError> {
    let photo = examine(view, options, context)?;
    // One photo in, one out.
    let mut read = read_blind_again(vec![photo], std::slice::from_ref(view), options, context)?;
    Ok(answer::detections(read.remove(0)))
}

/// The whole pipeline: stages 1–5 on every photo, then fusion, the chain and the answer.
pub fn identify(
    views: &[View],
    options: &PhotoOptions,
    context: &mut Context,
) -> Result<Identification, PipelineError> {
    if views.is_empty() {
        return Err(PipelineError::ViewCount(0));
    }
    let mut photos: Vec<Photo> = Vec::with_capacity(views.len());
    for (k, view) in views.iter().enumerate() {
        let photo = examine(view, options, context)?;
        // One explicit camera (pixels of the image as stored) cannot fit photos of two sizes;
        // a stored profile scales to each, and a photo may carry its own intrinsics.
        let size = |p: &Photo| (p.intake.gray.width(), p.intake.gray.height());
        let shared_camera = view.intrinsics.fx.is_some() && view.intrinsics == views[0].intrinsics;
        if let Some(first) = photos.first()
            && shared_camera
            && size(first) != size(&photo)
        {
            let ((w0, h0), (w, h)) = (size(first), size(&photo));
            return Err(PipelineError::PhotoSizes {
                photo: k,
                w,
                h,
                w0,
                h0,
            });
        }
        photos.push(photo);
    }
    let photos = read_blind_again(photos, views, options, context)?;

    let start = Instant::now();
    let params = options.chain_params();
    let expect = options.expectation().map_err(PipelineError::Options)?;
    let mut warnings = Vec::new();
    let seen: Vec<Option<(crate::camera::Camera, Vec<ObservedModule>)>> = photos
        .iter()
        .enumerate()
        .map(|(k, photo)| {
            let used = photo.camera.as_ref()?;
            let (modules, missing) =
                observed_modules(&photo.estimates, &photo.located, context.catalog);
            warnings.extend(missing.into_iter().map(|w| in_photo(views.len(), k, w)));
            Some((used.camera, modules))
        })
        .collect();
    let fused = fuse::fuse(&seen, &params);
    // Stage times over all photos, then the whole job's.
    let mut timings = Timings::new();
    for photo in &photos {
        for (stage, t) in &photo.timings {
            *timings.entry(stage).or_default() += t;
        }
    }
    timings.insert("fuse", ms(start));

    let start = Instant::now();
    let (fused, chain) = if fused.views.is_empty() {
        (fused, None)
    } else {
        let evidence = pixel_evidence(&photos, &fused, options, context);
        let (fused, chain) = fuse::identify_discerning(
            &seen,
            fused,
            context.catalog,
            &params,
            options.base.as_deref(),
            expect.as_ref(),
            evidence.as_ref(),
        );
        (fused, Some(chain))
    };
    // Fusion's warnings as the chain stage left it (a photo it settled is no longer left out).
    warnings.extend(fused.warnings.iter().cloned());
    timings.insert("chain", ms(start));
    context.cancel.check()?;

    let start = Instant::now();
    let next_photo = chain.as_ref().map_or_else(Vec::new, |result| {
        // T_base_view of the photos used, in the order they were given.
        let cameras = result.refined.as_ref().map_or_else(Vec::new, |r| {
            let mut by_photo: Vec<guide::PlacedCamera> = r
                .view_poses
                .iter()
                .enumerate()
                .map(|(v, view)| guide::PlacedCamera {
                    photo: fused.photo_of_view[v],
                    view: v,
                    pose: (view * r.base_pose).inverse(),
                    camera: fused.views[v].camera,
                })
                .collect();
            by_photo.sort_by_key(|c| c.photo);
            by_photo
        });
        guide::suggest(&guide::Scene {
            result,
            observed: &fused.modules,
            cameras,
            photos: photos.len(),
            max_fit_rms: params.max_fit_rms,
            tag_warning_rms: params.tag_warning_rms,
            extents: unread_extents(result, options, context),
        })
    });
    timings.insert("guide", ms(start));

    let mut answer = match &chain {
        Some(result) => answer::identification(&photos, &fused, result, warnings, timings),
        None => {
            let reason = photos[0].poses_unavailable.clone().unwrap_or_default();
            let empty = ChainResult::none(Vec::new(), vec![format!("no chain: {reason}")]);
            answer::identification(&photos, &fused, &empty, warnings, timings)
        }
    };
    let (urdf, xacro) = (answer.urdf.clone(), answer.xacro.take());
    if !options.urdf.unwrap_or(true) {
        answer.urdf = None;
    }
    if options.xacro.unwrap_or(false) {
        answer.xacro = xacro.clone();
    }
    answer.next_photo = next_photo;
    Ok(Identification {
        registrations: fused.photos,
        answer,
        urdf,
        xacro,
        photos,
        chain,
    })
}

/// Bounds on the size of the modules `expect` names that the tree lacks, for the guide: each
/// serial's type is the inventory's (from its tags), the catalog's largest module the bound
/// for any other (and for all of them where the inventory cannot list their tags).
fn unread_extents(
    result: &ChainResult,
    options: &PhotoOptions,
    context: &Context,
) -> guide::Extents {
    let largest = TagScale::of(context.catalog).map(|s| s.module_extent);
    let missing: Vec<&str> = result
        .expectation
        .iter()
        .flat_map(|check| check.missing.iter().map(String::as_str))
        .collect();
    let tags = if missing.is_empty() {
        HashMap::new()
    } else {
        let family = options.detector().family;
        context
            .inventory
            .tags_of(&family, &missing)
            .unwrap_or_default()
    };
    let of_missing = tags
        .into_values()
        .filter_map(|tag| {
            let spec = context.catalog.types.get(&tag.type_code)?;
            Some((tag.serial, detect::auto::module_type_extent(spec)))
        })
        .collect();
    guide::Extents {
        of_missing,
        largest,
    }
}

/// The photos, each on which no tag decoded read again deconvolved by a blur: the blur the
/// other photos measured (`measured_blur`; one camera, one focus, one hand), or, where none
/// measured one, the blur searched for on the blind photos (`searched_blur`). A photo of more
/// than the filter's 4 MP, or a request with `decimate`, is left as it was read. It costs one
/// more reading of each such photo, and the search up to five coarse readings of each.
fn read_blind_again(
    mut photos: Vec<Photo>,
    views: &[View],
    options: &PhotoOptions,
    context: &mut Context,
) -> Result<Vec<Photo>, PipelineError> {
    let blind: Vec<bool> = photos
        .iter()
        .map(|p| {
            p.detection_passes.iter().all(|pass| pass.tags == 0)
                && detect::auto::deblurrable(&p.intake.gray)
        })
        .collect();
    let blur = match options.decimate {
        Some(_) => None,
        None => match measured_blur(&photos) {
            Some(sigma) => Some(sigma),
            None => searched_blur(&mut photos, &blind, options, context)?,
        },
    };
    let Some(sigma) = blur else {
        return Ok(photos);
    };
    let mut again = Vec::with_capacity(photos.len());
    for ((photo, view), blind) in photos.into_iter().zip(views).zip(blind) {
        again.push(if blind {
            read_deblurred(photo, sigma, view, options, context)?
        } else {
            photo
        });
    }
    Ok(again)
}

/// The lower median of the blurs measured on the photos (their deconvolved passes' σ), if any
/// was: a blur undone too little still sharpens, one undone too much rings.
fn measured_blur(photos: &[Photo]) -> Option<f64> {
    let mut sigmas: Vec<f64> = photos
        .iter()
        .flat_map(|p| p.detection_passes.iter().filter_map(|pass| pass.deblurred))
        .collect();
    sigmas.sort_by(f64::total_cmp);
    sigmas.get(sigmas.len().saturating_sub(1) / 2).copied()
}

/// Where no photo measured a blur: the blur of the first `blind` photo whose blur search finds
/// a tag (see [`detect::auto::search_blur`]; up to five deconvolutions and coarse readings of a
/// photo of at most 4 MP, each blind photo in turn), its readings added to that photo's passes
/// and their time to its detection time. `None` where no search finds one. Searched even
/// beside a sharp photo of the robot, so that a scan reads its blurred first photo the same
/// after a sharp second one.
fn searched_blur(
    photos: &mut [Photo],
    blind: &[bool],
    options: &PhotoOptions,
    context: &mut Context,
) -> Result<Option<f64>, PipelineError> {
    let detector = context.detectors.get(&options.detector())?;
    for (photo, _) in photos.iter_mut().zip(blind).filter(|(_, b)| **b) {
        context.cancel.check()?;
        let start = Instant::now();
        let sigma =
            detect::auto::search_blur(detector, &photo.intake.gray, &mut photo.detection_passes);
        *photo.timings.entry("detect").or_default() += ms(start);
        if sigma.is_some() {
            return Ok(sigma);
        }
    }
    Ok(None)
}

/// `photo`, on which no tag decoded, examined again from its detection on, deconvolved by a
/// blur of `sigma` pixels: its passes are the first reading's and then the copy's, its
/// detection time both readings'.
fn read_deblurred(
    photo: Photo,
    sigma: f64,
    view: &View,
    options: &PhotoOptions,
    context: &mut Context,
) -> Result<Photo, PipelineError> {
    let Photo {
        intake,
        detection_passes: first,
        timings: before,
        ..
    } = photo;
    let decoded: Timings = before
        .iter()
        .filter(|(stage, _)| **stage == "decode")
        .map(|(s, t)| (*s, *t))
        .collect();
    let mut photo = examine_decoded(intake, decoded, Some(sigma), view, options, context)?;
    photo.detection_passes.splice(0..0, first);
    if let (Some(total), Some(earlier)) = (photo.timings.get_mut("detect"), before.get("detect")) {
        *total += earlier;
    }
    Ok(photo)
}

/// A warning about photo `k`, naming it only when there are several.
fn in_photo(count: usize, k: usize, warning: String) -> String {
    if count > 1 {
        format!("photo {k}: {warning}")
    } else {
        warning
    }
}

/// A warning for every tag on a module that is not in service.
fn status_warnings(located: &[LocatedTag]) -> Vec<String> {
    located
        .iter()
        .filter(|tag| tag.module_status != ModuleStatus::Active)
        .map(|tag| {
            format!(
                "tag {} is on {}, which is {}",
                tag.detection.id,
                tag.serial,
                tag.module_status.as_str()
            )
        })
        .collect()
}

/// The tags the pose stage left out of their link, as rejections with the reason.
fn disagreeing_tags(estimates: &[LinkEstimate], located: &[LocatedTag]) -> Vec<RejectedTag> {
    estimates
        .iter()
        .flat_map(|e| {
            e.disagreeing.iter().map(move |(i, off)| {
                RejectedTag::new(
                    &located[*i].detection,
                    format!(
                        "its pose disagrees with the rest of link {} of {} ({off:.1} px off)",
                        e.link, e.serial
                    ),
                )
            })
        })
        .collect()
}

/// The detected modules of one photo with their observed links in its camera frame (every tag
/// in view 0), for fusion and the chain search.
pub fn observed_modules(
    estimates: &[LinkEstimate],
    located: &[LocatedTag],
    catalog: &Catalog,
) -> (Vec<ObservedModule>, Vec<String>) {
    let mut by_serial: BTreeMap<String, ObservedModule> = BTreeMap::new();
    let mut warnings = Vec::new();
    for e in estimates {
        let Some(spec) = catalog.types.get(&e.type_code) else {
            warnings.push(format!(
                "{} is of type {}, which the catalog no longer has",
                e.serial, e.type_code
            ));
            continue;
        };
        let bus_id = e.used.first().and_then(|i| located[*i].bus_id);
        let module = by_serial
            .entry(e.serial.clone())
            .or_insert_with(|| ObservedModule {
                serial: e.serial.clone(),
                spec: spec.clone(),
                bus_id,
                links: BTreeMap::new(),
            });
        let tags = e
            .used
            .iter()
            .map(|i| {
                let t = &located[*i];
                LinkTag {
                    id: t.detection.id,
                    view: 0,
                    observation: TagObservation {
                        corners: t.detection.corners,
                        size: t.slot_geometry.size,
                        slot: t.slot_geometry.origin.isometry(),
                    },
                }
            })
            .collect();
        module.links.insert(
            e.link.clone(),
            ObservedLink {
                pose: e.pose.pose,
                alternative: e.pose.alternative,
                depth: e.pose.pose.translation.z,
                tags,
                seen: Vec::new(),
            },
        );
    }
    (by_serial.into_values().collect(), warnings)
}
