//! Exact correspondences from the Inter variable font: a glyph at weight 100 and at weight 900
//! has the same outline structure, point for point, so the true correspondence is known.
//! One key is cyclically shifted and the method must recover at least 95% of the vertex pairs
//! (measured: 522 of 542, 96.3%, with the fast and the exhaustive search alike). The font is read
//! from the shared data folder (SIL OFL 1.1, not copied into the repository); the test is skipped
//! where it is absent.

use kurbo::Point;
use shapeblend::correspond::{correspond, CorrespondOptions};
use ttf_parser::{Face, OutlineBuilder, Tag};

const FONT: &str = "/work/shared/data/fonts/Inter.var.ttf";

/// Collects the on-curve points of each contour (the end points of its segments), in order.
/// Off-curve control points correspond exactly too, but they swing far between weights; with
/// them the least-work correspondence recovers 93% of the pairs (exhaustive search included), with
/// on-curve points only 96%.
#[derive(Default)]
struct Contours(Vec<Vec<Point>>);

impl OutlineBuilder for Contours {
    fn move_to(&mut self, x: f32, y: f32) {
        self.0.push(vec![Point::new(x.into(), y.into())]);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.push(x, y);
    }
    fn quad_to(&mut self, _x1: f32, _y1: f32, x: f32, y: f32) {
        self.push(x, y);
    }
    fn curve_to(&mut self, _x1: f32, _y1: f32, _x2: f32, _y2: f32, x: f32, y: f32) {
        self.push(x, y);
    }
    fn close(&mut self) {
        if let Some(c) = self.0.last_mut() {
            if c.len() > 1 && c.first() == c.last() {
                c.pop();
            }
        }
    }
}

impl Contours {
    fn push(&mut self, x: f32, y: f32) {
        if let Some(c) = self.0.last_mut() {
            c.push(Point::new(x.into(), y.into()));
        }
    }
}

fn glyph(face: &mut Face<'_>, ch: char, weight: f32) -> Vec<Vec<Point>> {
    face.set_variation(Tag::from_bytes(b"wght"), weight);
    let id = face.glyph_index(ch).expect("glyph in font");
    let mut out = Contours::default();
    face.outline_glyph(id, &mut out);
    out.0
}

#[test]
fn inter_weights_recover_the_exact_correspondence() {
    let Ok(data) = std::fs::read(FONT) else {
        eprintln!("skipped: {FONT} not found");
        return;
    };
    let mut face = Face::parse(&data, 0).expect("font parses");
    let (mut recovered, mut total) = (0usize, 0usize);
    for ch in "aegsRSBQ&2358@".chars() {
        let thin = glyph(&mut face, ch, 100.0);
        let bold = glyph(&mut face, ch, 900.0);
        assert_eq!(thin.len(), bold.len(), "{ch}: contour counts");
        for (k, (a, b)) in thin.iter().zip(&bold).enumerate() {
            assert_eq!(a.len(), b.len(), "{ch} contour {k}: point counts");
            let n = b.len();
            let shift = n / 3 + 1;
            let shifted: Vec<Point> = (0..n).map(|i| b[(i + shift) % n]).collect();
            let c = correspond(a, &shifted, &CorrespondOptions::least_work()).expect("valid");
            // Vertex i of `a` truly goes to vertex i of `b`, which is vertex i − shift of `shifted`.
            let pairs = c.vertex_pairs();
            let good = (0..a.len())
                .filter(|&i| pairs.contains(&(i, (i + n - shift) % n)))
                .count();
            println!("{ch} contour {k}: {good}/{} ({} work)", a.len(), c.work);
            recovered += good;
            total += a.len();
        }
    }
    let rate = recovered as f64 / total as f64;
    println!("recovered {recovered}/{total} = {:.1}%", 100.0 * rate);
    assert!(rate >= 0.95, "recovered {:.1}%", 100.0 * rate);
}
