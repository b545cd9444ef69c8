//! Minimal SVG document builder for engineering drawings in millimetres (no dependency).
//!
//! World coordinates are mm with Y up (the sagittal X-Z plane of the global frame, say);
//! the builder flips Y itself, so text stays upright. One SVG user unit = 1 mm of paper
//! at scale 1 (`width`/`height` are written in mm).

use std::fmt::Write;

/// Text anchor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    Start,
    Middle,
    End,
}

/// Stroke, fill and font of one element.
#[derive(Debug, Clone, PartialEq)]
pub struct Style {
    /// Stroke colour (`"black"`, `"#1f77b4"`, `"none"`).
    pub stroke: String,
    /// Stroke width, user units (mm).
    pub stroke_width: f64,
    /// Fill colour or `"none"`.
    pub fill: String,
    /// Dash pattern (`"2 1"`), empty for solid.
    pub dash: String,
    /// Font size for text, user units.
    pub font_size: f64,
    /// Text anchor.
    pub anchor: Anchor,
    /// Opacity 0..1.
    pub opacity: f64,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            stroke: "black".into(),
            stroke_width: 0.35,
            fill: "none".into(),
            dash: String::new(),
            font_size: 3.5,
            anchor: Anchor::Start,
            opacity: 1.0,
        }
    }
}

impl Style {
    /// A stroked line of `color` and `width`.
    pub fn line(color: &str, width: f64) -> Style {
        Style {
            stroke: color.into(),
            stroke_width: width,
            ..Style::default()
        }
    }
    /// A filled shape with no outline.
    pub fn filled(color: &str) -> Style {
        Style {
            stroke: "none".into(),
            fill: color.into(),
            ..Style::default()
        }
    }
    /// Text of `size` with `anchor`.
    pub fn text(size: f64, anchor: Anchor) -> Style {
        Style {
            stroke: "none".into(),
            fill: "black".into(),
            font_size: size,
            anchor,
            ..Style::default()
        }
    }
    /// This style dashed.
    pub fn dashed(mut self, pattern: &str) -> Style {
        self.dash = pattern.into();
        self
    }
    /// This style with a fill.
    pub fn with_fill(mut self, fill: &str) -> Style {
        self.fill = fill.into();
        self
    }

    fn attrs(&self) -> String {
        let mut s = format!(
            r#"stroke="{}" stroke-width="{}" fill="{}""#,
            escape(&self.stroke),
            num(self.stroke_width),
            escape(&self.fill)
        );
        if !self.dash.is_empty() {
            let _ = write!(s, r#" stroke-dasharray="{}""#, escape(&self.dash));
        }
        if self.opacity < 1.0 {
            let _ = write!(s, r#" opacity="{}""#, num(self.opacity));
        }
        s
    }

    fn text_attrs(&self) -> String {
        let anchor = match self.anchor {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        };
        format!(
            r#"font-family="sans-serif" font-size="{}" text-anchor="{anchor}" fill="{}""#,
            num(self.font_size),
            escape(&self.fill)
        )
    }
}

/// An SVG document under construction.
#[derive(Debug, Clone)]
pub struct Svg {
    body: String,
    open_groups: usize,
    view: [f64; 4],
    /// Label font size, user units: 1.2% of the larger drawing side (at least 3 mm), so
    /// labels stay readable whether the drawing spans 100 mm or 2 m.
    font: f64,
}

impl Svg {
    /// A drawing of the world box `min_mm`..`max_mm` (x right, y up) with `margin_mm` around.
    pub fn new(min_mm: [f64; 2], max_mm: [f64; 2], margin_mm: f64) -> Svg {
        let w = (max_mm[0] - min_mm[0]).abs() + 2.0 * margin_mm;
        let h = (max_mm[1] - min_mm[1]).abs() + 2.0 * margin_mm;
        let x0 = min_mm[0].min(max_mm[0]) - margin_mm;
        let y0 = -(min_mm[1].max(max_mm[1]) + margin_mm);
        Svg {
            body: String::new(),
            open_groups: 0,
            view: [x0, y0, w.max(1e-9), h.max(1e-9)],
            font: (0.012 * w.max(h)).max(3.0),
        }
    }

    /// The label font size of this drawing (user units, mm).
    pub fn font_mm(&self) -> f64 {
        self.font
    }

    /// World point (y up) -> SVG user point (y down).
    fn p(&self, a: [f64; 2]) -> (f64, f64) {
        (a[0], -a[1])
    }

    fn points_attr(&self, pts: &[[f64; 2]]) -> String {
        let mut s = String::new();
        for (i, &q) in pts.iter().enumerate() {
            let (x, y) = self.p(q);
            if i > 0 {
                s.push(' ');
            }
            let _ = write!(s, "{},{}", num(x), num(y));
        }
        s
    }

    /// An open polyline through `points`.
    pub fn polyline(&mut self, points: &[[f64; 2]], style: &Style) {
        let pts = self.points_attr(points);
        let _ = writeln!(self.body, r#"<polyline points="{pts}" {}/>"#, style.attrs());
    }

    /// A closed polygon.
    pub fn polygon(&mut self, points: &[[f64; 2]], style: &Style) {
        let pts = self.points_attr(points);
        let _ = writeln!(self.body, r#"<polygon points="{pts}" {}/>"#, style.attrs());
    }

    /// A straight segment a-b.
    pub fn line(&mut self, a: [f64; 2], b: [f64; 2], style: &Style) {
        let ((x1, y1), (x2, y2)) = (self.p(a), self.p(b));
        let _ = writeln!(
            self.body,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}" {}/>"#,
            num(x1),
            num(y1),
            num(x2),
            num(y2),
            style.attrs()
        );
    }

    /// A circle of `radius_mm` about `centre`.
    pub fn circle(&mut self, centre: [f64; 2], radius_mm: f64, style: &Style) {
        let (x, y) = self.p(centre);
        let _ = writeln!(
            self.body,
            r#"<circle cx="{}" cy="{}" r="{}" {}/>"#,
            num(x),
            num(y),
            num(radius_mm.abs()),
            style.attrs()
        );
    }

    /// Text at `at` (escaped).
    pub fn text(&mut self, at: [f64; 2], text: &str, style: &Style) {
        let (x, y) = self.p(at);
        let _ = writeln!(
            self.body,
            r#"<text x="{}" y="{}" {}>{}</text>"#,
            num(x),
            num(y),
            style.text_attrs(),
            escape(text)
        );
    }

    /// A dimension of the distance a-b drawn on the segment itself: arrowheads at both ends,
    /// end ticks, `label` at the middle. See [`Svg::dimension_offset`] to draw it aside.
    pub fn dimension(&mut self, a: [f64; 2], b: [f64; 2], label: &str) {
        self.dimension_offset(a, b, label, 0.0);
    }

    /// A dimension drawn `offset_mm` to the left of a->b, with extension lines from a and b.
    pub fn dimension_offset(&mut self, a: [f64; 2], b: [f64; 2], label: &str, offset_mm: f64) {
        let d = [b[0] - a[0], b[1] - a[1]];
        let len = d[0].hypot(d[1]);
        if len == 0.0 {
            return;
        }
        let u = [d[0] / len, d[1] / len];
        let n = [-u[1], u[0]];
        let a2 = [a[0] + n[0] * offset_mm, a[1] + n[1] * offset_mm];
        let b2 = [b[0] + n[0] * offset_mm, b[1] + n[1] * offset_mm];
        let thin = Style::line("black", 0.06 * self.font);
        if offset_mm != 0.0 {
            self.line(a, a2, &thin);
            self.line(b, b2, &thin);
        }
        let tick = 0.5 * self.font;
        for q in [a2, b2] {
            self.line(
                [q[0] - n[0] * tick, q[1] - n[1] * tick],
                [q[0] + n[0] * tick, q[1] + n[1] * tick],
                &thin,
            );
        }
        self.line(a2, b2, &thin);
        self.arrowhead(a2, [-u[0], -u[1]]);
        self.arrowhead(b2, u);
        let m = [
            (a2[0] + b2[0]) / 2.0 + n[0] * 0.4 * self.font,
            (a2[1] + b2[1]) / 2.0 + n[1] * 0.4 * self.font,
        ];
        self.rotated_text(m, label, u);
    }

    /// A filled arrowhead with its tip at `tip` pointing along unit vector `u`.
    fn arrowhead(&mut self, tip: [f64; 2], u: [f64; 2]) {
        let (l, w) = (0.8 * self.font, 0.3 * self.font);
        let base = [tip[0] - u[0] * l, tip[1] - u[1] * l];
        let n = [-u[1], u[0]];
        self.polygon(
            &[
                tip,
                [base[0] + n[0] * w, base[1] + n[1] * w],
                [base[0] - n[0] * w, base[1] - n[1] * w],
            ],
            &Style::filled("black"),
        );
    }

    /// Centred text along direction `u` (kept readable: never upside down).
    fn rotated_text(&mut self, at: [f64; 2], text: &str, u: [f64; 2]) {
        let mut ang = -u[1].atan2(u[0]).to_degrees();
        if ang > 90.0 {
            ang -= 180.0;
        } else if ang < -90.0 {
            ang += 180.0;
        }
        let (x, y) = self.p(at);
        let st = Style::text(self.font, Anchor::Middle);
        let _ = writeln!(
            self.body,
            r#"<text x="{}" y="{}" transform="rotate({} {} {})" {}>{}</text>"#,
            num(x),
            num(y),
            num(ang),
            num(x),
            num(y),
            st.text_attrs(),
            escape(text)
        );
    }

    /// An angle arc about `centre` from `from_deg` to `to_deg` (counter-clockwise in the
    /// world, 0 deg = +x), with arrowheads and `label` at its middle.
    pub fn angle_arc(
        &mut self,
        centre: [f64; 2],
        from_deg: f64,
        to_deg: f64,
        radius_mm: f64,
        label: &str,
    ) {
        let at = |deg: f64| {
            let r = deg.to_radians();
            [
                centre[0] + radius_mm * r.cos(),
                centre[1] + radius_mm * r.sin(),
            ]
        };
        let n = (((to_deg - from_deg).abs() / 3.0).ceil() as usize).max(2);
        let pts: Vec<[f64; 2]> = (0..=n)
            .map(|i| at(from_deg + (to_deg - from_deg) * i as f64 / n as f64))
            .collect();
        self.polyline(&pts, &Style::line("black", 0.18));
        let s = (to_deg - from_deg).signum();
        let tangent = |deg: f64, sign: f64| {
            let r = deg.to_radians();
            [-r.sin() * sign, r.cos() * sign]
        };
        self.arrowhead(at(to_deg), tangent(to_deg, s));
        self.arrowhead(at(from_deg), tangent(from_deg, -s));
        let mid = (from_deg + to_deg) / 2.0;
        let r = mid.to_radians();
        let lab = [
            centre[0] + (radius_mm + 3.0) * r.cos(),
            centre[1] + (radius_mm + 3.0) * r.sin(),
        ];
        self.text(lab, label, &Style::text(self.font, Anchor::Middle));
    }

    /// Open a named group (`<g id=..>`); close it with [`Svg::end_group`] (or at `finish`).
    pub fn group(&mut self, name: &str) {
        let _ = writeln!(self.body, r#"<g id="{}">"#, escape(name));
        self.open_groups += 1;
    }

    /// Close the innermost open group.
    pub fn end_group(&mut self) {
        if self.open_groups > 0 {
            self.body.push_str("</g>\n");
            self.open_groups -= 1;
        }
    }

    /// A legend box at `at` (top-left corner, world coordinates): a line sample and the label
    /// per entry.
    pub fn legend(&mut self, at: [f64; 2], entries: &[(&str, Style)]) {
        // Sizes scale with the drawing's font so the legend stays readable at any scale.
        let f = self.font;
        let row = 1.6 * f;
        let w = 4.0 * f
            + entries
                .iter()
                .map(|(l, _)| l.chars().count() as f64 * 0.6 * f)
                .fold(0.0, f64::max);
        let h = row * entries.len() as f64 + 0.6 * f;
        self.group("legend");
        self.polygon(
            &[
                at,
                [at[0] + w, at[1]],
                [at[0] + w, at[1] - h],
                [at[0], at[1] - h],
            ],
            &Style::line("#888", 0.06 * f).with_fill("white"),
        );
        for (i, (label, st)) in entries.iter().enumerate() {
            let y = at[1] - row * (i as f64 + 0.5) - 0.3 * f;
            self.line([at[0] + 0.5 * f, y], [at[0] + 2.8 * f, y], st);
            self.text(
                [at[0] + 3.3 * f, y - 0.35 * f],
                label,
                &Style::text(f, Anchor::Start),
            );
        }
        self.end_group();
    }

    /// A raw, already well-formed SVG fragment (for callers that need an element not covered).
    pub fn raw(&mut self, fragment: &str) {
        self.body.push_str(fragment);
        self.body.push('\n');
    }

    /// The document text (open groups closed).
    pub fn finish(mut self) -> String {
        while self.open_groups > 0 {
            self.end_group();
        }
        let [x, y, w, h] = self.view;
        format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" \
             width=\"{}mm\" height=\"{}mm\" viewBox=\"{} {} {} {}\">\n{}</svg>\n",
            num(w),
            num(h),
            num(x),
            num(y),
            num(w),
            num(h),
            self.body
        )
    }
}

/// A number for SVG attributes: 4 decimals, trailing zeros dropped, never `-0`.
pub fn num(v: f64) -> String {
    if !v.is_finite() {
        return "0".into();
    }
    let s = format!("{:.4}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() {
        "0".into()
    } else {
        s.to_string()
    }
}

/// XML-escape text and attribute values (`& < > " '`), dropping control characters.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c if c.is_control() && c != '\n' && c != '\t' => {}
            c => o.push(c),
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn y_is_flipped_and_text_escaped() {
        let mut s = Svg::new([0.0, 0.0], [100.0, 50.0], 5.0);
        s.circle([10.0, 20.0], 2.0, &Style::default());
        s.text([0.0, 0.0], "a<b & \"c\"", &Style::text(3.0, Anchor::Start));
        let out = s.finish();
        assert!(out.contains(r#"viewBox="-5 -55 110 60""#), "{out}");
        assert!(out.contains(r#"cx="10" cy="-20""#));
        assert!(out.contains("a&lt;b &amp; &quot;c&quot;"));
        assert_eq!(num(-0.00001), "0");
        assert_eq!(num(2.5), "2.5");
    }
}
