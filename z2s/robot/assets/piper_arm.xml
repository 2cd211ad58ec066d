<!--
  One arm: a 6-DoF arm with a parallel-jaw gripper following the public AgileX Piper figures.
  The single source of the arm's kinematics: MuJoCo attaches two copies of this file into the
  dual-arm scenes, and Pinocchio loads it for IK (pinocchio.buildModelFromMJCF).

  Base at the origin (Pinocchio ignores the top-level body's pos). Joint frames from the public
  Piper URDF joint origins (xyz m; rpy rad -> quaternion w x y z, URDF rpy = extrinsic XYZ):
    j1 (0,0,0.123)              rpy (0,0,-1.5708)                 axis +z
    j2 (0,0,0)                  rpy (1.5708,-0.10095,-1.5708)     axis +z
    j3 (0.28503,0,0)            rpy (0,0,1.3826)                  axis +z
    j4 (0.021984,0.25075,0)     rpy (-1.5708,0,0)                 axis -z
    j5 (0,0,0)                  rpy (1.5708,-0.087266,0)          axis +z
    j6 (0,0.091,0.0014165)      rpy (-1.5708,-1.5708,0)           axis -z
  Joint limits (Piper SDK, rad): j1 +-2.618, j2 [0, 3.14], j3 [-2.967, 0], j4 +-1.745,
  j5 +-1.22, j6 +-2.094. Gripper: two prismatic fingers, 0-35 mm each (70 mm stroke), driven
  as one by an equality constraint. Tool centre point (site "tcp") 0.135 m ahead of the flange
  along link6's z axis; the jaws close along link6's y axis. Convention: URDF (not DH).
  Wrist camera (RGB-D): on the palm's side, 45 mm off the approach axis, looking 20 deg inward
  along the approach, so the open jaws frame its view left and right of the image centre.
-->
<mujoco model="piper_arm">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <default class="piper">
      <joint damping="2.0" armature="0.05" frictionloss="0.05"/>
      <!-- contype 2 / conaffinity 1: the arm collides with the world (contype 1) but never
           with itself, so neighbouring links need no exclude list -->
      <geom type="capsule" rgba="0.82 0.82 0.85 1" contype="2" conaffinity="1" group="2"/>
      <position kp="400" forcerange="-40 40" ctrllimited="true"/>
      <default class="wrist">
        <joint damping="0.6" armature="0.02"/>
        <position kp="120" forcerange="-12 12"/>
      </default>
      <default class="pad">
        <geom type="box" rgba="0.15 0.15 0.15 1" condim="6" friction="1.6 0.05 0.005"
              solref="0.004 1" solimp="0.95 0.99 0.001"/>
      </default>
      <default class="finger">
        <joint type="slide" axis="0 1 0" range="0 0.035" damping="4" armature="0.01"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base_link" childclass="piper">
      <geom name="base" type="cylinder" size="0.055 0.06" pos="0 0 0.06" mass="1.2" rgba="0.2 0.2 0.22 1"/>
      <body name="link1" pos="0 0 0.123" quat="0.707105 0 0 -0.707108" gravcomp="1">
        <joint name="joint1" axis="0 0 1" range="-2.618 2.618"/>
        <geom name="link1" type="sphere" size="0.045" mass="0.25"/>
        <body name="link2" pos="0 0 0" quat="0.524588 0.474136 -0.524592 -0.474136" gravcomp="1">
          <joint name="joint2" axis="0 0 1" range="0 3.14"/>
          <geom name="link2" fromto="0 0 0 0.28503 0 0" size="0.032" mass="0.9"/>
          <body name="link3" pos="0.28503 0 0" quat="0.770418 0 0 0.637539" gravcomp="1">
            <joint name="joint3" axis="0 0 1" range="-2.967 0"/>
            <geom name="link3" fromto="0 0 0 0.021984 0.25075 0" size="0.026" mass="0.6"/>
            <body name="link4" pos="0.021984 0.25075 0" quat="0.707105 -0.707108 0 0" gravcomp="1">
              <joint name="joint4" axis="0 0 -1" range="-1.745 1.745" class="wrist"/>
              <geom name="link4" type="sphere" size="0.03" mass="0.2"/>
              <body name="link5" pos="0 0 0" quat="0.706432 0.706435 -0.030843 0.030843" gravcomp="1">
                <joint name="joint5" axis="0 0 1" range="-1.22 1.22" class="wrist"/>
                <geom name="link5" fromto="0 0 0 0 0.091 0.0014165" size="0.024" mass="0.3"/>
                <body name="link6" pos="0 0.091 0.0014165" quat="0.499998 -0.5 -0.5 -0.500002" gravcomp="1">
                  <joint name="joint6" axis="0 0 -1" range="-2.094 2.094" class="wrist"/>
                  <geom name="palm" type="box" size="0.022 0.05 0.035" pos="0 0 0.055" mass="0.35"
                        rgba="0.25 0.25 0.28 1"/>
                  <site name="tcp" pos="0 0 0.135" size="0.005" rgba="1 0 0 1" group="4"/>
                  <camera name="wrist" pos="0.045 0 0.07" xyaxes="0 1 0 0.94 0 0.34" fovy="70"/>
                  <body name="finger_left" pos="0 0.006 0.125" gravcomp="1">
                    <joint name="finger_left" class="finger"/>
                    <geom name="pad_left" class="pad" size="0.011 0.006 0.026" mass="0.03"/>
                  </body>
                  <body name="finger_right" pos="0 -0.006 0.125" gravcomp="1">
                    <joint name="finger_right" class="finger" axis="0 -1 0"/>
                    <geom name="pad_right" class="pad" size="0.011 0.006 0.026" mass="0.03"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint name="finger_coupling" joint1="finger_right" joint2="finger_left" polycoef="0 1 0 0 0"
           solref="0.005 1"/>
  </equality>

  <actuator>
    <position name="joint1" joint="joint1" class="piper" ctrlrange="-2.618 2.618"/>
    <position name="joint2" joint="joint2" class="piper" ctrlrange="0 3.14"/>
    <position name="joint3" joint="joint3" class="piper" ctrlrange="-2.967 0"/>
    <position name="joint4" joint="joint4" class="wrist" ctrlrange="-1.745 1.745"/>
    <position name="joint5" joint="joint5" class="wrist" ctrlrange="-1.22 1.22"/>
    <position name="joint6" joint="joint6" class="wrist" ctrlrange="-2.094 2.094"/>
    <position name="gripper" joint="finger_left" class="piper" kp="1000" forcerange="-25 25"
              ctrlrange="0 0.035"/>
  </actuator>
</mujoco>
