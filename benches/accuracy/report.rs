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

/// `--plot-views`: the runs written to the given folders, one row and one point each, by the
/// series of what their requests said and how their photos were taken.
pub fn views(args: &Args) -> anyhow::Result<()> {
    let mut runs = Vec::new();
    let mut md = String::from(
        "| photos | `expect` | capture | exact chain | exact, clean levels | wrong `complete` | \
         joint error median / p95 (°) | run |\n|---|---|---|---|---|---|---|---|\n",
    );
    for dir in &args.plot_views {
        let path = dir.join("accuracy.json");
        let report: Value = serde_json::from_slice(&std::fs::read(&path)?)?;
        let (settings, overall) = (&report["settings"], &report["overall"]);
        let number = |v: &Value| {
            v.as_f64()
                .ok_or_else(|| anyhow::anyhow!("{}: a number is missing", path.display()))
        };
        let photos = number(&overall["photos_used_mean"])?;
        let exact = number(&overall["exact_chain_rate"])?;
        // The clean level of every nuisance, weighted by its scenes.
        let (mut clean_exact, mut clean_scenes) = (0.0, 0.0);
        for level in report["levels"].as_array().into_iter().flatten() {
            if level["level"] == json!(0) {
                let scenes = number(&level["scenes"])?;
                clean_exact += number(&level["exact_chain_rate"])? * scenes;
                clean_scenes += scenes;
            }
        }
        let exact_clean = clean_exact / f64::max(clean_scenes, 1.0);
        let (expect, capture) = (
            settings["expect"].as_str().unwrap_or("?"),
            settings["capture"].as_str().unwrap_or("?"),
        );
        md += &format!(
            "| {photos:.2} | {expect} | {capture} | {:.1} % | {:.1} % | {} | {} / {} | `{}` |\n",
            exact * 100.0,
            exact_clean * 100.0,
            overall["wrong_complete"],
            fmt(overall["joint_error_median_deg"].as_f64(), 3),
            fmt(overall["joint_error_p95_deg"].as_f64(), 3),
            dir.display()
        );
        runs.push(crate::plot::ViewsRun {
            series: format!("expect {expect}, {capture}"),
            photos,
            exact,
            exact_clean,
        });
    }
    std::fs::create_dir_all(&args.out)?;
    std::fs::write(args.out.join("views.md"), &md)?;
    println!("{md}");
    crate::plot::plot_views(&runs, &args.out.join("views.png"), &args.font)
        .map_err(|e| anyhow::anyhow!("no plot: {e}"))?;
    println!("written to {}", args.out.display());
    Ok(())
}
