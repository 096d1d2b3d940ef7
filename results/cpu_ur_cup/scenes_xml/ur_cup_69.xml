<mujoco model="ur_cup">
  <!-- The obstacles of one scene; ur_cup_base-7352d016.xml holds the arms, the held object and the fixed geometry. -->
  <include file="ur_cup_base-7352d016.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0727384 0.0368278 0.109474" pos="0.476 0.00990498 0.775703" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0637765 0.0505326 0.0434741" pos="0.546283 -0.47181 0.790304" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0614875 0.0446698 0.027588" pos="0.593288 0.353943 0.87965" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
