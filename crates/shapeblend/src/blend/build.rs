//! Building a blend: everything that depends on the keys alone, computed once.

use super::*;

impl Blend {
    /// Precompute the blend of `a` into `b`; errors name contour `contour`.
    pub fn for_contour(
        a: &Ring,
        b: &Ring,
        options: &BlendOptions,
        contour: usize,
    ) -> Result<Blend> {
        if a.len() != b.len() {
            return Err(Error::VertexCountMismatch {
                contour,
                a: a.len(),
                b: b.len(),
            });
        }
        if !(options.axis_tolerance >= 0.0 && options.axis_tolerance < 1.0) {
            return Err(Error::InvalidOption(format!(
                "axis tolerance {} is outside [0, 1)",
                options.axis_tolerance
            )));
        }
        let fa = IntrinsicForm::new(a);
        let fb = IntrinsicForm::new(b);
        if fa.signed_area() * fb.signed_area() < 0.0 {
            return Err(Error::OppositeOrientation {
                contour,
                area_a: fa.signed_area(),
                area_b: fb.signed_area(),
            });
        }
        // Turning-angle branches (item 4): make Σθ_A = Σθ_B with the fewest 2π moves.
        let mut theta_b = fb.turning().to_vec();
        let branch_moves = branches::reconcile(
            fa.turning(),
            &mut theta_b,
            fa.turning_number(),
            fb.turning_number(),
        );
        let da = fa.directions().to_vec();
        let mut db = if branch_moves == 0 {
            fb.directions().to_vec()
        } else {
            let raw: Vec<f64> = fb.directions().to_vec();
            crate::intrinsic::unwrap_directions(&raw, &theta_b)
        };
        // Branch of the second key: length-weighted mean rotation ρ̄ in [−π, π].
        let rho = crate::intrinsic::mean_rotation(&da, &db, (fa.lengths(), fb.lengths()));
        let shift = -TAU * (rho / TAU).round();
        for d in &mut db {
            *d += shift;
        }
        let mean_rotation = rho + shift;
        let la = fa.lengths().to_vec();
        let lb = fb.lengths().to_vec();
        if options
            .anchor_gravity
            .is_some_and(|g| !(g.x.is_finite() && g.y.is_finite()))
        {
            return Err(Error::InvalidOption(
                "the anchor's gravity must be finite".to_string(),
            ));
        }
        if options.anchor_gravity.is_some() && options.anchor_route.is_some() {
            return Err(Error::InvalidOption(
                "the anchor moves on a parabola or along a route, not both".to_string(),
            ));
        }
        if !(0.0..=0.5).contains(&options.rotation_window) {
            return Err(Error::InvalidOption(format!(
                "rotation window {} is outside [0, 0.5]",
                options.rotation_window
            )));
        }
        let shape_turn = match options.method {
            Method::Intrinsic => {
                let rotation: Vec<f64> = da.iter().zip(&db).map(|(a, b)| b - a).collect();
                let weights: Vec<f64> = la.iter().zip(&lb).map(|(a, b)| 0.5 * (a + b)).collect();
                shape_turns(&rotation, &weights, options.rotation_window)
            }
            Method::Linear => None,
        };
        let tweak = EdgeTweak::new(&la, &lb);
        if options.bend_weight.is_nan() || options.bend_weight <= 0.0 {
            return Err(Error::InvalidOption(format!(
                "bend weight {} is not positive",
                options.bend_weight
            )));
        }
        if options.auto_threshold.is_nan() || options.auto_threshold < 0.0 {
            return Err(Error::InvalidOption(format!(
                "auto threshold {} is negative or not a number",
                options.auto_threshold
            )));
        }
        let n = a.len();
        let mut distances = Vec::with_capacity(options.distances.len());
        for &(i, j) in &options.distances {
            for k in [i, j] {
                if k >= n {
                    return Err(Error::IndexOutOfRange {
                        contour,
                        what: "distance vertex",
                        index: k,
                        len: n,
                    });
                }
            }
            if i == j {
                return Err(Error::InvalidOption(format!(
                    "contour {contour}: a distance needs two different vertices, got {i} and {j}"
                )));
            }
            let d = |r: &Ring| (r.points()[j] - r.points()[i]).hypot();
            distances.push((i, j, d(a), d(b)));
        }
        let key_areas = (fa.signed_area(), fb.signed_area());
        let mut area = options.keep_area.then_some(key_areas);
        let auto = (options.closure == Closure::Auto
            && options.method == Method::Intrinsic
            && area.is_none()
            && distances.is_empty())
        .then(|| {
            let targets = Targets {
                la: &la,
                lb: &lb,
                da: &da,
                db: &db,
                shape_turn: shape_turn.as_deref(),
            };
            auto_probe(&tweak, &targets, options.auto_threshold, key_areas)
        });
        if matches!(auto, Some((AutoChoice::KeepArea, _))) {
            area = Some(key_areas);
        }
        let placement = match options.method {
            Method::Intrinsic => Some(Placement::new(
                a,
                b,
                options,
                mean_rotation,
                (&da, &db),
                contour,
            )?),
            Method::Linear => None,
        };
        // The plan: constraints imply the wire, auto resolves to its choice.
        let constrained = area.is_some() || !distances.is_empty();
        let wants_wire = match (options.closure, auto) {
            _ if constrained => true,
            (Closure::Auto, Some((AutoChoice::UseWire | AutoChoice::KeepArea, _)))
            | (Closure::Wire, _) => true,
            _ => false,
        };
        let plan = match options.method {
            Method::Linear => Plan::Linear,
            Method::Intrinsic if wants_wire => {
                let rotation: Vec<f64> = da.iter().zip(&db).map(|(a, b)| b - a).collect();
                let wire =
                    Wire::new(&la, &lb, &rotation, options.bend_weight).ok_or_else(|| {
                        Error::InvalidOption(format!(
                            "contour {contour}: the wire closure cannot be prepared"
                        ))
                    })?;
                Plan::Wire(Box::new(WirePlan {
                    wire,
                    settings: WireSettings {
                        max_iterations: options.wire_max_iterations,
                    },
                    area,
                    distances,
                    falls_back: matches!(
                        auto,
                        Some((AutoChoice::UseWire | AutoChoice::KeepArea, _))
                    ),
                }))
            }
            Method::Intrinsic => Plan::Tweak {
                // The lane kernel interpolates eq. 3–5 only; with shape turns the reference
                // path computes every frame.
                #[cfg(feature = "simd")]
                lanes: match (&placement, &shape_turn) {
                    (Some(placement), None) => {
                        LaneTweak::new(&la, &lb, (&da, &db), &tweak, placement.spin_rate())
                    }
                    _ => None,
                },
            },
        };
        let mut blend = Blend {
            contour,
            a: a.clone(),
            b: b.clone(),
            plan,
            la,
            lb,
            da,
            db,
            tweak,
            auto,
            placement,
            branch_moves,
            mean_rotation,
            shape_turn,
        };
        // A principal-axis line follows the axis of the unplaced in-between through the
        // blend (see `Placement::set_axis_track`): sample it once here.
        if let Some(placement) = &blend.placement {
            if placement.wants_axis_track() {
                let mut q = Vec::with_capacity(blend.len());
                let samples: Vec<Option<f64>> = crate::placement::axis_track_times()
                    .map(|t| {
                        blend
                            .walk(t, 0.0, &mut q)
                            .ok()
                            .and_then(|_| placement.axis_of(&q))
                    })
                    .collect();
                if let Some(p) = blend.placement.as_mut() {
                    p.set_axis_track(&samples);
                }
            }
        }
        // An automatic centroid anchor yields to the vertex mean for the whole blend when
        // the centroid of some in-between strays from its vertices (`placement` module docs).
        // The check is a rigid-motion invariant of the unplaced in-between, so its frame
        // spin is left out.
        if blend
            .placement
            .as_ref()
            .is_some_and(Placement::centroid_may_yield)
        {
            let mut q = Vec::with_capacity(blend.len());
            let strays = crate::placement::CENTROID_PROBES
                .iter()
                .any(|&t| blend.walk(t, 0.0, &mut q).is_ok() && crate::ring::centroid_strays(&q));
            if strays {
                let (ma, mb) = (blend.a.vertex_mean(), blend.b.vertex_mean());
                if let Some(p) = blend.placement.as_mut() {
                    p.anchor_at_vertex_mean(ma, mb);
                }
            }
        }
        Ok(blend)
    }
}

/// Auto's decision (module `closure/auto.rs`): the largest excess of the edge tweak over the
/// probe times, and whether some probe's area leaves [`auto::AUTO_AREA_RANGE`] × the
/// interpolated area of the keys' areas `key_areas`.
fn auto_probe(
    tweak: &EdgeTweak,
    targets: &Targets<'_>,
    threshold: f64,
    key_areas: (f64, f64),
) -> (AutoChoice, f64) {
    let (la, lb) = (targets.la, targets.lb);
    let n = la.len();
    let mut worst = 0.0_f64;
    let mut balloons = false;
    let mut lengths = vec![0.0; n];
    for &t in &auto::AUTO_PROBES {
        let lbar: Vec<f64> = (0..n).map(|i| targets.length(i, t)).collect();
        // A rotation of all directions does not change the tweak, so the frame spin is
        // left out.
        let dirs: Vec<Vec2> = (0..n)
            .map(|i| Vec2::from_angle(targets.direction(i, t)))
            .collect();
        match tweak.close(&lbar, &dirs, &mut lengths) {
            Some(report) if report.non_positive == 0 => {
                worst = worst.max(auto::excess(la, lb, &lbar, &lengths));
                // The closed polygon's area (shoelace over the walk of L_i·d_i).
                let (mut p, mut area2) = (Vec2::ZERO, 0.0);
                for (l, d) in lengths.iter().zip(&dirs) {
                    let e = *d * *l;
                    area2 += p.cross(e);
                    p += e;
                }
                // Keys of one orientation only: their interpolated area stays away from 0.
                if key_areas.0 * key_areas.1 > 0.0 {
                    let expected = (1.0 - t) * key_areas.0 + t * key_areas.1;
                    let ratio = 0.5 * area2 / expected;
                    let (lo, hi) = auto::AUTO_AREA_RANGE;
                    balloons |= !(lo..=hi).contains(&ratio);
                }
            }
            // Folded or singular: the edge tweak cannot be trusted here.
            _ => worst = f64::INFINITY,
        }
    }
    let choice = if balloons {
        AutoChoice::KeepArea
    } else {
        auto::choose(worst, 0, threshold)
    };
    (choice, worst)
}
