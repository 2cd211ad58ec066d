<!--
  The eight object categories, free bodies of realistic size and mass (toy-kitchen scale).
  Body name = category name = what a human would call it. Sizes in metres, masses in kg.
  A scenario places the objects it uses on the table; the others rest on the floor, out of view.
  Low objects (chili, plate, banana) sit under 4 cm: the ones a shallow grasp misses. Every
  object is at most 54 mm across its narrowest grasp, so the 70 mm jaws keep 8 mm a side (at 58
  to 66 mm, the first sizes, they had 2 to 6 mm a side: less than the error of a grasp planned
  from one head-camera view).
-->
<mujoco>
  <default>
    <default class="produce">
      <geom condim="6" friction="1.2 0.05 0.005" solref="0.004 1" density="0"/>
    </default>
  </default>
  <worldbody>
    <body name="banana" pos="-0.6 0.5 -0.7" childclass="produce">
      <freejoint name="banana"/>
      <geom name="banana" type="capsule" size="0.018 0.07" euler="0 1.5708 0" mass="0.12" rgba="0.95 0.85 0.2 1"/>
    </body>
    <body name="grape" pos="-0.6 0.3 -0.7" childclass="produce">
      <freejoint name="grape"/>
      <geom name="grape" type="ellipsoid" size="0.038 0.026 0.026" mass="0.15" rgba="0.45 0.15 0.5 1"/>
    </body>
    <body name="pepper" pos="-0.6 0.1 -0.7" childclass="produce">
      <freejoint name="pepper"/>
      <geom name="pepper" type="cylinder" size="0.025 0.04" mass="0.15" rgba="0.85 0.1 0.1 1"/>
    </body>
    <body name="chili" pos="-0.6 -0.1 -0.7" childclass="produce">
      <freejoint name="chili"/>
      <geom name="chili" type="capsule" size="0.0095 0.045" euler="0 1.5708 0" mass="0.02" rgba="0.9 0.3 0.05 1"/>
    </body>
    <body name="avocado" pos="-0.6 -0.3 -0.7" childclass="produce">
      <freejoint name="avocado"/>
      <geom name="avocado" type="ellipsoid" size="0.042 0.027 0.027" mass="0.18" rgba="0.2 0.35 0.12 1"/>
    </body>
    <body name="gourd" pos="-0.6 -0.5 -0.7" childclass="produce">
      <freejoint name="gourd"/>
      <geom name="gourd" type="capsule" size="0.025 0.05" euler="0 1.5708 0" mass="0.22" rgba="0.6 0.8 0.35 1"/>
    </body>
    <body name="carambola" pos="-0.8 0.4 -0.7" childclass="produce">
      <freejoint name="carambola"/>
      <!-- a five-ribbed star fruit approximated by three crossed boxes: a star cross-section -->
      <geom name="carambola" type="box" size="0.045 0.025 0.009" mass="0.04" rgba="0.9 0.85 0.3 1"/>
      <geom name="carambola_rib1" type="box" size="0.045 0.025 0.009" euler="1.0472 0 0" mass="0.03" rgba="0.9 0.85 0.3 1"/>
      <geom name="carambola_rib2" type="box" size="0.045 0.025 0.009" euler="2.0944 0 0" mass="0.03" rgba="0.9 0.85 0.3 1"/>
    </body>
    <body name="plate" pos="-0.8 0.0 -0.7" childclass="produce">
      <freejoint name="plate"/>
      <geom name="plate" type="cylinder" size="0.025 0.006" mass="0.05" rgba="0.93 0.93 0.9 1"/>
    </body>
  </worldbody>
</mujoco>
