"""The physics of the work cell: MuJoCo model, seeded placements, stepping, rendering, truth.

Pure logic: no bus. The sim driver service (``sim.service``) binds it to Zenoh; tests and the
in-process benchmark call it directly.

Invariants: arm joint order is ``ARM_JOINTS`` per arm, left then right; gripper values are the
opening of each finger in metres; rendered depth is metres along the optical axis (OpenCV camera
convention for the extrinsics: x right, y down, z forward).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from schemas.sim import (
    Arm,
    ContainmentState,
    FailureKnobs,
    GroundTruth,
    ObjectPlacement,
    ObjectState,
    SceneReset,
    SimFault,
    SimFaultKind,
)
from sim.model import scene_spec
from z2s.charuco import BOARD_SIZE_M, MOUNT_POS_M, MOUNT_QUAT, board_png
from z2s.robot.model import ARM_JOINTS, ARMS, GRIPPER_MAX_M, HOME_RAD
from z2s.taxonomy import CATEGORIES, VOCABULARY

__all__ = ["HOME_RAD", "ContainerBox", "SimWorld", "SimWorldError"]

# Home posture of each arm (rad): folded up and back with the gripper forward, clear of the
# head camera's view of the table.
DEPTH_RANGE_M = 6.0  # an RGB-D camera's range: farther (the room's sky) reads 0, invalid

# The fault watch (every WATCH_EVERY_STEPS physics steps): an object faster than anything the
# arms move or a fall from the lift height produces (~2.2 m/s), deeper than this inside another
# body, or outside the room is a physics fault, not a manipulation outcome.
WATCH_EVERY_STEPS = 8
FAULT_SPEED_M_S = 4.5
FAULT_PENETRATION_M = 0.012
ROOM_HALF_M = 2.0
WATCHED_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
)
FLOOR_Z_M = -0.75

# Where objects may be placed on the table (world frame, m), clear of the arms' pedestals.
PLACE_X_M = (0.16, 0.48)
PLACE_Y_M = (-0.40, 0.40)


# an object put down deep inside another is raised onto it in at most this many passes
STACK_PASSES = 12
STACK_CLEARANCE_M = 0.002
STACK_DEPTH_M = 0.004  # put down less deep into another than this, it is left to the solver


class SimWorldError(Exception):
    """A scene that cannot be built or a request the world cannot honour."""


@dataclass(frozen=True, slots=True)
class ContainerBox:
    """The inner volume of an open container, world frame (m)."""

    name: str
    x: tuple[float, float]
    y: tuple[float, float]
    floor_z: float
    rim_z: float

    def contains(self, p: np.ndarray) -> np.ndarray:
        return (
            (p[:, 0] > self.x[0])
            & (p[:, 0] < self.x[1])
            & (p[:, 1] > self.y[0])
            & (p[:, 1] < self.y[1])
            & (p[:, 2] > self.floor_z - 0.005)
            & (p[:, 2] < self.rim_z)
        )


def _mount_board(spec: mujoco.MjSpec, arm: Arm) -> None:
    """The ChArUco board in ``arm``'s gripper: a visual-only plate, textured with the board."""
    spec.add_texture(name="charuco", type=mujoco.mjtTexture.mjTEXTURE_2D, file=str(board_png()))
    mat = spec.add_material(name="charuco")
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "charuco"
    spec.body(f"{arm.value}_link6").add_geom(
        name="charuco",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[BOARD_SIZE_M[0] / 2, BOARD_SIZE_M[1] / 2, 0.002],
        pos=list(MOUNT_POS_M),
        quat=list(MOUNT_QUAT),
        material="charuco",
        contype=0,
        conaffinity=0,
        mass=0.0,
    )


class SimWorld:
    """One MuJoCo work cell: a scene, its objects, two arms, cameras, and failure knobs."""

    def __init__(self, reset: SceneReset | None = None, *, width: int = 640, height: int = 480):
        self.width, self.height = width, height
        self._renderers: dict[tuple[int, int], mujoco.Renderer] = {}
        self.reset(reset or SceneReset())

    # --- building ------------------------------------------------------------------------
    def reset(self, request: SceneReset) -> None:
        unknown = [o for o in request.objects if o not in CATEGORIES]
        if unknown:
            raise SimWorldError(f"unknown objects {unknown}; known: {', '.join(CATEGORIES)}")
        if len(set(request.objects)) != len(request.objects):
            raise SimWorldError("each object may be placed once")
        self.request = request
        self.knobs: FailureKnobs = request.knobs
        spec = scene_spec(request.scene)
        for ob in request.knobs.obstacles:
            spec.worldbody.add_geom(
                name=f"obstacle_{ob.name}",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                pos=list(ob.center_m),
                size=list(ob.half_size_m),
                rgba=[0.5, 0.5, 0.55, 1],
            )
        if request.calibration_board is not None:
            _mount_board(spec, request.calibration_board)
        try:
            self.model = spec.compile()
        except ValueError as exc:
            raise SimWorldError(f"scene {request.scene} does not compile: {exc}") from exc
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()
        self.data = mujoco.MjData(self.model)
        self.fault: SimFault | None = None
        self._warnings = dict.fromkeys(WATCHED_WARNINGS, 0)
        self._index()
        self.objects = list(request.objects)
        rng = np.random.default_rng(request.seed)
        placements = request.placements or self.sample_placements(rng, self.objects)
        self._place(placements, rng)
        for arm in ARMS:
            self.set_arm_target(Arm(arm), np.array(HOME_RAD), GRIPPER_MAX_M)
            self.data.qpos[self._arm_qpos[arm]] = HOME_RAD
        mujoco.mj_forward(self.model, self.data)
        if overlap := self._overlap():
            raise SimWorldError(f"the placements overlap: {overlap}; the scene is empty")
        self.step_for(0.4)
        self.fault = None  # objects dropped into place may bounce: not a fault of a motion

    def _index(self) -> None:
        m = self.model
        self._arm_qpos = {
            a: [m.jnt_qposadr[m.joint(f"{a}_{j}").id] for j in ARM_JOINTS] for a in ARMS
        }
        self._arm_dof = {
            a: [m.jnt_dofadr[m.joint(f"{a}_{j}").id] for j in ARM_JOINTS] for a in ARMS
        }
        self._arm_ctrl = {a: [m.actuator(f"{a}_{j}").id for j in ARM_JOINTS] for a in ARMS}
        self._grip_ctrl = {a: m.actuator(f"{a}_gripper").id for a in ARMS}
        self._grip_qpos = {a: m.jnt_qposadr[m.joint(f"{a}_finger_left").id] for a in ARMS}
        self._obj_body = {c: m.body(c).id for c in CATEGORIES}
        self._obj_qpos = {c: m.jnt_qposadr[m.joint(c).id] for c in CATEGORIES}
        self._obj_dof = {c: m.jnt_dofadr[m.joint(c).id] for c in CATEGORIES}
        self.seg_id = {c: i + 1 for i, c in enumerate(CATEGORIES)}
        geom_body = m.geom_bodyid
        self._geom_label = np.zeros(m.ngeom + 1, dtype=np.int32)
        for c, b in self._obj_body.items():
            self._geom_label[np.where(geom_body == b)[0]] = self.seg_id[c]
        self.containers = self._find_containers()
        self._obj_points = {c: self._body_sample_points(self._obj_body[c]) for c in CATEGORIES}

    def _find_containers(self) -> dict[str, ContainerBox]:
        m = self.model
        out: dict[str, ContainerBox] = {}
        names = [m.body(i).name for i in range(m.nbody)]
        for name in names:
            try:
                floor = m.geom(f"{name}_floor")
            except KeyError:
                continue
            body_pos = m.body(name).pos
            xp, xn = m.geom(f"{name}_wall_xp"), m.geom(f"{name}_wall_xn")
            yp, yn = m.geom(f"{name}_wall_yp"), m.geom(f"{name}_wall_yn")
            out[name] = ContainerBox(
                name=name,
                x=(body_pos[0] + xn.pos[0] + xn.size[0], body_pos[0] + xp.pos[0] - xp.size[0]),
                y=(body_pos[1] + yn.pos[1] + yn.size[1], body_pos[1] + yp.pos[1] - yp.size[1]),
                floor_z=float(body_pos[2] + floor.pos[2] + floor.size[2]),
                rim_z=float(body_pos[2] + xp.pos[2] + xp.size[2]),
            )
        return out

    def _body_sample_points(self, body: int) -> np.ndarray:
        """Points filling the body's geoms, in the body frame (for containment tests)."""
        m = self.model
        pts = []
        g = np.linspace(-0.8, 0.8, 5)
        cube = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)
        for gid in np.where(m.geom_bodyid == body)[0]:
            size = m.geom_size[gid]
            gtype = m.geom_type[gid]
            if gtype == mujoco.mjtGeom.mjGEOM_BOX:
                local = cube * size
            elif gtype == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
                local = cube[np.linalg.norm(cube, axis=1) <= 0.85] * size
            elif gtype == mujoco.mjtGeom.mjGEOM_SPHERE:
                local = cube[np.linalg.norm(cube, axis=1) <= 0.85] * size[0]
            elif gtype == mujoco.mjtGeom.mjGEOM_CYLINDER:
                c = cube[np.linalg.norm(cube[:, :2], axis=1) <= 0.85]
                local = c * np.array([size[0], size[0], size[1]])
            elif gtype == mujoco.mjtGeom.mjGEOM_CAPSULE:
                c = cube[np.linalg.norm(cube[:, :2], axis=1) <= 0.85]
                local = c * np.array([size[0], size[0], size[1] + size[0]])
            else:
                continue
            rot = np.zeros(9)
            mujoco.mju_quat2Mat(rot, m.geom_quat[gid])
            pts.append(local @ rot.reshape(3, 3).T + m.geom_pos[gid])
        return np.concatenate(pts) if pts else np.zeros((1, 3))

    # --- placements ----------------------------------------------------------------------
    def footprint_radius(self, name: str) -> float:
        pts = self._obj_points[name]
        return float(np.max(np.linalg.norm(pts[:, :2], axis=1))) * 1.15

    def sample_placements(
        self, rng: np.random.Generator, objects: list[str]
    ) -> list[ObjectPlacement]:
        """Non-overlapping seeded placements on the table, clear of containers."""
        placed: list[tuple[float, float, float]] = []
        out: list[ObjectPlacement] = []
        for name in objects:
            r = self.footprint_radius(name)
            for _ in range(500):
                x = float(rng.uniform(*PLACE_X_M))
                y = float(rng.uniform(*PLACE_Y_M))
                if self._clear_of_containers(x, y, r + 0.02) and all(
                    math.hypot(x - px, y - py) > r + pr + 0.03 for px, py, pr in placed
                ):
                    break
            else:
                raise SimWorldError(f"no free spot for {name} on the table")
            placed.append((x, y, r))
            out.append(
                ObjectPlacement(name=name, x_m=x, y_m=y, yaw_rad=float(rng.uniform(-np.pi, np.pi)))
            )
        return out

    def support_z(self, x: float, y: float) -> float:
        """Height of the surface an object put down at (x, y) rests on: a container's floor
        inside its walls, else the table top."""
        for c in self.containers.values():
            if c.x[0] < x < c.x[1] and c.y[0] < y < c.y[1]:
                return c.floor_z
        return 0.0

    def _clear_of_containers(self, x: float, y: float, margin: float) -> bool:
        return all(
            not (c.x[0] - margin < x < c.x[1] + margin and c.y[0] - margin < y < c.y[1] + margin)
            for c in self.containers.values()
        )

    def _place(self, placements: list[ObjectPlacement], rng: np.random.Generator) -> None:
        d = self.data
        by_name = {p.name: p for p in placements}
        missing = [o for o in self.objects if o not in by_name]
        if missing:
            raise SimWorldError(f"placements missing for {missing}")
        laid: list[int] = []  # the bodies put down so far
        for i, name in enumerate(CATEGORIES):
            adr = self._obj_qpos[name]
            if name in by_name:
                p = by_name[name]
                noise = (
                    rng.normal(0, self.knobs.reset_noise_m, 2)
                    if self.knobs.reset_noise_m
                    else (0, 0)
                )
                bottom = float(np.min(self._obj_points[name][:, 2])) * 1.25
                x, y = p.x_m + noise[0], p.y_m + noise[1]
                d.qpos[adr : adr + 3] = (x, y, self.support_z(x, y) - bottom + 0.003)
                d.qpos[adr + 3 : adr + 7] = (math.cos(p.yaw_rad / 2), 0, 0, math.sin(p.yaw_rad / 2))
                # put down where another object already lies, it lies on top of it, as an
                # object a person drops into a full basket does
                self._lift_clear(name, laid)
                laid.append(self._obj_body[name])
            else:  # out of the scene, resting on the floor under the table
                d.qpos[adr : adr + 3] = (0.9 + 0.15 * (i % 4), -0.3 + 0.2 * (i // 4), -0.70)
                d.qpos[adr + 3 : adr + 7] = (1, 0, 0, 0)
            d.qvel[self._obj_dof[name] : self._obj_dof[name] + 6] = 0

    def _lift_clear(self, name: str, laid: list[int]) -> None:
        """Raise ``name`` (its qpos just set) onto the objects in ``laid`` it was put down
        deep inside (MuJoCo's own collision of the exact geoms); a graze is left to the
        solver, as a person's hand would nudge it aside."""
        m, d = self.model, self.data
        adr, body = self._obj_qpos[name], self._obj_body[name]
        others = set(laid)
        for k in range(STACK_PASSES):
            mujoco.mj_fwdPosition(m, d)
            depth = 0.0
            for i in range(d.ncon):
                c = d.contact[i]
                pair = {int(m.geom_bodyid[c.geom1]), int(m.geom_bodyid[c.geom2])}
                if body in pair and (pair - {body}) & others:
                    depth = max(depth, -float(c.dist))
            if depth <= (STACK_DEPTH_M if k == 0 else 0.0):
                return
            d.qpos[adr + 2] += depth + STACK_CLEARANCE_M

    def place_objects(self, placements: list[ObjectPlacement], seed: int = 0) -> None:
        """Teleport objects to a layout (a physical reset by a person), then let them settle.
        Placements that put one object inside another are refused and nothing moves."""
        before = self.checkpoint()
        self._place(placements, np.random.default_rng(seed))
        mujoco.mj_forward(self.model, self.data)
        if overlap := self._overlap():
            self.restore(before)
            raise SimWorldError(f"the placements overlap: {overlap}; nothing was moved")
        self.step_for(0.3)
        self.fault = None

    def _overlap(self) -> str | None:
        """Two objects placed inside one another (a layout no person could lay out): which,
        and how deep; contacts after ``mj_forward``, before any step pushes them apart."""
        m, d = self.model, self.data
        bodies = {self._obj_body[n]: n for n in self.objects}
        for i in range(d.ncon):
            c = d.contact[i]
            a = bodies.get(int(m.geom_bodyid[c.geom1]))
            b = bodies.get(int(m.geom_bodyid[c.geom2]))
            if a and b and a != b and c.dist < -FAULT_PENETRATION_M:
                return f"{a} {-c.dist * 1000:.0f} mm inside {b}"
        return None

    # --- stepping ------------------------------------------------------------------------
    @property
    def time_s(self) -> float:
        return float(self.data.time)

    @property
    def dt_s(self) -> float:
        return float(self.model.opt.timestep)

    def set_arm_target(self, arm: Arm, q: np.ndarray, gripper_m: float) -> None:
        self.data.ctrl[self._arm_ctrl[arm.value]] = q
        self.data.ctrl[self._grip_ctrl[arm.value]] = float(np.clip(gripper_m, 0, GRIPPER_MAX_M))

    def step_for(self, seconds: float) -> int:
        """Step ``seconds`` of sim time, watching for physics faults every few steps; the
        first fault seen is kept in :attr:`fault` until :meth:`restore` or :meth:`reset`."""
        n = max(1, round(seconds / self.model.opt.timestep))
        done = 0
        while done < n:
            k = min(WATCH_EVERY_STEPS, n - done)
            mujoco.mj_step(self.model, self.data, k)
            done += k
            if self.fault is None:
                self.fault = self._watch()
        return int(n)

    def _watch(self) -> SimFault | None:
        """A physics fault now: the solver diverged, an object moves faster than anything
        the arms can throw, sits deep inside another body, or left the room."""
        d = self.data
        for w in WATCHED_WARNINGS:
            if d.warning[w].number > self._warnings[w]:
                self._warnings[w] = d.warning[w].number
                return SimFault(
                    kind=SimFaultKind.solver,
                    detail=f"MuJoCo warning {w.name}",
                    sim_time_s=self.time_s,
                )
        for name in self.objects:
            dof = self._obj_dof[name]
            v = float(np.linalg.norm(d.qvel[dof : dof + 3]))
            pos = d.xpos[self._obj_body[name]]
            if not np.isfinite(v) or v > FAULT_SPEED_M_S:
                return SimFault(
                    kind=SimFaultKind.thrown,
                    object=name,
                    detail=f"{name} moving at {v:.1f} m/s",
                    sim_time_s=self.time_s,
                )
            if not (
                abs(pos[0]) < ROOM_HALF_M
                and abs(pos[1]) < ROOM_HALF_M
                and pos[2] > FLOOR_Z_M - 0.05
            ):
                return SimFault(
                    kind=SimFaultKind.out_of_bounds,
                    object=name,
                    detail=f"{name} outside the cell at {np.round(pos, 2).tolist()}",
                    sim_time_s=self.time_s,
                )
        for i in range(d.ncon):
            c = d.contact[i]
            if c.dist < -FAULT_PENETRATION_M:
                b1 = int(self.model.geom_bodyid[c.geom1])
                b2 = int(self.model.geom_bodyid[c.geom2])
                names = [n for n in self.objects if self._obj_body[n] in (b1, b2)]
                if names:
                    other = self.model.body(b2 if self._obj_body[names[0]] == b1 else b1).name
                    return SimFault(
                        kind=SimFaultKind.penetration,
                        object=names[0],
                        detail=f"{names[0]} {-c.dist * 1000:.0f} mm inside {other}",
                        sim_time_s=self.time_s,
                    )
        return None

    def checkpoint(self) -> np.ndarray:
        """The full physics state (to restore after a fault)."""
        spec = mujoco.mjtState.mjSTATE_INTEGRATION
        state = np.empty(mujoco.mj_stateSize(self.model, spec))
        mujoco.mj_getState(self.model, self.data, state, spec)
        return state

    def restore(self, state: np.ndarray) -> None:
        """Back to a checkpoint, the fault cleared (sim time moves on from the fault)."""
        now = self.data.time
        mujoco.mj_setState(self.model, self.data, state, mujoco.mjtState.mjSTATE_INTEGRATION)
        self.data.time = now
        mujoco.mj_forward(self.model, self.data)
        self.fault = None

    def arm_q(self, arm: Arm) -> np.ndarray:
        return np.array(self.data.qpos[self._arm_qpos[arm.value]])

    def arm_qvel(self, arm: Arm) -> np.ndarray:
        return np.array(self.data.qvel[self._arm_dof[arm.value]])

    def gripper_m(self, arm: Arm) -> float:
        return float(self.data.qpos[self._grip_qpos[arm.value]])

    def joint_names(self) -> list[str]:
        return [f"{a}_{j}" for a in ARMS for j in ARM_JOINTS] + [f"{a}_gripper" for a in ARMS]

    def joint_positions(self) -> list[float]:
        q = [float(v) for a in ARMS for v in self.arm_q(Arm(a))]
        return q + [self.gripper_m(Arm(a)) for a in ARMS]

    def joint_velocities(self) -> list[float]:
        return [float(v) for a in ARMS for v in self.arm_qvel(Arm(a))]

    def T_world_base(self, arm: Arm) -> np.ndarray:
        body = self.data.body(f"{arm.value}_base_link")
        T = np.eye(4)
        T[:3, :3] = body.xmat.reshape(3, 3)
        T[:3, 3] = body.xpos
        return T

    # --- cameras -------------------------------------------------------------------------
    def _renderer(self, width: int, height: int) -> mujoco.Renderer:
        key = (width, height)
        if key not in self._renderers:
            self._renderers[key] = mujoco.Renderer(self.model, height, width)
        return self._renderers[key]

    def camera_intrinsics(
        self, camera: str, width: int, height: int
    ) -> tuple[float, float, float, float]:
        fovy = math.radians(float(self.model.cam_fovy[self.model.camera(camera).id]))
        fy = (height / 2) / math.tan(fovy / 2)
        return fy, fy, width / 2, height / 2

    def T_world_cam(self, camera: str) -> np.ndarray:
        """OpenCV-convention camera pose: MuJoCo's camera frame flipped about x."""
        cam = self.data.camera(camera)
        T = np.eye(4)
        T[:3, :3] = cam.xmat.reshape(3, 3) @ np.diag([1.0, -1.0, -1.0])
        T[:3, 3] = cam.xpos
        return T

    def render(
        self,
        camera: str,
        *,
        depth: bool = False,
        segmentation: bool = False,
        width: int | None = None,
        height: int | None = None,
    ) -> dict[str, np.ndarray]:
        w, h = width or self.width, height or self.height
        r = self._renderer(w, h)
        r.update_scene(self.data, camera)
        out = {"rgb": r.render().copy()}
        if depth:
            r.enable_depth_rendering()
            r.update_scene(self.data, camera)
            z = r.render().astype(np.float32)
            r.disable_depth_rendering()
            z[z > DEPTH_RANGE_M] = 0.0  # past its range an RGB-D camera reports no depth
            bias = self.knobs.head_depth_bias_mm / 1000.0 if camera == "head" else 0.0
            if bias:
                z = np.where(z > 0, np.maximum(z - bias, 1e-3), 0).astype(np.float32)
            out["depth_m"] = z
        if segmentation:
            r.enable_segmentation_rendering()
            r.update_scene(self.data, camera)
            seg = r.render()
            r.disable_segmentation_rendering()
            ids, types = seg[:, :, 0], seg[:, :, 1]
            is_geom = (types == int(mujoco.mjtObj.mjOBJ_GEOM)) & (ids >= 0)
            label = np.zeros(ids.shape, dtype=np.int32)
            label[is_geom] = self._geom_label[ids[is_geom]]
            out["segmentation"] = label
        return out

    # --- ground truth (evaluation only) --------------------------------------------------
    def object_world_points(self, name: str) -> np.ndarray:
        body = self.data.body(name)
        return np.asarray(self._obj_points[name] @ body.xmat.reshape(3, 3).T + body.xpos)

    def object_state(self, name: str) -> ObjectState:
        body = self.data.body(name)
        pts = self.object_world_points(name)
        best, frac = None, 0.0
        for c in self.containers.values():
            f = float(np.mean(c.contains(pts)))
            if f > frac:
                best, frac = c.name, f
        pos = body.xpos
        on_table = bool(
            best is None
            and pos[2] < 0.08
            and PLACE_X_M[0] - 0.2 < pos[0] < 0.7
            and abs(pos[1]) < 0.6
        )
        q = body.xquat
        xy = pts[:, :2] - pts[:, :2].mean(axis=0)
        _, _, vt = np.linalg.svd(xy, full_matrices=False)
        along, across = xy @ vt[0], xy @ vt[1]
        return ObjectState(
            name=name,
            position_m=(float(pos[0]), float(pos[1]), float(pos[2])),
            quat_wxyz=(float(q[0]), float(q[1]), float(q[2]), float(q[3])),
            on_table=on_table,
            container=best if frac > 0.05 else None,
            fraction_inside=round(frac, 3) if frac > 0.05 else 0.0,
            footprint_m=(float(np.ptp(along)), float(np.ptp(across))),
            long_axis_rad=float(np.arctan2(vt[0][1], vt[0][0])),
            z_range_m=(float(pts[:, 2].min()), float(pts[:, 2].max())),
        )

    def ground_truth(self) -> GroundTruth:
        states = [self.object_state(o) for o in self.objects]
        containers = []
        for c in self.containers:
            inside = [s for s in states if s.container == c]
            containers.append(
                ContainmentState(
                    container=c,
                    fully_inside=[s.name for s in inside if s.fraction_inside >= 0.97],
                    partly_inside=[s.name for s in inside if s.fraction_inside < 0.97],
                )
            )
        return GroundTruth(sim_time_s=self.time_s, objects=states, containers=containers)

    def vocabulary(self) -> dict[str, list[str]]:
        gaps = set(self.knobs.segmentation_gaps)
        return {
            name: [p for p in phrases if not (name in gaps and p == name)]
            for name, phrases in VOCABULARY.items()
            if name in self.objects
        }

    def close(self) -> None:
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()
