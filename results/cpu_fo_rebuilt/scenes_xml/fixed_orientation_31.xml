<mujoco model="fixed_orientation">
  <!-- The obstacles of one scene; fixed_orientation_base-68898917.xml holds the arms, the held object and the fixed geometry. -->
  <include file="fixed_orientation_base-68898917.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0281685 0.0317811 0.0809548" pos="0.380847 -0.228322 0.692893" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0289786 0.0426374 0.0330773" pos="0.776021 -0.0300749 0.531518" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0358015 0.0377235 0.0521312" pos="0.759344 0.241422 0.155241" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
