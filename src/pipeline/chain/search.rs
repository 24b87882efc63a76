//! The whole forest at once: the set of connections that attaches the most modules at the least
//! total cost, with every flange used at most once, no cycle, and every component orientable
//! (some module can be its base with every other module installed upright or inverted as the
//! catalog allows). Then the base of each component, by the rule in [`choose_root`].
//!
//! Exact branch and bound over the candidate list (include or leave out each connection,
//! cheapest first). A minimum-cost arborescence cannot hold the flange-per-connection and
//! install-direction constraints; with the handful of modules a photo shows and the few
//! candidates per pair that pass the cost threshold, the exact search is small. It keeps the
//! best few forests so a close second can be reported, and stops at a node budget.

use std::collections::BTreeSet;

use super::ObservedModule;
use super::matings::{Mating, flanges};
use crate::catalog::ModuleKind;

/// A set of connections (indices into the candidate list).
#[derive(Debug, Clone)]
pub struct Forest {
    pub edges: Vec<usize>,
    pub cost: f64,
}

impl Forest {
    /// More connections first, then the lower cost.
    fn better_than(&self, other: &Forest) -> bool {
        self.edges.len() > other.edges.len()
            || (self.edges.len() == other.edges.len() && self.cost < other.cost)
    }
}

struct Search<'a> {
    modules: &'a [ObservedModule],
    matings: &'a [Mating],
    keep: usize,
    budget: usize,
    visited: usize,
    best: Vec<Forest>,
}

fn find(parent: &[usize], mut x: usize) -> usize {
    while parent[x] != x {
        x = parent[x];
    }
    x
}

impl Search<'_> {
    fn record(&mut self, forest: Forest) {
        if !orientable(self.modules, self.matings, &forest.edges) {
            return;
        }
        let at = self
            .best
            .iter()
            .position(|f| forest.better_than(f))
            .unwrap_or(self.best.len());
        self.best.insert(at, forest);
        self.best.truncate(self.keep);
    }

    /// Can anything below this node still make the kept list?
    fn promising(&self, next: usize, chosen: usize, cost: f64) -> bool {
        if self.best.len() < self.keep {
            return true;
        }
        let worst = &self.best[self.keep - 1];
        let remaining = self.matings.len() - next;
        let most = chosen + remaining.min(self.modules.len().saturating_sub(1 + chosen));
        if most != worst.edges.len() {
            return most > worst.edges.len();
        }
        // Reaching as many connections as the worst kept one needs the cheapest remaining ones
        // at best (candidates are sorted by cost).
        let needed = worst.edges.len() - chosen;
        let bound: f64 = cost
            + self.matings[next..next + needed]
                .iter()
                .map(|m| m.cost)
                .sum::<f64>();
        bound < worst.cost
    }

    fn visit(
        &mut self,
        next: usize,
        chosen: &mut Vec<usize>,
        used: &mut BTreeSet<(usize, usize)>,
        roots: &[usize],
        cost: f64,
    ) {
        self.visited += 1;
        if next == self.matings.len() || self.visited > self.budget {
            self.record(Forest {
                edges: chosen.clone(),
                cost,
            });
            return;
        }
        if !self.promising(next, chosen.len(), cost) {
            return;
        }
        let m = &self.matings[next];
        let (ka, kb) = ((m.a, m.flange_a), (m.b, m.flange_b));
        let (ra, rb) = (find(roots, m.a), find(roots, m.b));
        if ra != rb && !used.contains(&ka) && !used.contains(&kb) {
            let mut joined = roots.to_vec();
            joined[ra] = rb;
            used.insert(ka);
            used.insert(kb);
            chosen.push(next);
            self.visit(next + 1, chosen, used, &joined, cost + m.cost);
            chosen.pop();
            used.remove(&ka);
            used.remove(&kb);
        }
        self.visit(next + 1, chosen, used, roots, cost);
    }
}

/// The best `keep` orientable forests, best first, and whether the search finished within its
/// budget (if not, they are the best found, not necessarily the best there are).
pub fn best_forests(
    modules: &[ObservedModule],
    matings: &[Mating],
    keep: usize,
    budget: usize,
) -> (Vec<Forest>, bool) {
    let mut search = Search {
        modules,
        matings,
        keep: keep.max(1),
        budget,
        visited: 0,
        best: Vec::new(),
    };
    let roots: Vec<usize> = (0..modules.len()).collect();
    search.visit(0, &mut Vec::new(), &mut BTreeSet::new(), &roots, 0.0);
    let finished = search.visited <= budget;
    let mut best = search.best;
    order_ties(&mut best, matings);
    (best, finished)
}

/// Costs within this share of each other tie: readings the photos fit equally, told apart only
/// by rounding.
pub const TIE: f64 = 1e-9;

/// Whether two forests' costs tie (see [`TIE`]).
pub fn ties(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIE * a.abs().max(b.abs()).max(1.0)
}

/// The forests that tie the best one (as many connections, the cost within [`TIE`]) put in the
/// order of their connections: modules, flanges and connection angles. They are readings the
/// photos fit equally (a symmetry the photos cannot break: an I joint's angle traded against
/// the next connection angle, say), and the search meets them in the candidates' order by
/// cost, which among equal costs is the arithmetic's last bits: so the same photos got another
/// of them first after any change to how a cost is computed.
fn order_ties(forests: &mut [Forest], matings: &[Mating]) {
    let Some(best) = forests.first() else {
        return;
    };
    let (connections, cost) = (best.edges.len(), best.cost);
    let tied = forests
        .iter()
        .take_while(|f| f.edges.len() == connections && ties(f.cost, cost))
        .count();
    forests[..tied].sort_by_cached_key(|f| {
        let mut key: Vec<(usize, usize, usize, usize, i32)> = f
            .edges
            .iter()
            .map(|&e| {
                let m = &matings[e];
                (m.a, m.flange_a, m.b, m.flange_b, m.angle)
            })
            .collect();
        key.sort_unstable();
        key
    });
}

/// The modules of each connected component, smallest index first.
pub fn components(n: usize, matings: &[Mating], edges: &[usize]) -> Vec<Vec<usize>> {
    let mut parent: Vec<usize> = (0..n).collect();
    for e in edges {
        let (ra, rb) = (find(&parent, matings[*e].a), find(&parent, matings[*e].b));
        if ra != rb {
            parent[ra] = rb;
        }
    }
    let mut groups: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    for m in 0..n {
        groups.entry(find(&parent, m)).or_default().push(m);
    }
    let mut out: Vec<Vec<usize>> = groups.into_values().collect();
    out.sort();
    out
}

/// A component hung from its base.
#[derive(Debug, Clone)]
pub struct Oriented {
    pub root: usize,
    /// Modules from the base, parents before children.
    pub order: Vec<usize>,
    /// Per module (indexed as the input): the connection to its parent, if any.
    pub parent_edge: Vec<Option<usize>>,
    pub inverted: Vec<bool>,
}

/// Orients the component of `root`, or `None` when some module would have to be installed in
/// a way its type does not allow.
pub fn orient(
    modules: &[ObservedModule],
    matings: &[Mating],
    edges: &[usize],
    root: usize,
) -> Option<Oriented> {
    let n = modules.len();
    let touching = |m: usize| {
        edges
            .iter()
            .copied()
            .filter(move |e| matings[*e].flange_of(m).is_some())
    };
    let mut inverted = vec![false; n];
    let mut parent_edge = vec![None; n];
    // The base: standing on its input with children on outputs, or (inverted) on its output
    // (a tool: on its working end) with its one child at its input.
    let root_flanges: Vec<usize> = touching(root)
        .filter_map(|e| matings[e].flange_of(root))
        .collect();
    let spec = &modules[root].spec;
    if root_flanges.contains(&0) {
        let can_invert = match spec.kind {
            ModuleKind::Tool => spec.tool_frame.is_some(),
            _ => spec.outputs.len() == 1,
        };
        if root_flanges.len() != 1 || !can_invert {
            return None;
        }
        inverted[root] = true;
    }
    let mut order = vec![root];
    let mut seen = vec![false; n];
    seen[root] = true;
    let mut k = 0;
    while k < order.len() {
        let m = order[k];
        k += 1;
        for e in touching(m) {
            let child = matings[e].other(m);
            if seen[child] {
                continue;
            }
            seen[child] = true;
            let flange = matings[e].flange_of(child).expect("touches the child");
            if flange != 0 {
                // Meeting its parent with an output: inverted, which needs exactly one output
                // (and an inverted tool has no parent).
                if modules[child].spec.outputs.len() != 1 {
                    return None;
                }
                inverted[child] = true;
            }
            parent_edge[child] = Some(e);
            order.push(child);
        }
    }
    Some(Oriented {
        root,
        order,
        parent_edge,
        inverted,
    })
}

pub(super) fn orientable(modules: &[ObservedModule], matings: &[Mating], edges: &[usize]) -> bool {
    components(modules.len(), matings, edges).iter().all(|c| {
        c.iter()
            .any(|r| orient(modules, matings, edges, *r).is_some())
    })
}

/// Why a base was picked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BaseRule {
    /// The request's `base`.
    Requested,
    /// The default rule (see [`choose_root`]).
    Default,
}

/// The base of a component. The request's `base` serial wins when it can be the base. Else,
/// among the modules that can: one that is not a tool (tools are end effectors), then one that
/// stands upright on its input, then the orientation with the fewest inverted modules, then the
/// smallest serial. Every orientation of a component explains the image equally well (a chain
/// read from the other end), so this is a convention, not an estimate.
pub fn choose_root(
    modules: &[ObservedModule],
    matings: &[Mating],
    edges: &[usize],
    component: &[usize],
    base: Option<&str>,
) -> Option<(Oriented, BaseRule)> {
    let options: Vec<Oriented> = component
        .iter()
        .filter_map(|r| orient(modules, matings, edges, *r))
        .collect();
    if let Some(serial) = base
        && let Some(o) = options.iter().find(|o| modules[o.root].serial == serial)
    {
        return Some((o.clone(), BaseRule::Requested));
    }
    options
        .into_iter()
        .min_by_key(|o| {
            let m = &modules[o.root];
            (
                m.spec.kind == ModuleKind::Tool,
                o.inverted[o.root],
                o.order.iter().filter(|i| o.inverted[**i]).count(),
                m.serial.clone(),
            )
        })
        .map(|o| (o, BaseRule::Default))
}

/// The port name a parent offers through flange `flange`, as the notation writes it.
pub fn port_name(module: &ObservedModule, flange: usize, inverted: bool) -> String {
    if inverted {
        crate::model::robot::INVERTED_PORT.to_string()
    } else {
        flanges(&module.spec)[flange].name.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mating(a: usize, b: usize, angle: i32, cost: f64) -> Mating {
        Mating {
            a,
            flange_a: 1,
            b,
            flange_b: 0,
            angle,
            cost,
            theta_a: None,
            theta_b: None,
        }
    }

    #[test]
    fn forests_that_tie_come_in_the_order_of_their_connections_whichever_was_met_first() {
        // Two readings of the first connection that the photos fit equally (their costs apart
        // by rounding), one dearer, and one with a connection fewer.
        let matings = [
            mating(0, 1, 90, 1.0),
            mating(0, 1, -90, 1.0 + 1e-13),
            mating(1, 2, 0, 2.0),
            mating(0, 1, 0, 1.5),
        ];
        let forest = |edges: &[usize]| Forest {
            cost: edges.iter().map(|&e| matings[e].cost).sum(),
            edges: edges.to_vec(),
        };
        let tied = [forest(&[0, 2]), forest(&[1, 2])];
        assert!(ties(tied[0].cost, tied[1].cost) && tied[0].cost < tied[1].cost);
        for met_first in [0, 1] {
            let mut forests = vec![
                tied[met_first].clone(),
                tied[1 - met_first].clone(),
                forest(&[3, 2]),
                forest(&[0]),
            ];
            order_ties(&mut forests, &matings);
            let edges: Vec<&[usize]> = forests.iter().map(|f| f.edges.as_slice()).collect();
            assert_eq!(edges, [&[1, 2][..], &[0, 2], &[3, 2], &[0]], "{met_first}");
        }
        assert!(!ties(1.0, 1.0 + 1e-6));
    }
}
