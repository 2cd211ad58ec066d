<!-- Two-basket category sorting: fruit into the left basket, vegetables into the right one. -->
<mujoco model="sorting">
  <include file="workcell.xml"/>
  <include file="objects.xml"/>
  <worldbody>
    <!-- each basket: inner 0.19 x 0.15 m (a banana lies flat in it), walls 0.06 m high -->
    <body name="fruit_basket" pos="0.32 0.17 0">
      <geom name="fruit_basket_floor" type="box" size="0.099 0.079 0.004" pos="0 0 0.004" rgba="0.6 0.45 0.2 1"/>
      <geom name="fruit_basket_wall_xp" type="box" size="0.004 0.079 0.03" pos="0.095 0 0.03" rgba="0.6 0.45 0.2 1"/>
      <geom name="fruit_basket_wall_xn" type="box" size="0.004 0.079 0.03" pos="-0.095 0 0.03" rgba="0.6 0.45 0.2 1"/>
      <geom name="fruit_basket_wall_yp" type="box" size="0.099 0.004 0.03" pos="0 0.075 0.03" rgba="0.6 0.45 0.2 1"/>
      <geom name="fruit_basket_wall_yn" type="box" size="0.099 0.004 0.03" pos="0 -0.075 0.03" rgba="0.6 0.45 0.2 1"/>
    </body>
    <body name="vegetable_basket" pos="0.32 -0.17 0">
      <geom name="vegetable_basket_floor" type="box" size="0.099 0.079 0.004" pos="0 0 0.004" rgba="0.3 0.5 0.3 1"/>
      <geom name="vegetable_basket_wall_xp" type="box" size="0.004 0.079 0.03" pos="0.095 0 0.03" rgba="0.3 0.5 0.3 1"/>
      <geom name="vegetable_basket_wall_xn" type="box" size="0.004 0.079 0.03" pos="-0.095 0 0.03" rgba="0.3 0.5 0.3 1"/>
      <geom name="vegetable_basket_wall_yp" type="box" size="0.099 0.004 0.03" pos="0 0.075 0.03" rgba="0.3 0.5 0.3 1"/>
      <geom name="vegetable_basket_wall_yn" type="box" size="0.099 0.004 0.03" pos="0 -0.075 0.03" rgba="0.3 0.5 0.3 1"/>
    </body>
  </worldbody>
</mujoco>
