//! What every frame of a blend does, decided once when the blend is built.

use super::*;

/// How the frames of a [`Blend`] are computed: the method, and for the intrinsic method the
/// closure with what it needs. [`Blend::new`] decides it once (the automatic closure's probe
/// included); a frame only follows it.
#[derive(Clone, Debug)]
pub(super) enum Plan {
    /// Straight vertex paths (no closure, no placement).
    Linear,
    /// The edge tweak (eq. 6–17): the lane kernel where it takes the frame, else the
    /// reference path.
    Tweak {
        /// The edge tweak's data dealt into SIMD lanes (`None` where the kernel does not
        /// apply: the rotation field's shape turns).
        #[cfg(feature = "simd")]
        lanes: Option<LaneTweak>,
    },
    /// The wire (section 2.2), with the constraints of section 4.
    Wire(Box<WirePlan>),
}

/// The wire of a [`Plan::Wire`] and its constraints.
#[derive(Clone, Debug)]
pub(super) struct WirePlan {
    pub(super) wire: Wire,
    pub(super) settings: WireSettings,
    /// The keys' signed areas, when the area is kept (section 4).
    pub(super) area: Option<(f64, f64)>,
    /// The kept distances `(i, j, |P_Ai − P_Aj|, |P_Bi − P_Bj|)` (section 4).
    pub(super) distances: Vec<(usize, usize, f64, f64)>,
    /// Whether [`Closure::Auto`] chose the wire: a frame that it cannot close takes the edge
    /// tweak instead (an explicit request, and the constraints, report the failure).
    pub(super) falls_back: bool,
}

impl WirePlan {
    /// The extra constraints at `t`: area and distances interpolated between the keys.
    pub(super) fn constraints_at(&self, t: f64) -> Vec<Constraint> {
        let lerp = |a: f64, b: f64| a + t * (b - a);
        self.area
            .iter()
            .map(|&(a, b)| Constraint::Area { target: lerp(a, b) })
            .chain(
                self.distances
                    .iter()
                    .map(|&(i, j, a, b)| Constraint::Distance {
                        i,
                        j,
                        target: lerp(a, b),
                    }),
            )
            .collect()
    }
}

#[cfg(all(test, feature = "simd"))]
impl Blend {
    /// The lane kernel's data, when frames are edge-tweak frames that it takes.
    pub(super) fn lanes(&self) -> Option<&LaneTweak> {
        match &self.plan {
            Plan::Tweak { lanes } => lanes.as_ref(),
            _ => None,
        }
    }
}

impl Plan {
    /// The closure every frame uses first (`None` for linear blends).
    pub(super) fn closure(&self) -> Option<Closure> {
        match self {
            Plan::Linear => None,
            Plan::Tweak { .. } => Some(Closure::EdgeTweak),
            Plan::Wire(_) => Some(Closure::Wire),
        }
    }
}

impl FrameDiagnostics {
    /// The diagnostics of an edge-tweak frame: its report, and the largest change of a
    /// length, `max |L_i − L̄_i|`.
    pub(super) fn edge_tweak(report: &TweakReport, max_length_change: f64) -> FrameDiagnostics {
        FrameDiagnostics {
            closure_gap: report.gap.hypot(),
            closure: Some(Closure::EdgeTweak),
            iterations: 0,
            max_relative_tweak: report.max_relative,
            max_length_change,
            max_angle_change: 0.0,
            non_positive_edges: report.non_positive,
            first_non_positive_edge: report.first_non_positive,
            ..FrameDiagnostics::default()
        }
    }

    /// The diagnostics of a wire frame.
    pub(super) fn wire(report: &WireReport) -> FrameDiagnostics {
        FrameDiagnostics {
            closure_gap: report.gap.hypot(),
            closure: Some(Closure::Wire),
            iterations: report.iterations,
            max_relative_tweak: report.max_relative,
            max_length_change: report.max_length_change,
            max_angle_change: report.max_angle_change,
            non_positive_edges: report.non_positive,
            first_non_positive_edge: report.first_non_positive,
            ..FrameDiagnostics::default()
        }
    }
}
