<mujoco model="ur_cup">
  <!-- The obstacles of one scene; ur_cup_base-7352d016.xml holds the arms, the held object and the fixed geometry. -->
  <include file="ur_cup_base-7352d016.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0444813 0.0350391 0.127051" pos="0.564143 -0.0120373 0.530695" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0375542 0.0436717 0.0284591" pos="0.734462 -0.357824 0.924466" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.033642 0.0413519 0.0401395" pos="0.497741 0.38515 0.845256" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
