<!-- Blue-box clearing: a shallow blue box where fruit rests partly above the rim (ambiguous). -->
<mujoco model="bluebox">
  <include file="workcell.xml"/>
  <include file="objects.xml"/>
  <worldbody>
    <!-- blue box: inner 0.19 x 0.15 m (a banana lies flat in it), walls only 0.035 m high -->
    <body name="blue_box" pos="0.30 0 0">
      <geom name="blue_box_floor" type="box" size="0.099 0.079 0.004" pos="0 0 0.004" rgba="0.15 0.3 0.8 1"/>
      <geom name="blue_box_wall_xp" type="box" size="0.004 0.079 0.0175" pos="0.095 0 0.0175" rgba="0.15 0.3 0.8 1"/>
      <geom name="blue_box_wall_xn" type="box" size="0.004 0.079 0.0175" pos="-0.095 0 0.0175" rgba="0.15 0.3 0.8 1"/>
      <geom name="blue_box_wall_yp" type="box" size="0.099 0.004 0.0175" pos="0 0.075 0.0175" rgba="0.15 0.3 0.8 1"/>
      <geom name="blue_box_wall_yn" type="box" size="0.099 0.004 0.0175" pos="0 -0.075 0.0175" rgba="0.15 0.3 0.8 1"/>
    </body>
  </worldbody>
</mujoco>
