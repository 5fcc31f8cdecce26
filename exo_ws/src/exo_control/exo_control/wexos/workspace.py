"""Covered fraction of the human wrist workspace by the W-EXOS (seed 001 §4.4.1: "93.3 %").

Two definitions, both computed (the seed does not say which it used):

* `range_product_fraction`: per axis min(device span, ROM span) / ROM span, multiplied
  (J1 220 vs PS 180, J2 62 vs RUD 60, J3 159 vs FE 170 deg -> 159/170 = 93.5 %). This is the
  figure the thesis's "-6.5 %" on FE implies; it ignores the coupling of the joints.
* `covered_fraction`: the orientation workspace proper. The ROM box [PS] x [RUD] x [FE]
  (seed 001 SPEC. 1) is sampled on a regular grid of `n` points per axis (uniform in the
  wrist angles, end points included); a sample is covered when the closed-form inverse map
  has a solution inside the device joint ranges. Lower than the product: the ROM corners
  (combined PS + RUD + FE extremes) need J2/J3 excursions beyond the ranges, which the
  thesis set from one combined sinusoidal trajectory (+106/-110, +46/-16, +72/-94 deg).
"""
from __future__ import annotations

import numpy as np

from exo_control.errors import UnreachableOrientation, WexosParameterError
from exo_control.wexos.kinematics import DeviceRanges, WexosKinematics, WristROM, wrist_rotation


def range_product_fraction(ranges: DeviceRanges | None = None, rom: WristROM | None = None) -> float:
    """prod_i min(device span_i, ROM span_i) / ROM span_i (dimensionless)."""
    ranges = ranges or DeviceRanges()
    rom = rom or WristROM()
    dev = ranges.span_deg()
    hum = rom.span_deg()
    return float(np.prod(np.minimum(dev, hum) / hum))


def rom_grid(rom: WristROM | None = None, n: int = 21) -> np.ndarray:
    """(n^3, 3) wrist angles [PS, RUD, FE] (rad) on a regular grid of the ROM box."""
    if n < 2:
        raise WexosParameterError("n", f"need at least 2 samples per axis, got {n}")
    rom = rom or WristROM()
    axes = [np.radians(np.linspace(lo, hi, n)) for lo, hi in zip(rom.lower_deg, rom.upper_deg)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def covered_fraction(kin: WexosKinematics | None = None, rom: WristROM | None = None,
                     n: int = 21) -> float:
    """Fraction (0..1) of ROM-grid orientations reachable inside the device joint ranges."""
    kin = kin or WexosKinematics()
    pts = rom_grid(rom, n)
    ok = 0
    for ang in pts:
        try:
            sols = kin.inverse_solutions(wrist_rotation(ang))
        except UnreachableOrientation:
            continue
        ok += any(kin.ranges.contains(s) for s in sols)
    return ok / len(pts)


def required_joint_ranges_deg(kin: WexosKinematics | None = None, rom: WristROM | None = None,
                              n: int = 21) -> tuple:
    """(min, max) per joint (deg) of the solution nearest to q = 0 over the ROM grid."""
    kin = kin or WexosKinematics()
    qs = np.array([kin.inverse(wrist_rotation(a), enforce_ranges=False) for a in rom_grid(rom, n)])
    return np.degrees(qs.min(axis=0)), np.degrees(qs.max(axis=0))


def main(argv=None) -> int:
    """Print both covered fractions (`python -m exo_control.wexos.workspace [n]`)."""
    import sys
    argv = list(sys.argv[1:] if argv is None else argv)
    n = int(argv[0]) if argv else 31
    lo, hi = required_joint_ranges_deg(n=n)
    print(f"range-product fraction (thesis definition): {100 * range_product_fraction():.1f} % (thesis 93.3 %)")
    print(f"orientation-workspace fraction, {n}^3 grid: {100 * covered_fraction(n=n):.1f} %")
    print(f"joint extremes needed over the ROM box (deg): min {np.round(lo, 1)}, max {np.round(hi, 1)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
