"""Plug-in grasp backend: an AnyGrasp-style HTTP endpoint predicting 6-DoF grasps on the full
scene cloud (collision detection is the endpoint's job).

Wire format::

    POST <url>  {"points_m_b64": "<float32 (N,3), world frame>", "colors_b64": "<uint8 (N,3)>",
                 "target_b64": "<bool (N,) points on the segmented target>", "n_points": N}
    200         {"grasps": [{"translation_m": [x, y, z], "rotation": [[3x3, columns x y z]],
                             "width_m": w, "depth_m": d, "score": s}, ...]}

The rotation's columns follow our TCP frame (z approach, y closing axis). Grasps then go
through the same filter chain as the embedded sampler's.

Errors::

    GraspBackendError    the endpoint failed or replied out of format
"""

from __future__ import annotations

import base64

import httpx
import numpy as np

from services.grasp.sampler import GraspCandidates

__all__ = ["GraspBackendError", "HttpGraspBackend", "candidates_to_wire", "decode_request"]


class GraspBackendError(Exception):
    pass


def _b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode()


def decode_request(body: dict[str, object]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(points, colors, target mask) of a request body: for endpoint implementations."""
    n = int(str(body["n_points"]))
    pts = np.frombuffer(base64.b64decode(str(body["points_m_b64"])), np.float32).reshape(n, 3)
    col = np.frombuffer(base64.b64decode(str(body["colors_b64"])), np.uint8).reshape(n, 3)
    tgt = np.frombuffer(base64.b64decode(str(body["target_b64"])), np.bool_).reshape(n)
    return pts, col, tgt


def candidates_to_wire(c: GraspCandidates) -> dict[str, object]:
    return {
        "grasps": [
            {
                "translation_m": c.positions[i].tolist(),
                "rotation": c.rotations[i].tolist(),
                "width_m": float(c.widths[i]),
                "depth_m": float(c.depths[i]),
                "score": float(c.scores[i]),
            }
            for i in range(len(c))
        ]
    }


class HttpGraspBackend:
    def __init__(self, url: str, timeout_s: float = 30.0) -> None:
        self.url = url
        self._client = httpx.AsyncClient(timeout=timeout_s)

    async def sample(
        self, points: np.ndarray, colors: np.ndarray, target: np.ndarray
    ) -> GraspCandidates:
        body = {
            "points_m_b64": _b64(points.astype(np.float32)),
            "colors_b64": _b64(colors.astype(np.uint8)),
            "target_b64": _b64(target.astype(np.bool_)),
            "n_points": len(points),
        }
        try:
            resp = await self._client.post(self.url, json=body)
            resp.raise_for_status()
            grasps = resp.json()["grasps"]
            R = np.array([g["rotation"] for g in grasps], dtype=float).reshape(-1, 3, 3)
            t = np.array([g["translation_m"] for g in grasps], dtype=float).reshape(-1, 3)
            w = np.array([g["width_m"] for g in grasps], dtype=float)
            d = np.array([g.get("depth_m", 0.0) for g in grasps], dtype=float)
            s = np.array([g["score"] for g in grasps], dtype=float)
        except (httpx.HTTPError, KeyError, ValueError, TypeError) as exc:
            raise GraspBackendError(f"grasp endpoint {self.url}: {exc}") from exc
        return GraspCandidates(R, t, w, d, s, sampled=len(grasps), collision_free=len(grasps))

    async def aclose(self) -> None:
        await self._client.aclose()
