"""Sensor noise models of the simulated suit and shoes, seeded and reproducible.

**Default rule: consistent with the estimator's default covariances** (``EstimatorParams``,
docs/models/estimator.md): for a measurement the estimator weights with a covariance ``sigma^2``, the
simulated white noise has std ``sigma`` and the constant per-sensor bias / offset has std
``OFFSET_FRACTION * sigma`` (0.2): a bias the estimator cannot see in one frame stays small next
to the noise it is told about. (Before this rule the F/T offsets were 0.5 N / 0.05 N m per sensor,
twice / once the estimator's std, and ended up in the unmeasured left-hand estimate: NE RMSE
0.95 N m against a 1 N m limit.) Terms without an estimator covariance (gyro, orientation) keep
their own values.

- IMU accelerometer: ``y = a + b_a + n``, constant bias ``b_a ~ N(0, acc_bias_std^2 I)`` drawn once
  per sensor, white ``n ~ N(0, acc_std^2 I)`` per sample (m/s^2). Default ``acc_std`` =
  sqrt(accelerometer_cov 1.1e-3 (m/s^2)^2) = 0.033 m/s^2, bias 0.2 x 0.033 = 0.0066 m/s^2.
- gyroscope: same structure (rad/s): white 0.01, bias 0.005.
- orientation: ``R_meas = R Exp(b_o) Exp(n_o)`` (rotation vectors in the sensor frame, rad):
  constant offset ``orient_bias_std`` 0.01 rad, white ``orient_std`` 0.005 rad.
- shoe F/T: ``w = w_true + o + n`` per sensor, white noise force sqrt(0.059 N^2) = 0.243 N, torque
  sqrt(2.25e-3 (N m)^2) = 0.047 N m (the estimator's foot F/T covariance, x/y axes, applied
  isotropically), constant offset ``o`` 0.2 x those: 0.049 N, 0.0095 N m. (Each foot sums a front
  and a rear sensor, so the per-foot noise is sqrt(2) x the per-sensor one.)

Two independent streams are spawned from ``seed`` (``numpy.random.SeedSequence``): IMUs and shoes,
so the same seed gives the same readings bit for bit, and changing the shoe rate does not change
the IMU noise. All standard deviations are parameters (0 disables a term).
"""
from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import pinocchio as pin

from exo_estimation.estimation.params import EstimatorParams
from exo_sim_bridge.errors import SimParameterError

OFFSET_FRACTION = 0.2  # bias / offset std as a fraction of the white-noise std (module docstring)
_EST = EstimatorParams()
_ACC_STD = float(np.sqrt(_EST.accelerometer_cov))
_FORCE_STD = float(np.sqrt(_EST.foot_ft_cov[0]))
_TORQUE_STD = float(np.sqrt(_EST.foot_ft_cov[3]))


@dataclass(frozen=True)
class NoiseParams:
    acc_std: float = _ACC_STD
    acc_bias_std: float = OFFSET_FRACTION * _ACC_STD
    gyro_std: float = 0.01
    gyro_bias_std: float = 0.005
    orient_std: float = 0.005
    orient_bias_std: float = 0.01
    force_std: float = _FORCE_STD
    torque_std: float = _TORQUE_STD
    force_offset_std: float = OFFSET_FRACTION * _FORCE_STD
    torque_offset_std: float = OFFSET_FRACTION * _TORQUE_STD

    def __post_init__(self) -> None:
        for f in fields(self):
            val = getattr(self, f.name)
            if not np.isfinite(val) or val < 0:
                raise SimParameterError(f"noise.{f.name}", f"must be a finite value >= 0, got {val}")

    @classmethod
    def zero(cls) -> "NoiseParams":
        return cls(**{f.name: 0.0 for f in fields(cls)})


def _quat_mul_xyzw(q: np.ndarray, r: np.ndarray) -> np.ndarray:
    x1, y1, z1, w1 = q
    x2, y2, z2, w2 = r
    return np.array([w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                     w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2])


def _exp_xyzw(rv: np.ndarray) -> np.ndarray:
    c = pin.Quaternion(pin.exp3(rv)).coeffs()  # x, y, z, w
    return np.asarray(c, dtype=float)


class SensorNoise:
    """Noise for ``n_imu`` IMUs and ``n_shoe`` F/T sensors; biases are drawn at construction."""

    def __init__(self, params: NoiseParams, n_imu: int, n_shoe: int, seed: int = 0) -> None:
        if n_imu < 0 or n_shoe < 0:
            raise SimParameterError("n_imu/n_shoe", "sensor counts must be >= 0")
        self.p = params
        imu_ss, shoe_ss = np.random.SeedSequence(int(seed)).spawn(2)
        self.rng_imu = np.random.default_rng(imu_ss)
        self.rng_shoe = np.random.default_rng(shoe_ss)
        p = params
        self.acc_bias = p.acc_bias_std * self.rng_imu.standard_normal((n_imu, 3))
        self.gyro_bias = p.gyro_bias_std * self.rng_imu.standard_normal((n_imu, 3))
        self.orient_bias = p.orient_bias_std * self.rng_imu.standard_normal((n_imu, 3))
        self.shoe_offset = np.concatenate(
            [p.force_offset_std * self.rng_shoe.standard_normal((n_shoe, 3)),
             p.torque_offset_std * self.rng_shoe.standard_normal((n_shoe, 3))], axis=1)
        self._bias_q = np.array([_exp_xyzw(b) for b in self.orient_bias]).reshape(n_imu, 4)

    def imu(self, acc: np.ndarray, gyro: np.ndarray, quat_xyzw: np.ndarray):
        """Noisy (acc, gyro, quat_xyzw) of one sample, arrays (k, 3), (k, 3), (k, 4)."""
        p, r = self.p, self.rng_imu
        k = acc.shape[0]
        acc_n = acc + self.acc_bias + p.acc_std * r.standard_normal((k, 3))
        gyro_n = gyro + self.gyro_bias + p.gyro_std * r.standard_normal((k, 3))
        white = p.orient_std * r.standard_normal((k, 3))
        quat_n = np.array([_quat_mul_xyzw(_quat_mul_xyzw(quat_xyzw[i], self._bias_q[i]), _exp_xyzw(white[i]))
                           for i in range(k)]).reshape(k, 4)
        quat_n /= np.linalg.norm(quat_n, axis=1, keepdims=True)
        return acc_n, gyro_n, quat_n

    def shoes(self, wrenches: np.ndarray) -> np.ndarray:
        """Noisy shoe readings (s, 6) of one sample."""
        p, r = self.p, self.rng_shoe
        s = wrenches.shape[0]
        white = np.concatenate([p.force_std * r.standard_normal((s, 3)),
                                p.torque_std * r.standard_normal((s, 3))], axis=1)
        return wrenches + self.shoe_offset + white
