<mujoco model="tocabi_dual">
  <!-- The obstacles of one scene; tocabi_dual_base-86f1d187.xml holds the arms, the held object and the fixed geometry. -->
  <include file="tocabi_dual_base-86f1d187.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.0481783 0.0373578 0.0655898" pos="0.586161 0.037839 0.968859" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0346629 0.0654539 0.02821" pos="0.602814 0.2126 1.30477" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.049522 0.0620674 0.0290983" pos="0.567934 -0.398079 1.21394" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
