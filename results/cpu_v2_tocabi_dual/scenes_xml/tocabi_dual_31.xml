<mujoco model="tocabi_dual">
  <!-- The obstacles of one scene; tocabi_dual_base-86f1d187.xml holds the arms, the held object and the fixed geometry. -->
  <include file="tocabi_dual_base-86f1d187.xml" />
  <worldbody>
    <geom name="obstacle0" size="0.05066 0.0346099 0.0538254" pos="0.640146 0.0323313 0.973377" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle1" size="0.0399038 0.0488572 0.0289282" pos="0.59211 -0.387859 1.15387" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
    <geom name="obstacle2" size="0.0305146 0.0389098 0.0393326" pos="0.595484 0.323173 1.40941" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.2 0.2 0.8" />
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
