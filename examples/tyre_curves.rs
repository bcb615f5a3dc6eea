//! Plots the curves of the authored tyres (`race_slick`, `fsae_slick`) into
//! `docs/tyre_curves.svg`: F_y(α) and F_x(κ) at 0.5, 1 and 1.5 × FNOMIN, and μ_y
//! against load. Run with `cargo run --example tyre_curves`; plain SVG, no plotting
//! dependency.

use std::fmt::Write as _;

use gripmap::model::tyre::curves::{Curves, curves};
use gripmap::setup::TyreModel;

const PANEL_W: f64 = 300.0;
const PANEL_H: f64 = 220.0;
const MARGIN: f64 = 45.0;
const COLOURS: [&str; 3] = ["#1f77b4", "#d62728", "#2ca02c"];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut svg = String::new();
    let ids = ["race_slick", "fsae_slick"];
    let width = 3.0 * (PANEL_W + MARGIN) + MARGIN;
    let height = ids.len() as f64 * (PANEL_H + 2.0 * MARGIN) + MARGIN;
    writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="11">"#
    )?;
    writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#)?;
    for (row, id) in ids.iter().enumerate() {
        let object: TyreModel =
            serde_json::from_value(serde_json::json!({"model": "magic_formula", "tir_id": id}))?;
        let tyre = object.build();
        let sweeps = tyre.default_sweeps();
        let f0 = sweeps.nominal_load;
        let c = curves(&tyre, &[0.5 * f0, f0, 1.5 * f0], sweeps);
        let top = MARGIN + row as f64 * (PANEL_H + 2.0 * MARGIN);
        panels(&mut svg, id, &c, top)?;
    }
    writeln!(svg, "</svg>")?;
    std::fs::write("docs/tyre_curves.svg", svg)?;
    println!("wrote docs/tyre_curves.svg");
    Ok(())
}

fn panels(svg: &mut String, id: &str, c: &Curves, top: f64) -> std::fmt::Result {
    let lateral: Vec<(String, Vec<(f64, f64)>)> = c
        .fy_alpha
        .iter()
        .map(|l| {
            (
                format!("{:.0} N", l.fz),
                l.alpha_deg
                    .iter()
                    .copied()
                    .zip(l.fy.iter().copied())
                    .collect(),
            )
        })
        .collect();
    let longitudinal: Vec<(String, Vec<(f64, f64)>)> = c
        .fx_kappa
        .iter()
        .map(|l| {
            (
                format!("{:.0} N", l.fz),
                l.kappa.iter().copied().zip(l.fx.iter().copied()).collect(),
            )
        })
        .collect();
    let mu = vec![(
        String::new(),
        c.mu_y_load
            .fz
            .iter()
            .copied()
            .zip(c.mu_y_load.mu_y.iter().copied())
            .collect(),
    )];
    let left = |k: f64| MARGIN + k * (PANEL_W + MARGIN);
    panel(
        svg,
        left(0.0),
        top,
        &format!("{id}: F_y (N) against α (deg)"),
        &lateral,
    )?;
    panel(
        svg,
        left(1.0),
        top,
        &format!("{id}: F_x (N) against κ"),
        &longitudinal,
    )?;
    panel(
        svg,
        left(2.0),
        top,
        &format!("{id}: peak μ_y against F_z (N)"),
        &mu,
    )
}

fn panel(
    svg: &mut String,
    x0: f64,
    y0: f64,
    title: &str,
    series: &[(String, Vec<(f64, f64)>)],
) -> std::fmt::Result {
    let points = series.iter().flat_map(|(_, p)| p.iter());
    let (mut xmin, mut xmax, mut ymin, mut ymax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in points {
        (xmin, xmax, ymin, ymax) = (xmin.min(x), xmax.max(x), ymin.min(y), ymax.max(y));
    }
    let sx = |x: f64| x0 + (x - xmin) / (xmax - xmin) * PANEL_W;
    let sy = |y: f64| y0 + PANEL_H - (y - ymin) / (ymax - ymin) * PANEL_H;
    writeln!(
        svg,
        r##"<rect x="{x0}" y="{y0}" width="{PANEL_W}" height="{PANEL_H}" fill="none" stroke="#888"/>"##
    )?;
    writeln!(svg, r#"<text x="{x0}" y="{}">{title}</text>"#, y0 - 6.0)?;
    for (x, anchor, label) in [(x0, "start", xmin), (x0 + PANEL_W, "end", xmax)] {
        writeln!(
            svg,
            r#"<text x="{x}" y="{}" text-anchor="{anchor}">{label:.3}</text>"#,
            y0 + PANEL_H + 14.0
        )?;
    }
    for (y, label) in [(y0 + PANEL_H, ymin), (y0 + 10.0, ymax)] {
        writeln!(
            svg,
            r#"<text x="{}" y="{y}" text-anchor="end">{label:.3}</text>"#,
            x0 - 3.0
        )?;
    }
    for (k, (name, p)) in series.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let path: Vec<String> = p
            .iter()
            .map(|&(x, y)| format!("{:.1},{:.1}", sx(x), sy(y)))
            .collect();
        writeln!(
            svg,
            r#"<polyline fill="none" stroke="{colour}" stroke-width="1.5" points="{}"/>"#,
            path.join(" ")
        )?;
        if !name.is_empty() {
            writeln!(
                svg,
                r#"<text x="{}" y="{}" fill="{colour}">{name}</text>"#,
                x0 + 6.0,
                y0 + 14.0 + 13.0 * k as f64
            )?;
        }
    }
    Ok(())
}
