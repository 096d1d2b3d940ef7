<mujoco model="tocabi_dual">
  <!-- The obstacles of one scene; tocabi_dual_base-86f1d187.xml holds the arms, the held object and the fixed geometry. -->
  <include file="tocabi_dual_base-86f1d187.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0596898 0.0220166 0.119643" pos="0.610256 0.00363509 1.09384" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0415828 0.0552461 0.0466117" pos="0.668027 0.117699 1.27802" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0365319 0.0484575 0.0204068" pos="0.300554 -0.24602 1.32174" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
