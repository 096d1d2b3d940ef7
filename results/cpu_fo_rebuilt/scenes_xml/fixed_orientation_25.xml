<mujoco model="fixed_orientation">
  <!-- The obstacles of one scene; fixed_orientation_base-68898917.xml holds the arms, the held object and the fixed geometry. -->
  <include file="fixed_orientation_base-68898917.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0264172 0.0332895 0.0480868" pos="0.429775 0.216886 0.776455" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0263647 0.0247988 0.0512056" pos="0.775874 -0.0371908 0.544943" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0401419 0.0332147 0.0413034" pos="0.75807 0.187756 0.150713" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
