//! The options of a photo request: the same names work as query parameters and in a JSON
//! `options` part. They are stored with every identification (and hashed for idempotency), so
//! their serialised form is part of the records.

use serde::{Deserialize, Serialize};

use super::camera::Intrinsics;
use super::chain::{ChainParams, Expectation};
use super::detect::DetectorConfig;

#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PhotoOptions {
    pub fx: Option<f64>,
    pub fy: Option<f64>,
    pub cx: Option<f64>,
    pub cy: Option<f64>,
    pub k1: Option<f64>,
    pub k2: Option<f64>,
    pub p1: Option<f64>,
    pub p2: Option<f64>,
    pub k3: Option<f64>,
    /// A stored camera profile (`/v1/cameras`), used when the request gives no intrinsics.
    pub camera: Option<String>,
    pub family: Option<String>,
    pub decimate: Option<f32>,
    pub sigma: Option<f32>,
    pub refine_edges: Option<bool>,
    pub sharpening: Option<f64>,
    pub max_hamming: Option<u32>,
    /// Identify only: the serial of the base module.
    pub base: Option<String>,
    /// Identify only: include the URDF (default true) and the Xacro (default false).
    pub urdf: Option<bool>,
    pub xacro: Option<bool>,
    /// Identify only: chain search tolerances (see `ChainParams`).
    pub max_edge_cost: Option<f64>,
    pub ambiguity_margin: Option<f64>,
    /// Identify only: the serials the robot is made of, comma-separated; the answer is
    /// `complete` only with exactly these placed.
    pub expect: Option<String>,
    /// Identify only: the number of modules the robot is made of.
    pub expect_modules: Option<u32>,
    /// Identify only: answer 202 at once and run in the background (as `Prefer:
    /// respond-async`).
    #[serde(rename = "async", skip_serializing_if = "Option::is_none")]
    pub respond_async: Option<bool>,
}

impl PhotoOptions {
    pub fn detector(&self) -> DetectorConfig {
        let d = DetectorConfig::default();
        DetectorConfig {
            family: self.family.clone().unwrap_or(d.family),
            decimate: self.decimate.unwrap_or(d.decimate),
            sigma: self.sigma.unwrap_or(d.sigma),
            refine_edges: self.refine_edges.unwrap_or(d.refine_edges),
            sharpening: self.sharpening.unwrap_or(d.sharpening),
            max_hamming: self.max_hamming.unwrap_or(d.max_hamming),
        }
    }

    pub fn chain_params(&self) -> ChainParams {
        let d = ChainParams::default();
        ChainParams {
            max_edge_cost: self.max_edge_cost.unwrap_or(d.max_edge_cost),
            ambiguity_margin: self.ambiguity_margin.unwrap_or(d.ambiguity_margin),
            ..d
        }
    }

    /// The intrinsics the request gives, for the image as stored.
    pub fn intrinsics(&self) -> Intrinsics {
        Intrinsics {
            fx: self.fx,
            fy: self.fy,
            cx: self.cx,
            cy: self.cy,
            distortion: [self.k1, self.k2, self.p1, self.p2, self.k3],
        }
    }

    /// The stored camera profile to fetch: the one named, unless the request gives its own
    /// intrinsics (`fx`), which come first.
    pub fn profile_name(&self) -> Option<&str> {
        self.camera.as_deref().filter(|_| self.fx.is_none())
    }

    /// What the client says the robot is made of, if it says.
    pub fn expectation(&self) -> Result<Option<Expectation>, String> {
        match (&self.expect, self.expect_modules) {
            (Some(_), Some(_)) => {
                Err("give `expect` (serials) or `expect_modules`, not both".into())
            }
            (Some(list), None) => {
                let serials: Vec<String> = list.split(',').map(|s| s.trim().to_string()).collect();
                if serials.iter().any(String::is_empty) {
                    return Err(format!(
                        "expect must be serials separated by commas, got `{list}`"
                    ));
                }
                let mut unique = serials.clone();
                unique.sort();
                unique.dedup();
                if unique.len() != serials.len() {
                    return Err(format!("expect names a serial twice: `{list}`"));
                }
                Ok(Some(Expectation::Serials(serials)))
            }
            (None, Some(0)) => Err("expect_modules must be 1 or more".into()),
            (None, Some(n)) => Ok(Some(Expectation::Modules(n as usize))),
            (None, None) => Ok(None),
        }
    }

    /// Checks what can be checked before a photo is seen: detector settings, chain
    /// tolerances and the expectation.
    pub fn validate(&self) -> Result<(), String> {
        self.detector().validate().map_err(|e| e.to_string())?;
        self.chain_params().validate()?;
        self.expectation().map(|_| ())
    }

    /// The identify-only options that are set, for endpoints that do not take them.
    pub fn identify_only(&self) -> Vec<&'static str> {
        let set = [
            ("base", self.base.is_some()),
            ("urdf", self.urdf.is_some()),
            ("xacro", self.xacro.is_some()),
            ("max_edge_cost", self.max_edge_cost.is_some()),
            ("ambiguity_margin", self.ambiguity_margin.is_some()),
            ("expect", self.expect.is_some()),
            ("expect_modules", self.expect_modules.is_some()),
            ("async", self.respond_async.is_some()),
        ];
        set.iter().filter(|(_, s)| *s).map(|(n, _)| *n).collect()
    }
}
