//! A small SVG writer: just what the figures need, with escaping.

use std::fmt::Write;

/// Escapes text for XML content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            _ => out.push(c),
        }
    }
    out
}

/// Formats a coordinate compactly (3 decimals, no `-0`).
pub fn num(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    let r = if r == 0.0 { 0.0 } else { r };
    let s = format!("{r:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// An SVG document being written.
#[derive(Debug, Clone)]
pub struct Svg {
    body: String,
    width: f64,
    height: f64,
}

impl Svg {
    /// A document of `width × height` user units (pixels).
    pub fn new(width: f64, height: f64) -> Self {
        Svg {
            body: String::new(),
            width,
            height,
        }
    }

    /// Appends raw, already-escaped markup.
    pub fn raw(&mut self, s: &str) {
        self.body.push_str(s);
    }

    /// Opens a group with attributes (`key="value"` pairs, values escaped).
    pub fn open_group(&mut self, attrs: &[(&str, &str)]) {
        self.body.push_str("<g");
        self.attrs(attrs);
        self.body.push_str(">\n");
    }

    /// Closes a group.
    pub fn close_group(&mut self) {
        self.body.push_str("</g>\n");
    }

    fn attrs(&mut self, attrs: &[(&str, &str)]) {
        for (k, v) in attrs {
            let _ = write!(self.body, " {k}=\"{}\"", escape(v));
        }
    }

    /// A closed polygon through `points` (already in document coordinates).
    pub fn polygon(&mut self, points: &[[f64; 2]], attrs: &[(&str, &str)]) {
        let pts: Vec<String> = points
            .iter()
            .map(|p| format!("{},{}", num(p[0]), num(p[1])))
            .collect();
        let _ = write!(self.body, "<polygon points=\"{}\"", pts.join(" "));
        self.attrs(attrs);
        self.body.push_str("/>\n");
    }

    /// An open polyline.
    pub fn polyline(&mut self, points: &[[f64; 2]], attrs: &[(&str, &str)]) {
        let pts: Vec<String> = points
            .iter()
            .map(|p| format!("{},{}", num(p[0]), num(p[1])))
            .collect();
        let _ = write!(
            self.body,
            "<polyline points=\"{}\" fill=\"none\"",
            pts.join(" ")
        );
        self.attrs(attrs);
        self.body.push_str("/>\n");
    }

    /// A line segment.
    pub fn line(&mut self, a: [f64; 2], b: [f64; 2], attrs: &[(&str, &str)]) {
        let _ = write!(
            self.body,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"",
            num(a[0]),
            num(a[1]),
            num(b[0]),
            num(b[1])
        );
        self.attrs(attrs);
        self.body.push_str("/>\n");
    }

    /// A circle.
    pub fn circle(&mut self, c: [f64; 2], r: f64, attrs: &[(&str, &str)]) {
        let _ = write!(
            self.body,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"",
            num(c[0]),
            num(c[1]),
            num(r)
        );
        self.attrs(attrs);
        self.body.push_str("/>\n");
    }

    /// Text at `p`.
    pub fn text(&mut self, p: [f64; 2], text: &str, attrs: &[(&str, &str)]) {
        let _ = write!(self.body, "<text x=\"{}\" y=\"{}\"", num(p[0]), num(p[1]));
        self.attrs(attrs);
        let _ = writeln!(self.body, ">{}</text>", escape(text));
    }

    /// An arrow from `a` to `b` with a head of size `head`.
    pub fn arrow(&mut self, a: [f64; 2], b: [f64; 2], head: f64, attrs: &[(&str, &str)]) {
        self.line(a, b, attrs);
        let d = [b[0] - a[0], b[1] - a[1]];
        let n = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1e-12);
        let u = [d[0] / n, d[1] / n];
        let w = [-u[1], u[0]];
        let p1 = [
            b[0] - head * u[0] + 0.5 * head * w[0],
            b[1] - head * u[1] + 0.5 * head * w[1],
        ];
        let p2 = [
            b[0] - head * u[0] - 0.5 * head * w[0],
            b[1] - head * u[1] - 0.5 * head * w[1],
        ];
        let stroke = attrs
            .iter()
            .find(|(k, _)| *k == "stroke")
            .map(|(_, v)| *v)
            .unwrap_or("black");
        self.polygon(&[b, p1, p2], &[("fill", stroke), ("stroke", "none")]);
    }

    /// The finished document.
    /// The document, scaled to its container (a browser window, a page):
    /// `width` and `height` 100 %, the drawing's own size only in its
    /// `viewBox` (aspect kept, top-centred), so a figure opened on its own
    /// fills the window instead of sitting in a corner of it.
    pub fn finish_scalable(self, title: &str) -> String {
        let (w, h) = (num(self.width), num(self.height));
        let size = format!(
            "width=\"100%\" height=\"100%\" viewBox=\"0 0 {w} {h}\" preserveAspectRatio=\"xMidYMin meet\" data-width=\"{w}\" data-height=\"{h}\""
        );
        self.document(&size, title)
    }

    /// The document at its own size (`width` and `height` in pixels).
    pub fn finish(self, title: &str) -> String {
        let (w, h) = (num(self.width), num(self.height));
        let size = format!("width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\"");
        self.document(&size, title)
    }

    fn document(self, size: &str, title: &str) -> String {
        format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" {size} font-family=\"sans-serif\">\n<title>{t}</title>\n<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n{b}</svg>\n",
            w = num(self.width),
            h = num(self.height),
            t = escape(title),
            b = self.body
        )
    }
}

/// A linear map from a rectangle in mm (x right, z up) to a panel on the
/// page (y down).
#[derive(Debug, Clone, Copy)]
pub struct View {
    /// Page position of the panel's top-left corner.
    pub origin: [f64; 2],
    /// Pixels per mm.
    pub scale: f64,
    /// The mm rectangle shown: `[x_min, z_min]`, `[x_max, z_max]`.
    pub lo: [f64; 2],
    /// Upper corner.
    pub hi: [f64; 2],
}

impl View {
    /// A view fitting `lo..hi` into a square panel of `size` pixels.
    pub fn fit(origin: [f64; 2], size: f64, lo: [f64; 2], hi: [f64; 2]) -> Self {
        let w = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-9);
        let cx = 0.5 * (lo[0] + hi[0]);
        let cz = 0.5 * (lo[1] + hi[1]);
        View {
            origin,
            scale: size / w,
            lo: [cx - 0.5 * w, cz - 0.5 * w],
            hi: [cx + 0.5 * w, cz + 0.5 * w],
        }
    }

    /// Page coordinates of `p` (mm).
    pub fn map(&self, p: [f64; 2]) -> [f64; 2] {
        [
            self.origin[0] + (p[0] - self.lo[0]) * self.scale,
            self.origin[1] + (self.hi[1] - p[1]) * self.scale,
        ]
    }

    /// Panel size in pixels.
    pub fn size(&self) -> f64 {
        (self.hi[0] - self.lo[0]) * self.scale
    }
}

/// A "nice" tick spacing for a span of `span` mm with about `n` ticks.
pub fn tick_step(span: f64, n: f64) -> f64 {
    let raw = span / n;
    let mag = 10f64.powf(raw.log10().floor());
    for m in [1.0, 2.0, 5.0, 10.0] {
        if m * mag >= raw {
            return m * mag;
        }
    }
    10.0 * mag
}

/// Draws mm axes with ticks and labels along the bottom and left of `view`.
pub fn axes(svg: &mut Svg, view: &View, xlabel: &str, zlabel: &str) {
    let s = view.size();
    let [x0, y0] = view.origin;
    svg.polyline(
        &[[x0, y0], [x0, y0 + s], [x0 + s, y0 + s]],
        &[("stroke", "#444"), ("stroke-width", "1"), ("class", "axes")],
    );
    let step = tick_step(view.hi[0] - view.lo[0], 6.0);
    let mut v = (view.lo[0] / step).ceil() * step;
    while v <= view.hi[0] + 1e-9 {
        let p = view.map([v, view.lo[1]]);
        svg.line(p, [p[0], p[1] + 4.0], &[("stroke", "#444")]);
        svg.text(
            [p[0], p[1] + 15.0],
            &num(v),
            &[("font-size", "10"), ("text-anchor", "middle")],
        );
        v += step;
    }
    let mut v = (view.lo[1] / step).ceil() * step;
    while v <= view.hi[1] + 1e-9 {
        let p = view.map([view.lo[0], v]);
        svg.line(p, [p[0] - 4.0, p[1]], &[("stroke", "#444")]);
        svg.text(
            [p[0] - 6.0, p[1] + 3.0],
            &num(v),
            &[("font-size", "10"), ("text-anchor", "end")],
        );
        v += step;
    }
    svg.text(
        [x0 + s / 2.0, y0 + s + 30.0],
        xlabel,
        &[("font-size", "11"), ("text-anchor", "middle")],
    );
    svg.text(
        [x0 - 34.0, y0 + s / 2.0],
        zlabel,
        &[
            ("font-size", "11"),
            ("text-anchor", "middle"),
            (
                "transform",
                &format!("rotate(-90 {} {})", num(x0 - 34.0), num(y0 + s / 2.0)),
            ),
        ],
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_and_formats() {
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
        assert_eq!(num(-0.0001), "0");
        assert_eq!(num(12.5), "12.5");
        assert_eq!(num(3.0), "3");
    }

    #[test]
    fn view_maps_z_up_to_y_down() {
        let v = View::fit([10.0, 20.0], 100.0, [0.0, 0.0], [10.0, 10.0]);
        assert_eq!(v.map([0.0, 0.0]), [10.0, 120.0]);
        assert_eq!(v.map([10.0, 10.0]), [110.0, 20.0]);
    }

    #[test]
    fn tick_steps_are_nice() {
        assert_eq!(tick_step(100.0, 6.0), 20.0);
        assert_eq!(tick_step(7.0, 6.0), 2.0);
    }
}
