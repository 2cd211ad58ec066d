"""Back-projection of an RGB-D frame into a colored point cloud (open3d).

The cloud is in the world frame and keeps the full scene, table included; ``pixel`` holds each
point's flat pixel index, so a mask selects its points without re-projecting.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d

from schemas.sensors import CameraIntrinsics

__all__ = ["SceneCloud", "backproject", "project", "project_K"]

MAX_DEPTH_M = 3.0


@dataclass(frozen=True, slots=True)
class SceneCloud:
    points_m: np.ndarray  # float32 (N, 3), world frame
    colors: np.ndarray  # uint8 (N, 3)
    pixel: np.ndarray  # int32 (N,), flat index into the (H, W) image


def backproject(
    rgb: np.ndarray,
    depth_m: np.ndarray,
    intr: CameraIntrinsics,
    T_world_cam: np.ndarray,
    min_depth_m: float = 0.0,
) -> SceneCloud:
    """``min_depth_m``: nearer pixels are dropped (what a wrist camera sees of its own jaws)."""
    h, w = depth_m.shape
    if min_depth_m > 0:
        depth_m = np.where(depth_m >= min_depth_m, depth_m, 0.0)
    rgbd = o3d.geometry.RGBDImage.create_from_color_and_depth(
        o3d.geometry.Image(np.ascontiguousarray(rgb)),  # type: ignore[call-overload]
        o3d.geometry.Image(np.ascontiguousarray(depth_m, dtype=np.float32)),  # type: ignore[call-overload]
        depth_scale=1.0,
        depth_trunc=MAX_DEPTH_M,
        convert_rgb_to_intensity=False,
    )
    pinhole = o3d.camera.PinholeCameraIntrinsic(
        w, h, intr.fx_px, intr.fy_px, intr.cx_px, intr.cy_px
    )
    pcd = o3d.geometry.PointCloud.create_from_rgbd_image(
        rgbd, pinhole, extrinsic=np.linalg.inv(T_world_cam), project_valid_depth_only=False
    )
    pts = np.asarray(pcd.points, dtype=np.float32)
    valid = np.isfinite(pts).all(axis=1)
    pixel = np.nonzero(valid)[0].astype(np.int32)
    colors = (np.asarray(pcd.colors)[valid] * 255).round().astype(np.uint8)
    return SceneCloud(points_m=pts[valid], colors=colors, pixel=pixel)


def project(
    points_world: np.ndarray, intr: CameraIntrinsics, T_world_cam: np.ndarray
) -> np.ndarray:
    """Pixel coordinates (N, 2) float of world points; NaN behind the camera."""
    return project_K(points_world, np.asarray(intr.matrix()), T_world_cam)


def project_K(points_world: np.ndarray, K: np.ndarray, T_world_cam: np.ndarray) -> np.ndarray:
    """The pinhole projection with a 3x3 intrinsic matrix (any image size it was scaled to)."""
    T = np.linalg.inv(T_world_cam)
    pc = points_world @ T[:3, :3].T + T[:3, 3]
    z = pc[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        uvw = pc @ np.asarray(K, dtype=float).T
        uv = uvw[:, :2] / z[:, None]
    uv[z <= 0] = np.nan
    return np.asarray(uv)
