<mujoco model="fixed_orientation">
  <!-- The obstacles of one scene; fixed_orientation_base-68898917.xml holds the arms, the held object and the fixed geometry. -->
  <include file="fixed_orientation_base-68898917.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0395281 0.0762629 0.0949311" pos="0.364177 0.296006 0.662535" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0408077 0.0488644 0.0481513" pos="0.667118 0.060647 0.158347" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0202361 0.0493548 0.0381314" pos="0.754287 0.111406 0.892586" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
  </worldbody>
  <contact>
    <pair geom1="obstacle0" geom2="link1_col0" />
    <pair geom1="obstacle1" geom2="link1_col0" />
    <pair geom1="obstacle2" geom2="link1_col0" />
    <pair geom1="obstacle0" geom2="link1_col1" />
    <pair geom1="obstacle1" geom2="link1_col1" />
    <pair geom1="obstacle2" geom2="link1_col1" />
    <pair geom1="obstacle0" geom2="link2_col0" />
    <pair geom1="obstacle1" geom2="link2_col0" />
    <pair geom1="obstacle2" geom2="link2_col0" />
    <pair geom1="obstacle0" geom2="link2_col1" />
    <pair geom1="obstacle1" geom2="link2_col1" />
    <pair geom1="obstacle2" geom2="link2_col1" />
    <pair geom1="obstacle0" geom2="link3_col0" />
    <pair geom1="obstacle1" geom2="link3_col0" />
    <pair geom1="obstacle2" geom2="link3_col0" />
    <pair geom1="obstacle0" geom2="link3_col1" />
    <pair geom1="obstacle1" geom2="link3_col1" />
    <pair geom1="obstacle2" geom2="link3_col1" />
    <pair geom1="obstacle0" geom2="link4_col0" />
    <pair geom1="obstacle1" geom2="link4_col0" />
    <pair geom1="obstacle2" geom2="link4_col0" />
    <pair geom1="obstacle0" geom2="link4_col1" />
    <pair geom1="obstacle1" geom2="link4_col1" />
    <pair geom1="obstacle2" geom2="link4_col1" />
    <pair geom1="obstacle0" geom2="link5_col0" />
    <pair geom1="obstacle1" geom2="link5_col0" />
    <pair geom1="obstacle2" geom2="link5_col0" />
    <pair geom1="obstacle0" geom2="link5_col1" />
    <pair geom1="obstacle1" geom2="link5_col1" />
    <pair geom1="obstacle2" geom2="link5_col1" />
    <pair geom1="obstacle0" geom2="link5_col2" />
    <pair geom1="obstacle1" geom2="link5_col2" />
    <pair geom1="obstacle2" geom2="link5_col2" />
    <pair geom1="obstacle0" geom2="link6_col0" />
    <pair geom1="obstacle1" geom2="link6_col0" />
    <pair geom1="obstacle2" geom2="link6_col0" />
    <pair geom1="obstacle0" geom2="link6_col1" />
    <pair geom1="obstacle1" geom2="link6_col1" />
    <pair geom1="obstacle2" geom2="link6_col1" />
    <pair geom1="obstacle0" geom2="link7_col0" />
    <pair geom1="obstacle1" geom2="link7_col0" />
    <pair geom1="obstacle2" geom2="link7_col0" />
    <pair geom1="obstacle0" geom2="link7_col1" />
    <pair geom1="obstacle1" geom2="link7_col1" />
    <pair geom1="obstacle2" geom2="link7_col1" />
    <pair geom1="obstacle0" geom2="hand_col0" />
    <pair geom1="obstacle1" geom2="hand_col0" />
    <pair geom1="obstacle2" geom2="hand_col0" />
    <pair geom1="obstacle0" geom2="hand_col1" />
    <pair geom1="obstacle1" geom2="hand_col1" />
    <pair geom1="obstacle2" geom2="hand_col1" />
    <pair geom1="obstacle0" geom2="hand_col2" />
    <pair geom1="obstacle1" geom2="hand_col2" />
    <pair geom1="obstacle2" geom2="hand_col2" />
    <pair geom1="obstacle0" geom2="cup" />
    <pair geom1="obstacle1" geom2="cup" />
    <pair geom1="obstacle2" geom2="cup" />
  </contact>
</mujoco>
