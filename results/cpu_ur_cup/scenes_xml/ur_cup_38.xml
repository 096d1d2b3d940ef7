<mujoco model="ur_cup">
  <!-- The obstacles of one scene; ur_cup_base-7352d016.xml holds the arms, the held object and the fixed geometry. -->
  <include file="ur_cup_base-7352d016.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0686198 0.0559129 0.0822907" pos="0.498474 -0.00435614 0.672277" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0560763 0.0697851 0.0429554" pos="0.473789 -0.547857 0.906128" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0612467 0.0695567 0.0371946" pos="0.396215 0.298121 0.897154" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
