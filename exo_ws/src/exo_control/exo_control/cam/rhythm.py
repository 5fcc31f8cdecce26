"""Shoulder rhythm: the glenohumeral centre (CGH) moving with the arm elevation (seed 002 §2.6,
eq. 2.2-2.6; the same model is seed 000 eq. 1.1-1.3).

Frontal plane, origin at the sternoclavicular joint (cm in seed 000, m here):

    x_CGH = (-l_c cos(alpha - 90) + l_s sin(beta + alpha)) h / h_ref                (eq. 2.2)
    y_CGH = ( l_c sin(alpha - 90) + l_s cos(beta + alpha)) h / h_ref
    alpha = 99 + Delta alpha,  beta = 143 + Delta beta,  eta = 118 + Delta eta (deg)  (eq. 2.4-2.6)

``l_c = 149.4 mm`` (clavicle), ``l_s = 66.8 mm`` (scapula), ``h_ref = 1.80 m``, ``h`` the subject's
height; ``theta1`` the arm elevation (deg). The increments are linear between the phase limits
theta1 = 0, 30, 80, 140, 180 deg:

    Delta alpha = 0, 4, 15, 15, 24;   Delta beta = 0, 0, 0, 35, 35;   Delta eta = 0, 26, 65, 90, 121

Decision: Table 2.1 prints the Delta alpha and Delta eta columns swapped; the thesis's own code
(Appendix D.3) uses the assignment above, which is also seed 000's eq. 1.2-1.3 (alpha = 0.13
theta1 + 99 ... 114 deg; printed, alpha would reach 220 deg). Either way the chain closes,
``alpha + beta + eta - 360 = theta1`` (tested). The code's x has the
opposite sign (a mirrored lateral axis); eq. 2.2 is used as printed. ``l_c``: the code's 0.14999 m
is taken as a typing slip for the text's 149.4 mm (seed 000: 14.94 cm).
"""
from __future__ import annotations

import numpy as np

PHASES_DEG = (0.0, 30.0, 80.0, 140.0, 180.0)
D_ALPHA_DEG = (0.0, 4.0, 15.0, 15.0, 24.0)
D_BETA_DEG = (0.0, 0.0, 0.0, 35.0, 35.0)
D_ETA_DEG = (0.0, 26.0, 65.0, 90.0, 121.0)
ALPHA0, BETA0, ETA0 = 99.0, 143.0, 118.0
L_C, L_S, H_REF = 0.1494, 0.0668, 1.80


def rhythm_angles(theta1_deg):
    """(alpha, beta, eta) in deg at the elevation ``theta1_deg`` (0-180, array-friendly)."""
    t = np.clip(np.asarray(theta1_deg, dtype=float), PHASES_DEG[0], PHASES_DEG[-1])
    return (ALPHA0 + np.interp(t, PHASES_DEG, D_ALPHA_DEG), BETA0 + np.interp(t, PHASES_DEG, D_BETA_DEG),
            ETA0 + np.interp(t, PHASES_DEG, D_ETA_DEG))


def cgh_position(theta1_deg, height_m: float = H_REF, l_c: float = L_C, l_s: float = L_S):
    """(x, y) of the CGH (m) from eq. 2.2 at elevation ``theta1_deg``."""
    a, b, _ = (np.deg2rad(v) for v in rhythm_angles(theta1_deg))
    s = height_m / H_REF
    x = (-l_c * np.cos(a - np.pi / 2) + l_s * np.sin(b + a)) * s
    y = (l_c * np.sin(a - np.pi / 2) + l_s * np.cos(b + a)) * s
    return x, y
