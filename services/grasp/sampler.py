"""Antipodal 6-DoF grasp sampling on the full scene cloud (GPD-style), with collision checks.

For points sampled on the target's surface, candidate hand frames are built from the surface
normal (approach = -normal, swept toward straight down) and a set of rolls about the approach.
Each frame is pushed in over a few depths; the deepest one whose jaws and palm clear every
scene point (table included) is kept. Scoring: antipodality of the contact normals along the
closing axis, points between the jaws, centring. All vectorized over frames x points.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d

from services.grasp.gripper import GripperGeometry, gripper_geometry

__all__ = ["GraspCandidates", "SamplerConfig", "sample_grasps"]


@dataclass(frozen=True, slots=True)
class SamplerConfig:
    samples: int = 48  # surface points sampled on the target
    rolls: int = 6  # closing-axis angles per approach over [0, pi)
    approach_blend: tuple[float, ...] = (0.0, 0.6, 1.0)  # 0: -normal, 1: straight down
    # push-in beyond the sampled surface point along approach; negative: stop short of it
    depths_m: tuple[float, ...] = (-0.012, -0.006, 0.0, 0.008, 0.016, 0.024, 0.032)
    voxel_m: float = 0.004
    crop_margin_m: float = 0.09
    min_points_between: int = 6
    clearance_m: float = 0.003
    seed: int = 0


@dataclass(frozen=True, slots=True)
class GraspCandidates:
    """N candidates: rotations (N, 3, 3) with columns x, y (closing), z (approach) in the
    world frame; TCP positions (N, 3); jaw widths needed (N,); depth pushed in (N,); scores."""

    rotations: np.ndarray
    positions: np.ndarray
    widths: np.ndarray
    depths: np.ndarray
    scores: np.ndarray
    sampled: int  # frames evaluated
    collision_free: int  # frames that cleared the scene at some depth

    def __len__(self) -> int:
        return len(self.scores)

    def take(self, idx: np.ndarray) -> GraspCandidates:
        return GraspCandidates(
            self.rotations[idx],
            self.positions[idx],
            self.widths[idx],
            self.depths[idx],
            self.scores[idx],
            self.sampled,
            self.collision_free,
        )


def _downsample(points: np.ndarray, voxel: float) -> o3d.geometry.PointCloud:
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points.astype(np.float64)))
    return pcd.voxel_down_sample(voxel)


def _frames(normals: np.ndarray, cfg: SamplerConfig) -> tuple[np.ndarray, np.ndarray]:
    """Rotation matrices (S, A*R, 3, 3) for each sampled normal."""
    down = np.array([0.0, 0.0, -1.0])
    rots = []
    for n in normals:
        approaches = []
        for b in cfg.approach_blend:
            a = (1 - b) * (-n) + b * down
            norm = np.linalg.norm(a)
            if norm < 1e-6:
                continue
            a = a / norm
            if not any(np.dot(a, q) > 0.995 for q in approaches):
                approaches.append(a)
        frames = []
        for a in approaches:
            ref = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
            u = np.cross(a, ref)
            u /= np.linalg.norm(u)
            v = np.cross(a, u)
            for k in range(cfg.rolls):
                th = np.pi * k / cfg.rolls
                y = np.cos(th) * u + np.sin(th) * v
                x = np.cross(y, a)
                frames.append(np.stack([x, y, a], axis=1))
        rots.append(frames)
    width = max(len(f) for f in rots)
    out = np.full((len(rots), width, 3, 3), np.nan)
    for i, f in enumerate(rots):
        out[i, : len(f)] = f
    return out, np.array([len(f) for f in rots])


def sample_grasps(
    scene_points: np.ndarray,
    target_points: np.ndarray,
    camera_position: np.ndarray,
    cfg: SamplerConfig | None = None,
    geom: GripperGeometry | None = None,
) -> GraspCandidates:
    """Collision-free antipodal candidates on ``target_points`` (world frame, metres)."""
    cfg = cfg or SamplerConfig()
    g = geom or gripper_geometry()
    rng = np.random.default_rng(cfg.seed)
    empty = GraspCandidates(
        np.zeros((0, 3, 3)), np.zeros((0, 3)), np.zeros(0), np.zeros(0), np.zeros(0), 0, 0
    )
    if len(target_points) < cfg.min_points_between:
        return empty
    lo = target_points.min(axis=0) - cfg.crop_margin_m
    hi = target_points.max(axis=0) + cfg.crop_margin_m
    crop = scene_points[np.all((scene_points >= lo) & (scene_points <= hi), axis=1)]
    scene = np.asarray(_downsample(crop, cfg.voxel_m).points)
    obj_pcd = _downsample(target_points, cfg.voxel_m)
    obj_pcd.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=0.012, max_nn=30))
    obj_pcd.orient_normals_towards_camera_location(camera_position.astype(np.float64))
    obj = np.asarray(obj_pcd.points)
    normals = np.asarray(obj_pcd.normals)
    if len(obj) < cfg.min_points_between:
        return empty
    pick = rng.choice(len(obj), size=min(cfg.samples, len(obj)), replace=False)
    rots, _ = _frames(normals[pick], cfg)
    F = rots.shape[1]
    R = rots.reshape(-1, 3, 3)
    anchor = np.repeat(obj[pick], F, axis=0)
    valid = ~np.isnan(R[:, 0, 0])
    R, anchor = R[valid], anchor[valid]
    n = len(R)
    depths = np.asarray(cfg.depths_m)
    best_depth = np.full(n, -1)
    width = np.zeros(n)
    n_between = np.zeros(n)
    antipodal = np.zeros(n)
    centred = np.zeros(n)
    y0, y1 = g.open_half_m, g.open_half_m + g.pad_thickness_m + cfg.clearance_m
    px = g.pad_half_x_m + cfg.clearance_m
    pz0, pz1 = g.pad_z_m
    for di, d in enumerate(depths):  # shallow to deep: the last clear depth wins
        tcp = anchor + R[:, :, 2] * d
        for lo_i in range(0, n, 256):
            sl = slice(lo_i, min(n, lo_i + 256))
            Rt = R[sl]
            rel_s = np.einsum("nij,nmi->nmj", Rt, scene[None, :, :] - tcp[sl, None, :])
            ax, ay, az = np.abs(rel_s[..., 0]), np.abs(rel_s[..., 1]), rel_s[..., 2]
            in_z = (az > pz0 - cfg.clearance_m) & (az < pz1 + cfg.clearance_m)
            finger_hit = (ax < px) & (ay > y0) & (ay < y1) & in_z
            palm_hit = (
                (ax < g.palm_half_x_m + cfg.clearance_m)
                & (ay < g.palm_half_y_m + cfg.clearance_m)
                & (az > g.palm_z_m[0])
                & (az < g.palm_z_m[1] + cfg.clearance_m)
            )
            free = ~(finger_hit.any(axis=1) | palm_hit.any(axis=1))
            rel_o = np.einsum("nij,nmi->nmj", Rt, obj[None, :, :] - tcp[sl, None, :])
            between = (np.abs(rel_o[..., 0]) < g.pad_half_x_m) & (np.abs(rel_o[..., 1]) < y0)
            between &= (rel_o[..., 2] > pz0) & (rel_o[..., 2] < pz1)
            cnt = between.sum(axis=1)
            ok = free & (cnt >= cfg.min_points_between)
            if not ok.any():
                continue
            yv = np.where(between, rel_o[..., 1], np.nan)
            with np.errstate(all="ignore"):
                ymin, ymax = np.nanmin(yv, axis=1), np.nanmax(yv, axis=1)
                wid = ymax - ymin
                ok &= wid < 2 * y0 - 0.004
                # contact normals near each jaw should be parallel to the closing axis
                ny = np.abs(np.einsum("mi,ni->nm", normals, Rt[:, :, 1]))
                near = between & (
                    (rel_o[..., 1] < ymin[:, None] + 0.005)
                    | (rel_o[..., 1] > ymax[:, None] - 0.005)
                )
                anti = np.nansum(np.where(near, ny, 0), axis=1) / np.maximum(near.sum(axis=1), 1)
                cen = 1 - np.abs((ymin + ymax) / 2) / y0
            idx = np.arange(sl.start, sl.stop)[ok]
            best_depth[idx] = di
            width[idx] = wid[ok]
            n_between[idx] = cnt[ok]
            antipodal[idx] = anti[ok]
            centred[idx] = cen[ok]
    keep = best_depth >= 0
    if not keep.any():
        return GraspCandidates(
            np.zeros((0, 3, 3)), np.zeros((0, 3)), np.zeros(0), np.zeros(0), np.zeros(0), n, 0
        )
    d = depths[best_depth[keep]]
    pos = anchor[keep] + R[keep][:, :, 2] * d[:, None]
    score = (
        0.5 * antipodal[keep]
        + 0.3 * np.minimum(n_between[keep] / 40.0, 1.0)
        + 0.2 * np.clip(centred[keep], 0, 1)
    )
    return GraspCandidates(R[keep], pos, width[keep], d, score, n, int(keep.sum()))
