//! Parsing of the blend options shared by the subcommands.

use clap::{Args, ValueEnum};
use shapeblend::{Anchor, AngleLine, BlendOptions, Closure, Method};

/// How vertices travel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Interpolate edge lengths and turning angles (the paper's method).
    Intrinsic,
    /// Straight-line vertex paths (the baseline).
    Linear,
}

/// How the intrinsic polygon is closed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ClosureArg {
    /// Change edge lengths only (section 2.1).
    Edges,
}

/// How vertices of the two keys are matched.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CorrespondArg {
    /// Vertex i travels to vertex i (equal counts needed).
    Index,
}

/// Options of a blend, as flags.
#[derive(Args, Debug, Clone)]
pub struct BlendArgs {
    /// Vertex paths.
    #[arg(long, value_enum, default_value = "intrinsic")]
    pub method: MethodArg,
    /// Closure of intrinsic in-betweens.
    #[arg(long, value_enum, default_value = "edges")]
    pub closure: ClosureArg,
    /// Anchor point: vertex:K, centroid or mean.
    #[arg(long, default_value = "centroid", value_parser = parse_anchor)]
    pub anchor: Anchor,
    /// Angle line: edge:K, vertices:I,J, principal or mean (the mean edge rotation).
    #[arg(long = "angle-line", default_value = "mean", value_parser = parse_angle_line)]
    pub angle_line: AngleLine,
    /// Whole extra turns of the angle line from the first key to the second.
    #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
    pub turns: i32,
    /// Vertex correspondence.
    #[arg(long, value_enum, default_value = "index")]
    pub correspond: CorrespondArg,
}

impl BlendArgs {
    /// The library options.
    pub fn options(&self) -> BlendOptions {
        BlendOptions {
            method: match self.method {
                MethodArg::Intrinsic => Method::Intrinsic,
                MethodArg::Linear => Method::Linear,
            },
            closure: match self.closure {
                ClosureArg::Edges => Closure::EdgeTweak,
            },
            anchor: self.anchor,
            angle_line: self.angle_line,
            turns: self.turns,
            ..BlendOptions::default()
        }
    }
}

fn index(s: &str, what: &str) -> Result<usize, String> {
    s.trim()
        .parse::<usize>()
        .map_err(|_| format!("{what} must be a vertex index (0, 1, 2, …), got '{s}'"))
}

/// `vertex:K`, `centroid` or `mean`.
pub fn parse_anchor(s: &str) -> Result<Anchor, String> {
    match s {
        "centroid" => Ok(Anchor::Centroid),
        "mean" => Ok(Anchor::VertexMean),
        _ => match s.strip_prefix("vertex:") {
            Some(k) => Ok(Anchor::Vertex(index(k, "the anchor vertex")?)),
            None => Err(format!(
                "unknown anchor '{s}'; use vertex:K, centroid or mean"
            )),
        },
    }
}

/// `edge:K`, `vertices:I,J`, `principal` or `mean`.
pub fn parse_angle_line(s: &str) -> Result<AngleLine, String> {
    match s {
        "principal" => Ok(AngleLine::PrincipalAxis),
        "mean" => Ok(AngleLine::MeanRotation),
        _ => {
            if let Some(k) = s.strip_prefix("edge:") {
                Ok(AngleLine::Edge(index(k, "the angle-line edge")?))
            } else if let Some(ij) = s.strip_prefix("vertices:") {
                let (i, j) = ij
                    .split_once(',')
                    .ok_or_else(|| format!("'{s}': use vertices:I,J"))?;
                Ok(AngleLine::Vertices(
                    index(i, "an angle-line vertex")?,
                    index(j, "an angle-line vertex")?,
                ))
            } else {
                Err(format!(
                    "unknown angle line '{s}'; use edge:K, vertices:I,J, principal or mean"
                ))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_placements() {
        assert_eq!(parse_anchor("vertex:3"), Ok(Anchor::Vertex(3)));
        assert_eq!(parse_anchor("mean"), Ok(Anchor::VertexMean));
        assert!(parse_anchor("vertex:-1").is_err());
        assert_eq!(
            parse_angle_line("vertices:1,4"),
            Ok(AngleLine::Vertices(1, 4))
        );
        assert_eq!(parse_angle_line("edge:0"), Ok(AngleLine::Edge(0)));
        assert!(parse_angle_line("vertices:1").is_err());
        assert!(parse_angle_line("axis").is_err());
    }
}
