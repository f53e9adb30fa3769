"""The paper's controller in plain NumPy: the baseline nsb is compared against.

Written the way a careful Python user would write it from the paper, with the
closed forms the paper itself gives (they are cheaper than general
pseudo-inverses, so the baseline is as fast as NumPy allows):

- obstacle avoidance, eq. (10)-(14): sigma1 = |p - p_o|, r_hat = (p - p_o)/sigma1,
  v1 = r_hat * lambda1 * (d - sigma1);
- its null-space projector, eq. (15): N1 = I - r_hat r_hat^T;
- activation, eq. (16)-(18) and the text after (16): |r| < thr, theta < rng and
  sigma1 < d, with theta measured against the go-to-goal velocity (the lower
  priority task, the paper's open choice that nsb makes too);
- move to goal, eq. (19)-(22): v2 = Lambda2 (p_g - p), saturated at 5 cm/s;
- the schemes: NSB v = v1 + N1 v2 (eq. 8 for two tasks, where the strict variant
  is the same), MSC v = v1 + v2, LCS v = v1 if |v1| > dead band else v2;
- the command saturated at 5 cm/s, and a holonomic robot integrated by Euler.

Two forms: ``step`` (one robot, one step: the natural loop body) and
``step_many`` (N robots at once, every operation vectorised over the first axis).
"""

from __future__ import annotations

import numpy as np

# Section IV parameter table, and the three open choices nsb makes (scenarios/paper.toml).
START = np.array([0.0, 0.0])
GOAL = np.array([40.0, -3.0])
OBSTACLE = np.array([20.0, -5.0])
THR = 10.0
D = 8.0
LAMBDA_1 = 10.0
LAMBDA_2 = 1.0
DT = 0.05
MAX_SPEED = 5.0
GOAL_TOLERANCE = 0.8
LCS_DEAD_BAND = 0.3
DURATION = 60.0

_IDENTITY = np.eye(2)


def _saturate(v: np.ndarray, limit: float) -> np.ndarray:
    n = np.linalg.norm(v)
    return v * (limit / n) if n > limit else v


def step(p: np.ndarray, scheme: str = "nsb") -> np.ndarray:
    """One control step for a robot at ``p`` (shape (2,)): the commanded velocity."""
    v2 = _saturate(LAMBDA_2 * (GOAL - p), MAX_SPEED)
    r = p - OBSTACLE
    sigma = np.linalg.norm(r)
    r_hat = r / sigma
    # Eq. (16)-(18): theta < rng  <=>  cos(theta) > cos(rng), with r pointing at the obstacle.
    speed = np.linalg.norm(v2)
    cos_theta = -(r_hat @ v2) / speed
    rng = np.arcsin(min(D / sigma, 1.0))
    active = sigma < THR and sigma < D and speed > 0 and np.arccos(np.clip(cos_theta, -1, 1)) < rng
    if not active:
        v = v2
    else:
        v1 = r_hat * (LAMBDA_1 * (D - sigma))
        if scheme in ("nsb", "nsb-strict"):
            v = v1 + (_IDENTITY - np.outer(r_hat, r_hat)) @ v2
        elif scheme == "msc":
            v = v1 + v2
        elif scheme == "lcs":
            v = v1 if np.linalg.norm(v1) > LCS_DEAD_BAND else v2
        else:
            raise ValueError(f"unknown scheme {scheme!r}")
    return _saturate(v, MAX_SPEED)


def _saturate_rows(v: np.ndarray, limit: float) -> np.ndarray:
    n = np.linalg.norm(v, axis=1, keepdims=True)
    return np.where(n > limit, v * (limit / np.maximum(n, limit)), v)


def step_many(P: np.ndarray, scheme: str = "nsb") -> np.ndarray:
    """One control step for N robots at the rows of ``P`` (shape (N, 2)), vectorised."""
    v2 = _saturate_rows(LAMBDA_2 * (GOAL - P), MAX_SPEED)
    r = P - OBSTACLE
    sigma = np.linalg.norm(r, axis=1, keepdims=True)
    r_hat = r / sigma
    speed = np.linalg.norm(v2, axis=1, keepdims=True)
    cos_theta = -np.sum(r_hat * v2, axis=1, keepdims=True) / speed
    rng = np.arcsin(np.minimum(D / sigma, 1.0))
    active = (sigma < THR) & (sigma < D) & (speed > 0) & (np.arccos(np.clip(cos_theta, -1, 1)) < rng)
    v1 = r_hat * (LAMBDA_1 * (D - sigma))
    if scheme in ("nsb", "nsb-strict"):
        # (I - r r^T) v2 = v2 - r (r . v2), row by row.
        combined = v1 + v2 - r_hat * np.sum(r_hat * v2, axis=1, keepdims=True)
    elif scheme == "msc":
        combined = v1 + v2
    elif scheme == "lcs":
        combined = np.where(np.linalg.norm(v1, axis=1, keepdims=True) > LCS_DEAD_BAND, v1, v2)
    else:
        raise ValueError(f"unknown scheme {scheme!r}")
    return _saturate_rows(np.where(active, combined, v2), MAX_SPEED)


def simulate(scheme: str = "nsb") -> tuple[np.ndarray, np.ndarray]:
    """The paper's closed-loop run: positions p_k and commands v_k, k = 0 .. steps-1."""
    p = START.copy()
    ps, vs = [], []
    max_steps = int(np.ceil(DURATION / DT))
    while np.linalg.norm(p - GOAL) >= GOAL_TOLERANCE and len(ps) < max_steps:
        v = step(p, scheme)
        ps.append(p)
        vs.append(v)
        p = p + v * DT
    return np.array(ps), np.array(vs)
