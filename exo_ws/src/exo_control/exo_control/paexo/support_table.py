"""Per-subject PAEXO force table over the arm elevation angle beta (seed 003 §IV, Fig. 6a).

The manufacturer provided, per subject, the raw forces as a table over beta (seed 003 §IV);
its file format is not given in the seed, so this module defines a plain CSV, one file per arm:

    # comment lines start with '#', blank lines are ignored
    beta_deg,F_RSRF_N,F_RHF_N          <- header (left arm: beta_deg,F_RSLF_N,F_RHF_N)
    0,0.0,0.0
    30,21.5,20.1
    ...

* ``beta_deg``: arm elevation angle, degrees (see ``angles.elevation_angle``), strictly
  increasing, at least 2 rows;
* ``F_RSRF_N`` / ``F_RSLF_N``: magnitude (N, >= 0) of the support force at that arm's bracelet;
* ``F_RHF_N``: magnitude (N, >= 0) of that arm's share of the hip-belt force.

Between rows the forces are interpolated linearly; outside ``[beta_min, beta_max]`` they are
clamped to the end rows and the look-up is flagged ``clamped``. Anything else (wrong header,
wrong number of fields, non-numbers, NaN, negative force, non-increasing beta) raises
``ForceTableError`` naming the file and the 1-based line.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ForceTableError

ARM_COLUMNS = {"right": "F_RSRF_N", "left": "F_RSLF_N"}
HIP_COLUMN = "F_RHF_N"


@dataclass(frozen=True)
class SupportLookup:
    """Forces for one arm at one beta: arm force (N), hip share (N), clamped flag."""

    arm_force: float
    hip_force: float
    clamped: bool


@dataclass(frozen=True)
class ForceTable:
    """A validated force table of one arm; ``beta`` in rad, forces in N."""

    side: str
    beta: np.ndarray
    arm_force: np.ndarray
    hip_force: np.ndarray
    source: str = "<table>"

    def lookup(self, beta: float) -> SupportLookup:
        """Linear interpolation at ``beta`` (rad); clamp + flag outside the table range."""
        if not math.isfinite(beta):
            raise ForceTableError(self.source, 0, f"look-up at non-finite beta {beta}")
        clamped = bool(beta < self.beta[0] or beta > self.beta[-1])
        b = min(max(beta, self.beta[0]), self.beta[-1])
        return SupportLookup(float(np.interp(b, self.beta, self.arm_force)),
                             float(np.interp(b, self.beta, self.hip_force)), clamped)


def parse_force_table(text: str, side: str, source: str = "<table>") -> ForceTable:
    """Parse the CSV text of one arm's table (format in the module docstring)."""
    if side not in ARM_COLUMNS:
        raise ForceTableError(source, 0, f"side must be 'right' or 'left', got {side!r}")
    expected = ["beta_deg", ARM_COLUMNS[side], HIP_COLUMN]
    header_seen = False
    rows: list[tuple[float, float, float]] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        fields = [f.strip() for f in line.split(",")]
        if not header_seen:
            if fields != expected:
                raise ForceTableError(source, lineno, f"header must be {','.join(expected)}, got {line!r}")
            header_seen = True
            continue
        if len(fields) != 3:
            raise ForceTableError(source, lineno, f"expected 3 comma-separated fields, got {len(fields)}")
        try:
            values = tuple(float(f) for f in fields)
        except ValueError:
            raise ForceTableError(source, lineno, f"not a number in {line!r}") from None
        for name, v in zip(expected, values):
            if not math.isfinite(v):
                raise ForceTableError(source, lineno, f"{name} is not finite ({v})")
        if values[1] < 0.0 or values[2] < 0.0:
            raise ForceTableError(source, lineno, "forces are magnitudes and must be >= 0")
        if rows and values[0] <= rows[-1][0]:
            raise ForceTableError(source, lineno, f"beta_deg must increase strictly ({values[0]} after {rows[-1][0]})")
        rows.append(values)
    if not header_seen:
        raise ForceTableError(source, 0, f"empty table: no header {','.join(expected)}")
    if len(rows) < 2:
        raise ForceTableError(source, 0, f"at least 2 data rows needed, got {len(rows)}")
    data = np.array(rows)
    return ForceTable(side, np.deg2rad(data[:, 0]), data[:, 1].copy(), data[:, 2].copy(), source)


def load_force_table(path: str | Path, side: str) -> ForceTable:
    """Read and parse one arm's CSV table from ``path``."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as exc:
        raise ForceTableError(str(p), 0, f"cannot read: {exc.strerror or exc}") from None
    return parse_force_table(text, side, str(p))
