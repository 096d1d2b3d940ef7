<mujoco model="tocabi_dual">
  <compiler angle="radian" />
  <worldbody>
    <geom name="floor" size="3 3 0.05" type="plane" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <geom name="table_r" size="0.25 0.45 0.025" pos="0.6 -0.6 0.8" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="table_l" size="0.25 0.45 0.025" pos="0.6 0.6 0.8" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <light name="top" pos="0 0 3" />
    <body name="Pelvis_Link" pos="0 0 0.92">
      <geom name="pelvis_col" size="0.1 0.16 0.09" type="box" contype="0" conaffinity="0" group="3" />
      <body name="Upperbody_Link" pos="0.11 0 0.1979">
        <geom name="torso_col" size="0.11 0.12 0.17" pos="-0.02 0 0.12" type="box" contype="0" conaffinity="0" group="3" />
        <geom name="head_col" size="0.11" pos="0 0 0.48" contype="0" conaffinity="0" group="3" />
        <body name="L_Shoulder1_Link" pos="0.023 0.154 0.2275">
          <joint name="L_Shoulder1_Joint" range="-2.09 1.54" limited="true" />
          <geom name="L_Shoulder1_col0" size="0.06 0.0367009" pos="0 0.01705 0.0325" quat="0.23923 0.970963 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
          <body name="L_Shoulder2_Link" pos="0 0.0341 0.065">
            <joint name="L_Shoulder2_Joint" range="-3.14159 3.14159" axis="0 1 0" limited="true" />
            <geom name="L_Shoulder2_col0" size="0.06 0.0575" pos="0 0.0575 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
            <body name="L_Shoulder3_Link" pos="0 0.115 0">
              <joint name="L_Shoulder3_Joint" range="-1.9199 1.9199" axis="-1 0 0" limited="true" />
              <geom name="L_Shoulder3_col0" size="0.055 0.06405" pos="0 0.06405 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
              <body name="L_Armlink_Link" pos="0 0.1281 0">
                <joint name="L_Armlink_Joint" range="-3.14159 3.14159" axis="0 1 0" limited="true" />
                <geom name="L_Armlink_col0" size="0.055 0.104768" pos="0 0.1035 -0.01625" quat="0.759969 0.64996 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <body name="L_Elbow_Link" pos="0 0.207 -0.0325">
                  <joint name="L_Elbow_Joint" range="-3.14159 2.8" axis="1 0 0" limited="true" />
                  <geom name="L_Elbow_col0" size="0.05 0.0642877" pos="0 0.0622 0.01625" quat="0.61124 0.791445 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                  <body name="L_Forearm_Link" pos="0 0.1244 0.0325">
                    <joint name="L_Forearm_Joint" range="-3.14159 3.14159" axis="0 1 0" limited="true" />
                    <geom name="L_Forearm_col0" size="0.05 0.07255" pos="0 0.07255 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                    <body name="L_Wrist1_Link" pos="0 0.1451 0">
                      <joint name="L_Wrist1_Joint" range="-3.14159 3.14159" axis="1 0 0" limited="true" />
                      <geom name="L_Wrist1_col0" size="0.045 0.023" pos="0 0.023 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                      <body name="L_Wrist2_Link" pos="0 0.046 0" quat="0 0 -0.707107 0.707107">
                        <joint name="L_Wrist2_Joint" range="-2.094 2.094" axis="0 1 0" limited="true" />
                        <geom name="L_Wrist2_col0" size="0.045 0.05" pos="0 0 -0.05" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                        <site name="L_tcp" size="0.01" pos="0 0 -0.08" quat="-0.280053 0.116357 0.861049 -0.408198" group="4" rgba="1 0 0 1" />
                        <body name="object_body" pos="-0.0860096 -0.0161967 -0.243292" quat="0.0176953 0.302747 0.668863 0.678714">
                          <geom name="tray" size="0.1125 0.15 0.005" type="box" contype="0" conaffinity="0" group="3" rgba="0.6 0.4 0.2 1" />
                          <site name="object" size="0.01" group="4" rgba="0 0 1 1" />
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="R_Shoulder1_Link" pos="0.023 -0.154 0.2275">
          <joint name="R_Shoulder1_Joint" range="-1.54 2.09" limited="true" />
          <geom name="R_Shoulder1_col0" size="0.06 0.0367009" pos="0 -0.01705 0.0325" quat="0.23923 -0.970963 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
          <body name="R_Shoulder2_Link" pos="0 -0.0341 0.065">
            <joint name="R_Shoulder2_Joint" range="-3.14159 3.14159" axis="0 -1 0" limited="true" />
            <geom name="R_Shoulder2_col0" size="0.06 0.0575" pos="0 -0.0575 0" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
            <body name="R_Shoulder3_Link" pos="0 -0.115 0">
              <joint name="R_Shoulder3_Joint" range="-1.9199 1.9199" axis="-1 0 0" limited="true" />
              <geom name="R_Shoulder3_col0" size="0.055 0.06405" pos="0 -0.06405 0" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
              <body name="R_Armlink_Link" pos="0 -0.1281 0">
                <joint name="R_Armlink_Joint" range="-3.14159 3.14159" axis="0 -1 0" limited="true" />
                <geom name="R_Armlink_col0" size="0.055 0.104768" pos="0 -0.1035 -0.01625" quat="0.759969 -0.64996 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <body name="R_Elbow_Link" pos="0 -0.207 -0.0325">
                  <joint name="R_Elbow_Joint" range="-2.967 3.14159" axis="1 0 0" limited="true" />
                  <geom name="R_Elbow_col0" size="0.05 0.0642877" pos="0 -0.0622 0.01625" quat="0.61124 -0.791445 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                  <body name="R_Forearm_Link" pos="0 -0.1244 0.0325">
                    <joint name="R_Forearm_Joint" range="-3.14159 3.14159" axis="0 -1 0" limited="true" />
                    <geom name="R_Forearm_col0" size="0.05 0.07255" pos="0 -0.07255 0" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                    <body name="R_Wrist1_Link" pos="0 -0.1451 0">
                      <joint name="R_Wrist1_Joint" range="-3.14159 3.14159" axis="1 0 0" limited="true" />
                      <geom name="R_Wrist1_col0" size="0.045 0.023" pos="0 -0.023 0" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                      <body name="R_Wrist2_Link" pos="0 -0.046 0" quat="0 0 0.707107 0.707107">
                        <joint name="R_Wrist2_Joint" range="-2.094 2.094" axis="0 -1 0" limited="true" />
                        <geom name="R_Wrist2_col0" size="0.045 0.05" pos="0 0 -0.05" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                        <site name="R_tcp" size="0.01" pos="0 0 -0.08" quat="0.0982502 -0.524963 0.844015 0.0489734" group="4" rgba="1 0 0 1" />
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <pair geom1="L_Shoulder1_col0" geom2="L_Armlink_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="L_Elbow_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="L_Forearm_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="L_Wrist1_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="L_Wrist2_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="R_Shoulder1_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="R_Shoulder2_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="R_Shoulder3_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="R_Armlink_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="R_Elbow_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="R_Forearm_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="R_Wrist1_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="R_Wrist2_col0" />
    <pair geom1="L_Shoulder1_col0" geom2="tray" />
    <pair geom1="L_Shoulder2_col0" geom2="L_Elbow_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="L_Forearm_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="L_Wrist1_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="L_Wrist2_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="R_Shoulder1_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="R_Shoulder2_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="R_Shoulder3_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="R_Armlink_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="R_Elbow_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="R_Forearm_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="R_Wrist1_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="R_Wrist2_col0" />
    <pair geom1="L_Shoulder2_col0" geom2="tray" />
    <pair geom1="L_Shoulder3_col0" geom2="L_Forearm_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="L_Wrist1_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="L_Wrist2_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="R_Shoulder1_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="R_Shoulder2_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="R_Shoulder3_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="R_Armlink_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="R_Elbow_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="R_Forearm_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="R_Wrist1_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="L_Shoulder3_col0" />
    <pair geom1="torso_col" geom2="L_Shoulder3_col0" />
    <pair geom1="head_col" geom2="L_Shoulder3_col0" />
    <pair geom1="L_Shoulder3_col0" geom2="tray" />
    <pair geom1="L_Armlink_col0" geom2="L_Wrist1_col0" />
    <pair geom1="L_Armlink_col0" geom2="L_Wrist2_col0" />
    <pair geom1="L_Armlink_col0" geom2="R_Shoulder1_col0" />
    <pair geom1="L_Armlink_col0" geom2="R_Shoulder2_col0" />
    <pair geom1="L_Armlink_col0" geom2="R_Shoulder3_col0" />
    <pair geom1="L_Armlink_col0" geom2="R_Armlink_col0" />
    <pair geom1="L_Armlink_col0" geom2="R_Elbow_col0" />
    <pair geom1="L_Armlink_col0" geom2="R_Forearm_col0" />
    <pair geom1="L_Armlink_col0" geom2="R_Wrist1_col0" />
    <pair geom1="L_Armlink_col0" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="L_Armlink_col0" />
    <pair geom1="torso_col" geom2="L_Armlink_col0" />
    <pair geom1="head_col" geom2="L_Armlink_col0" />
    <pair geom1="L_Armlink_col0" geom2="tray" />
    <pair geom1="L_Elbow_col0" geom2="L_Wrist2_col0" />
    <pair geom1="L_Elbow_col0" geom2="R_Shoulder1_col0" />
    <pair geom1="L_Elbow_col0" geom2="R_Shoulder2_col0" />
    <pair geom1="L_Elbow_col0" geom2="R_Shoulder3_col0" />
    <pair geom1="L_Elbow_col0" geom2="R_Armlink_col0" />
    <pair geom1="L_Elbow_col0" geom2="R_Elbow_col0" />
    <pair geom1="L_Elbow_col0" geom2="R_Forearm_col0" />
    <pair geom1="L_Elbow_col0" geom2="R_Wrist1_col0" />
    <pair geom1="L_Elbow_col0" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="L_Elbow_col0" />
    <pair geom1="torso_col" geom2="L_Elbow_col0" />
    <pair geom1="head_col" geom2="L_Elbow_col0" />
    <pair geom1="L_Elbow_col0" geom2="tray" />
    <pair geom1="L_Forearm_col0" geom2="R_Shoulder1_col0" />
    <pair geom1="L_Forearm_col0" geom2="R_Shoulder2_col0" />
    <pair geom1="L_Forearm_col0" geom2="R_Shoulder3_col0" />
    <pair geom1="L_Forearm_col0" geom2="R_Armlink_col0" />
    <pair geom1="L_Forearm_col0" geom2="R_Elbow_col0" />
    <pair geom1="L_Forearm_col0" geom2="R_Forearm_col0" />
    <pair geom1="L_Forearm_col0" geom2="R_Wrist1_col0" />
    <pair geom1="L_Forearm_col0" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="L_Forearm_col0" />
    <pair geom1="torso_col" geom2="L_Forearm_col0" />
    <pair geom1="head_col" geom2="L_Forearm_col0" />
    <pair geom1="L_Forearm_col0" geom2="tray" />
    <pair geom1="L_Wrist1_col0" geom2="R_Shoulder1_col0" />
    <pair geom1="L_Wrist1_col0" geom2="R_Shoulder2_col0" />
    <pair geom1="L_Wrist1_col0" geom2="R_Shoulder3_col0" />
    <pair geom1="L_Wrist1_col0" geom2="R_Armlink_col0" />
    <pair geom1="L_Wrist1_col0" geom2="R_Elbow_col0" />
    <pair geom1="L_Wrist1_col0" geom2="R_Forearm_col0" />
    <pair geom1="L_Wrist1_col0" geom2="R_Wrist1_col0" />
    <pair geom1="L_Wrist1_col0" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="L_Wrist1_col0" />
    <pair geom1="torso_col" geom2="L_Wrist1_col0" />
    <pair geom1="head_col" geom2="L_Wrist1_col0" />
    <pair geom1="L_Wrist2_col0" geom2="R_Shoulder1_col0" />
    <pair geom1="L_Wrist2_col0" geom2="R_Shoulder2_col0" />
    <pair geom1="L_Wrist2_col0" geom2="R_Shoulder3_col0" />
    <pair geom1="L_Wrist2_col0" geom2="R_Armlink_col0" />
    <pair geom1="L_Wrist2_col0" geom2="R_Elbow_col0" />
    <pair geom1="L_Wrist2_col0" geom2="R_Forearm_col0" />
    <pair geom1="L_Wrist2_col0" geom2="R_Wrist1_col0" />
    <pair geom1="L_Wrist2_col0" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="L_Wrist2_col0" />
    <pair geom1="torso_col" geom2="L_Wrist2_col0" />
    <pair geom1="head_col" geom2="L_Wrist2_col0" />
    <pair geom1="R_Shoulder1_col0" geom2="R_Armlink_col0" />
    <pair geom1="R_Shoulder1_col0" geom2="R_Elbow_col0" />
    <pair geom1="R_Shoulder1_col0" geom2="R_Forearm_col0" />
    <pair geom1="R_Shoulder1_col0" geom2="R_Wrist1_col0" />
    <pair geom1="R_Shoulder1_col0" geom2="R_Wrist2_col0" />
    <pair geom1="tray" geom2="R_Shoulder1_col0" />
    <pair geom1="R_Shoulder2_col0" geom2="R_Elbow_col0" />
    <pair geom1="R_Shoulder2_col0" geom2="R_Forearm_col0" />
    <pair geom1="R_Shoulder2_col0" geom2="R_Wrist1_col0" />
    <pair geom1="R_Shoulder2_col0" geom2="R_Wrist2_col0" />
    <pair geom1="tray" geom2="R_Shoulder2_col0" />
    <pair geom1="R_Shoulder3_col0" geom2="R_Forearm_col0" />
    <pair geom1="R_Shoulder3_col0" geom2="R_Wrist1_col0" />
    <pair geom1="R_Shoulder3_col0" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="R_Shoulder3_col0" />
    <pair geom1="torso_col" geom2="R_Shoulder3_col0" />
    <pair geom1="head_col" geom2="R_Shoulder3_col0" />
    <pair geom1="tray" geom2="R_Shoulder3_col0" />
    <pair geom1="R_Armlink_col0" geom2="R_Wrist1_col0" />
    <pair geom1="R_Armlink_col0" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="R_Armlink_col0" />
    <pair geom1="torso_col" geom2="R_Armlink_col0" />
    <pair geom1="head_col" geom2="R_Armlink_col0" />
    <pair geom1="tray" geom2="R_Armlink_col0" />
    <pair geom1="R_Elbow_col0" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="R_Elbow_col0" />
    <pair geom1="torso_col" geom2="R_Elbow_col0" />
    <pair geom1="head_col" geom2="R_Elbow_col0" />
    <pair geom1="tray" geom2="R_Elbow_col0" />
    <pair geom1="pelvis_col" geom2="R_Forearm_col0" />
    <pair geom1="torso_col" geom2="R_Forearm_col0" />
    <pair geom1="head_col" geom2="R_Forearm_col0" />
    <pair geom1="tray" geom2="R_Forearm_col0" />
    <pair geom1="pelvis_col" geom2="R_Wrist1_col0" />
    <pair geom1="torso_col" geom2="R_Wrist1_col0" />
    <pair geom1="head_col" geom2="R_Wrist1_col0" />
    <pair geom1="pelvis_col" geom2="R_Wrist2_col0" />
    <pair geom1="torso_col" geom2="R_Wrist2_col0" />
    <pair geom1="head_col" geom2="R_Wrist2_col0" />
    <pair geom1="pelvis_col" geom2="tray" />
    <pair geom1="torso_col" geom2="tray" />
    <pair geom1="head_col" geom2="tray" />
    <pair geom1="table_r" geom2="L_Shoulder1_col0" />
    <pair geom1="table_l" geom2="L_Shoulder1_col0" />
    <pair geom1="table_r" geom2="L_Shoulder2_col0" />
    <pair geom1="table_l" geom2="L_Shoulder2_col0" />
    <pair geom1="table_r" geom2="L_Shoulder3_col0" />
    <pair geom1="table_l" geom2="L_Shoulder3_col0" />
    <pair geom1="table_r" geom2="L_Armlink_col0" />
    <pair geom1="table_l" geom2="L_Armlink_col0" />
    <pair geom1="table_r" geom2="L_Elbow_col0" />
    <pair geom1="table_l" geom2="L_Elbow_col0" />
    <pair geom1="table_r" geom2="L_Forearm_col0" />
    <pair geom1="table_l" geom2="L_Forearm_col0" />
    <pair geom1="table_r" geom2="L_Wrist1_col0" />
    <pair geom1="table_l" geom2="L_Wrist1_col0" />
    <pair geom1="table_r" geom2="L_Wrist2_col0" />
    <pair geom1="table_l" geom2="L_Wrist2_col0" />
    <pair geom1="table_r" geom2="R_Shoulder1_col0" />
    <pair geom1="table_l" geom2="R_Shoulder1_col0" />
    <pair geom1="table_r" geom2="R_Shoulder2_col0" />
    <pair geom1="table_l" geom2="R_Shoulder2_col0" />
    <pair geom1="table_r" geom2="R_Shoulder3_col0" />
    <pair geom1="table_l" geom2="R_Shoulder3_col0" />
    <pair geom1="table_r" geom2="R_Armlink_col0" />
    <pair geom1="table_l" geom2="R_Armlink_col0" />
    <pair geom1="table_r" geom2="R_Elbow_col0" />
    <pair geom1="table_l" geom2="R_Elbow_col0" />
    <pair geom1="table_r" geom2="R_Forearm_col0" />
    <pair geom1="table_l" geom2="R_Forearm_col0" />
    <pair geom1="table_r" geom2="R_Wrist1_col0" />
    <pair geom1="table_l" geom2="R_Wrist1_col0" />
    <pair geom1="table_r" geom2="R_Wrist2_col0" />
    <pair geom1="table_l" geom2="R_Wrist2_col0" />
    <pair geom1="table_r" geom2="pelvis_col" />
    <pair geom1="table_l" geom2="pelvis_col" />
    <pair geom1="table_r" geom2="torso_col" />
    <pair geom1="table_l" geom2="torso_col" />
    <pair geom1="table_r" geom2="head_col" />
    <pair geom1="table_l" geom2="head_col" />
    <pair geom1="table_r" geom2="tray" />
    <pair geom1="table_l" geom2="tray" />
  </contact>
</mujoco>
