<mujoco model="fixed_orientation">
  <!-- The obstacles of one scene; fixed_orientation_base-68898917.xml holds the arms, the held object and the fixed geometry. -->
  <include file="fixed_orientation_base-68898917.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0497212 0.0707349 0.073142" pos="0.315001 0.0469895 0.671254" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0205476 0.0274834 0.0326075" pos="0.675265 0.135169 0.115305" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0268543 0.0215559 0.05691" pos="0.661777 0.26642 0.485206" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
