<!-- Desktop clearing: objects scattered on the table, one basket between the arms. -->
<mujoco model="basket">
  <include file="workcell.xml"/>
  <include file="objects.xml"/>
  <worldbody>
    <!-- basket: inner 0.22 x 0.18 m, walls 0.07 m high -->
    <body name="basket" pos="0.30 0 0">
      <geom name="basket_floor" type="box" size="0.118 0.098 0.004" pos="0 0 0.004" rgba="0.55 0.38 0.2 1"/>
      <geom name="basket_wall_xp" type="box" size="0.004 0.098 0.035" pos="0.114 0 0.035" rgba="0.55 0.38 0.2 1"/>
      <geom name="basket_wall_xn" type="box" size="0.004 0.098 0.035" pos="-0.114 0 0.035" rgba="0.55 0.38 0.2 1"/>
      <geom name="basket_wall_yp" type="box" size="0.118 0.004 0.035" pos="0 0.094 0.035" rgba="0.55 0.38 0.2 1"/>
      <geom name="basket_wall_yn" type="box" size="0.118 0.004 0.035" pos="0 -0.094 0.035" rgba="0.55 0.38 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
