//! The report: the markdown table of every level and the JSON of every scene.

use serde_json::{Value, json};

use crate::Args;
use crate::scoring::{LevelSummary, SceneResult};

fn fmt(value: Option<f64>, digits: usize) -> String {
    value.map_or("–".into(), |v| format!("{v:.digits$}"))
}

pub fn markdown(
    levels: &[LevelSummary],
    overall: &LevelSummary,
    args: &Args,
    jobs: usize,
) -> String {
    let mut md = format!(
        "{} scenes ({} per level), {}×{}, random robots of up to 9 modules from the default \
         catalog, `--seed {}`, `--expect {}`, `--views {}`, `--capture {:?}`, {jobs} threads.\n\n",
        overall.scenes,
        args.per_level,
        args.width,
        args.height,
        args.seed,
        format!("{:?}", args.expect).to_lowercase(),
        args.views,
        args.capture
    );
    md += "| nuisance | level | scenes | exact chain | exact, all modules seen | wrong `complete` (all seen) | connection angles | \
           joint error median (°) | p95 (°) | tag recall | decode ms | detect ms | pose ms | \
           chain ms |\n";
    md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    let stage = |s: &LevelSummary, k: &str| fmt(s.stage_ms.get(k).copied(), 1);
    let row = |name: String, level: String, s: &LevelSummary| {
        format!(
            "| {name} | {level} | {} | {:.0} % | {} | {} ({}) | {} | {} | {} | {:.0} % | {} | {} | {} | {} |\n",
            s.scenes,
            s.exact_chain_rate * 100.0,
            s.exact_rate_all_seen.map_or("–".into(), |r| format!(
                "{:.0} % of {}",
                r * 100.0,
                s.scenes_all_seen
            )),
            s.wrong_complete,
            s.wrong_complete_all_seen,
            s.connection_angle_accuracy
                .map_or("–".into(), |a| format!("{:.1} %", a * 100.0)),
            fmt(s.joint_error_median_deg, 3),
            fmt(s.joint_error_p95_deg, 3),
            s.tag_recall * 100.0,
            stage(s, "decode"),
            stage(s, "detect"),
            stage(s, "pose"),
            stage(s, "chain"),
        )
    };
    for s in levels {
        let (Some(axis), Some(value)) = (s.axis, s.value) else {
            continue;
        };
        md += &row(
            format!("{axis:?}").to_lowercase(),
            format!("{value} {}", s.unit),
            s,
        );
    }
    md += &row("**all**".into(), String::new(), overall);
    md
}

/// Every scene and every level, with the settings that made them.
pub fn json(
    args: &Args,
    jobs: usize,
    wall_s: f64,
    overall: &LevelSummary,
    levels: &[LevelSummary],
    results: &[SceneResult],
) -> Value {
    json!({
        "command": "cargo bench --bench accuracy -- --jobs N",
        "settings": {
            "scenes": results.len(),
            "per_level": args.per_level,
            "width": args.width,
            "height": args.height,
            "seed": args.seed,
            "expect": args.expect,
            "views": args.views,
            "capture": args.capture,
            "jobs": jobs,
            "wall_s": wall_s,
        },
        "overall": overall,
        "levels": levels,
        "scenes": results,
    })
}
