<!--
  The dual-arm tabletop work cell shared by every scene: table (top surface at z = 0), floor,
  two arms from piper_arm.xml on 0.15 m pedestals, head RGB-D camera, lights.

  World frame: x forward (away from the arms), y left, z up; origin on the table's back edge
  between the arms. Arm bases (their IK frames): left at (0, +0.30, 0.15), right at
  (0, -0.30, 0.15), both facing +x. The 0.15 m mount lets a straight-down gripper lift 0.20 m
  above the table (a table-height base could not).
  Head camera: 640x480, fovy 60 deg -> fy = 240 / tan(30 deg) = 415.69 px, at (-0.12, 0, 0.72)
  looking at (0.32, 0, 0).
-->
<mujoco>
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" cone="elliptic" impratio="10" integrator="implicitfast"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
  </visual>
  <asset>
    <model name="piper" file="piper_arm.xml"/>
    <texture name="wood" type="2d" builtin="flat" rgb1="0.72 0.6 0.45" width="64" height="64"/>
    <!-- the lab around the cell: a wrist camera at home looks past the table at it, not into
         a black void (which the recording's quality check would rightly call a dark camera) -->
    <texture name="lab" type="skybox" builtin="gradient" rgb1="0.78 0.79 0.8" rgb2="0.52 0.53 0.55"
             width="64" height="64"/>
    <material name="table" texture="wood" rgba="0.78 0.68 0.55 1"/>
  </asset>
  <worldbody>
    <light name="top" pos="0.3 0 1.6" dir="0 0 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="2 2 0.1" pos="0 0 -0.75" rgba="0.35 0.35 0.38 1"/>
    <geom name="table" type="box" size="0.40 0.60 0.02" pos="0.30 0 -0.02" material="table"
          friction="0.8 0.01 0.001"/>
    <geom name="table_leg" type="box" size="0.3 0.5 0.36" pos="0.30 0 -0.40" rgba="0.4 0.35 0.3 1"
          contype="0" conaffinity="0"/>
    <geom name="left_pedestal" type="cylinder" size="0.07 0.075" pos="0 0.30 0.075" rgba="0.3 0.3 0.32 1"/>
    <geom name="right_pedestal" type="cylinder" size="0.07 0.075" pos="0 -0.30 0.075" rgba="0.3 0.3 0.32 1"/>
    <body name="left_mount" pos="0 0.30 0.15">
      <attach model="piper" body="base_link" prefix="left_"/>
    </body>
    <body name="right_mount" pos="0 -0.30 0.15">
      <attach model="piper" body="base_link" prefix="right_"/>
    </body>
    <camera name="head" pos="-0.12 0 0.72" xyaxes="0 -1 0 0.8533 0 0.5215" fovy="60"/>
  </worldbody>
</mujoco>
