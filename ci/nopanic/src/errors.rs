//! Every error variant, displayed through a fixed-size buffer.

use core::fmt::Write;
use core::hint::black_box;

use phong::{Error, Param};

use crate::inputs::{f, sink};

/// A fixed-size buffer for `Display` (truncates; never panics).
struct Buf {
    bytes: [u8; 160],
    len: usize,
}

impl Write for Buf {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        let room = self.bytes.len().saturating_sub(self.len);
        for (d, b) in self.bytes.iter_mut().skip(self.len).zip(s.bytes()) {
            *d = b;
        }
        self.len = self.len.saturating_add(s.len()).min(self.bytes.len());
        if s.len() > room {
            Err(core::fmt::Error)
        } else {
            Ok(())
        }
    }
}

/// Every error variant, displayed (and `Param`'s `Display`).
///
/// `Error::OutOfRange` holds `f32`s; `src/error.rs` writes them with its own short formatter,
/// since core's float formatting (`core::num::flt2dec`) keeps bounds checks and asserts the
/// optimizer cannot remove, which this check would (rightly) reject.
pub fn errors() {
    let p = Param::new("material.shininess");
    let all = [
        Error::NotFinite(p),
        Error::Negative(p.of_light(2)),
        Error::OutOfRange {
            param: p,
            value: f(200.0),
            min: 0.0,
            max: 128.0,
        },
        Error::ZeroVector(p),
        Error::ZeroAttenuation,
        Error::EmptySpotEdge { light: Some(1) },
        Error::EmptySpotEdge { light: None },
        Error::SingularMatrix,
        Error::NonFiniteMatrix,
        Error::LengthMismatch {
            slice: "normal[1]",
            expected: 4,
            found: 3,
        },
        Error::VisibilityCount {
            expected: 2,
            found: 1,
        },
        Error::VisibilityLength {
            light: 1,
            expected: 2,
            found: 1,
        },
        Error::ZeroWidth,
        Error::NotRectangular { len: 7, width: 2 },
        Error::PointOutOfRange {
            slice: "specular_power",
            index: 3,
            value: f(5000.0),
            min: 0.0,
            max: 4096.0,
        },
    ];
    for e in black_box(all) {
        let mut b = Buf {
            bytes: [0; 160],
            len: 0,
        };
        sink(write!(b, "{e}"));
        sink(e);
        sink(write!(b, "{}", p.of_light(black_box(7))));
        sink(write!(b, "{p}"));
        sink(b.bytes);
    }
}
