//! Fuse: several photos of one robot that stands still while the camera moves, as one set of
//! observations in the reference photo's camera frame.
//!
//! 1. reference — the photo that shows the most links (the first of equals)
//! 2. register — every other photo's camera through the links it shares with the photos
//!    registered so far: each shared link proposes a camera pose, the proposal that most shared
//!    links agree with wins (one badly seen link cannot drag a view), and the camera is then
//!    resected on the agreeing links' tag corners
//! 3. moved — a photo where two or more shared links disagree with the best proposal (or fewer
//!    than two agree) shows the robot moved or is misread: it is reported and left out, never
//!    averaged in. A single disagreeing link among two or more that agree is a badly seen link:
//!    that sighting alone is left out
//! 4. fuse — every link seen in several photos gets one pose from all its tags in all of them
//! 5. identify — the chain of what they show; when it leaves modules unattached, read again
//!    with every camera where the refined chain puts it (a camera registered through one
//!    poorly seen link puts every link only it shows off by as much); a photo left out for one
//!    ambiguous link is placed each way on trial, and kept where the chain settles which
//!
//! With one photo this is the identity: the photo is the reference and its links stay as the
//! pose stage found them.

use std::collections::BTreeMap;

use nalgebra::Isometry3;
use serde::Serialize;

use super::chain::{
    self, ChainParams, ChainResult, ChainStatus, Expectation, LinkTag, ObservedLink,
    ObservedModule, SeenIn, Unattached, ViewCamera, refine,
};
use super::discern::Evidence;
use super::pose::{self, TagObservation, perturb, pose_difference_step, weighted_residuals};
use crate::camera::Camera;
use crate::least_squares;
use crate::model::Catalog;

/// How a photo took part in the fused answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Registration {
    /// The frame every pose is given in.
    Reference,
    /// Placed through two or more shared links that agree.
    Registered,
    /// Placed through a single shared link: nothing could check it.
    OneLink,
    /// It shares a single link with the photos placed, and one of the two sightings is a lone
    /// tag that fits its mirror pose too: either pose would place the camera, and nothing
    /// tells which. Left out (a camera placed by a guess puts every link only it shows in the
    /// wrong place).
    OneAmbiguousLink,
    /// It shares a single link seen as one tag that fits its mirror pose too (as
    /// `OneAmbiguousLink`), and the chain settled which pose places it: the photo placed each
    /// way, only one way (or ways that agree on every connection and joint) lets the chain fit
    /// the photos within the fit limit, with the others' fit kept, and place more modules than
    /// without it.
    SettledByChain,
    /// Two or more of its shared links disagree with the rest (or fewer than two agree): the
    /// robot moved, or the photo is misread. Left out.
    Moved,
    /// It shares no link with the photos placed before it. Left out.
    Unconnected,
    /// No camera for it, or no link pose in it. Left out.
    Unused,
}

/// One photo's part in the fused answer.
#[derive(Debug, Clone, Serialize)]
pub struct PhotoRegistration {
    pub photo: usize,
    pub registration: Registration,
    /// Links it shares with the photos placed before it.
    pub shared_links: usize,
    /// Of those, the ones that agree with where the other photos put them.
    pub agreeing_links: usize,
    pub reason: Option<String>,
    /// Index into [`Fused::views`], when it is used.
    #[serde(skip)]
    pub view: Option<usize>,
}

/// What all the photos show, in the reference photo's camera frame.
pub struct Fused {
    /// The photos used, in the order the chain's [`LinkTag::view`] indexes.
    pub views: Vec<ViewCamera>,
    /// Per view: the photo it is.
    pub photo_of_view: Vec<usize>,
    /// Per photo, in the order given.
    pub photos: Vec<PhotoRegistration>,
    pub modules: Vec<ObservedModule>,
    pub warnings: Vec<String>,
}

type LinkKey = (String, String);

/// One photo's links by (serial, link), with the module each belongs to.
fn links_of(modules: &[ObservedModule]) -> BTreeMap<LinkKey, (&ObservedModule, &ObservedLink)> {
    modules
        .iter()
        .flat_map(|m| {
            m.links
                .iter()
                .map(move |(name, link)| ((m.serial.clone(), name.clone()), (m, link)))
        })
        .collect()
}

/// Where the photos placed so far put each link, in the reference frame: every pose its first
/// sighting allows (its own and, for a single tag that cannot tell, its mirror).
type World = BTreeMap<LinkKey, Vec<Isometry3<f64>>>;

/// Whether a link placed at `predicted` by a proposed camera pose is where the other photos
/// put it (`known`), within the registration tolerances at `depth`.
fn agrees(predicted: &Isometry3<f64>, known: &Isometry3<f64>, depth: f64, p: &ChainParams) -> bool {
    let rotation = predicted.rotation.angle_to(&known.rotation);
    let offset = (predicted.translation.vector - known.translation.vector).norm();
    rotation <= p.registration_rotation_tolerance
        && offset
            <= (p.registration_translation_tolerance * depth.abs())
                .max(p.registration_min_translation)
}

/// A link's poses in its own photo: its pose and, when one small tag cannot tell, its mirror.
fn poses(link: &ObservedLink) -> Vec<Isometry3<f64>> {
    std::iter::once(link.pose).chain(link.alternative).collect()
}

/// The best proposal for one photo's camera: T_reference_view, and for each agreeing link the
/// pose it has in the photo and the one the others give it; the shared links that disagree.
struct Proposal {
    reference_from_view: Isometry3<f64>,
    agreeing: BTreeMap<LinkKey, (Isometry3<f64>, Isometry3<f64>)>,
    disagreeing: Vec<LinkKey>,
    error: f64,
}

/// Every way one shared link can place the camera: its pose in this photo (its own or its
/// mirror) against each pose the photos placed so far give it.
fn pairings(
    links: &BTreeMap<LinkKey, (&ObservedModule, &ObservedLink)>,
    world: &World,
    key: &LinkKey,
) -> Vec<(Isometry3<f64>, Isometry3<f64>)> {
    poses(links[key].1)
        .into_iter()
        .flat_map(|local| world[key].iter().map(move |known| (local, *known)))
        .collect()
}

/// The camera at `reference_from_view`, judged by every shared link: which agree with where
/// the others put them (each through whichever of its poses fits best) and which do not.
fn proposal_at(
    reference_from_view: Isometry3<f64>,
    links: &BTreeMap<LinkKey, (&ObservedModule, &ObservedLink)>,
    world: &World,
    shared: &[&LinkKey],
    params: &ChainParams,
) -> Proposal {
    let mut agreeing = BTreeMap::new();
    let mut disagreeing = Vec::new();
    let mut error = 0.0;
    for other in shared {
        let link = links[*other].1;
        let fit = poses(link)
            .into_iter()
            .flat_map(|pose| world[*other].iter().map(move |w| (pose, *w)))
            .filter(|(pose, w)| agrees(&(reference_from_view * pose), w, link.depth, params))
            .map(|(pose, w)| {
                let e = (reference_from_view * pose).rotation.angle_to(&w.rotation);
                (pose, w, e)
            })
            .min_by(|a, b| a.2.total_cmp(&b.2));
        match fit {
            Some((pose, w, e)) => {
                error += e;
                agreeing.insert((*other).clone(), (pose, w));
            }
            None => disagreeing.push((*other).clone()),
        }
    }
    Proposal {
        reference_from_view,
        agreeing,
        disagreeing,
        error,
    }
}

/// Tries every shared link's poses as the one that places the camera; keeps the proposal the
/// most shared links agree with (the smallest summed rotation error among equals).
fn propose(
    links: &BTreeMap<LinkKey, (&ObservedModule, &ObservedLink)>,
    world: &World,
    params: &ChainParams,
) -> Option<Proposal> {
    let shared: Vec<&LinkKey> = links.keys().filter(|k| world.contains_key(*k)).collect();
    let mut best: Option<Proposal> = None;
    for key in &shared {
        for (local, known) in pairings(links, world, key) {
            let proposal = proposal_at(known * local.inverse(), links, world, &shared, params);
            let better = best.as_ref().is_none_or(|b| {
                proposal.agreeing.len() > b.agreeing.len()
                    || (proposal.agreeing.len() == b.agreeing.len() && proposal.error < b.error)
            });
            if better {
                best = Some(proposal);
            }
        }
    }
    best
}

/// Whether `proposal` rests on a single shared link seen as one tag that fits its mirror pose
/// too, in this photo or where the others put it.
fn one_ambiguous_link(
    proposal: &Proposal,
    links: &BTreeMap<LinkKey, (&ObservedModule, &ObservedLink)>,
    world: &World,
) -> bool {
    let shared = proposal.agreeing.len() + proposal.disagreeing.len();
    let Some(key) = proposal.agreeing.keys().next().filter(|_| shared == 1) else {
        return false;
    };
    poses(links[key].1).len() > 1 || world[key].len() > 1
}

/// The camera pose (T_view_reference) that best explains the agreeing links' tag corners with
/// those links where the other photos put them.
fn resect(
    camera: &Camera,
    proposal: &Proposal,
    links: &BTreeMap<LinkKey, (&ObservedModule, &ObservedLink)>,
) -> Isometry3<f64> {
    let placed: Vec<TagObservation> = proposal
        .agreeing
        .iter()
        .flat_map(|(key, (_, known))| {
            links[key].1.tags.iter().map(move |t| TagObservation {
                slot: known * t.observation.slot,
                ..t.observation.clone()
            })
        })
        .collect();
    let refs: Vec<&TagObservation> = placed.iter().collect();
    pose::refine(camera, proposal.reference_from_view.inverse(), &refs).0
}

/// One link's pose (T_reference_link) from its tags in several views at once, the views held.
struct LinkInViews<'a> {
    views: &'a [ViewCamera],
    tags: &'a [LinkTag],
}

impl least_squares::Problem for LinkInViews<'_> {
    type Point = Isometry3<f64>;

    fn dim(&self) -> usize {
        6
    }

    fn residuals(&self, at: &Isometry3<f64>) -> Vec<f64> {
        self.tags
            .iter()
            .flat_map(|t| {
                let view = &self.views[t.view];
                weighted_residuals(&view.camera, &(view.from_reference * at), &[&t.observation])
            })
            .collect()
    }

    fn moved(&self, at: &Isometry3<f64>, step: &[f64]) -> Isometry3<f64> {
        perturb(at, step)
    }

    fn difference_step(&self, at: &Isometry3<f64>, k: usize) -> f64 {
        pose_difference_step(at, k)
    }
}

const LINK_SOLVER: least_squares::Settings = least_squares::Settings {
    max_iterations: 60,
    relative_tolerance: 1e-12,
    absolute_tolerance: 1e-6,
    stall: None,
};

/// One link as one registered photo shows it.
struct Sighting<'a> {
    view: usize,
    photo: usize,
    module: &'a ObservedModule,
    link: &'a ObservedLink,
    /// The pose it was registered with, in the photo's frame (its own or its mirror).
    local: Isometry3<f64>,
}

/// The photos placed so far: the views, the world they make, and every sighting.
type PhotoLinks<'p> = BTreeMap<LinkKey, (&'p ObservedModule, &'p ObservedLink)>;

struct Registrar<'p, 'l> {
    photos: &'p [Option<(Camera, Vec<ObservedModule>)>],
    links: &'l [Option<PhotoLinks<'p>>],
    fused: Fused,
    world: World,
    sightings: BTreeMap<LinkKey, Vec<Sighting<'p>>>,
}

impl<'p> Registrar<'p, '_> {
    /// Adds `photo` as a view at `from_reference` (T_view_reference): its links join the world
    /// (those the proposal matched with the pose they matched with) and the sightings.
    fn add_view(
        &mut self,
        photo: usize,
        from_reference: Isometry3<f64>,
        proposal: Option<&Proposal>,
    ) {
        let (camera, _) = self.photos[photo].as_ref().expect("a usable photo");
        let view = self.fused.views.len();
        self.fused.views.push(ViewCamera {
            camera: *camera,
            from_reference,
        });
        self.fused.photo_of_view.push(photo);
        self.fused.photos[photo].view = Some(view);
        let reference_from_view = from_reference.inverse();
        for (key, (module, link)) in self.links[photo].as_ref().expect("usable") {
            let matched = proposal.and_then(|p| p.agreeing.get(key));
            let local = matched.map_or(link.pose, |(local, _)| *local);
            self.world.entry(key.clone()).or_insert_with(|| {
                poses(link)
                    .iter()
                    .map(|pose| reference_from_view * pose)
                    .collect()
            });
            self.sightings
                .entry(key.clone())
                .or_default()
                .push(Sighting {
                    view,
                    photo,
                    module,
                    link,
                    local,
                });
        }
    }
}

/// Registers the photos (each with its camera and the modules the pose stage found in it, in
/// its own camera frame) and fuses what they show. Every photo with a link pose is tried as
/// the reference; the one that places the most photos wins (then the one with the most links,
/// then the first), so a photo of another robot, or of the robot moved, cannot take the
/// others out by showing more links than any of them.
pub fn fuse(photos: &[Option<(Camera, Vec<ObservedModule>)>], params: &ChainParams) -> Fused {
    fuse_trying(photos, params, &[])
}

/// A photo that only a single ambiguous link would place, placed on trial through one of its
/// [`pairings`] (`pair`, an index into them).
#[derive(Debug, Clone, Copy)]
struct Trial {
    photo: usize,
    pair: usize,
}

/// Pairings of one link: its own pose or its mirror, against one or two where the others put it.
const MAX_PAIRINGS: usize = 4;

/// [`fuse`], with the photos of `trials` placed the way each names.
fn fuse_trying(
    photos: &[Option<(Camera, Vec<ObservedModule>)>],
    params: &ChainParams,
    trials: &[Trial],
) -> Fused {
    let links: Vec<Option<PhotoLinks>> = photos
        .iter()
        .map(|p| p.as_ref().map(|(_, modules)| links_of(modules)))
        .collect();
    let usable: Vec<usize> = (0..photos.len())
        .filter(|p| links[*p].as_ref().is_some_and(|l| !l.is_empty()))
        .collect();
    let link_count = |p: usize| links[p].as_ref().map_or(0, |l| l.len());
    let best = usable
        .iter()
        .map(|&reference| register(photos, &links, &usable, reference, params, trials))
        .max_by_key(|r| {
            let reference = r.fused.photo_of_view[0];
            (
                r.fused.views.len(),
                link_count(reference),
                std::cmp::Reverse(reference),
            )
        });
    let Some(mut registrar) = best else {
        return unplaced(photos.len());
    };
    // Registration placed each camera against the first photo's view of the shared links,
    // which is least sure in depth. Alternating between fusing every link over all its photos
    // and placing every camera again against the fused links makes them agree.
    for _ in 0..REFINEMENT_ROUNDS {
        let (modules, _) = fuse_links(&registrar.fused.views, &registrar.sightings, params);
        replace_cameras(&mut registrar, &modules);
    }
    let (modules, warnings) = fuse_links(&registrar.fused.views, &registrar.sightings, params);
    registrar.fused.modules = modules;
    registrar.fused.warnings.extend(warnings);
    registrar.fused
}

/// The chain of what the fused photos show (`fused`, of `photos`). When it leaves modules
/// unattached, read once more with every camera where the refined chain puts it
/// ([`Fused::with_cameras`]), kept when that places more modules within the fit limit. Then
/// every photo left out as [`Registration::OneAmbiguousLink`] is placed each way its link
/// allows and the chain read again: kept when the ways that fit within the limit and place
/// more modules agree on every connection and joint ([`Registration::SettledByChain`]).
pub fn identify(
    photos: &[Option<(Camera, Vec<ObservedModule>)>],
    fused: Fused,
    catalog: &Catalog,
    params: &ChainParams,
    base: Option<&str>,
    expect: Option<&Expectation>,
) -> (Fused, ChainResult) {
    identify_discerning(photos, fused, catalog, params, base, expect, None)
}

/// [`identify`], with readings that the detected tags fit equally told apart by the photos'
/// pixels where `evidence` is given (see `discern`).
pub fn identify_discerning(
    photos: &[Option<(Camera, Vec<ObservedModule>)>],
    fused: Fused,
    catalog: &Catalog,
    params: &ChainParams,
    base: Option<&str>,
    expect: Option<&Expectation>,
    evidence: Option<&Evidence>,
) -> (Fused, ChainResult) {
    let read = |fused: &Fused| {
        let pixels = evidence.map(|e| e.in_views(&fused.photo_of_view));
        let discern = pixels.as_ref().map(|p| p as &dyn chain::Discern);
        chain::identify_discerning(
            &fused.views,
            &fused.modules,
            catalog,
            params,
            base,
            expect,
            discern,
        )
    };
    let placed = |c: &ChainResult| c.tree.as_ref().map_or(0, |t| t.observed.len());
    let fits = |c: &ChainResult| {
        c.refined
            .as_ref()
            .is_some_and(|r| r.rms <= params.max_fit_rms)
    };
    let first = read(&fused);
    let (mut fused, mut chain) = match first
        .refined
        .as_ref()
        .filter(|_| fused.views.len() > 1 && !first.unattached.is_empty())
    {
        Some(refined) => {
            let again_fused = fused.with_cameras(&refined.view_poses);
            let again = read(&again_fused);
            if fits(&again) && placed(&again) > placed(&first) {
                (again_fused, again)
            } else {
                (fused, first)
            }
        }
        None => (fused, first),
    };
    let left_out: Vec<usize> = fused
        .photos
        .iter()
        .filter(|p| p.registration == Registration::OneAmbiguousLink)
        .map(|p| p.photo)
        .collect();
    let mut settled: Vec<Trial> = Vec::new();
    for photo in left_out {
        let tried: Vec<(Trial, Fused, ChainResult)> = (0..MAX_PAIRINGS)
            .filter_map(|pair| {
                let trial = Trial { photo, pair };
                let trials: Vec<Trial> = settled.iter().copied().chain([trial]).collect();
                let on_trial = fuse_trying(photos, params, &trials);
                (on_trial.photos[photo].registration == Registration::SettledByChain).then(|| {
                    let reading = read(&on_trial);
                    (trial, on_trial, reading)
                })
            })
            .filter(|(_, on_trial, reading)| {
                fits(reading)
                    && fits_itself(on_trial, reading, photo, params.max_fit_rms)
                    && placed(reading) > placed(&chain)
                    && keeps_fit((&fused, &chain), (on_trial, reading))
            })
            .collect();
        let agree = tried
            .iter()
            .all(|(_, _, reading)| same_reading(reading, &tried[0].2));
        let best = tried.into_iter().min_by(|a, b| {
            let cost = |c: &ChainResult| c.refined.as_ref().map_or(f64::INFINITY, |r| r.cost);
            cost(&a.2).total_cmp(&cost(&b.2))
        });
        if let Some((trial, on_trial, reading)) = best.filter(|_| agree) {
            settled.push(trial);
            (fused, chain) = (on_trial, reading);
        }
    }
    // Modules only photos left out show are detections the tree cannot place.
    for (serial, (photo, module)) in shown_only_left_out(photos, &fused) {
        chain.unattached.push(Unattached {
            serial,
            type_code: module.spec.code.clone(),
            reason: format!(
                "seen only in photo {photo}, which could not be placed among the others"
            ),
            left_out_photo: Some(photo),
        });
        if chain.status == ChainStatus::Complete {
            chain.status = ChainStatus::Partial;
        }
    }
    (fused, chain)
}

/// The modules that only photos left out show (no placed photo does: one that shares no link
/// with the others, one taken after the robot moved), each with the first such photo.
fn shown_only_left_out<'a>(
    photos: &'a [Option<(Camera, Vec<ObservedModule>)>],
    fused: &Fused,
) -> BTreeMap<String, (usize, &'a ObservedModule)> {
    let mut shown = BTreeMap::new();
    for left_out in fused.photos.iter().filter(|p| p.view.is_none()) {
        let Some((_, modules)) = &photos[left_out.photo] else {
            continue;
        };
        for module in modules {
            if !fused.modules.iter().any(|m| m.serial == module.serial) {
                shown
                    .entry(module.serial.clone())
                    .or_insert((left_out.photo, module));
            }
        }
    }
    shown
}

/// Whether `photo`, placed only by the chain's say-so, fits the chain `after` in itself, not
/// only as part of all the corners: its tags are the one check that the chain it settled is
/// right. It must not fit both over `max_fit_rms` and worse than the other photos by more than
/// `refine::RIVAL_CHI2` of their corner variance (a noisy photo fits no better than its
/// noise, and its siblings share that noise). Five far photos of a robot with two small links
/// unseen between two others had joined those two at 1.8 px RMS over all, `complete`, while
/// the photo settled that way, the one to show both ends of the gap, fit 3.7 px off, against
/// 0.1–0.3 px for the others.
fn fits_itself(after: &Fused, chain: &ChainResult, photo: usize, max_fit_rms: f64) -> bool {
    let (Some(view), Some(r)) = (after.photos[photo].view, chain.refined.as_ref()) else {
        return false;
    };
    let Some(own) = r.view_rms.get(view).copied().flatten() else {
        return false;
    };
    // The other photos' corners together: every tag has its four, so the mean of their tags'
    // squared RMS is the corners'.
    let squares: Vec<f64> = r
        .tag_rms
        .iter()
        .filter(|t| t.view != view)
        .map(|t| t.rms * t.rms)
        .collect();
    let others = (squares.iter().sum::<f64>() / squares.len().max(1) as f64)
        .max(refine::MIN_CORNER_SIGMA.powi(2));
    own <= max_fit_rms || own * own / others <= refine::RIVAL_CHI2
}

/// Whether the photos placed `before` fit the chain `after` (with one more photo placed) about
/// as well as they did: each within two corner standard deviations of `before` of its fit
/// there. A photo placed the wrong way can still be fit within the limit by bending the chain
/// (joints a few degrees off) at the cost of the others' fit; a photo placed right costs them
/// next to nothing.
fn keeps_fit(before: (&Fused, &ChainResult), after: (&Fused, &ChainResult)) -> bool {
    let (Some(was), Some(now)) = (&before.1.refined, &after.1.refined) else {
        return false;
    };
    let margin = 2.0 * was.corner_variance.sqrt();
    let view_of = |fused: &Fused, photo: usize| fused.photos[photo].view;
    before
        .0
        .photo_of_view
        .iter()
        .enumerate()
        .all(|(v, &photo)| {
            let old = was.view_rms.get(v).copied().flatten();
            let new = view_of(after.0, photo).and_then(|w| now.view_rms.get(w).copied().flatten());
            match (old, new) {
                (Some(old), Some(new)) => new <= old + margin,
                _ => true,
            }
        })
}

/// Whether two readings give the same chain (every module on the same mount and installed the
/// same way: `chain::differing_modules`, by serial) and joint angles (each joint determined in
/// both within three standard deviations of the two).
fn same_reading(a: &ChainResult, b: &ChainResult) -> bool {
    let (Some(ta), Some(tb), Some(ra), Some(rb)) = (&a.tree, &b.tree, &a.refined, &b.refined)
    else {
        return false;
    };
    if ta.robot.modules.len() != tb.robot.modules.len()
        || !chain::differing_modules(ta, tb).is_empty()
    {
        return false;
    }
    ta.robot.modules.iter().enumerate().all(|(i, m)| {
        let k = tb.robot.modules.iter().position(|o| o.serial == m.serial);
        match (&ra.joints[i], k.and_then(|k| rb.joints[k].as_ref())) {
            (Some(x), Some(y)) if x.determined && y.determined => {
                let sigma = x.sigma.unwrap_or(0.0).hypot(y.sigma.unwrap_or(0.0));
                chain::refine::wrap(x.angle - y.angle).abs() <= 3.0 * sigma
            }
            _ => true,
        }
    })
}

impl Fused {
    /// The same photos with each camera at `from_reference` (T_view_reference per view: the
    /// refined chain's, which every tag on the chain placed), and every link placed again
    /// through them: a link one photo shows moves with that photo's camera, one several show
    /// is solved again from all its tags. A camera registered through one poorly seen link
    /// puts every link only it shows off by as much; the chain's fit of that photo does not.
    pub fn with_cameras(&self, from_reference: &[Isometry3<f64>]) -> Fused {
        let views: Vec<ViewCamera> = self
            .views
            .iter()
            .zip(from_reference)
            .map(|(view, at)| ViewCamera {
                camera: view.camera,
                from_reference: *at,
            })
            .collect();
        // Per view: T_new_old, the reference frame as the new camera sees it from the old.
        let moved: Vec<Isometry3<f64>> = self
            .views
            .iter()
            .zip(&views)
            .map(|(old, new)| new.from_reference.inverse() * old.from_reference)
            .collect();
        let modules = self
            .modules
            .iter()
            .map(|m| {
                let mut m = m.clone();
                for link in m.links.values_mut() {
                    place_link_again(link, &views, &moved);
                }
                m
            })
            .collect();
        Fused {
            views,
            photo_of_view: self.photo_of_view.clone(),
            photos: self.photos.clone(),
            modules,
            warnings: self.warnings.clone(),
        }
    }
}

/// `link` through the cameras `views`, `moved` (T_new_old per view) taking each photo's own
/// view of it along.
fn place_link_again(link: &mut ObservedLink, views: &[ViewCamera], moved: &[Isometry3<f64>]) {
    for s in &mut link.seen {
        s.pose = moved[s.view] * s.pose;
        s.alternative = s.alternative.map(|a| moved[s.view] * a);
    }
    let mut in_views: Vec<usize> = link.tags.iter().map(|t| t.view).collect();
    in_views.sort_unstable();
    in_views.dedup();
    if let [only] = in_views.as_slice() {
        link.pose = moved[*only] * link.pose;
        link.alternative = link.alternative.map(|a| moved[*only] * a);
        return;
    }
    let problem = LinkInViews {
        views,
        tags: &link.tags,
    };
    let starts = link.seen.iter().map(|s| s.pose).chain([link.pose]);
    if let Some(best) = starts
        .map(|start| least_squares::minimise(&problem, start, LINK_SOLVER))
        .min_by(|a, b| a.cost.total_cmp(&b.cost))
    {
        link.pose = best.point;
    }
}

/// Rounds of fusing links and placing cameras again after registration.
const REFINEMENT_ROUNDS: usize = 2;

/// Every camera but the reference's placed again against the fused links it sees (the pose it
/// has as the start).
fn replace_cameras(registrar: &mut Registrar, modules: &[ObservedModule]) {
    let fused_pose = |(serial, link): &LinkKey| {
        modules
            .iter()
            .find(|m| &m.serial == serial)
            .and_then(|m| m.links.get(link))
            .map(|l| l.pose)
    };
    for view in 1..registrar.fused.views.len() {
        let placed: Vec<TagObservation> = registrar
            .sightings
            .iter()
            .filter_map(|(key, seen)| Some((fused_pose(key)?, seen)))
            .flat_map(|(at, seen)| {
                seen.iter()
                    .filter(move |s| s.view == view)
                    .flat_map(move |s| {
                        s.link.tags.iter().map(move |t| TagObservation {
                            slot: at * t.observation.slot,
                            ..t.observation.clone()
                        })
                    })
            })
            .collect();
        if placed.is_empty() {
            continue;
        }
        let refs: Vec<&TagObservation> = placed.iter().collect();
        let camera = &mut registrar.fused.views[view];
        camera.from_reference = pose::refine(&camera.camera, camera.from_reference, &refs).0;
    }
}

/// Nothing placed yet: every photo unused.
fn unplaced(count: usize) -> Fused {
    Fused {
        views: Vec::new(),
        photo_of_view: Vec::new(),
        photos: (0..count)
            .map(|photo| PhotoRegistration {
                photo,
                registration: Registration::Unused,
                shared_links: 0,
                agreeing_links: 0,
                reason: Some("no camera for it, or no module link in it".into()),
                view: None,
            })
            .collect(),
        modules: Vec::new(),
        warnings: Vec::new(),
    }
}

/// Every usable photo placed, from `reference` on: the next is always the one the most
/// shared links agree on.
fn register<'p, 'l>(
    photos: &'p [Option<(Camera, Vec<ObservedModule>)>],
    links: &'l [Option<PhotoLinks<'p>>],
    usable: &[usize],
    reference: usize,
    params: &ChainParams,
    trials: &[Trial],
) -> Registrar<'p, 'l> {
    let mut registrar = Registrar {
        photos,
        links,
        fused: unplaced(photos.len()),
        world: World::new(),
        sightings: BTreeMap::new(),
    };
    registrar.add_view(reference, Isometry3::identity(), None);
    registrar.fused.photos[reference].registration = Registration::Reference;
    registrar.fused.photos[reference].reason = None;

    let mut pending: Vec<usize> = usable.iter().copied().filter(|p| *p != reference).collect();
    loop {
        // The photo the most shared links agree on goes next; one that only a single ambiguous
        // link would place waits (a photo placed later may share more with it).
        let next = pending
            .iter()
            .enumerate()
            .filter_map(|(k, p)| {
                let links = registrar.links[*p].as_ref()?;
                let proposal = propose(links, &registrar.world, params)?;
                if !one_ambiguous_link(&proposal, links, &registrar.world) {
                    return Some((k, *p, proposal, false));
                }
                // On trial: placed through the pairing of its one link that the trial names.
                let pair = trials.iter().find(|t| t.photo == *p)?.pair;
                let key = proposal.agreeing.keys().next()?;
                let (local, known) = *pairings(links, &registrar.world, key).get(pair)?;
                let at = known * local.inverse();
                let on_trial = proposal_at(at, links, &registrar.world, &[key], params);
                Some((k, *p, on_trial, true))
            })
            .max_by_key(|(_, p, proposal, _)| {
                (
                    proposal.agreeing.len(),
                    std::cmp::Reverse(proposal.disagreeing.len()),
                    std::cmp::Reverse(*p),
                )
            });
        let Some((k, photo, proposal, on_trial)) = next else {
            break;
        };
        pending.remove(k);
        let (agree, shared) = (
            proposal.agreeing.len(),
            proposal.agreeing.len() + proposal.disagreeing.len(),
        );
        let entry = &mut registrar.fused.photos[photo];
        entry.shared_links = shared;
        entry.agreeing_links = agree;
        // Links beyond a joint that turned between photos all move together: two that disagree
        // are a moved robot, not a misread tag, and a photo of another configuration would put
        // the links only it shows in the wrong place.
        if shared > 1 && (agree < 2 || shared - agree > 1) {
            entry.registration = Registration::Moved;
            entry.reason = Some(format!(
                "of the {shared} links it shares with the other photos {} do not fit where those put them: the robot moved between photos, or this photo is misread; it is left out",
                shared - agree
            ));
            registrar.fused.warnings.push(format!(
                "photo {photo} does not fit the others and is left out (the robot may have moved)"
            ));
            continue;
        }
        (entry.registration, entry.reason) = if on_trial {
            (
                Registration::SettledByChain,
                Some("it shares a single link with the other photos, whose lone tag fits its mirror pose too; placed the way that lets the chain fit every photo".to_string()),
            )
        } else if shared == 1 {
            (
                Registration::OneLink,
                Some("placed through a single shared link: nothing checks it".to_string()),
            )
        } else {
            (Registration::Registered, None)
        };
        let (camera, _) = photos[photo].as_ref().expect("usable");
        let here = registrar.links[photo].as_ref().expect("usable");
        let from_reference = resect(camera, &proposal, here);
        registrar.add_view(photo, from_reference, Some(&proposal));
    }
    for photo in pending {
        let ambiguous = registrar.links[photo].as_ref().and_then(|links| {
            let proposal = propose(links, &registrar.world, params)?;
            one_ambiguous_link(&proposal, links, &registrar.world).then_some(())
        });
        let entry = &mut registrar.fused.photos[photo];
        if ambiguous.is_some() {
            entry.registration = Registration::OneAmbiguousLink;
            (entry.shared_links, entry.agreeing_links) = (1, 1);
            entry.reason = Some(
                "it shares a single link with the other photos, and that link shows one tag that fits two poses (its mirror): where its camera stood cannot be told; it is left out (a photo that also shows another module already seen places it)".into(),
            );
            registrar.fused.warnings.push(format!(
                "photo {photo} shares only one ambiguous link with the others and is left out"
            ));
            continue;
        }
        entry.registration = Registration::Unconnected;
        entry.reason = Some(
            "it shares no module link with the other photos, so where its camera stood is unknown; it is left out".into(),
        );
        registrar.fused.warnings.push(format!(
            "photo {photo} shares no link with the others and is left out"
        ));
    }
    registrar
}

/// A link seen in several photos: its pose from all their tags at once, started from every
/// pose a sighting allows (its own and its mirror; the other photos settle which), the best
/// kept. A sighting whose corners still do not fit is left out (a misread or moved link must
/// not drag the others), and the rest solved again.
fn fuse_sightings(
    views: &[ViewCamera],
    (serial, link): &LinkKey,
    seen: &[Sighting],
    params: &ChainParams,
    warnings: &mut Vec<String>,
) -> (Isometry3<f64>, Vec<LinkTag>) {
    let tags_of = |s: &Sighting| -> Vec<LinkTag> {
        s.link
            .tags
            .iter()
            .map(|t| LinkTag {
                view: s.view,
                ..t.clone()
            })
            .collect()
    };
    let solve = |kept: &[&Sighting], starts: &[Isometry3<f64>]| {
        let tags: Vec<LinkTag> = kept.iter().flat_map(|s| tags_of(s)).collect();
        let problem = LinkInViews { views, tags: &tags };
        let best = starts
            .iter()
            .map(|start| least_squares::minimise(&problem, *start, LINK_SOLVER))
            .min_by(|a, b| a.cost.total_cmp(&b.cost))
            .expect("a start");
        (best.point, tags)
    };
    let starts: Vec<Isometry3<f64>> = seen
        .iter()
        .flat_map(|s| {
            let reference_from_view = views[s.view].from_reference.inverse();
            poses(s.link)
                .into_iter()
                .map(move |pose| reference_from_view * pose)
        })
        .collect();
    let all: Vec<&Sighting> = seen.iter().collect();
    let (pose, tags) = solve(&all, &starts);
    let misfit = |s: &Sighting| {
        let view = &views[s.view];
        let observations: Vec<&TagObservation> =
            s.link.tags.iter().map(|t| &t.observation).collect();
        let r = pose::residuals(&view.camera, &(view.from_reference * pose), &observations);
        pose::rms(&r) > params.tag_warning_rms
    };
    let (bad, good): (Vec<&Sighting>, Vec<&Sighting>) = all.iter().partition(|s| misfit(s));
    if bad.is_empty() || good.is_empty() {
        return (pose, tags);
    }
    for s in &bad {
        warnings.push(format!(
            "link {link} of {serial} in photo {} does not fit where the other photos put it; that sighting is left out",
            s.photo
        ));
    }
    solve(&good, &[pose])
}

/// Every module with its links in the reference frame: a link seen once as its photo has it,
/// one seen in several photos from all its tags in all of them.
fn fuse_links(
    views: &[ViewCamera],
    sightings: &BTreeMap<LinkKey, Vec<Sighting>>,
    params: &ChainParams,
) -> (Vec<ObservedModule>, Vec<String>) {
    let mut modules: BTreeMap<String, ObservedModule> = BTreeMap::new();
    let mut warnings = Vec::new();
    for (key, seen) in sightings {
        let (serial, name) = key;
        let first = &seen[0];
        let depth = seen
            .iter()
            .map(|s| s.link.depth)
            .fold(f64::INFINITY, f64::min);
        // With several photos, each one's own view of the link too: the chain search compares
        // two links within one photo, where no registration error comes between them.
        let seen_in: Vec<SeenIn> = if views.len() > 1 {
            seen.iter()
                .map(|s| {
                    let reference_from_view = views[s.view].from_reference.inverse();
                    SeenIn {
                        view: s.view,
                        pose: reference_from_view * s.local,
                        alternative: poses(s.link)
                            .into_iter()
                            .find(|pose| *pose != s.local)
                            .map(|a| reference_from_view * a),
                    }
                })
                .collect()
        } else {
            Vec::new()
        };
        let link = if let [only] = seen.as_slice() {
            let reference_from_view = views[only.view].from_reference.inverse();
            ObservedLink {
                pose: reference_from_view * only.local,
                alternative: poses(only.link)
                    .into_iter()
                    .find(|pose| *pose != only.local)
                    .map(|a| reference_from_view * a),
                depth,
                tags: only
                    .link
                    .tags
                    .iter()
                    .map(|t| LinkTag {
                        view: only.view,
                        ..t.clone()
                    })
                    .collect(),
                seen: seen_in,
            }
        } else {
            let (pose, tags) = fuse_sightings(views, key, seen, params, &mut warnings);
            // Other photos settle a single tag's mirror pose: no alternative is left.
            ObservedLink {
                pose,
                alternative: None,
                depth,
                tags,
                seen: seen_in,
            }
        };
        let module = modules
            .entry(serial.clone())
            .or_insert_with(|| ObservedModule {
                serial: serial.clone(),
                spec: first.module.spec.clone(),
                bus_id: first.module.bus_id,
                links: BTreeMap::new(),
            });
        module.bus_id = module.bus_id.or(first.module.bus_id);
        module.links.insert(name.clone(), link);
    }
    (modules.into_values().collect(), warnings)
}
