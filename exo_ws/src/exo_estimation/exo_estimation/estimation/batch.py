"""`exo estimate CASE.npz --out RESULT.npz [--mode sot|task2] [--session NE|WE] [--params FILE]`.

Runs the estimator (`estimator.Estimator`) frame by frame over a case file
(docs/formats/estimator-case.md) and writes the result file. A plain-text progress
line goes to stderr every 2 % (frames done, frames/s). Exit codes: 0 ok, 2 bad arguments or
case/parameter key (the message names the key), 3 a frame that cannot be estimated (the message
names the frame and field, e.g. Task 1 not identifiable).
The session defaults to WE when the case has exoskeleton forces, else NE. The case's payloads and
gravity override those of the parameter file.
"""
from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from exo_estimation.errors import CaseFormatError, ExoEstimationError, MeasurementError, ModelError
from exo_estimation.estimation.case_io import case_frames, case_payloads, read_case, write_result
from exo_estimation.estimation.estimator import Estimator
from exo_estimation.estimation.params import EstimatorParams
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.resolve import resolve_urdf


class Progress:
    """Plain-text progress on a stream every `step` fraction (frames/s)."""

    def __init__(self, total: int, stream=None, step: float = 0.02):
        self.total, self.stream, self.step = max(total, 1), stream or sys.stderr, step
        self.t0 = time.perf_counter()
        self.next = step

    def update(self, done: int) -> None:
        frac = done / self.total
        if frac + 1e-12 >= self.next or done == self.total:
            dt = time.perf_counter() - self.t0
            rate = done / dt if dt > 0 else float("inf")
            print(f"estimate: {100 * frac:5.1f} % ({done}/{self.total} frames, {rate:.0f} frames/s)",
                  file=self.stream, flush=True)
            while self.next <= frac + 1e-12:
                self.next += self.step


def estimator_for_case(case: dict, params: EstimatorParams, mode: str, session: str | None) -> Estimator:
    hm = HumanModel.from_urdf(resolve_urdf(case["urdf"]))
    if case["base_link"] != hm.base_link:
        raise CaseFormatError("base_link", f"case says '{case['base_link']}' but the model's base is '{hm.base_link}'")
    params = params.replace(payloads=case_payloads(case), gravity=tuple(float(g) for g in case["gravity"]))
    if session is None:
        session = "WE" if len(case["exo_links"]) else "NE"
    imus = [(link, H) for link, H in zip(case["imu_links"], case["imu_link_H_sensor"])]
    try:
        return Estimator(hm, params, mode=mode, session=session, imus=imus,
                         contact_links=tuple(case["contact_links"]))
    except MeasurementError as exc:
        raise CaseFormatError(exc.field, str(exc)) from None


def run(case: dict, params: EstimatorParams, mode: str = "sot", session: str | None = None,
        progress: bool = True) -> dict:
    """Estimate every frame of `case`; returns the result dict (result-file keys + extras)."""
    est = estimator_for_case(case, params, mode, session)
    T = len(case["t"])
    names = tuple(case["joint_names"])
    idx = est.hm.joint_indices(names)
    tau = np.zeros((T, len(names)))
    var = np.zeros((T, len(names)))
    ext = np.zeros((T, est.nb, 6))
    st = np.zeros(T)
    effort_wb = np.zeros(T)
    rel = np.zeros((T, 3))
    bar = Progress(T) if progress else None
    for f, frame in enumerate(case_frames(case)):
        try:
            r = est.estimate(frame)
        except ExoEstimationError as exc:
            raise FrameError(f, exc) from None
        tau[f], var[f] = r.tau[idx], r.tau_var[idx]
        ext[f] = r.ext_wrenches
        st[f] = r.solve_time_s
        effort_wb[f] = r.effort_whole_body
        rel[f] = [r.relative_error[g] for g in ("accelerometers", "shoes", "exo")]
        if bar:
            bar.update(f + 1)
    return {"joint_names": np.array(names), "tau": tau, "tau_var": var,
            "ext_wrench_links": np.array(est.body_links), "ext_wrenches": ext, "solve_time_s": st,
            "effort_whole_body": effort_wb, "relative_error": rel,
            "relative_error_groups": np.array(["accelerometers", "shoes", "exo"]),
            "mode": np.array(mode), "session": np.array(est.session)}


class FrameError(Exception):
    def __init__(self, frame: int, exc: Exception):
        super().__init__(f"frame {frame}: {exc}")
        self.frame, self.exc = frame, exc


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="exo estimate", description="batch joint-torque estimation of a case .npz")
    ap.add_argument("case")
    ap.add_argument("--out", required=True)
    ap.add_argument("--mode", choices=("sot", "task2"), default="sot")
    ap.add_argument("--session", choices=("NE", "WE"), default=None)
    ap.add_argument("--params", default=None, help="YAML file of estimator parameters")
    ap.add_argument("--quiet", action="store_true")
    try:
        args = ap.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    try:
        params = EstimatorParams.from_yaml(args.params) if args.params else EstimatorParams()
        case = read_case(args.case)
        result = run(case, params, args.mode, args.session, progress=not args.quiet)
        write_result(args.out, result)
    except CaseFormatError as exc:
        print(f"exo estimate: {args.case}: bad key {exc}", file=sys.stderr)
        return 2
    except MeasurementError as exc:
        print(f"exo estimate: bad parameter or key {exc}", file=sys.stderr)
        return 2
    except ModelError as exc:
        print(f"exo estimate: urdf: {exc}", file=sys.stderr)
        return 2
    except FrameError as exc:
        print(f"exo estimate: {exc}", file=sys.stderr)
        return 3
    T = len(result["t"]) if "t" in result else result["tau"].shape[0]
    if not args.quiet:
        print(f"exo estimate: wrote {args.out} ({T} frames, median {1e3 * np.median(result['solve_time_s']):.2f} ms/frame)",
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
