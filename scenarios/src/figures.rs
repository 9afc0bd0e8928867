//! Line figures as SVG with `plotters`.
//!
//! The SVG backend writes text as `<text>` elements (the viewer renders the
//! glyphs), but `plotters` lays labels out with real font metrics, so a
//! TrueType font is registered once: `$KANEGEN_FONT` if set, else the first
//! of a few common system paths (DejaVu Sans, Liberation Sans, Noto Sans;
//! `apt-get install fonts-dejavu-core` provides the first).

use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf",
    "/Library/Fonts/Arial.ttf",
    "C:\\Windows\\Fonts\\arial.ttf",
];

/// Why a figure could not be written.
#[derive(Clone, Debug)]
pub enum FigureError {
    /// No TrueType font was found for the text metrics.
    NoFont,
    /// The font file found is not usable (its path).
    BadFont(String),
    /// No curve has a finite point (the figure's path).
    NoPoints(PathBuf),
    /// `plotters` failed to draw or write the file.
    Draw {
        /// The figure's path.
        path: PathBuf,
        /// `plotters`' message (its error type is generic over the backend).
        message: String,
    },
}

impl std::fmt::Display for FigureError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FigureError::NoFont => write!(
                f,
                "no TrueType font for the figures' text metrics: set KANEGEN_FONT to a .ttf file \
                 or install one of {} (e.g. apt-get install fonts-dejavu-core)",
                FONT_PATHS.join(", ")
            ),
            FigureError::BadFont(path) => write!(f, "{path} is not a usable TrueType font"),
            FigureError::NoPoints(path) => {
                write!(f, "{}: no finite points to plot", path.display())
            }
            FigureError::Draw { path, message } => write!(f, "{}: {message}", path.display()),
        }
    }
}

impl std::error::Error for FigureError {}

static FONT: OnceLock<Result<(), FigureError>> = OnceLock::new();

/// Registers the font `plotters` measures text with (once).
fn ensure_font() -> Result<(), FigureError> {
    FONT.get_or_init(|| {
        let candidates: Vec<String> = std::env::var("KANEGEN_FONT")
            .into_iter()
            .chain(FONT_PATHS.iter().map(|s| s.to_string()))
            .collect();
        for path in &candidates {
            if let Ok(bytes) = std::fs::read(path) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                return plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
                    .map_err(|_| FigureError::BadFont(path.clone()));
            }
        }
        Err(FigureError::NoFont)
    })
    .clone()
}

/// One curve: its legend label and its points.
pub struct Curve<'a> {
    /// Legend label.
    pub label: &'a str,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Drawn dashed-looking (thinner, lighter) when true: a reference curve.
    pub reference: bool,
}

/// A curve of a figure's table: legend label, a sample's value, drawn as a
/// reference.
pub type CurveSpec<S> = (&'static str, fn(&S) -> f64, bool);

impl Curve<'static> {
    /// The curve of `spec` through `samples`: the points `(x, value(sample))`.
    pub fn from_spec<'s, S: 's>(
        spec: &CurveSpec<S>,
        samples: impl Iterator<Item = (f64, &'s S)>,
    ) -> Self {
        let &(label, value, reference) = spec;
        Self {
            label,
            points: samples.map(|(x, s)| (x, value(s))).collect(),
            reference,
        }
    }
}

/// A figure with one panel of curves against time.
pub struct Figure<'a> {
    /// Title.
    pub title: &'a str,
    /// y-axis label.
    pub y_label: &'a str,
    /// The curves.
    pub curves: Vec<Curve<'a>>,
}

const COLOURS: [RGBColor; 5] = [
    RGBColor(0, 90, 181),
    RGBColor(220, 50, 32),
    RGBColor(0, 140, 70),
    RGBColor(150, 80, 170),
    RGBColor(230, 150, 0),
];

/// Writes the figure as an SVG file (800×420), x axis time.
pub fn write_svg(path: &Path, fig: &Figure<'_>) -> Result<(), FigureError> {
    write_svg_xy(path, fig, "t [s]")
}

/// Writes the figure as an SVG file (800×420) with the given x-axis label.
pub fn write_svg_xy(path: &Path, fig: &Figure<'_>, x_label: &str) -> Result<(), FigureError> {
    ensure_font()?;
    let err = |e: &dyn std::fmt::Display| FigureError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for c in &fig.curves {
        for &(x, y) in &c.points {
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
    }
    if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less) {
        return Err(FigureError::NoPoints(path.to_path_buf()));
    }
    let pad = if y1 > y0 {
        0.06 * (y1 - y0)
    } else {
        0.5 * y0.abs().max(1.0)
    };
    let (y0, y1) = (y0 - pad, y1 + pad);
    let root = SVGBackend::new(path, (800, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(fig.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(fig.y_label)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| err(&e))?;
    for (i, c) in fig.curves.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let style = if c.reference {
            ShapeStyle::from(colour.mix(0.7)).stroke_width(1)
        } else {
            ShapeStyle::from(colour).stroke_width(2)
        };
        chart
            .draw_series(LineSeries::new(c.points.iter().copied(), style))
            .map_err(|e| err(&e))?
            .label(c.label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
