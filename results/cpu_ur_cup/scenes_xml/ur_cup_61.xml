<mujoco model="ur_cup">
  <!-- The obstacles of one scene; ur_cup_base-7352d016.xml holds the arms, the held object and the fixed geometry. -->
  <include file="ur_cup_base-7352d016.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0772972 0.037334 0.0660111" pos="0.434562 0.0254739 0.618542" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0477308 0.0549845 0.0393419" pos="0.595608 -0.589725 0.833984" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0679902 0.0640536 0.0491969" pos="0.494003 0.513041 0.946549" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
