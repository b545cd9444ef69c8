//! The sampler's coordinates: a point of the unit hypercube over the *independent*
//! coordinates (continuous in [0, 1]) plus one level index per categorical coordinate.

use serde::{Deserialize, Serialize};

use super::error::StudyError;

/// One sample point before realisation. Plain data (cacheable): `continuous[i]` is the unit
/// coordinate `ContinuousCoord::ALL[i]`, `levels[j]` an index into the `ParamSpace` level list
/// of `LevelCoord::ALL[j]` (so changing a level list changes what old points mean).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UnitPoint {
    /// Unit coordinates in [0, 1], length `ContinuousCoord::COUNT` for study points.
    pub continuous: Vec<f64>,
    /// Level indices, length `LevelCoord::COUNT` for study points.
    pub levels: Vec<u32>,
}

/// The continuous unit coordinates, in storage order. Dependent parameters get their own
/// coordinate, which is mapped into the band the independents allow (`rules.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContinuousCoord {
    /// Seatback depth at bight (full boosters).
    SeatbackDepthBight,
    /// Total cushion length.
    TotalCushionLength,
    /// Cushion angle 1.
    CushionAngle1,
    /// Position of cushion depth at bight inside its band / backless range.
    CushionDepthBight,
    /// Cushion breadth.
    CushionBreadth,
    /// Position of seatback depth at 300 mm inside its band around the fit (band 0: unused).
    SeatbackDepth300,
    /// Position of cushion length 1 inside its band around the fit (band 0: unused).
    CushionLength1,
    /// Position of cushion angle 2 inside its band around the fit (band 0: unused).
    CushionAngle2,
    /// Lap guide x inside the type's window.
    LapGuideX,
    /// Lap guide z inside the type's window.
    LapGuideZ,
    /// Lap guide angle inside the region's angle range (unused for sliprings).
    LapGuideAngle,
    /// Shoulder guide x inside the window (full boosters).
    ShoulderGuideX,
    /// Shoulder guide y inside the window (full boosters).
    ShoulderGuideY,
}

impl ContinuousCoord {
    /// Number of continuous coordinates.
    pub const COUNT: usize = 13;
    /// All, in storage order.
    pub const ALL: [ContinuousCoord; Self::COUNT] = [
        Self::SeatbackDepthBight,
        Self::TotalCushionLength,
        Self::CushionAngle1,
        Self::CushionDepthBight,
        Self::CushionBreadth,
        Self::SeatbackDepth300,
        Self::CushionLength1,
        Self::CushionAngle2,
        Self::LapGuideX,
        Self::LapGuideZ,
        Self::LapGuideAngle,
        Self::ShoulderGuideX,
        Self::ShoulderGuideY,
    ];

    /// Storage index.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The design field this coordinate drives.
    pub fn name(self) -> &'static str {
        match self {
            Self::SeatbackDepthBight => "seatback_depth_bight_mm",
            Self::TotalCushionLength => "total_cushion_length_mm",
            Self::CushionAngle1 => "cushion_angle_1_deg",
            Self::CushionDepthBight => "cushion_depth_bight_mm",
            Self::CushionBreadth => "cushion_breadth_mm",
            Self::SeatbackDepth300 => "seatback_depth_300_mm",
            Self::CushionLength1 => "cushion_length_1_mm",
            Self::CushionAngle2 => "cushion_angle_2_deg",
            Self::LapGuideX => "lap_guide_x_mm",
            Self::LapGuideZ => "lap_guide_z_mm",
            Self::LapGuideAngle => "lap_guide_angle_deg",
            Self::ShoulderGuideX => "shoulder_guide_x_mm",
            Self::ShoulderGuideY => "shoulder_guide_y_mm",
        }
    }
}

/// The categorical coordinates, in storage order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LevelCoord {
    /// Booster type.
    BoosterType,
    /// Cushion stiffness.
    CushionStiffness,
    /// ISOFIX.
    Isofix,
    /// Lap guide type.
    LapGuideType,
    /// Shoulder guide type used if the booster is backless (full: always fixed).
    ShoulderGuideBackless,
    /// Lap anchor.
    LapAnchor,
    /// Posture.
    Posture,
}

impl LevelCoord {
    /// Number of categorical coordinates.
    pub const COUNT: usize = 7;
    /// All, in storage order.
    pub const ALL: [LevelCoord; Self::COUNT] = [
        Self::BoosterType,
        Self::CushionStiffness,
        Self::Isofix,
        Self::LapGuideType,
        Self::ShoulderGuideBackless,
        Self::LapAnchor,
        Self::Posture,
    ];

    /// Storage index.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The `ParamSpace` level list this coordinate indexes.
    pub fn name(self) -> &'static str {
        match self {
            Self::BoosterType => "booster_type",
            Self::CushionStiffness => "cushion_stiffness",
            Self::Isofix => "isofix",
            Self::LapGuideType => "lap_guide_type",
            Self::ShoulderGuideBackless => "shoulder_guide_type_backless",
            Self::LapAnchor => "lap_anchor",
            Self::Posture => "posture",
        }
    }
}

/// Which coordinates can change a design under a given space and rules; the sampler's
/// distance uses only these (a pinned range, a zero band or a single level is inactive).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActiveMask {
    /// Per continuous coordinate.
    pub continuous: Vec<bool>,
    /// Per categorical coordinate.
    pub levels: Vec<bool>,
}

impl ActiveMask {
    /// The point restricted to its active coordinates (for distance criteria).
    pub fn project(&self, p: &UnitPoint) -> UnitPoint {
        UnitPoint {
            continuous: p
                .continuous
                .iter()
                .zip(&self.continuous)
                .filter(|(_, a)| **a)
                .map(|(x, _)| *x)
                .collect(),
            levels: p
                .levels
                .iter()
                .zip(&self.levels)
                .filter(|(_, a)| **a)
                .map(|(x, _)| *x)
                .collect(),
        }
    }

    /// Number of active coordinates (continuous + categorical).
    pub fn count(&self) -> usize {
        self.continuous
            .iter()
            .chain(&self.levels)
            .filter(|a| **a)
            .count()
    }
}

/// Check a study point's shape, unit range and level indices against the level counts.
pub(crate) fn check_point(
    index: usize,
    p: &UnitPoint,
    level_counts: &[usize; LevelCoord::COUNT],
) -> Result<(), StudyError> {
    if p.continuous.len() != ContinuousCoord::COUNT {
        return Err(StudyError::PointShape {
            index,
            kind: "continuous",
            expected: ContinuousCoord::COUNT,
            found: p.continuous.len(),
        });
    }
    if p.levels.len() != LevelCoord::COUNT {
        return Err(StudyError::PointShape {
            index,
            kind: "level",
            expected: LevelCoord::COUNT,
            found: p.levels.len(),
        });
    }
    for (c, &u) in ContinuousCoord::ALL.iter().zip(&p.continuous) {
        if !(0.0..=1.0).contains(&u) {
            return Err(StudyError::PointValue {
                index,
                coordinate: c.name(),
                value: u,
            });
        }
    }
    for (c, (&l, &k)) in LevelCoord::ALL
        .iter()
        .zip(p.levels.iter().zip(level_counts))
    {
        if l as usize >= k {
            return Err(StudyError::PointValue {
                index,
                coordinate: c.name(),
                value: l as f64,
            });
        }
    }
    Ok(())
}
