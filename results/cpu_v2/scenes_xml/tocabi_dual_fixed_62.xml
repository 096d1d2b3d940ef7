<mujoco model="tocabi_dual_fixed">
  <!-- The obstacles of one scene; tocabi_dual_fixed_base-23373cb3.xml holds the arms, the held object and the fixed geometry. -->
  <include file="tocabi_dual_fixed_base-23373cb3.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0368896 0.0332649 0.0725385" pos="0.507992 -0.0579664 1.25987" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.064752 0.030068 0.0255738" pos="0.582411 0.0622302 1.31378" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0376719 0.0355268 0.0377216" pos="0.512117 -0.301888 1.28128" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
  </worldbody>
  <contact>
    <pair geom1="obstacle0" geom2="L_Shoulder1_col0" />
    <pair geom1="obstacle1" geom2="L_Shoulder1_col0" />
    <pair geom1="obstacle2" geom2="L_Shoulder1_col0" />
    <pair geom1="obstacle0" geom2="L_Shoulder2_col0" />
    <pair geom1="obstacle1" geom2="L_Shoulder2_col0" />
    <pair geom1="obstacle2" geom2="L_Shoulder2_col0" />
    <pair geom1="obstacle0" geom2="L_Shoulder3_col0" />
    <pair geom1="obstacle1" geom2="L_Shoulder3_col0" />
    <pair geom1="obstacle2" geom2="L_Shoulder3_col0" />
    <pair geom1="obstacle0" geom2="L_Armlink_col0" />
    <pair geom1="obstacle1" geom2="L_Armlink_col0" />
    <pair geom1="obstacle2" geom2="L_Armlink_col0" />
    <pair geom1="obstacle0" geom2="L_Elbow_col0" />
    <pair geom1="obstacle1" geom2="L_Elbow_col0" />
    <pair geom1="obstacle2" geom2="L_Elbow_col0" />
    <pair geom1="obstacle0" geom2="L_Forearm_col0" />
    <pair geom1="obstacle1" geom2="L_Forearm_col0" />
    <pair geom1="obstacle2" geom2="L_Forearm_col0" />
    <pair geom1="obstacle0" geom2="L_Wrist1_col0" />
    <pair geom1="obstacle1" geom2="L_Wrist1_col0" />
    <pair geom1="obstacle2" geom2="L_Wrist1_col0" />
    <pair geom1="obstacle0" geom2="L_Wrist2_col0" />
    <pair geom1="obstacle1" geom2="L_Wrist2_col0" />
    <pair geom1="obstacle2" geom2="L_Wrist2_col0" />
    <pair geom1="obstacle0" geom2="R_Shoulder1_col0" />
    <pair geom1="obstacle1" geom2="R_Shoulder1_col0" />
    <pair geom1="obstacle2" geom2="R_Shoulder1_col0" />
    <pair geom1="obstacle0" geom2="R_Shoulder2_col0" />
    <pair geom1="obstacle1" geom2="R_Shoulder2_col0" />
    <pair geom1="obstacle2" geom2="R_Shoulder2_col0" />
    <pair geom1="obstacle0" geom2="R_Shoulder3_col0" />
    <pair geom1="obstacle1" geom2="R_Shoulder3_col0" />
    <pair geom1="obstacle2" geom2="R_Shoulder3_col0" />
    <pair geom1="obstacle0" geom2="R_Armlink_col0" />
    <pair geom1="obstacle1" geom2="R_Armlink_col0" />
    <pair geom1="obstacle2" geom2="R_Armlink_col0" />
    <pair geom1="obstacle0" geom2="R_Elbow_col0" />
    <pair geom1="obstacle1" geom2="R_Elbow_col0" />
    <pair geom1="obstacle2" geom2="R_Elbow_col0" />
    <pair geom1="obstacle0" geom2="R_Forearm_col0" />
    <pair geom1="obstacle1" geom2="R_Forearm_col0" />
    <pair geom1="obstacle2" geom2="R_Forearm_col0" />
    <pair geom1="obstacle0" geom2="R_Wrist1_col0" />
    <pair geom1="obstacle1" geom2="R_Wrist1_col0" />
    <pair geom1="obstacle2" geom2="R_Wrist1_col0" />
    <pair geom1="obstacle0" geom2="R_Wrist2_col0" />
    <pair geom1="obstacle1" geom2="R_Wrist2_col0" />
    <pair geom1="obstacle2" geom2="R_Wrist2_col0" />
    <pair geom1="obstacle0" geom2="pelvis_col" />
    <pair geom1="obstacle1" geom2="pelvis_col" />
    <pair geom1="obstacle2" geom2="pelvis_col" />
    <pair geom1="obstacle0" geom2="torso_col" />
    <pair geom1="obstacle1" geom2="torso_col" />
    <pair geom1="obstacle2" geom2="torso_col" />
    <pair geom1="obstacle0" geom2="head_col" />
    <pair geom1="obstacle1" geom2="head_col" />
    <pair geom1="obstacle2" geom2="head_col" />
    <pair geom1="obstacle0" geom2="tray" />
    <pair geom1="obstacle1" geom2="tray" />
    <pair geom1="obstacle2" geom2="tray" />
  </contact>
</mujoco>
