//! A plain SVG plot of a table over time, one small panel per column, for the documentation
//! page: enough to see what a reference case does without any plotting package.

use super::cross_check::Table;
use std::fmt::Write as _;

const COLUMNS: usize = 2;
const PANEL_W: f64 = 360.0;
const PANEL_H: f64 = 120.0;
const MARGIN: f64 = 14.0;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn short(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() >= 1e5 || x.abs() < 1e-3 {
        format!("{x:.3e}")
    } else {
        format!("{:.4}", x).trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// The SVG document: `title` on top, then the columns after time, in order.
pub fn svg(table: &Table, title: &str) -> String {
    let n = table.names.len().saturating_sub(1);
    let rows = n.div_ceil(COLUMNS);
    // the title in lines of at most about 110 characters, broken between words
    let mut lines = vec![String::new()];
    for word in title.split_whitespace() {
        let last = lines.last_mut().expect("one line at least");
        if !last.is_empty() && last.len() + word.len() > 110 {
            lines.push(word.to_string());
        } else {
            if !last.is_empty() {
                last.push(' ');
            }
            last.push_str(word);
        }
    }
    let top = 14.0 * lines.len() as f64 + 14.0;
    let (w, h) = (COLUMNS as f64 * PANEL_W, top + rows as f64 * PANEL_H);
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
         font-family=\"sans-serif\" font-size=\"10\">\n"
    );
    for (i, line) in lines.iter().enumerate() {
        let _ = writeln!(s, "<text x=\"4\" y=\"{}\" font-size=\"11\">{}</text>", 14 * (i + 1), escape(line));
    }
    let time: Vec<f64> = table.column(0).collect();
    let (t0, t1) = (time.first().copied().unwrap_or(0.0), time.last().copied().unwrap_or(1.0));
    for k in 1..=n {
        let (col, row) = ((k - 1) % COLUMNS, (k - 1) / COLUMNS);
        let (x0, y0) = (col as f64 * PANEL_W + MARGIN * 3.0, top + row as f64 * PANEL_H + MARGIN);
        let (pw, ph) = (PANEL_W - MARGIN * 4.0, PANEL_H - MARGIN * 3.0);
        let y: Vec<f64> = table.column(k).collect();
        let lo = y.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = y.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let span = if hi > lo { hi - lo } else { 1.0 };
        let px = |t: f64| x0 + pw * (t - t0) / (t1 - t0).max(f64::MIN_POSITIVE);
        let py = |v: f64| y0 + ph - ph * (v - lo) / span;
        // One pixel column keeps its first, lowest, highest and last value: the shape survives,
        // the file stays small.
        let mut points = String::new();
        let mut bucket: Vec<(f64, f64)> = Vec::new();
        let flush = |b: &mut Vec<(f64, f64)>, points: &mut String| {
            if b.is_empty() {
                return;
            }
            let lo_i = (0..b.len()).min_by(|&i, &j| b[i].1.total_cmp(&b[j].1)).unwrap_or(0);
            let hi_i = (0..b.len()).max_by(|&i, &j| b[i].1.total_cmp(&b[j].1)).unwrap_or(0);
            let mut keep = vec![0, lo_i, hi_i, b.len() - 1];
            keep.sort_unstable();
            keep.dedup();
            for i in keep {
                let _ = write!(points, "{:.1},{:.1} ", px(b[i].0), py(b[i].1));
            }
            b.clear();
        };
        let mut pixel = f64::NAN;
        for (&t, &v) in time.iter().zip(&y) {
            let p = px(t).floor();
            if p != pixel {
                flush(&mut bucket, &mut points);
                pixel = p;
            }
            bucket.push((t, v));
        }
        flush(&mut bucket, &mut points);
        let _ = write!(
            s,
            "<rect x=\"{x0}\" y=\"{y0}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"#999\"/>\n\
             <text x=\"{x0}\" y=\"{:.1}\">{}</text>\n\
             <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>\n\
             <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>\n\
             <text x=\"{x0}\" y=\"{:.1}\">{} s</text>\n\
             <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{} s</text>\n\
             <polyline fill=\"none\" stroke=\"#1f5fa8\" stroke-width=\"1\" points=\"{}\"/>\n",
            y0 - 3.0,
            escape(&table.names[k]),
            x0 - 2.0,
            y0 + 8.0,
            short(hi),
            x0 - 2.0,
            y0 + ph,
            short(lo),
            y0 + ph + 11.0,
            short(t0),
            x0 + pw,
            y0 + ph + 11.0,
            short(t1),
            points.trim_end()
        );
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_panel_per_output_and_few_points_per_pixel() {
        let rows = (0..20_000).map(|k| vec![k as f64 * 0.01, (k as f64 * 0.01).sin(), k as f64]).collect();
        let t = Table { names: vec!["time".into(), "a".into(), "b<c".into()], rows };
        let s = svg(&t, "test");
        assert_eq!(s.matches("<polyline").count(), 2);
        assert!(s.contains("b&lt;c"));
        let points = s.split("points=\"").skip(1).map(|p| p.split('"').next().unwrap().split(' ').count());
        for p in points {
            assert!(p <= 4 * 300 + 4, "{p} points");
        }
    }
}
