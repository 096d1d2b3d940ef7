<mujoco model="ur_cup">
  <compiler angle="radian" />
  <worldbody>
    <geom name="floor" size="3 3 0.05" type="plane" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <geom name="pedestal" size="0.12 0.12 0.25" pos="0 0 0.25" type="box" contype="0" conaffinity="0" rgba="0.55 0.5 0.45 1" />
    <geom name="table_l" size="0.2 0.25 0.025" pos="0.55 0.45 0.425" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="table_r" size="0.2 0.25 0.025" pos="0.55 -0.45 0.425" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <light name="top" pos="0 0 3" />
    <body name="base_link" pos="0 0 0.5">
      <geom name="base_col" size="0.075 0.02" pos="0 0 0.02" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
      <body name="link1">
        <joint name="joint1" range="-3.14159 3.14159" />
        <geom name="link1_col0" size="0.06 0.04625" pos="0 0 0.11625" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
        <body name="link2" pos="0 0 0.1625" quat="0.707107 0.707107 0 0">
          <joint name="joint2" range="-3.14159 3.14159" />
          <geom name="link2_col0" size="0.055 0.01" pos="0 0 0.01" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
          <geom name="link2_col1" size="0.055 0.2125" pos="-0.2125 0 0" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
          <body name="link3" pos="-0.425 0 0">
            <joint name="joint3" range="-3.14159 3.14159" />
            <geom name="link3_col0" size="0.045 0.01" pos="0 0 0.01" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
            <geom name="link3_col1" size="0.045 0.1961" pos="-0.1961 0 0" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
            <body name="link4" pos="-0.3922 0 0">
              <joint name="joint4" range="-3.14159 3.14159" />
              <geom name="link4_col0" size="0.04 0.06665" pos="0 0 0.06665" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
              <body name="link5" pos="0 0 0.1333" quat="0.707107 0.707107 0 0">
                <joint name="joint5" range="-3.14159 3.14159" />
                <geom name="link5_col0" size="0.04 0.04985" pos="0 0 0.04985" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
                <body name="link6" pos="0 0 0.0997" quat="0.707107 -0.707107 0 0">
                  <joint name="joint6" range="-3.14159 3.14159" />
                  <geom name="link6_col0" size="0.04 0.0498" pos="0 0 0.0498" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
                  <geom name="gripper_col" size="0.03 0.035" pos="0 0 0.1346" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.6 0.7 0.8 1" />
                  <site name="tcp" size="0.01" pos="0 0 0.1996" group="4" />
                  <body name="object_body" pos="0 0 0.1996">
                    <geom name="cup" size="0.03 0.05" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.2 0.5 0.9 1" />
                    <site name="object" size="0.01" group="4" rgba="0 0 1 1" />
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
    <pair geom1="base_col" geom2="link3_col0" />
    <pair geom1="base_col" geom2="link3_col1" />
    <pair geom1="base_col" geom2="link4_col0" />
    <pair geom1="base_col" geom2="link5_col0" />
    <pair geom1="base_col" geom2="link6_col0" />
    <pair geom1="base_col" geom2="gripper_col" />
    <pair geom1="base_col" geom2="cup" />
    <pair geom1="link1_col0" geom2="link4_col0" />
    <pair geom1="link1_col0" geom2="link5_col0" />
    <pair geom1="link1_col0" geom2="link6_col0" />
    <pair geom1="link1_col0" geom2="gripper_col" />
    <pair geom1="link1_col0" geom2="cup" />
    <pair geom1="link2_col0" geom2="link5_col0" />
    <pair geom1="link2_col0" geom2="link6_col0" />
    <pair geom1="link2_col0" geom2="gripper_col" />
    <pair geom1="link2_col0" geom2="cup" />
    <pair geom1="link2_col1" geom2="link5_col0" />
    <pair geom1="link2_col1" geom2="link6_col0" />
    <pair geom1="link2_col1" geom2="gripper_col" />
    <pair geom1="link2_col1" geom2="cup" />
    <pair geom1="link3_col0" geom2="link6_col0" />
    <pair geom1="link3_col0" geom2="gripper_col" />
    <pair geom1="link3_col0" geom2="cup" />
    <pair geom1="link3_col1" geom2="link6_col0" />
    <pair geom1="link3_col1" geom2="gripper_col" />
    <pair geom1="link3_col1" geom2="cup" />
    <pair geom1="link4_col0" geom2="cup" />
    <pair geom1="link5_col0" geom2="cup" />
    <pair geom1="pedestal" geom2="link1_col0" />
    <pair geom1="table_l" geom2="link1_col0" />
    <pair geom1="table_r" geom2="link1_col0" />
    <pair geom1="pedestal" geom2="link2_col0" />
    <pair geom1="table_l" geom2="link2_col0" />
    <pair geom1="table_r" geom2="link2_col0" />
    <pair geom1="pedestal" geom2="link2_col1" />
    <pair geom1="table_l" geom2="link2_col1" />
    <pair geom1="table_r" geom2="link2_col1" />
    <pair geom1="pedestal" geom2="link3_col0" />
    <pair geom1="table_l" geom2="link3_col0" />
    <pair geom1="table_r" geom2="link3_col0" />
    <pair geom1="pedestal" geom2="link3_col1" />
    <pair geom1="table_l" geom2="link3_col1" />
    <pair geom1="table_r" geom2="link3_col1" />
    <pair geom1="pedestal" geom2="link4_col0" />
    <pair geom1="table_l" geom2="link4_col0" />
    <pair geom1="table_r" geom2="link4_col0" />
    <pair geom1="pedestal" geom2="link5_col0" />
    <pair geom1="table_l" geom2="link5_col0" />
    <pair geom1="table_r" geom2="link5_col0" />
    <pair geom1="pedestal" geom2="link6_col0" />
    <pair geom1="table_l" geom2="link6_col0" />
    <pair geom1="table_r" geom2="link6_col0" />
    <pair geom1="pedestal" geom2="gripper_col" />
    <pair geom1="table_l" geom2="gripper_col" />
    <pair geom1="table_r" geom2="gripper_col" />
    <pair geom1="pedestal" geom2="cup" />
    <pair geom1="table_l" geom2="cup" />
    <pair geom1="table_r" geom2="cup" />
  </contact>
</mujoco>
