<mujoco model="tocabi_dual_fixed">
  <!-- The obstacles of one scene; tocabi_dual_fixed_base-23373cb3.xml holds the arms, the held object and the fixed geometry. -->
  <include file="tocabi_dual_fixed_base-23373cb3.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0494459 0.0226571 0.073127" pos="0.561816 -0.00200572 1.24669" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0366486 0.0462476 0.045999" pos="0.428754 -0.346043 1.28295" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0305653 0.0353612 0.0226538" pos="0.280996 0.237626 1.25502" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
