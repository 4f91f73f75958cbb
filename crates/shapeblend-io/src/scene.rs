//! What is drawn where: the layout shared by the SVG and raster writers.
//!
//! A *panel* is one sequence of frames (e.g. "intrinsic" and, with `--compare linear`,
//! "linear"). Animated outputs put the panels side by side and show frame `k` of each at once;
//! sheets put each panel in a row, its frames across (wrapping into a grid), or — onion skin —
//! all its frames stacked in one cell with rising opacity.

use crate::model::{Color, Contour, FrameData, Overlays};
use kurbo::{Point, Rect, Vec2};

/// One labelled sequence of frames.
#[derive(Debug, Clone, Copy)]
pub struct Panel<'a> {
    /// A caption (drawn in SVG output only; raster outputs have no text).
    pub label: Option<&'a str>,
    /// The frames, all with the same contours in the same order.
    pub frames: &'a [FrameData],
}

/// How a sheet lays out frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SheetLayout {
    /// Frames side by side; `columns: None` means all frames of a panel in one row when there
    /// are several panels, or a near-square grid for one panel.
    Grid {
        /// Cells per row.
        columns: Option<usize>,
    },
    /// All frames of a panel drawn over each other, earlier ones fainter.
    Onion,
}

/// Colour of vertex trajectories.
pub const PATH_COLOR: Color = Color::rgb(0xd6, 0x27, 0x28);
/// Opacity of ghosted keys.
pub const KEY_ALPHA: f64 = 0.18;

/// One thing to draw, in user units, shifted by `offset`.
#[derive(Debug, Clone)]
pub enum Item<'a> {
    /// A frame's contours, styled with the styling at the frame's `t`
    /// ([`Styling::at`](crate::Styling::at)), at `alpha` × their own opacity.
    Shapes {
        /// Shift.
        offset: Vec2,
        /// The contours.
        contours: &'a [Contour],
        /// Extra opacity.
        alpha: f64,
        /// The frame's parameter (0 at the first key, 1 at the second), for shapes whose
        /// style changes between the keys.
        t: f64,
    },
    /// Thin polylines (vertex trajectories).
    Lines {
        /// Shift.
        offset: Vec2,
        /// Polylines.
        lines: Vec<Vec<Point>>,
        /// Line width in user units.
        width: f64,
        /// Colour.
        color: Color,
    },
    /// A caption: `<text>` in SVG, glyph outlines in raster output ([`caption_outline`](crate::caption_outline)).
    Label {
        /// Baseline start.
        at: Point,
        /// Text.
        text: &'a str,
        /// Font size in user units.
        size: f64,
    },
}

/// A static picture: its area in user units and what is drawn in it, back to front.
#[derive(Debug, Clone)]
pub struct Scene<'a> {
    /// The area shown.
    pub view: Rect,
    /// Items, back to front.
    pub items: Vec<Item<'a>>,
}

/// The trajectories of every `every`-th vertex of each contour over `frames`.
pub fn trajectories(frames: &[FrameData], every: usize) -> Vec<Vec<Point>> {
    let every = every.max(1);
    let Some(first) = frames.first() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (ci, c) in first.contours.iter().enumerate() {
        let n = c.points.len();
        let consistent = frames
            .iter()
            .all(|f| f.contours.get(ci).is_some_and(|d| d.points.len() == n));
        if !consistent {
            continue;
        }
        for vi in (0..n).step_by(every) {
            out.push(frames.iter().map(|f| f.contours[ci].points[vi]).collect());
        }
    }
    out
}

/// The size of one cell: the padded union of all frames of all panels and the keys.
pub fn cell_view(panels: &[Panel], overlays: &Overlays, margin: f64) -> Rect {
    let b = crate::fit::frames_bounds(
        panels.iter().flat_map(|p| p.frames.iter()),
        overlays.keys.iter().flatten(),
    )
    .unwrap_or(Rect::new(0.0, 0.0, 1.0, 1.0));
    crate::fit::padded(b, margin)
}

/// Line width for trajectories and the label size, relative to the cell.
pub fn line_width(cell: Rect) -> f64 {
    cell.width().hypot(cell.height()) * 0.003
}

fn label_size(cell: Rect) -> f64 {
    cell.height().max(cell.width()) * 0.07
}

/// Items common to a cell: the ghosted keys and the trajectories of `frames`.
pub fn overlay_items<'a>(
    offset: Vec2,
    frames: &'a [FrameData],
    overlays: &'a Overlays,
    cell: Rect,
) -> Vec<Item<'a>> {
    let mut items = Vec::new();
    let last = overlays.keys.len().saturating_sub(1).max(1) as f64;
    for (i, k) in overlays.keys.iter().enumerate() {
        items.push(Item::Shapes {
            offset,
            contours: k,
            alpha: KEY_ALPHA,
            t: i as f64 / last,
        });
    }
    if let Some(every) = overlays.paths_every {
        items.push(Item::Lines {
            offset,
            lines: trajectories(frames, every),
            width: line_width(cell),
            color: PATH_COLOR,
        });
    }
    items
}

/// Where each panel goes in an animation: side by side, with a gap of 5% of the cell width,
/// and a caption band above when any panel has a label. Returns the whole view and the
/// offsets (added to user coordinates) of each panel.
pub fn animation_layout(panels: &[Panel], cell: Rect) -> (Rect, Vec<Vec2>, Option<f64>) {
    let gap = cell.width() * 0.05;
    let label = panels
        .iter()
        .any(|p| p.label.is_some())
        .then(|| label_size(cell));
    let band = label.map_or(0.0, |s| s * 1.4);
    let n = panels.len().max(1) as f64;
    let view = Rect::new(
        cell.x0,
        cell.y0 - band,
        cell.x0 + n * cell.width() + (n - 1.0) * gap,
        cell.y1,
    );
    let offsets = (0..panels.len())
        .map(|i| Vec2::new(i as f64 * (cell.width() + gap), 0.0))
        .collect();
    (view, offsets, label)
}

/// Label items for an animation layout.
pub fn label_items<'a>(
    panels: &[Panel<'a>],
    offsets: &[Vec2],
    cell: Rect,
    size: Option<f64>,
) -> Vec<Item<'a>> {
    let Some(size) = size else {
        return Vec::new();
    };
    panels
        .iter()
        .zip(offsets)
        .filter_map(|(p, o)| {
            p.label.map(|text| Item::Label {
                at: Point::new(cell.x0 + o.x + size * 0.2, cell.y0 - size * 0.35),
                text,
                size,
            })
        })
        .collect()
}

/// The scene of frame `k` of an animation (panels side by side, overlays under each).
pub fn animation_frame<'a>(
    panels: &[Panel<'a>],
    k: usize,
    overlays: &'a Overlays,
    cell: Rect,
) -> Scene<'a> {
    let (view, offsets, label) = animation_layout(panels, cell);
    let mut items = label_items(panels, &offsets, cell, label);
    for (p, &o) in panels.iter().zip(&offsets) {
        items.extend(overlay_items(o, p.frames, overlays, cell));
        if let Some(f) = p.frames.get(k).or_else(|| p.frames.last()) {
            items.push(Item::Shapes {
                offset: o,
                contours: &f.contours,
                alpha: 1.0,
                t: f.t,
            });
        }
    }
    Scene { view, items }
}

/// A static sheet of all frames of all panels.
pub fn sheet<'a>(
    panels: &[Panel<'a>],
    layout: SheetLayout,
    overlays: &'a Overlays,
    margin: f64,
) -> Scene<'a> {
    let cell = cell_view(panels, overlays, margin);
    let (cw, ch) = (cell.width(), cell.height());
    let labelled = panels.iter().any(|p| p.label.is_some());
    let lsize = label_size(cell);
    let band = if labelled { lsize * 1.4 } else { 0.0 };
    let mut items = Vec::new();
    let mut y = 0.0;
    let mut max_cols = 1usize;
    for p in panels {
        let n = p.frames.len().max(1);
        let cols = match layout {
            SheetLayout::Onion => 1,
            SheetLayout::Grid { columns: Some(c) } => c.max(1),
            SheetLayout::Grid { columns: None } if panels.len() == 1 => {
                (n as f64).sqrt().ceil() as usize
            }
            SheetLayout::Grid { columns: None } => n,
        };
        let rows = match layout {
            SheetLayout::Onion => 1,
            SheetLayout::Grid { .. } => n.div_ceil(cols),
        };
        max_cols = max_cols.max(cols);
        if let Some(text) = p.label {
            items.push(Item::Label {
                at: Point::new(cell.x0 + lsize * 0.2, cell.y0 + y + band - lsize * 0.35),
                text,
                size: lsize,
            });
        }
        y += band;
        match layout {
            SheetLayout::Onion => {
                let o = Vec2::new(0.0, y);
                items.extend(overlay_items(o, p.frames, overlays, cell));
                let m = p.frames.len();
                for (i, f) in p.frames.iter().enumerate() {
                    let alpha = if m <= 1 {
                        1.0
                    } else {
                        0.15 + 0.85 * i as f64 / (m - 1) as f64
                    };
                    items.push(Item::Shapes {
                        offset: o,
                        contours: &f.contours,
                        alpha,
                        t: f.t,
                    });
                }
            }
            SheetLayout::Grid { .. } => {
                for (i, f) in p.frames.iter().enumerate() {
                    let o = Vec2::new((i % cols) as f64 * cw, y + (i / cols) as f64 * ch);
                    items.extend(overlay_items(o, p.frames, overlays, cell));
                    items.push(Item::Shapes {
                        offset: o,
                        contours: &f.contours,
                        alpha: 1.0,
                        t: f.t,
                    });
                }
            }
        }
        y += rows as f64 * ch;
    }
    let view = Rect::new(
        cell.x0,
        cell.y0,
        cell.x0 + max_cols as f64 * cw,
        cell.y0 + y,
    );
    Scene { view, items }
}
