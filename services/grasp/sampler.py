"""Antipodal 6-DoF grasp sampling on the full scene cloud (GPD-style), with collision checks.

For points sampled on the target's surface, candidate hand frames are built from the surface
normal (approach = -normal, swept toward straight down) and a set of rolls about the approach.
Each frame is pushed in over a few depths; the deepest one whose jaws and palm clear every
scene point (table included) is kept. Scoring: antipodality of the contact normals along the
closing axis, points between the jaws, centring, balance (the target's centroid near the
line between the jaws, so a long object does not pivot out) and enclosure (jaws around the
object's middle, not its top cap). All vectorized over frames x points.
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
    # each frame also pitched this far (deg) about its closing axis, the jaws level: a hand
    # leaning out over an object reaches farther than one held straight down
    pitches_deg: tuple[float, ...] = (0.0,)
    # push-in beyond the sampled surface point along approach; negative: stop short of it
    depths_m: tuple[float, ...] = tuple(round(-0.012 + 0.002 * i, 3) for i in range(23))
    voxel_m: float = 0.004  # target points
    scene_voxel_m: float = 0.005  # collision points
    crop_margin_m: float = 0.075  # > the hand's half-extent across the approach
    min_points_between: int = 6
    clearance_m: float = 0.003
    lever_scale_m: float = 0.04  # centroid this far off the jaws' line scores zero for balance
    max_lever_slack_m: float = 0.004  # beyond the pads' half width
    preshape_margin_m: float = 0.008  # jaws open this far past the object's extent (per side)
    min_open_m: float = 0.012  # never pre-shaped narrower than this per finger
    # the pads must reach this far past the middle of what lies between them (along approach):
    # flat pads closing on a round object above its equator squeeze it out of the hand
    past_middle_m: float = 0.003
    near_bottom_m: float = 0.006
    # ... unless the object stands on vertical sides seen over at least upright_side_m of
    # height and what is seen of it below the pad tips sticks out no further than
    # straight_side_tol_m past what lies between the pads (a standing cylinder)
    upright_side_m: float = 0.025
    straight_side_tol_m: float = 0.003
    # jaws that close at a slant across a long object (wider than its narrowest horizontal
    # extent by this factor, or by 1 cm) turn it in the hand and lose it
    max_width_ratio: float = 1.3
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
    # per-finger opening to approach with (m): the object's extent plus a margin, not the
    # full stroke, so jaws fit between a wall and the object; None: fully open
    openings: np.ndarray | None = None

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
            None if self.openings is None else self.openings[idx],
        )


def _downsample(points: np.ndarray, voxel: float) -> o3d.geometry.PointCloud:
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points.astype(np.float64)))
    return pcd.voxel_down_sample(voxel)


def _solid(obj: np.ndarray, voxel: float) -> np.ndarray:
    """The seen surface filled down to its lowest seen point. One camera sees the tops and
    near sides of what lies on a table; what is under a seen top surface is solid (an object
    rests on its support, a wall stands on the floor), so a jaw may not go there and a grasp
    width must span it."""
    z0 = float(obj[:, 2].min())
    levels = np.floor((obj[:, 2] - z0) / voxel).astype(int)
    idx = np.repeat(np.arange(len(obj)), levels)
    if len(idx) == 0:
        return obj
    step = np.concatenate([np.arange(1, k + 1) for k in levels if k > 0])
    below = obj[idx].copy()
    below[:, 2] -= step * voxel
    pcd = _downsample(np.concatenate([obj, below]), voxel)
    return np.asarray(pcd.points)


def _middle_frames(solid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The grasps a person tries first: straight down onto the top of the object's middle,
    jaws across its long axis (and turned 20 deg either way), at the middle and 1.5 cm to
    either side along the axis. Random surface samples rarely land there exactly."""
    centre, minor, major = _horizontal_axes(solid)
    rots, anchors = [], []
    for shift in (0.0, -0.015, 0.015):
        c = centre + major * shift
        near = solid[np.linalg.norm(solid[:, :2] - c, axis=1) < 0.008]
        top = float(near[:, 2].max()) if len(near) else float(solid[:, 2].max())
        for turn in np.radians([0.0, -20.0, 20.0]):
            cs, sn = np.cos(turn), np.sin(turn)
            y = np.array([cs * minor[0] - sn * minor[1], sn * minor[0] + cs * minor[1], 0.0])
            z = np.array([0.0, 0.0, -1.0])
            rots.append(np.stack([np.cross(y, z), y, z], axis=1))
            anchors.append([c[0], c[1], top])
    return np.asarray(rots), np.asarray(anchors)


def _horizontal_axes(points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centre, minor and major horizontal principal axes of the points (xy)."""
    centre = points[:, :2].mean(axis=0)
    xy = points[:, :2] - centre
    _, vecs = np.linalg.eigh(xy.T @ xy)
    return centre, vecs[:, 0], vecs[:, 1]


def _narrowest(points: np.ndarray) -> float:
    """Extent of the points along their minor horizontal principal axis (m)."""
    if len(points) < 3:
        return 0.0
    centre, minor, _ = _horizontal_axes(points)
    along = (points[:, :2] - centre) @ minor
    return float(along.max() - along.min())


def _upright(obj: np.ndarray, normals: np.ndarray, min_height_m: float) -> bool:
    """Whether the seen surface has vertical sides over ``min_height_m`` of height (a standing
    cylinder or box), not only a band round the equator (a ball, a lying cylinder)."""
    side = obj[np.abs(normals[:, 2]) < 0.25, 2]
    if len(side) < 10:
        return False
    lo, hi = np.percentile(side, [10, 90])
    return bool(hi - lo >= min_height_m)


def _others(crop: np.ndarray, target: np.ndarray, radius: float) -> np.ndarray:
    """The scene points farther than ``radius`` from every target point."""
    if len(crop) == 0:
        return crop
    a = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(crop.astype(np.float64)))
    b = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(target.astype(np.float64)))
    return crop[np.asarray(a.compute_point_cloud_distance(b)) > radius]


def _frames(normals: np.ndarray, cfg: SamplerConfig) -> np.ndarray:
    """Hand rotations (S * A * R, 3, 3) for S normals, A approach blends, R rolls; NaN where an
    approach duplicates an earlier blend of the same normal."""
    down = np.array([0.0, 0.0, -1.0])
    blend = np.asarray(cfg.approach_blend)[None, :, None]  # (1, A, 1)
    a = (1 - blend) * (-normals[:, None, :]) + blend * down  # (S, A, 3)
    norm = np.linalg.norm(a, axis=-1, keepdims=True)
    a = a / np.maximum(norm, 1e-9)
    dup = np.zeros(a.shape[:2], dtype=bool)
    for j in range(1, a.shape[1]):
        dup[:, j] = (np.einsum("si,ski->sk", a[:, j], a[:, :j]) > 0.995).any(axis=1)
    dup |= norm[..., 0] < 1e-6
    ref = np.where(np.abs(a[..., :1]) < 0.9, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    u = np.cross(a, ref)
    u /= np.linalg.norm(u, axis=-1, keepdims=True)
    v = np.cross(a, u)
    th = np.pi * np.arange(cfg.rolls) / cfg.rolls
    y = (
        np.cos(th)[None, None, :, None] * u[:, :, None]
        + np.sin(th)[None, None, :, None] * v[:, :, None]
    )
    z = np.broadcast_to(a[:, :, None], y.shape)
    x = np.cross(y, z)
    R = np.stack([x, y, z], axis=-1)  # (S, A, R, 3, 3), columns x, y, z
    R[dup] = np.nan
    return R.reshape(-1, 3, 3)


def _pitched(
    R: np.ndarray, anchor: np.ndarray, pitches_deg: tuple[float, ...]
) -> tuple[np.ndarray, np.ndarray]:
    """Every frame turned by each pitch about its own closing axis (hand y), about the anchor."""
    out = []
    for p in np.radians(pitches_deg):
        c, s = np.cos(p), np.sin(p)
        out.append(R @ np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]))
    return np.concatenate(out), np.tile(anchor, (len(pitches_deg), 1))


def _enclosure(obj: np.ndarray, pos: np.ndarray, R: np.ndarray, g: GripperGeometry) -> np.ndarray:
    """0..1 per candidate: how far the TCP reaches past the object's first surface along the
    approach, relative to half the object's seen extent there. Jaws that squeeze only the top
    cap of a round object push it out of the hand; jaws around its middle hold it."""
    out = np.zeros(len(pos))
    for lo in range(0, len(pos), 256):
        sl = slice(lo, lo + 256)
        rel = np.matmul(obj[None, :, :] - pos[sl, None, :], R[sl])  # (m, K, 3) hand coords
        jaw = (np.abs(rel[..., 0]) < g.pad_half_x_m) & (np.abs(rel[..., 1]) < g.open_half_m)
        z = np.where(jaw, rel[..., 2], np.nan)
        with np.errstate(all="ignore"):
            top, bottom = np.nanmin(z, axis=1), np.nanmax(z, axis=1)
            frac = -top / np.maximum(0.5 * (bottom - top), 0.005)
        out[sl] = np.clip(np.nan_to_num(frac, nan=0.0), 0, 1)
    return out


def sample_grasps(
    scene_points: np.ndarray,
    target_points: np.ndarray,
    camera_position: np.ndarray,
    cfg: SamplerConfig | None = None,
    geom: GripperGeometry | None = None,
    hidden_points: np.ndarray | None = None,
) -> GraspCandidates:
    """Collision-free antipodal candidates on ``target_points`` (world frame, metres).
    ``hidden_points`` fill space the camera cannot see (behind a wall next to the target):
    a jaw may not go there, as if it were a wall."""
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
    obj_pcd = _downsample(target_points, cfg.voxel_m)
    obj_pcd.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=0.012, max_nn=30))
    obj_pcd.orient_normals_towards_camera_location(camera_position.astype(np.float64))
    obj = np.asarray(obj_pcd.points)
    normals = np.asarray(obj_pcd.normals)
    if len(obj) < cfg.min_points_between:
        return empty
    solid = _solid(obj, cfg.voxel_m)
    narrowest = _narrowest(solid)
    upright = _upright(obj, normals, cfg.upright_side_m)
    # the same for the scene around it: a container wall seen from above is solid to the floor
    others = _others(crop, target_points, cfg.voxel_m * 1.5)
    if hidden_points is not None and len(hidden_points):
        others = np.concatenate([others, hidden_points.astype(others.dtype)])
    if len(others):
        others = _solid(others, cfg.scene_voxel_m)
        others = np.asarray(_downsample(others, cfg.scene_voxel_m).points)
    scene = np.concatenate([others, np.asarray(_downsample(solid, cfg.scene_voxel_m).points)])
    is_other = np.arange(len(scene)) < len(others)
    pick = rng.choice(len(obj), size=min(cfg.samples, len(obj)), replace=False)
    R = _frames(normals[pick], cfg)
    anchor = np.repeat(obj[pick], len(R) // len(pick), axis=0)
    valid = ~np.isnan(R[:, 0, 0])
    R, anchor = R[valid], anchor[valid]
    R_mid, a_mid = _middle_frames(solid)
    R, anchor = np.concatenate([R, R_mid]), np.concatenate([anchor, a_mid])
    if cfg.pitches_deg != (0.0,):
        R, anchor = _pitched(R, anchor, cfg.pitches_deg)
    n = len(R)
    depths = np.asarray(cfg.depths_m)
    best_depth = np.full(n, -1)
    width = np.zeros(n)
    n_between = np.zeros(n)
    antipodal = np.zeros(n)
    centred = np.zeros(n)
    opening = np.full(n, g.open_half_m)
    y0, y1 = g.open_half_m, g.open_half_m + g.pad_thickness_m + cfg.clearance_m
    px = g.pad_half_x_m + cfg.clearance_m
    pz0, pz1 = g.pad_z_m
    clr = cfg.clearance_m
    # Only points inside the hand's bounding box at some depth can collide: find those pairs
    # once per frame (TCP at the anchor), then test every depth by shifting along approach.
    x_max = max(px, g.palm_half_x_m + clr)
    y_max = max(y1, g.palm_half_y_m + clr)
    z_lo = min(pz0 - clr, g.palm_z_m[0]) + float(depths.min())
    z_hi = pz1 + clr + float(depths.max())
    scene32 = scene.astype(np.float32)
    obj32 = obj.astype(np.float32)
    solid32 = solid.astype(np.float32)
    R32 = R.astype(np.float32)
    for lo_i in range(0, n, 128):
        sl = slice(lo_i, min(n, lo_i + 128))
        Rt, at = R32[sl], anchor[sl].astype(np.float32)
        m = len(Rt)
        rel = np.matmul(scene32[None, :, :] - at[:, None, :], Rt)  # (m, P, 3) hand coords
        near = (np.abs(rel[..., 0]) < x_max) & (np.abs(rel[..., 1]) < y_max)
        near &= (rel[..., 2] > z_lo) & (rel[..., 2] < z_hi)
        fi, pi = np.nonzero(near)
        ax, ay, az = np.abs(rel[fi, pi, 0]), np.abs(rel[fi, pi, 1]), rel[fi, pi, 2]
        # the solid decides width and reach; the seen surface (with normals) antipodality
        rel_s = np.matmul(solid32[None, :, :] - at[:, None, :], Rt)  # (m, K, 3)
        # pre-shape: each frame's jaws open just past the object's extent across them
        span = (np.abs(rel_s[..., 0]) < g.pad_half_x_m) & (np.abs(rel_s[..., 1]) < y0)
        with np.errstate(all="ignore"):
            ext = np.nanmax(np.where(span, np.abs(rel_s[..., 1]), np.nan), axis=1)
        yo = np.clip(np.nan_to_num(ext + cfg.preshape_margin_m, nan=y0), cfg.min_open_m, y0)
        yo_p = yo[fi]
        # the open jaws' inner faces keep their clearance too: a jaw that grazes the object
        # on the way down lands on it
        in_finger_xy = (ax < px) & (ay > yo_p - clr) & (ay < yo_p + y1 - y0)
        in_palm_xy = (ax < g.palm_half_x_m + clr) & (ay < g.palm_half_y_m + clr)
        # nothing but the target between the jaws: closing on a wall or a neighbour too
        # would pull a jaw into it
        in_gap_xy = is_other[pi] & (ax < g.pad_half_x_m) & (ay < yo_p - clr)
        window = (np.abs(rel_s[..., 0]) < g.pad_half_x_m) & (np.abs(rel_s[..., 1]) < yo[:, None])
        with np.errstate(all="ignore"):
            zw = np.where(window, rel_s[..., 2], np.nan)
            bottom = np.nanmax(zw, axis=1)
            middle = 0.5 * (np.nanmin(zw, axis=1) + bottom)
        # how deep the pad tips must reach: past the middle of a round object, or to near the
        # bottom of a flat one (a plate's rim is lower than any middle plus clearance)
        reach = np.nan_to_num(np.minimum(middle + cfg.past_middle_m, bottom - cfg.near_bottom_m))
        rel_o = np.matmul(obj32[None, :, :] - at[:, None, :], Rt)
        seen_xy = (np.abs(rel_o[..., 0]) < g.pad_half_x_m) & (np.abs(rel_o[..., 1]) < yo[:, None])
        # the depth loop runs on the (frame, point) pairs inside the jaws' window only
        sf, sk = np.nonzero(window)
        s_y, s_z = rel_s[sf, sk, 1], rel_s[sf, sk, 2]
        of, ko = np.nonzero(seen_xy)
        o_y, o_z = rel_o[of, ko, 1], rel_o[of, ko, 2]
        o_ny = np.abs(np.einsum("pi,pi->p", normals[ko], Rt[of, :, 1]))
        too_wide = max(cfg.max_width_ratio * narrowest, narrowest + 0.01)
        for di, d in enumerate(depths):  # shallow to deep: the deepest clear depth wins
            zd = az - d
            hit = in_finger_xy & (zd > pz0 - clr) & (zd < pz1 + clr)
            hit |= in_palm_xy & (zd > g.palm_z_m[0]) & (zd < g.palm_z_m[1] + clr)
            hit |= in_gap_xy & (zd > pz0) & (zd < pz1)
            collides = np.bincount(fi[hit], minlength=m) > 0
            inb = (s_z - d > pz0) & (s_z - d < pz1)
            cnt = np.bincount(sf[inb], minlength=m)
            ok = ~collides & (cnt >= cfg.min_points_between)
            if not ok.any():
                continue
            ymin = np.full(m, np.inf)
            ymax = np.full(m, -np.inf)
            np.minimum.at(ymin, sf[inb], s_y[inb])
            np.maximum.at(ymax, sf[inb], s_y[inb])
            # pads short of the middle hold only an object whose sides run straight down past
            # their tips (a standing cylinder); one that widens below them (a lying one, a
            # round one) is squeezed out upward
            below = o_z - d > pz1
            out_max = np.full(m, -np.inf)
            out_min = np.full(m, np.inf)
            np.maximum.at(out_max, of[below], o_y[below])
            np.minimum.at(out_min, of[below], o_y[below])
            seen_below = np.bincount(of[below], minlength=m)
            straight = (seen_below >= cfg.min_points_between) & (
                (out_max <= ymax + cfg.straight_side_tol_m)
                & (out_min >= ymin - cfg.straight_side_tol_m)
            )
            ok &= (pz1 + d > reach) | (straight & upright)
            wid = ymax - ymin
            ok &= (wid < 2 * yo - 0.004) & (wid < too_wide)
            # contact normals near each jaw should be parallel to the closing axis
            ins = (o_z - d > pz0) & (o_z - d < pz1)
            near_jaw = ins & ((o_y < ymin[of] + 0.005) | (o_y > ymax[of] - 0.005))
            hits = np.bincount(of[near_jaw], minlength=m)
            ny_sum = np.bincount(of[near_jaw], weights=o_ny[near_jaw], minlength=m)
            anti = ny_sum / np.maximum(hits, 1)
            with np.errstate(all="ignore"):
                cen = 1 - np.abs((ymin + ymax) / 2) / y0
            idx = np.arange(sl.start, sl.stop)[ok]
            best_depth[idx] = di
            width[idx] = wid[ok]
            n_between[idx] = cnt[ok]
            antipodal[idx] = anti[ok]
            centred[idx] = cen[ok]
            opening[idx] = yo[ok]
    keep = best_depth >= 0
    if not keep.any():
        return GraspCandidates(
            np.zeros((0, 3, 3)), np.zeros((0, 3)), np.zeros(0), np.zeros(0), np.zeros(0), n, 0
        )
    d = depths[best_depth[keep]]
    pos = anchor[keep] + R[keep][:, :, 2] * d[:, None]
    # lever arm: how far the target's centroid lies off the jaws' line along the pad width
    # (hand x); a grasp at one end of a long object lets it pivot out of the jaws
    lever = np.abs(np.einsum("ni,ni->n", solid.mean(axis=0) - pos, R[keep][:, :, 0]))
    # and the centroid must lie within the pads' width: held off it, the object swings out
    # under the lift's and the transport's accelerations
    balanced = lever <= g.pad_half_x_m + cfg.max_lever_slack_m
    if not balanced.any():
        return GraspCandidates(
            np.zeros((0, 3, 3)), np.zeros((0, 3)), np.zeros(0), np.zeros(0), np.zeros(0), n, 0
        )
    keep[np.nonzero(keep)[0][~balanced]] = False
    d, pos, lever = d[balanced], pos[balanced], lever[balanced]
    score = (
        0.35 * antipodal[keep]
        + 0.15 * np.minimum(n_between[keep] / 60.0, 1.0)
        + 0.1 * np.clip(centred[keep], 0, 1)
        + 0.2 * np.clip(1 - lever / cfg.lever_scale_m, 0, 1)
        + 0.2 * _enclosure(solid, pos, R[keep], g)
    )
    return GraspCandidates(R[keep], pos, width[keep], d, score, n, int(keep.sum()), opening[keep])
