<mujoco model="fixed_orientation">
  <!-- The obstacles of one scene; fixed_orientation_base-68898917.xml holds the arms, the held object and the fixed geometry. -->
  <include file="fixed_orientation_base-68898917.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0402227 0.0529059 0.0446887" pos="0.303537 -0.293459 0.280432" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0201518 0.0393033 0.0466638" pos="0.702838 0.00356512 0.87208" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0357583 0.0393441 0.0513142" pos="0.638139 0.175968 0.456957" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
