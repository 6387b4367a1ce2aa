//! Cortex-M4F firmware for QEMU's `mps2-an386`: `phong` on the target it claims, checked and timed.
//!
//! Prints, over semihosting:
//! 1. the reference lines of the determinism table (`shade_point`, `shade_point_split`, `reflect`,
//!    `half_vector`, attenuation factors, spot cosines, `NormalMatrix` and its `transform`) for the
//!    fixed cases of `tests/cases/mod.rs` (included from there, so host and target shade the same
//!    inputs), in the format of `tests/data/determinism.txt`;
//! 2. the `batch` lines (`batch::shade` over the same scenes and points) and `tbatch` lines
//!    (`batch::transform_normals`); `ci/check_bits.py` compares all of it with the host's table;
//! 3. `#` lines: instructions per point and per lane-light for `batch::shade` (on
//!    `lanes::Single`, the SIMD lanes' `pow`), `batch::shade_lanes::<f32>` (the reference's
//!    `libm::powf`) and `shade_point` on the reference workload
//!    (`shared/bench/workload.md`, 64 points), at shininess 32 (squaring) and 32.5 (polynomial
//!    `pow` for SIMD lanes, `libm::powf` for `f32`).
//!
//! Then exits QEMU through semihosting (status 0; a panic exits with a failure). Run:
//! `qemu-system-arm -M mps2-an386 -nographic -semihosting-config enable=on,target=native
//! -icount shift=0 -kernel target/thumbv7em-none-eabihf/release/phong-m4f` (`ci/cross.sh` does).
//!
//! Counting: with `-icount shift=0` QEMU advances its virtual clock by exactly 1 ns per executed
//! instruction, and SysTick (on the core clock) counts that virtual clock. The firmware calibrates
//! instructions per SysTick tick against `cortex_m::asm::delay`, a loop of a known instruction
//! count (pinned by Cargo.lock: cortex-m 0.7.10), so the figures are executed instructions (not
//! cycles: QEMU models no pipeline, and a real M4F spends 1 cycle on most instructions but more
//! on loads, divisions and square roots).

#![no_std]
#![no_main]
// The generator fills three arrays per index, in the benchmark's order.
#![allow(clippy::needless_range_loop)]

use core::fmt::{self, Write};
use core::hint::black_box;

use cortex_m::peripheral::SYST;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hio};
use glam::Vec3;
use panic_semihosting as _;
use phong::batch::{self, Surfaces};
use phong::{Attenuation, Light, Material, Scene, Viewer};

#[path = "../../../tests/cases/mod.rs"]
mod cases;

/// Semihosting stdout, one host call per line.
struct Out {
    host: hio::HostStream,
    buf: [u8; 256],
    len: usize,
}

impl Out {
    fn flush(&mut self) -> fmt::Result {
        let r = self.host.write_all(&self.buf[..self.len]);
        self.len = 0;
        r.map_err(|_| fmt::Error)
    }
}

impl Write for Out {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for &b in s.as_bytes() {
            if self.len == self.buf.len() {
                self.flush()?;
            }
            self.buf[self.len] = b;
            self.len += 1;
            if b == b'\n' {
                self.flush()?;
            }
        }
        Ok(())
    }
}

/// SysTick's 24-bit range.
const RELOAD: u32 = 0x00ff_ffff;

/// SysTick ticks spent in `f` (SysTick counts down; at most one wrap, so `f` must take fewer than
/// 2²⁴ ticks).
fn ticks(f: impl FnOnce()) -> u32 {
    let start = SYST::get_current();
    f();
    let end = SYST::get_current();
    start.wrapping_sub(end) & RELOAD
}

/// Points of the reference workload.
const N: usize = 64;

/// The reference workload's points (`phong_reference::fixtures::workload::Points`, whose
/// generator this `no_std` firmware copies): `[p, n, albedo]`, SoA.
fn workload_points() -> [[[f32; N]; 3]; 3] {
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        ((s.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40) as f32) / (1u64 << 24) as f32
    };
    let mut out = [[[0.0; N]; 3]; 3];
    for i in 0..N {
        for axis in &mut out[0] {
            axis[i] = 2.0 * next() - 1.0;
        }
        let v = loop {
            let v = Vec3::new(2.0 * next() - 1.0, 2.0 * next() - 1.0, 2.0 * next() - 1.0);
            if (0.01..=1.0).contains(&v.length_squared()) {
                break v.normalize();
            }
        };
        for c in 0..3 {
            out[1][c][i] = v[c];
            out[2][c][i] = next();
        }
    }
    out
}

/// Calibrates SysTick against `asm::delay`, then prints the instruction table of the reference
/// workload.
fn timing(out: &mut Out, syst: &mut SYST) -> fmt::Result {
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(RELOAD);
    syst.clear_current();
    syst.enable_counter();

    // Instructions per tick: `asm::delay(c)` (cortex-m 0.7.10) runs `c + 1` iterations of a
    // two-instruction loop (`subs`, `bne`), `2c + 2` instructions. The difference of two lengths
    // cancels the call overhead. (Expected: 40, SysTick's 25 MHz against 1 ns per instruction.)
    const CAL: u32 = 2_000_000;
    let t1 = ticks(|| cortex_m::asm::delay(CAL));
    let t2 = ticks(|| cortex_m::asm::delay(2 * CAL));
    let per_tick = f64::from(2 * CAL) / f64::from(t2.saturating_sub(t1).max(1));
    writeln!(
        out,
        "# SysTick calibration: {t1} and {t2} ticks for delay({CAL}) and delay({}): {per_tick:.2} instructions per tick",
        2 * CAL
    )?;

    let [p, n, c] = workload_points();
    let lights_at = [
        (Vec3::new(2.0, 2.0, 2.0), Vec3::new(1.0, 1.0, 1.0)),
        (Vec3::new(-2.0, 1.0, 3.0), Vec3::new(1.0, 0.6, 0.3)),
        (Vec3::new(0.0, -3.0, 1.0), Vec3::new(0.3, 0.5, 1.0)),
        (Vec3::new(1.0, 0.0, -2.5), Vec3::new(0.8, 0.8, 0.2)),
    ];
    let att = Attenuation::new(1.0, 0.09, 0.032).map_err(|_| fmt::Error)?;
    let lights = lights_at.map(|(at, color)| Light::point(at, color, att));
    let mut scene = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 5.0)));
    scene.ambient = Vec3::splat(0.2);
    let material = |shininess| Material {
        emissive: Vec3::splat(0.01),
        ..Material::from_coefficients(Vec3::ONE, 0.1, 0.7, 0.5, shininess)
    };
    let mut surf = Surfaces::new([&p[0], &p[1], &p[2]], [&n[0], &n[1], &n[2]]);
    surf.albedo = Some([&c[0], &c[1], &c[2]]);
    let (mut r, mut g, mut b) = ([0.0; N], [0.0; N], [0.0; N]);
    let lane_lights = (N * lights.len()) as f64;
    writeln!(
        out,
        "# instructions (QEMU mps2-an386, -icount shift=0), reference workload: {N} points, {} point lights, Blinn-Phong, local viewer, albedo",
        lights.len()
    )?;
    writeln!(out, "# | entry point | n | per point | per lane-light |")?;
    for shininess in [32.0, 32.5] {
        let m = material(shininess);
        // Warm up once (nothing is cached in QEMU, but keep the two measurements alike).
        batch::shade(&scene, &m, &surf, [&mut r, &mut g, &mut b]).map_err(|_| fmt::Error)?;
        // A row of the table: the instructions `$f` executes, per point and per lane-light.
        // (Macros, not functions: the code the firmware runs between two measurements stays
        // what it was, so the SysTick phase, and the figures, do too.)
        macro_rules! row {
            ($name:expr, $f:expr) => {
                let insn = f64::from(ticks($f)) * per_tick;
                writeln!(
                    out,
                    concat!("# | ", $name, " | {} | {:.0} | {:.0} |"),
                    shininess,
                    insn / N as f64,
                    insn / lane_lights
                )?;
            };
        }
        // A batch entry point on the workload.
        macro_rules! batch_row {
            ($entry:path) => {
                row!(stringify!($entry), || {
                    let res = $entry(
                        black_box(&scene),
                        black_box(&m),
                        black_box(&surf),
                        [&mut r, &mut g, &mut b],
                    );
                    black_box(res).ok();
                });
            };
        }
        batch_row!(batch::shade);
        batch_row!(batch::shade_lanes::<f32>);
        row!("shade_point", || {
            for i in 0..N {
                let pos = Vec3::new(p[0][i], p[1][i], p[2][i]);
                let nn = Vec3::new(n[0][i], n[1][i], n[2][i]);
                let alb = Vec3::new(c[0][i], c[1][i], c[2][i]);
                black_box(phong::shade_point(black_box(&scene), &m, pos, nn, alb));
            }
        });
    }
    Ok(())
}

fn run() -> fmt::Result {
    let host = hio::hstdout().map_err(|_| fmt::Error)?;
    let mut out = Out {
        host,
        buf: [0; 256],
        len: 0,
    };
    cases::reference(&mut out)?;
    cases::batch(&mut out)?;
    let mut core = cortex_m::Peripherals::take().ok_or(fmt::Error)?;
    timing(&mut out, &mut core.SYST)?;
    writeln!(out, "# done")?;
    out.flush()
}

#[entry]
fn main() -> ! {
    match run() {
        Ok(()) => debug::exit(debug::EXIT_SUCCESS),
        Err(_) => debug::exit(debug::EXIT_FAILURE),
    }
    // Not reached under QEMU (semihosting exit ends it); on hardware without a debugger, wait.
    loop {
        cortex_m::asm::wfi();
    }
}
