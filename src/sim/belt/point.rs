//! Where webbing ends or passes: fixed anchors, sliprings (webbing slides through with
//! capstan friction) and the retractor (a spool force until it locks), each on a body,
//! optionally hanging from it on a short strap (a flexible guide, a buckle stalk).

use crate::geom::na::V3;
use crate::sim::BodyHandle;

/// What a belt point does to the webbing.
#[derive(Debug, Clone, PartialEq)]
pub enum PointKind {
    /// The webbing is fixed here.
    Anchor,
    /// The webbing slides through; tensions on the two sides stay within the capstan ratio
    /// `exp(friction * wrap angle)` (LS-DYNA `*ELEMENT_SEATBELT_SLIPRING`, FC).
    Slipring { friction: f64 },
    /// The end where webbing is reeled in or paid out at the spool force until the payout
    /// reaches `lock_payout_mm` (never locks when `None`).
    Retractor {
        spool_force_kn: f64,
        lock_payout_mm: Option<f64>,
    },
}

/// A belt point: kind, the body it is on and where, and its state at the last step.
#[derive(Debug, Clone, PartialEq)]
pub struct BeltPoint {
    pub name: String,
    pub kind: PointKind,
    pub body: BodyHandle,
    /// Attachment point in the body's reference frame (mm).
    pub local_mm: V3,
    /// Strap length (mm): the point hangs this far from the attachment, along the pull of
    /// the webbing on it (a massless point on a tension-only strap).
    pub strap_mm: Option<f64>,
    /// World position (mm) and velocity (mm/ms) at the last step.
    pub position_mm: V3,
    pub velocity: V3,
    /// Pull of the webbing on the point at the last step (kN): the body carries it.
    pub force_kn: V3,
    /// Angle the webbing turns through here (rad; 0 for a straight pass).
    pub wrap_rad: f64,
    /// Webbing paid out of a retractor since the start (mm; negative when reeled in).
    pub payout_mm: f64,
    /// True once a retractor has locked.
    pub locked: bool,
}

impl BeltPoint {
    /// A point of `kind` on `body` at `local_mm`, not on a strap.
    pub fn new(name: impl Into<String>, kind: PointKind, body: BodyHandle, local_mm: V3) -> Self {
        Self {
            name: name.into(),
            kind,
            body,
            local_mm,
            strap_mm: None,
            position_mm: V3::zeros(),
            velocity: V3::zeros(),
            force_kn: V3::zeros(),
            wrap_rad: 0.0,
            payout_mm: 0.0,
            locked: false,
        }
    }

    /// The same point hanging on a strap of `length_mm`.
    pub fn on_strap(mut self, length_mm: f64) -> Self {
        self.strap_mm = Some(length_mm);
        self
    }

    /// Friction coefficient of a slipring (0 for other points).
    pub fn friction(&self) -> f64 {
        match self.kind {
            PointKind::Slipring { friction } => friction,
            _ => 0.0,
        }
    }
}
