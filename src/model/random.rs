//! Random valid assemblies of a catalog: chains and (where the catalog has modules with
//! several outputs) trees, inverted installs and every connection angle.

use std::collections::HashMap;

use rand::Rng;
use rand::seq::IndexedRandom;

use super::notation::{Assembly, AssemblyModule, Mount};
use super::robot::{Catalog, INVERTED_PORT};
use crate::catalog::{ModuleKind, ModuleTypeSpec};

/// The size class a module offers its children, per port, and the one it attaches with.
fn attach_size(t: &ModuleTypeSpec, inverted: bool) -> Option<&str> {
    if inverted {
        t.outputs.first().map(|o| o.size.as_str())
    } else {
        Some(t.input.size.as_str())
    }
}

fn port_sizes(t: &ModuleTypeSpec, inverted: bool) -> Vec<(String, String)> {
    if inverted {
        vec![(INVERTED_PORT.to_string(), t.input.size.clone())]
    } else {
        t.outputs
            .iter()
            .map(|o| (o.name.clone(), o.size.clone()))
            .collect()
    }
}

/// A random valid assembly of up to `max_modules` modules, using at most `available[code]`
/// modules of each type (all types unlimited when a code is missing).
pub fn random_assembly(
    rng: &mut impl Rng,
    catalog: &Catalog,
    max_modules: usize,
    available: &HashMap<String, usize>,
) -> Option<Assembly> {
    let mut left = available.clone();
    let mut codes: Vec<&String> = catalog.types.keys().collect();
    codes.sort();
    let take = |code: &str, left: &mut HashMap<String, usize>| match left.get_mut(code) {
        Some(0) => false,
        Some(n) => {
            *n -= 1;
            true
        }
        None => available.is_empty(),
    };
    let angles = [-90, 0, 90, 180];
    let mut modules: Vec<AssemblyModule> = Vec::new();
    // Open ports: (module index, port name, size).
    let mut open: Vec<(usize, String, String)> = Vec::new();

    // The base: any non-tool, either way up, or now and then an inverted tool (a biped's foot).
    let bases: Vec<(&String, bool)> = codes
        .iter()
        .flat_map(|c| [(*c, false), (*c, true)])
        .filter(|(c, inv)| {
            let t = &catalog.types[*c];
            match t.kind {
                ModuleKind::Tool => *inv && t.tool_frame.is_some(),
                _ => !*inv || t.outputs.len() == 1,
            }
        })
        .filter(|(c, _)| left.get(*c).is_none_or(|n| *n > 0))
        .collect();
    let (code, inverted) = *bases.choose(rng)?;
    take(code, &mut left);
    modules.push(AssemblyModule {
        code: code.clone(),
        inverted,
        serial: None,
        mount: None,
    });
    open.extend(
        port_sizes(&catalog.types[code], inverted)
            .into_iter()
            .map(|(p, s)| (0, p, s)),
    );

    let target = rng.random_range(2..=max_modules.max(2));
    while modules.len() < target.saturating_sub(1) && !open.is_empty() {
        let (parent, port, size) = open.remove(rng.random_range(0..open.len()));
        let fits: Vec<(&String, bool)> = codes
            .iter()
            .flat_map(|c| [(*c, false), (*c, true)])
            .filter(|(c, inv)| {
                let t = &catalog.types[*c];
                t.kind != ModuleKind::Tool
                    && (!*inv || t.outputs.len() == 1)
                    && attach_size(t, *inv) == Some(size.as_str())
                    && left.get(*c).is_none_or(|n| *n > 0)
            })
            .collect();
        let Some((code, inverted)) = fits.choose(rng).copied() else {
            continue;
        };
        take(code, &mut left);
        let index = modules.len();
        modules.push(AssemblyModule {
            code: code.clone(),
            inverted,
            serial: None,
            mount: Some(Mount {
                parent,
                port: Some(port),
                angle: *angles.choose(rng)?,
            }),
        });
        open.extend(
            port_sizes(&catalog.types[code], inverted)
                .into_iter()
                .map(|(p, s)| (index, p, s)),
        );
    }
    // Tools at the ends.
    for (parent, port, size) in open {
        if !rng.random_bool(0.8) {
            continue;
        }
        let tools: Vec<&String> = codes
            .iter()
            .copied()
            .filter(|c| {
                let t = &catalog.types[*c];
                t.kind == ModuleKind::Tool
                    && t.input.size == size
                    && left.get(*c).is_none_or(|n| *n > 0)
            })
            .collect();
        if let Some(code) = tools.choose(rng) {
            take(code, &mut left);
            modules.push(AssemblyModule {
                code: (*code).clone(),
                inverted: false,
                serial: None,
                mount: Some(Mount {
                    parent,
                    port: Some(port),
                    angle: *angles.choose(rng)?,
                }),
            });
        }
    }
    Some(Assembly { modules })
}
