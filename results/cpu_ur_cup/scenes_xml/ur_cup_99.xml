<mujoco model="ur_cup">
  <!-- The obstacles of one scene; ur_cup_base-7352d016.xml holds the arms, the held object and the fixed geometry. -->
  <include file="ur_cup_base-7352d016.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0754744 0.0414626 0.0677284" pos="0.531037 0.0481924 0.569326" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0584716 0.0354202 0.0335689" pos="0.717763 0.438833 0.830091" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0493485 0.0619059 0.0439189" pos="0.540906 -0.46321 0.782174" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
  </worldbody>
  <contact>
    <pair geom1="obstacle0" geom2="link1_col0" />
    <pair geom1="obstacle1" geom2="link1_col0" />
    <pair geom1="obstacle2" geom2="link1_col0" />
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
    <pair geom1="obstacle0" geom2="link5_col0" />
    <pair geom1="obstacle1" geom2="link5_col0" />
    <pair geom1="obstacle2" geom2="link5_col0" />
    <pair geom1="obstacle0" geom2="link6_col0" />
    <pair geom1="obstacle1" geom2="link6_col0" />
    <pair geom1="obstacle2" geom2="link6_col0" />
    <pair geom1="obstacle0" geom2="gripper_col" />
    <pair geom1="obstacle1" geom2="gripper_col" />
    <pair geom1="obstacle2" geom2="gripper_col" />
    <pair geom1="obstacle0" geom2="cup" />
    <pair geom1="obstacle1" geom2="cup" />
    <pair geom1="obstacle2" geom2="cup" />
  </contact>
</mujoco>
