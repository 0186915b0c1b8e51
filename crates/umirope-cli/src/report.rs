//! `umirope report`: what accuracy costs, per variant — time per step,
//! counted operations and SNES cycles, error against the f64 reference on
//! every asset scene, and swing energy kept — written as JSON, Markdown and
//! plots to `out/report/` in the current folder (or `--out`).
//!
//! ```text
//! cargo run --release -- report [--out DIR] [--quick]
//! cargo run --release -- report --plots-from docs/report/run-<unix>.json   # the plots again, measuring nothing
//! ```
//!
//! The figures are measured by [`umirope_harness::measure::report`] (its
//! module doc says what each one is), on the built-in scenes: the timed
//! scene is [`TIMED_SCENE`] (the scene of `benches/step.rs`); run it from a
//! release build. This module writes them: JSON, Markdown and plots.
//!
//! # Files
//!
//! - `run-<unix seconds>.json`: one per run, [`Report`] (schema below);
//! - `report.md`: [`markdown`] of the run;
//! - `pareto-time.svg`, `pareto-snes.svg`: error against ns per step and
//!   against SNES cycles, log axes, points labelled by variant, the Pareto
//!   front drawn;
//! - `amplitude.svg`: the swing's amplitude (°) over 10 periods at 30° and
//!   60° for Rigid, Arc and Rigid × 8 substeps, in 16.16.
//!
//! # JSON schema ([`SCHEMA`] = 2)
//!
//! ```text
//! {
//!   "schema": 2,
//!   "unix_time": u64, "build": "release" | "debug",
//!   "machine": { "cpu": str, "cores": u64, "rustc": str|null,
//!                "load_before": [f64; 3], "load_after": [f64; 3] },
//!   "timing": { "steps": u64, "iters": u64, "runs": u64, "scene": str },
//!   "scenes": [str],                      // asset scene files compared
//!   "variants": [{
//!     "variant": str,                     // as in benches/step.rs
//!     "kind": "baseline" | "variant" | "solve",
//!     "number": "f64" | "16.16", "metric": str, "recip": str, "solve": str,
//!     "ns_per_step": { "taut": f64, "slack": f64 },
//!     "ratio_to_plain_f64": f64,          // taut ns / the plain f64 step's
//!     "ops_per_side": OpCounts | null,    // mul_full, mul_half, mul_narrow, div, add,
//!                                         // shift, shift_bits, shift_cycles, cmp, clz,
//!                                         // lookup, sqrt_loop
//!     "ops_source": str,
//!     "snes_cycles": u64 | null,
//!     "errors": [{ "scene": str, "pos_max_exact_px": f64|null,
//!                  "pos_max_quantised_px": f64|null }],
//!     "energy_kept": { "deg30": f64|null, "deg60": f64|null }
//!   }],
//!   "amplitude": [{ "mode": str, "theta0_deg": f64,
//!                   "points": [[periods, degrees]] }]
//! }
//! ```
//!
//! `null` is a figure that does not exist (no ops for the f64 reference)
//! or a run that did not swing (no zero crossings to measure).

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use clap::Args;
use plotters::prelude::*;
use umirope_harness::counts;
use umirope_harness::measure::compare::sci;
pub use umirope_harness::measure::energy::AmplitudeSeries;
pub use umirope_harness::measure::report::{Report, Row, SCHEMA};
pub use umirope_harness::measure::timing::Options;

use crate::error::CliError;

/// The timed scene, one of the built-in scenes.
pub const TIMED_SCENE: &str = "pendulum_wide.ron";

/// `umirope report`'s arguments.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Where to write (default: out/report in the current folder).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Few timing samples and short comparisons: checks the pipeline, not the figures.
    #[arg(long)]
    pub quick: bool,
    /// Measure nothing: draw the plots again from a run's JSON, into
    /// `--out` (default: the JSON's folder).
    #[arg(long, value_name = "RUN.json", conflicts_with = "quick")]
    pub plots_from: Option<PathBuf>,
}

/// Measures everything ([`umirope_harness::measure::report::build`]): the
/// built-in [`TIMED_SCENE`] timed, every built-in scene
/// ([`crate::builtin::SCENES`]) that does not wrap compared.
///
/// # Errors
/// A built-in scene that does not load.
pub fn build(o: &Options) -> Result<Report, CliError> {
    let (_, timed) = crate::builtin::named(TIMED_SCENE)?;
    let mut scenes = Vec::new();
    for (name, _) in crate::builtin::SCENES {
        let (_, s) = crate::builtin::named(name)?;
        scenes.push(((*name).to_string(), s));
    }
    Ok(umirope_harness::measure::report::build(o, TIMED_SCENE, &timed, scenes))
}

// ---------------------------------------------------------------- output

fn fmt_opt(x: Option<f64>, f: impl Fn(f64) -> String) -> String {
    x.map_or_else(|| "–".into(), f)
}

fn pct(x: f64) -> String {
    format!("{:.1}%", x * 100.0)
}

/// The SNES paragraph: the cheapest 16.16 variant (by the cost model's
/// cycles) whose end error is under 1 px on every asset scene, where its
/// cycles go, and what the same counts would cost with narrower
/// multiplies (the cost model's 32×16 and 16×16 prices).
fn snes_budget(r: &Report) -> String {
    let best = r
        .variants
        .iter()
        .filter(|v| v.kind == "variant" && v.number == "16.16")
        .filter(|v| v.worst(false).is_some_and(|e| e < 1.0))
        .filter_map(|v| Some((v, v.snes_cycles?, v.ops_per_side?)))
        .min_by_key(|(_, c, _)| *c);
    let Some((v, total, o)) = best else { return String::new() };
    let muls = o.mul_full * counts::MUL_FULL + o.mul_half * counts::MUL_HALF + o.mul_narrow * counts::MUL_NARROW;
    let rest = total.saturating_sub(muls);
    format!(
        "\nSNES (cost model of `umirope_harness::counts`): the cheapest 16.16 variant under 1 px end error on every \
         asset scene is **{}**, {total} cycles a frame ({} rope(s) in a tenth of a 60 Hz frame): multiplies {muls} \
         ({} 32×32, {} 32×16, {} 16×16), everything else {rest} (shifts {}). The same operations with every \
         multiply 32×16 would cost {} cycles, with every multiply 16×16 {}.\n",
        v.variant,
        counts::ropes_per_tenth_frame(total),
        o.mul_full,
        o.mul_half,
        o.mul_narrow,
        o.shift_cycles,
        rest + o.muls() * counts::MUL_HALF,
        rest + o.muls() * counts::MUL_NARROW,
    )
}

/// The report as Markdown: the main table, then the errors per scene.
#[must_use]
pub fn markdown(r: &Report) -> String {
    let mut s = format!(
        "Run at unix time {} ({} build) on {} ({} cores), {}; load average {:.2} before, {:.2} after.\n\
         ns per step: median of {} samples of {} × {} steps on {}, each row timed in turn; × plain f64 is the taut \
         ns over the plain f64 step's (a minimal f64 step of the same physics, the benches' yardstick; criterion, \
         `cargo bench --bench step`, times them side by side and is the \
         authoritative timing). Ops and SNES cycles per side per frame. Error: max end-position error (px) against \
         the f64 Euclidean reference over the asset scenes ({}), exact / 16.16-quantised constants. Energy: kept \
         after 10 periods of a frictionless pendulum (L = 100 px, g = 0.25 px/frame²).\n\n",
        r.unix_time,
        r.build,
        r.machine.cpu,
        r.machine.cores,
        r.machine.rustc.as_deref().unwrap_or("rustc ?"),
        r.machine.load_before[0],
        r.machine.load_after[0],
        r.timing.runs,
        r.timing.iters,
        r.timing.steps,
        r.timing.scene,
        r.scenes.join(", "),
    );
    s += "| variant | solve | ns/step taut | ns/step slack | × plain f64 | muls/side | div | SNES cycles | err exact px | err quantised px | energy 30° | energy 60° |\n";
    s += "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for v in &r.variants {
        s += &format!(
            "| {} | {} | {:.2} | {:.2} | {:.2} | {} | {} | {} | {} | {} | {} | {} |\n",
            v.variant,
            v.solve,
            v.ns_per_step.taut,
            v.ns_per_step.slack,
            v.ratio_to_plain_f64,
            v.ops_per_side.map_or_else(|| "–".into(), |o| o.muls().to_string()),
            v.ops_per_side.map_or_else(|| "–".into(), |o| o.div.to_string()),
            v.snes_cycles.map_or_else(|| "–".into(), |c| c.to_string()),
            fmt_opt(v.worst(false), sci),
            fmt_opt(v.worst(true), sci),
            fmt_opt(v.energy_kept.deg30, pct),
            fmt_opt(v.energy_kept.deg60, pct),
        );
    }
    s += &snes_budget(r);
    s += "\nMax end-position error per scene (px), exact / quantised constants:\n\n| variant |";
    for n in &r.scenes {
        s += &format!(" {n} |");
    }
    s += "\n|---|";
    s += &"---:|".repeat(r.scenes.len());
    s += "\n";
    for v in &r.variants {
        s += &format!("| {} |", v.variant);
        for e in &v.errors {
            s += &format!(" {} / {} |", fmt_opt(e.pos_max_exact_px, sci), fmt_opt(e.pos_max_quantised_px, sci));
        }
        s += "\n";
    }
    s
}

/// The smallest error shown on a log axis; smaller errors (the f64 core's
/// rounding) are drawn at it, as a hollow ring with "≤ 1e-9" in the label.
pub const ERROR_FLOOR: f64 = 1e-9;

/// A short label for a plot point.
fn short(name: &str) -> String {
    name.trim_start_matches("16.16 ")
        .replace("magnitude exact sqrt + ", "exact+")
        .replace(" + int-table (source)", "+int")
        .replace(" + lut256+0", "")
        .replace("solve: ", "")
}

/// A point of a Pareto plot.
#[derive(Clone, Debug, PartialEq)]
struct ParetoPoint {
    /// Cost (ns or cycles).
    x: f64,
    /// Error, px, at least [`ERROR_FLOOR`].
    e: f64,
    /// Its label, with "≤ 1e-9" when clamped.
    label: String,
    /// The error was below [`ERROR_FLOOR`] and is drawn at it.
    clamped: bool,
}

/// The Pareto plots' points: rows with a figure for `x`.
fn pareto_points(r: &Report, x: impl Fn(&Row) -> Option<f64>) -> Vec<ParetoPoint> {
    r.variants
        .iter()
        .filter(|v| v.kind == "variant")
        .filter_map(|v| {
            let e = v.worst(false)?;
            let x = x(v)?;
            (x.is_finite() && x > 0.0 && e.is_finite()).then(|| {
                let clamped = e < ERROR_FLOOR;
                let mut label = short(&v.variant);
                if clamped {
                    label.push_str(" (error ≤ 1e-9)");
                }
                ParetoPoint { x, e: e.max(ERROR_FLOOR), label, clamped }
            })
        })
        .collect()
}

/// The Pareto front of `(x, error)`: no other point is both cheaper and
/// more accurate; sorted by x.
fn front(points: &[ParetoPoint]) -> Vec<(f64, f64)> {
    let mut p: Vec<(f64, f64)> = points.iter().map(|q| (q.x, q.e)).collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for q in p {
        if out.last().is_none_or(|l| q.1 < l.1) {
            out.push(q);
        }
    }
    out
}

/// A pixel box `[x0, x1) × [y0, y1)` of the plot.
type PxBox = (i32, i32, i32, i32);

fn overlaps(a: PxBox, b: PxBox) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// The width a label of the plots' 11 px sans-serif takes at most, px:
/// 7 px a character (the font's widest lowercase and digits are under 7).
const LABEL_CHAR_PX: i32 = 7;
/// A label's height, px.
const LABEL_H: i32 = 13;
/// A point marker's half size, px.
const MARKER_R: i32 = 4;

/// Where each label goes, as its top-left offset from its point: the first
/// of the candidate places, right of the point then left of it, at
/// widening heights, whose box lies inside `area` (the plotting area, so
/// never on the title or the axes) and overlaps no earlier label, no
/// point's marker and nothing in `keep_out` (the legend). `None` for a
/// label with no such place (the test asserts there is none).
fn labels(points: &[ParetoPoint], pixel: &[(i32, i32)], area: PxBox, keep_out: &[PxBox]) -> Vec<Option<PxBox>> {
    let markers: Vec<PxBox> =
        pixel.iter().map(|&(x, y)| (x - MARKER_R, y - MARKER_R, x + MARKER_R + 1, y + MARKER_R + 1)).collect();
    let mut taken: Vec<PxBox> = keep_out.to_vec();
    let mut out = Vec::with_capacity(points.len());
    for (p, &(px, py)) in points.iter().zip(pixel) {
        let w = i32::try_from(p.label.chars().count()).unwrap_or(40) * LABEL_CHAR_PX;
        let mut candidates = Vec::new();
        // beside the point first, then further up and down, right then left
        for k in 0..12 {
            for dy in [-6 - 13 * k, -6 + 13 * k] {
                candidates.push((px + 8, py + dy));
                candidates.push((px - 8 - w, py + dy));
            }
        }
        let place = candidates.into_iter().map(|(x, y)| (x, y, x + w, y + LABEL_H)).find(|&b| {
            b.0 >= area.0
                && b.1 >= area.1
                && b.2 <= area.2
                && b.3 <= area.3
                && !taken.iter().any(|&t| overlaps(b, t))
                && !markers.iter().any(|&m| overlaps(b, m))
        });
        if let Some(b) = place {
            taken.push(b);
        }
        out.push(place);
    }
    out
}

fn plot_err(e: impl std::fmt::Display) -> io::Error {
    io::Error::other(e.to_string())
}

/// An error-against-cost plot as SVG text, and its labels' boxes (px) with
/// the plotting area they must lie in.
fn pareto_layout(
    title: &str,
    x_label: &str,
    points: &[ParetoPoint],
    vline: Option<(f64, &str)>,
) -> io::Result<(String, Vec<Option<PxBox>>, PxBox)> {
    let mut svg = String::new();
    let boxes;
    let area_box;
    {
        let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let (mut x0, mut x1) = points.iter().fold((f64::INFINITY, 0.0f64), |(a, b), p| (a.min(p.x), b.max(p.x)));
        if let Some((x, _)) = vline {
            x0 = x0.min(x);
            x1 = x1.max(x);
        }
        let (y0, y1) = points.iter().fold((f64::INFINITY, 0.0f64), |(a, b), p| (a.min(p.e), b.max(p.e)));
        // room left and right for labels, and above for the legend
        let (x0, x1) = if x0.is_finite() { (x0 / 2.0, x1 * 2.0) } else { (1.0, 10.0) };
        let (y0, y1) = if y0.is_finite() { (y0 / 3.0, y1 * 30.0) } else { (ERROR_FLOOR, 1.0) };
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc("max end-position error, px (log)")
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .x_label_formatter(&|x| format!("{x:.0}"))
            .draw()
            .map_err(plot_err)?;
        let mut legend: Vec<String> = Vec::new();
        if let Some((x, label)) = vline {
            chart
                .draw_series(LineSeries::new([(x, y0), (x, y1)], MAGENTA.stroke_width(2)))
                .map_err(plot_err)?
                .label(label.to_string())
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], MAGENTA.stroke_width(2)));
            legend.push(label.to_string());
        }
        chart
            .draw_series(LineSeries::new(front(points), RED.stroke_width(2)))
            .map_err(plot_err)?
            .label("Pareto front")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED.stroke_width(2)));
        legend.push("Pareto front".into());
        if points.iter().any(|p| p.clamped) {
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                .map_err(plot_err)?
                .label(format!("error below {ERROR_FLOOR:.0e} px, drawn at it"))
                .legend(|(x, y)| Circle::new((x + 10, y), MARKER_R, BLUE.stroke_width(2)));
            legend.push(format!("error below {ERROR_FLOOR:.0e} px, drawn at it"));
        }
        let (xr, yr) = chart.plotting_area().get_pixel_range();
        area_box = (xr.start, yr.start, xr.end, yr.end);
        // the legend in the upper right corner: 20 px a row, the sample and
        // the text, a margin round it (as plotters draws it, rounded up)
        let widest = legend.iter().map(|l| l.chars().count()).max().unwrap_or(0);
        let lw = 50 + LABEL_CHAR_PX * i32::try_from(widest).unwrap_or(60);
        let lh = 20 * i32::try_from(legend.len()).unwrap_or(4) + 20;
        let legend_box = (area_box.2 - lw, area_box.1, area_box.2, area_box.1 + lh);
        // the vertical line is no place for a label either
        let mut keep_out = vec![legend_box];
        if let Some((x, _)) = vline {
            let (vx, _) = chart.backend_coord(&(x, y0));
            keep_out.push((vx - 2, area_box.1, vx + 3, area_box.3));
        }
        let pixel: Vec<(i32, i32)> = points.iter().map(|p| chart.backend_coord(&(p.x, p.e))).collect();
        boxes = labels(points, &pixel, area_box, &keep_out);
        chart
            .draw_series(points.iter().zip(&pixel).zip(&boxes).map(|((p, &(px, py)), b)| {
                let marker = if p.clamped {
                    Circle::new((0, 0), MARKER_R, BLUE.stroke_width(2))
                } else {
                    Circle::new((0, 0), MARKER_R, BLUE.filled())
                };
                // a label with no free place is drawn right of its point (never, as tested)
                let off = b.map_or((8, -6), |b| (b.0 - px, b.1 - py));
                // a label moved off its point's row is tied to it by a thin grey line
                let w = b.map_or(0, |b| b.2 - b.0);
                let end = if off.0 > 0 { (off.0 - 1, off.1 + 6) } else { (off.0 + w + 1, off.1 + 6) };
                let leader = if off.1 == -6 { vec![(0, 0)] } else { vec![(0, 0), end] };
                EmptyElement::at((p.x, p.e))
                    + PathElement::new(leader, RGBColor(150, 150, 150).stroke_width(1))
                    + marker
                    + Text::new(p.label.clone(), off, ("sans-serif", 11))
            }))
            .map_err(plot_err)?;
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(plot_err)?;
        root.present().map_err(plot_err)?;
    }
    Ok((svg, boxes, area_box))
}

fn pareto_time_points(r: &Report) -> (Vec<ParetoPoint>, Option<(f64, String)>) {
    let pts = pareto_points(r, |v| (v.variant != "f64 reference").then_some(v.ns_per_step.taut));
    let ref_ns = r.variants.iter().find(|v| v.variant == "f64 reference").map(|v| v.ns_per_step.taut);
    let vline =
        ref_ns.filter(|n| n.is_finite() && *n > 0.0).map(|n| (n, format!("f64 reference: {n:.1} ns (error 0)")));
    (pts, vline)
}

const PARETO_TIME: (&str, &str) =
    ("Accuracy against time: every variant on the asset scenes", "ns per step, taut (log)");
const PARETO_SNES: (&str, &str) = ("Accuracy against estimated SNES cost", "SNES CPU cycles per side per frame (log)");

/// `pareto-time.svg`: error against measured ns per step (taut).
///
/// # Errors
/// Plotting failed.
pub fn pareto_time_svg(r: &Report) -> io::Result<String> {
    let (pts, vline) = pareto_time_points(r);
    let (title, x) = PARETO_TIME;
    Ok(pareto_layout(title, x, &pts, vline.as_ref().map(|(n, l)| (*n, l.as_str())))?.0)
}

/// `pareto-snes.svg`: error against estimated SNES cycles per side.
///
/// # Errors
/// Plotting failed.
pub fn pareto_snes_svg(r: &Report) -> io::Result<String> {
    let pts = pareto_points(r, |v| v.snes_cycles.map(|c| c as f64));
    let (title, x) = PARETO_SNES;
    Ok(pareto_layout(title, x, &pts, None)?.0)
}

/// The amplitude plot's series name: mode and release angle.
fn amplitude_name(s: &AmplitudeSeries) -> String {
    format!("{}, from {:.0}°", s.mode, s.theta0_deg)
}

/// `amplitude.svg`: the swing's amplitude over 10 periods per solve mode,
/// each release angle its own legend entry (30°: solid, round markers;
/// 60°: the colour lighter, square markers).
///
/// # Errors
/// Plotting failed.
pub fn amplitude_svg(r: &Report) -> io::Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption("Swing amplitude, 16.16, friction off (L = 100 px, g = 0.25 px/frame²)", ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(55)
            // room above the 60° swings for the legend
            .build_cartesian_2d(0.0..10.0, 0.0..82.0)
            .map_err(plot_err)?;
        chart.configure_mesh().x_desc("time, periods").y_desc("amplitude, degrees").draw().map_err(plot_err)?;
        let colour = |mode: &str| match mode {
            "Rigid" => RED,
            "Arc" => BLUE,
            _ => GREEN,
        };
        for s in &r.amplitude {
            let base = colour(&s.mode);
            let high = s.theta0_deg > 45.0;
            // the 60° swings lighter, with squares: told apart in the legend too
            let c = if high { base.mix(0.45) } else { base.mix(1.0) };
            let pts: Vec<(f64, f64)> = s.points.iter().map(|p| (p[0], p[1])).collect();
            let series = chart.draw_series(LineSeries::new(pts.clone(), c.stroke_width(2))).map_err(plot_err)?;
            if high {
                series.label(amplitude_name(s)).legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new([(0, 0), (20, 0)], c.stroke_width(2))
                        + Rectangle::new([(7, -3), (13, 3)], c.filled())
                });
                chart
                    .draw_series(
                        pts.iter().map(|&p| EmptyElement::at(p) + Rectangle::new([(-2, -2), (2, 2)], c.filled())),
                    )
                    .map_err(plot_err)?;
            } else {
                series.label(amplitude_name(s)).legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new([(0, 0), (20, 0)], c.stroke_width(2))
                        + Circle::new((10, 0), 3, c.filled())
                });
                chart.draw_series(pts.iter().map(|&p| Circle::new(p, 2, c.filled()))).map_err(plot_err)?;
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(plot_err)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// The files of one run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Written {
    /// `run-<unix>.json`.
    pub json: PathBuf,
    /// `report.md`.
    pub markdown: PathBuf,
    /// The SVGs.
    pub plots: Vec<PathBuf>,
}

/// Writes `r` into `dir` (created if missing).
///
/// # Errors
/// A file that cannot be written, or a plot that fails.
pub fn write(r: &Report, dir: &Path) -> Result<Written, CliError> {
    let fail = |path: &Path| {
        let path = path.to_path_buf();
        move |error| CliError::Write { path, error }
    };
    fs::create_dir_all(dir).map_err(fail(dir))?;
    let json = dir.join(format!("run-{}.json", r.unix_time));
    let text = serde_json::to_string_pretty(r).map_err(|e| CliError::Write { path: json.clone(), error: e.into() })?;
    fs::write(&json, text + "\n").map_err(fail(&json))?;
    let markdown_path = dir.join("report.md");
    fs::write(&markdown_path, markdown(r)).map_err(fail(&markdown_path))?;
    let plots = write_plots(r, dir)?;
    Ok(Written { json, markdown: markdown_path, plots })
}

/// Writes `r`'s three plots into `dir` (which exists); returns their paths.
///
/// # Errors
/// A plot that fails or cannot be written.
pub fn write_plots(r: &Report, dir: &Path) -> Result<Vec<PathBuf>, CliError> {
    let mut plots = Vec::new();
    for (name, svg) in [
        ("pareto-time.svg", pareto_time_svg(r)),
        ("pareto-snes.svg", pareto_snes_svg(r)),
        ("amplitude.svg", amplitude_svg(r)),
    ] {
        let p = dir.join(name);
        let svg = svg.map_err(|error| CliError::Write { path: p.clone(), error })?;
        fs::write(&p, svg).map_err(|error| CliError::Write { path: p.clone(), error })?;
        plots.push(p);
    }
    Ok(plots)
}

/// A run's JSON read back ([`Report`], schema [`SCHEMA`]).
///
/// # Errors
/// The file cannot be read, is not a report, or is of another schema.
pub fn read_run(path: &Path) -> Result<Report, CliError> {
    let bad = |reason: String| CliError::Output { flag: "--plots-from", path: path.to_path_buf(), reason };
    let text = fs::read_to_string(path).map_err(|e| bad(e.to_string()))?;
    let r: Report = serde_json::from_str(&text).map_err(|e| bad(format!("not a report run: {e}")))?;
    if r.schema != SCHEMA {
        return Err(bad(format!("schema {} (this build reads schema {SCHEMA})", r.schema)));
    }
    Ok(r)
}

/// `umirope report`: measure, write, print the table and where it went.
///
/// # Errors
/// As [`build`] and [`write`](fn@write).
pub fn main(a: &ReportArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if let Some(run) = &a.plots_from {
        let r = read_run(run)?;
        let dir = a.out.clone().unwrap_or_else(|| run.parent().map_or_else(PathBuf::new, Path::to_path_buf));
        let dir = if dir.as_os_str().is_empty() { PathBuf::from(".") } else { dir };
        fs::create_dir_all(&dir).map_err(|error| CliError::Write { path: dir.clone(), error })?;
        for p in write_plots(&r, &dir)? {
            let _ = writeln!(out, "wrote {}", p.display());
        }
        return Ok(());
    }
    let o = if a.quick { Options::quick() } else { Options::full() };
    if cfg!(debug_assertions) {
        let _ = writeln!(out, "note: a debug build — the timings mean nothing; use `cargo run --release`");
    }
    let r = build(&o)?;
    // the current folder's, never the checkout the binary was built in
    let dir = a.out.clone().unwrap_or_else(|| PathBuf::from("out").join("report"));
    let w = write(&r, &dir)?;
    let _ = write!(out, "{}", markdown(&r));
    let _ = writeln!(out, "\nwrote {}\nwrote {}", w.json.display(), w.markdown.display());
    for p in &w.plots {
        let _ = writeln!(out, "wrote {}", p.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One quick run, shared by the tests.
    fn quick() -> &'static Report {
        static R: std::sync::OnceLock<Report> = std::sync::OnceLock::new();
        R.get_or_init(|| build(&Options::quick()).unwrap_or_else(|e| panic!("{e}")))
    }

    /// The JSON has the documented shape, for every row.
    #[test]
    fn the_json_has_the_documented_shape() {
        let r = quick();
        let v: serde_json::Value = serde_json::to_value(r).unwrap();
        assert_eq!(v["schema"], SCHEMA);
        for k in ["unix_time", "build", "machine", "timing", "scenes", "variants", "amplitude"] {
            assert!(!v[k].is_null(), "{k} missing");
        }
        for k in ["cpu", "cores", "load_before", "load_after"] {
            assert!(!v["machine"][k].is_null(), "machine.{k} missing");
        }
        let scenes = v["scenes"].as_array().unwrap();
        assert!(scenes.iter().any(|s| s == "pendulum_wide.ron"), "{scenes:?}");
        let rows = v["variants"].as_array().unwrap();
        // the plain f64 step, the f64 reference, the core in f64, every
        // row of the variant table, and 4 solve modes
        assert_eq!(rows.len(), 3 + umirope::Variant::ALL.len() + 4);
        for row in rows {
            let name = row["variant"].as_str().unwrap();
            assert!(row["ns_per_step"]["taut"].as_f64().is_some_and(|x| x > 0.0), "{name}");
            assert!(row["ns_per_step"]["slack"].as_f64().is_some_and(|x| x > 0.0), "{name}");
            assert!(row["ratio_to_plain_f64"].is_number(), "{name}");
            assert_eq!(row["errors"].as_array().unwrap().len(), scenes.len(), "{name}");
            for e in row["errors"].as_array().unwrap() {
                assert!(e["scene"].is_string() && e.get("pos_max_exact_px").is_some());
                assert!(e.get("pos_max_quantised_px").is_some());
            }
            assert!(row["energy_kept"].get("deg30").is_some() && row["energy_kept"].get("deg60").is_some());
            if name == "f64 reference" || name == "plain f64" {
                assert!(row["ops_per_side"].is_null() && row["snes_cycles"].is_null());
            } else {
                for k in ["mul_full", "mul_half", "mul_narrow", "div", "add", "shift", "cmp", "lookup", "sqrt_loop"] {
                    assert!(row["ops_per_side"][k].is_u64(), "{name}: ops_per_side.{k}");
                }
                assert!(row["snes_cycles"].is_u64(), "{name}");
            }
        }
        assert_eq!(v["amplitude"].as_array().unwrap().len(), 6);
        // and it reads back
        let text = serde_json::to_string(r).unwrap();
        let back: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back["variants"].as_array().map(Vec::len), Some(rows.len()));
    }

    /// The figures the report exists to show are sane even in a quick run:
    /// the f64 core follows the reference, 16.16 has no divide, Arc keeps
    /// the swing and Rigid bleeds it.
    #[test]
    fn the_figures_are_sane() {
        let r = quick();
        let row = |n: &str| r.variants.iter().find(|v| v.variant == n).unwrap_or_else(|| panic!("{n}"));
        assert!(row("f64 core").worst(false).unwrap() < 1e-6);
        assert_eq!(row("16.16 rsqrt256+1").ops_per_side.unwrap().div, 0);
        assert!(row("solve: Arc").energy_kept.deg30.unwrap() > 0.95);
        assert!(row("solve: Rigid").energy_kept.deg30.unwrap() < 0.10);
        let amp = &r.amplitude[0];
        // a turning point every half period, from the release at 30°
        assert!(amp.points.len() >= 20, "{amp:?}");
        assert!(amp.points[0][0] == 0.0 && (amp.points[0][1] - 30.0).abs() < 1e-9, "{amp:?}");
    }

    #[test]
    fn the_markdown_has_a_row_per_variant_and_the_plots_are_svg() {
        let r = quick();
        let md = markdown(r);
        let table: Vec<&str> = md.lines().filter(|l| l.starts_with("| ")).collect();
        // two tables, each with a header and one row per variant
        assert_eq!(table.len(), 2 * (1 + r.variants.len()), "{md}");
        for svg in [pareto_time_svg(r).unwrap(), pareto_snes_svg(r).unwrap(), amplitude_svg(r).unwrap()] {
            assert!(svg.starts_with("<svg") && svg.contains("</svg>"), "{}", &svg[..svg.len().min(200)]);
        }
    }

    /// The committed run the docs' plots are drawn from.
    fn docs_run() -> Report {
        let dir = umirope_harness::scene::workspace_root().join("docs/report");
        let mut runs: Vec<PathBuf> = fs::read_dir(&dir)
            .expect("docs/report")
            .map(|e| e.expect("entry").path())
            .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("run-")))
            .collect();
        runs.sort();
        read_run(runs.last().expect("a run in docs/report")).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Every point label of both Pareto plots has a place inside the
    /// plotting area (so off the title and the axes), clear of every other
    /// label, every marker and the legend, on the docs' run (a quick run's
    /// timings move with the machine's load: its points are no fixed case).
    #[test]
    fn pareto_labels_overprint_nothing() {
        for r in [&docs_run()] {
            let (pts, vline) = pareto_time_points(r);
            let time = pareto_layout(PARETO_TIME.0, PARETO_TIME.1, &pts, vline.as_ref().map(|(n, l)| (*n, l.as_str())));
            let snes_pts = pareto_points(r, |v| v.snes_cycles.map(|c| c as f64));
            let snes = pareto_layout(PARETO_SNES.0, PARETO_SNES.1, &snes_pts, None);
            for ((_, boxes, area), pts) in [(time.unwrap(), &pts), (snes.unwrap(), &snes_pts)] {
                assert!(pts.len() >= 10, "{} points", pts.len());
                let placed: Vec<PxBox> = boxes
                    .iter()
                    .zip(pts)
                    .map(|(b, p)| b.unwrap_or_else(|| panic!("no free place for {:?}", p.label)))
                    .collect();
                for (i, &a) in placed.iter().enumerate() {
                    assert!(a.0 >= area.0 && a.1 >= area.1 && a.2 <= area.2 && a.3 <= area.3, "{a:?} outside {area:?}");
                    for &b in &placed[..i] {
                        assert!(!overlaps(a, b), "{a:?} on {b:?}");
                    }
                }
            }
        }
    }

    /// An error under the log axis' floor is drawn at it, and says so: its
    /// label and a hollow marker, explained in the legend.
    #[test]
    fn a_clamped_error_is_marked_as_clamped() {
        let r = docs_run();
        let pts = pareto_time_points(&r).0;
        let core = pts.iter().find(|p| p.label.starts_with("f64 core")).expect("the f64 core");
        assert!(core.clamped && core.e == ERROR_FLOOR, "{core:?}");
        assert!(core.label.contains("≤ 1e-9"), "{}", core.label);
        assert!(pts.iter().filter(|p| p.clamped).all(|p| p.label.contains("≤ 1e-9")));
        assert!(pts.iter().filter(|p| !p.clamped).all(|p| !p.label.contains("≤")));
        let svg = pareto_time_svg(&r).unwrap();
        assert!(svg.contains("f64 core (error ≤ 1e-9)") && svg.contains("drawn at it"), "the label and the legend");
    }

    /// The amplitude legend names each swing's mode and its release angle.
    #[test]
    fn the_amplitude_legend_tells_30_from_60_degrees() {
        let svg = amplitude_svg(&docs_run()).unwrap();
        for mode in ["Rigid", "Arc", "Rigid ×8 substeps"] {
            for deg in [30, 60] {
                assert!(svg.contains(&format!("{mode}, from {deg}°")), "{mode} {deg}°");
            }
        }
    }

    #[test]
    fn the_pareto_front_keeps_only_undominated_points() {
        let p = |x: f64, e: f64| ParetoPoint { x, e, label: String::new(), clamped: false };
        let f = front(&[p(1.0, 10.0), p(2.0, 5.0), p(3.0, 7.0), p(4.0, 1.0), p(0.5, 20.0)]);
        assert_eq!(f, vec![(0.5, 20.0), (1.0, 10.0), (2.0, 5.0), (4.0, 1.0)]);
    }

    #[test]
    fn writes_every_file() {
        let r = quick();
        let dir = std::env::temp_dir().join(format!("umirope-report-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        let w = write(r, &dir).unwrap();
        let json: serde_json::Value = serde_json::from_str(&fs::read_to_string(&w.json).unwrap()).unwrap();
        assert_eq!(json["schema"], SCHEMA);
        assert!(fs::read_to_string(&w.markdown).unwrap().contains("| variant |"));
        assert_eq!(w.plots.len(), 3);
        let _ = fs::remove_dir_all(&dir);
    }
}
