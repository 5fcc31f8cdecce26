"""The project's own subjects (`exo_description/urdf/subjects.yaml`) and `exo make-model`.

Each subject is a name, a height (m) and a mass (kg); its URDF is `generate_urdf(height, mass,
name=<name>)` (`model.anthropometric`). The shipped files are regenerated from the table with
`exo make-model --subjects [--out DIR]`; one subject from any anthropometrics with
`exo make-model --height 1.75 --mass 70 --out subject.urdf [--name NAME]`.
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import yaml

from exo_estimation.errors import ModelError
from exo_estimation.model.anthropometric import generate_urdf
from exo_estimation.model.resolve import description_dir

TABLE = "subjects.yaml"


@dataclass(frozen=True)
class Subject:
    name: str
    height_m: float
    mass_kg: float
    source: str

    def urdf(self) -> str:
        return generate_urdf(self.height_m, self.mass_kg, name=self.name)


def load_table(path: str | Path | None = None) -> list[Subject]:
    """The subjects of `subjects.yaml` (default: the installed exo_description's)."""
    path = Path(path) if path is not None else description_dir() / TABLE
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ModelError(f"{path}: cannot read the subject table: {exc}") from None
    rows = (doc or {}).get("subjects") if isinstance(doc, dict) else None
    if not isinstance(rows, dict) or not rows:
        raise ModelError(f"{path}: expected a 'subjects:' mapping of name -> {{height_m, mass_kg, source}}")
    out = []
    for name, row in rows.items():
        try:
            out.append(Subject(str(name), float(row["height_m"]), float(row["mass_kg"]), str(row.get("source", ""))))
        except (KeyError, TypeError, ValueError):
            raise ModelError(f"{path}: subjects.{name}: needs numeric height_m and mass_kg") from None
    return out


def write_subjects(out_dir: str | Path, table: str | Path | None = None) -> list[Path]:
    """Write `<name>.urdf` for every subject of the table into `out_dir`; returns the paths."""
    out_dir = Path(out_dir)
    paths = []
    for s in load_table(table):
        p = out_dir / f"{s.name}.urdf"
        p.write_text(s.urdf(), encoding="utf-8")
        paths.append(p)
    return paths


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="exo make-model",
                                 description="a 48-DoF human URDF from anthropometrics (Winter's tables)")
    ap.add_argument("--height", type=float, help="subject height, m (1.0-2.5)")
    ap.add_argument("--mass", type=float, help="subject mass, kg (20-200)")
    ap.add_argument("--name", default="generated_human", help="robot name in the URDF")
    ap.add_argument("--out", help="output .urdf (one subject) or folder (--subjects)")
    ap.add_argument("--subjects", action="store_true",
                    help="regenerate every subject of exo_description's subjects.yaml")
    ap.add_argument("--table", help="subject table to use with --subjects (default: the installed one)")
    args = ap.parse_args(argv)
    try:
        if args.subjects:
            out = Path(args.out) if args.out else Path(args.table).parent if args.table else description_dir()
            for p in write_subjects(out, args.table):
                print(f"exo make-model: wrote {p}")
            return 0
        if args.height is None or args.mass is None or not args.out:
            ap.error("give --height, --mass and --out (or --subjects)")
        Path(args.out).write_text(generate_urdf(args.height, args.mass, name=args.name), encoding="utf-8")
        print(f"exo make-model: wrote {args.out} ({args.height} m, {args.mass} kg)")
        return 0
    except (ModelError, OSError) as exc:
        print(f"exo make-model: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
