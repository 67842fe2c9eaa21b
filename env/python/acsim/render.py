"""Headless frames for the ``"rgb_array"`` render mode, drawn with numpy only.

Left half: an attitude indicator (sky and ground split by the horizon, rolled by φ and
shifted by θ, with the commanded attitude as a yellow line in the attitude task). Right half:
the ground track seen from above, north up, with the target (heading arrow or waypoint) in red.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["render_frame", "FRAME_SHAPE"]

H, W = 200, 400
#: Shape of every frame: (height, width, RGB).
FRAME_SHAPE = (H, W, 3)

_SKY = np.array([70, 130, 200], np.uint8)
_GROUND = np.array([140, 95, 50], np.uint8)
_YY, _XX = np.mgrid[0:H, 0 : W // 2].astype(np.float64)
_CX, _CY = W / 4, H / 2
_PX_PER_RAD = H / 2 / np.radians(30.0)


def _horizon_side(phi: float, theta: float) -> np.ndarray:
    """True where the pixel shows sky for roll ``phi`` and pitch ``theta`` (rad)."""
    # Screen coordinates relative to the centre, y up; the horizon is rolled by -phi and
    # lies theta below the centre in pitch.
    x, y = _XX - _CX, _CY - _YY
    c, s = np.cos(phi), np.sin(phi)
    v = -s * x + c * y  # distance along the aircraft's up axis
    return np.asarray(v > -theta * _PX_PER_RAD, dtype=np.bool_)


def _line(img: np.ndarray, p0: tuple[float, float], p1: tuple[float, float], color: Sequence[int]) -> None:
    n = int(max(abs(p1[0] - p0[0]), abs(p1[1] - p0[1]), 1)) + 1
    xs = np.clip(np.linspace(p0[0], p1[0], n).round().astype(int), 0, img.shape[1] - 1)
    ys = np.clip(np.linspace(p0[1], p1[1], n).round().astype(int), 0, img.shape[0] - 1)
    img[ys, xs] = color


def render_frame(task: str, info: dict[str, Any], track: Sequence[tuple[float, float]]) -> np.ndarray:
    """One RGB frame (uint8, ``FRAME_SHAPE``) from an env's info and its ground track."""
    x = np.asarray(info["state"], dtype=np.float64)
    target = np.asarray(info["target"], dtype=np.float64)
    phi, theta, psi = float(x[3]), float(x[4]), float(x[5])
    img = np.empty(FRAME_SHAPE, np.uint8)
    sky = _horizon_side(phi, theta)
    img[:, : W // 2] = np.where(sky[..., None], _SKY, _GROUND)
    if task == "attitude_tracking":
        c, s = np.cos(phi - target[0]), np.sin(phi - target[0])
        dy = (target[1] - theta) * _PX_PER_RAD
        _line(img, (_CX - 40 * c, _CY - dy + 40 * s), (_CX + 40 * c, _CY - dy - 40 * s), (255, 220, 0))
    # Aircraft symbol (fixed wings in the centre).
    _line(img, (_CX - 30, _CY), (_CX - 8, _CY), (0, 0, 0))
    _line(img, (_CX + 8, _CY), (_CX + 30, _CY), (0, 0, 0))
    # Ground track, north up, scaled to fit.
    right = img[:, W // 2 :]
    right[:] = (235, 235, 235)
    pts = np.asarray(track, dtype=np.float64).reshape(-1, 2)
    wps = target[None, :2] if task == "waypoints" else np.zeros((0, 2))
    allp = np.vstack([pts, wps]) if len(wps) else pts
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    span = max(float((hi - lo).max()), 2000.0) * 1.2
    mid = (lo + hi) / 2

    def to_px(n: float, e: float) -> tuple[float, float]:
        return ((e - mid[1]) / span * (W // 2 - 10) + W // 4, H / 2 - (n - mid[0]) / span * (H - 10))

    for (n0, e0), (n1, e1) in zip(pts[:-1], pts[1:]):
        _line(right, to_px(n0, e0), to_px(n1, e1), (30, 30, 30))
    px, py = to_px(*pts[-1]) if len(pts) else (W / 4, H / 2)
    _line(right, (px, py), (px + 12 * np.sin(psi), py - 12 * np.cos(psi)), (0, 90, 255))
    if task == "waypoints":
        wx, wy = to_px(target[0], target[1])
        for d in range(-4, 5):
            _line(right, (wx - 4, wy + d), (wx + 4, wy + d), (220, 0, 0))
    elif task == "heading_hold":
        _line(right, (px, py), (px + 25 * np.sin(target[0]), py - 25 * np.cos(target[0])), (220, 0, 0))
    return img
