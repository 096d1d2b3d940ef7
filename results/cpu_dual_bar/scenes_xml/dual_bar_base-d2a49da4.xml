<mujoco model="dual_bar">
  <compiler angle="radian" />
  <worldbody>
    <geom name="floor" size="3 3 0.05" type="plane" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <geom name="base" size="0.15 0.45 0.5" type="box" contype="0" conaffinity="0" rgba="0.55 0.5 0.45 1" />
    <geom name="table_r" size="0.25 0.45 0.025" pos="0.5 -0.6 0.575" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="table_l" size="0.25 0.45 0.025" pos="0.5 0.6 0.575" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <light name="top" pos="0 0 3" />
    <body name="left_link0" pos="0 0.3 0.5">
      <geom name="left_link0_col0" size="0.088 0.03" pos="0 0 0.08" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
      <geom name="left_link0_col1" size="0.07" pos="-0.08 0 0.06" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
      <body name="left_link1" pos="0 0 0.333">
        <joint name="left_joint1" range="-2.8973 2.8973" limited="true" />
        <geom name="left_link1_col0" size="0.066 0.075" pos="0 0 -0.125" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
        <geom name="left_link1_col1" size="0.062 0.035" pos="0 -0.05 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
        <body name="left_link2" quat="0.707107 -0.707107 0 0">
          <joint name="left_joint2" range="-1.7628 1.7628" limited="true" />
          <geom name="left_link2_col0" size="0.058 0.04" pos="0 0 0.04" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
          <geom name="left_link2_col1" size="0.058 0.085" pos="0 -0.115 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
          <body name="left_link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
            <joint name="left_joint3" range="-2.8973 2.8973" limited="true" />
            <geom name="left_link3_col0" size="0.063 0.055" pos="0 0 -0.085" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
            <geom name="left_link3_col1" size="0.055 0.035" pos="0.08 0.035 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
            <body name="left_link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
              <joint name="left_joint4" range="-3.0718 -0.0698" limited="true" />
              <geom name="left_link4_col0" size="0.055 0.035" pos="0 0 0.035" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
              <geom name="left_link4_col1" size="0.055 0.03" pos="-0.08 0.08 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
              <body name="left_link5" pos="-0.0825 0.384 0" quat="0.707107 -0.707107 0 0">
                <joint name="left_joint5" range="-2.8973 2.8973" limited="true" />
                <geom name="left_link5_col0" size="0.065 0.06" pos="0 0 -0.2" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <geom name="left_link5_col1" size="0.04 0.065" pos="0 0.075 -0.095" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <geom name="left_link5_col2" size="0.055 0.03" pos="0 0 -0.03" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <body name="left_link6" quat="0.707107 0.707107 0 0">
                  <joint name="left_joint6" range="-0.0175 3.7525" limited="true" />
                  <geom name="left_link6_col0" size="0.055 0.02" pos="0 0 -0.01" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                  <geom name="left_link6_col1" size="0.055 0.03" pos="0.088 0.01 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                  <body name="left_link7" pos="0.088 0 0" quat="0.707107 0.707107 0 0">
                    <joint name="left_joint7" range="-2.8973 2.8973" limited="true" />
                    <geom name="left_link7_col0" size="0.05 0.03" pos="0 0 0.06" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                    <geom name="left_link7_col1" size="0.03" pos="0.042 0.042 0.085" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                    <site name="left_flange" pos="0 0 0.107" group="4" />
                    <body name="left_hand" pos="0 0 0.107" quat="0.92388 0 0 -0.382683">
                      <geom name="left_hand_col0" size="0.035 0.08" pos="0 0 0.03" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.3 0.3 0.3 1" />
                      <geom name="left_hand_col1" size="0.012 0.02" pos="0 -0.015 0.085" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.3 0.3 0.3 1" />
                      <geom name="left_hand_col2" size="0.012 0.02" pos="0 0.015 0.085" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.3 0.3 0.3 1" />
                      <site name="left_tcp" size="0.01" pos="0 0 0.1034" group="4" rgba="1 0 0 1" />
                      <body name="object_body" pos="0 0.2 0.1034" quat="0 1 0 0">
                        <geom name="bar_rod" size="0.02 0.25" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.55 0.45 0.7 1" />
                        <geom name="bar_plate" size="0.06 0.08 0.008" pos="0 0 0.03" type="box" contype="0" conaffinity="0" group="3" rgba="0.55 0.45 0.7 1" />
                        <geom name="bar_weight" size="0.04" pos="0 0 -0.06" contype="0" conaffinity="0" group="3" rgba="0.55 0.45 0.7 1" />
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
    </body>
    <body name="right_link0" pos="0 -0.3 0.5">
      <geom name="right_link0_col0" size="0.088 0.03" pos="0 0 0.08" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
      <geom name="right_link0_col1" size="0.07" pos="-0.08 0 0.06" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
      <body name="right_link1" pos="0 0 0.333">
        <joint name="right_joint1" range="-2.8973 2.8973" limited="true" />
        <geom name="right_link1_col0" size="0.066 0.075" pos="0 0 -0.125" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
        <geom name="right_link1_col1" size="0.062 0.035" pos="0 -0.05 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
        <body name="right_link2" quat="0.707107 -0.707107 0 0">
          <joint name="right_joint2" range="-1.7628 1.7628" limited="true" />
          <geom name="right_link2_col0" size="0.058 0.04" pos="0 0 0.04" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
          <geom name="right_link2_col1" size="0.058 0.085" pos="0 -0.115 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
          <body name="right_link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
            <joint name="right_joint3" range="-2.8973 2.8973" limited="true" />
            <geom name="right_link3_col0" size="0.063 0.055" pos="0 0 -0.085" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
            <geom name="right_link3_col1" size="0.055 0.035" pos="0.08 0.035 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
            <body name="right_link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
              <joint name="right_joint4" range="-3.0718 -0.0698" limited="true" />
              <geom name="right_link4_col0" size="0.055 0.035" pos="0 0 0.035" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
              <geom name="right_link4_col1" size="0.055 0.03" pos="-0.08 0.08 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
              <body name="right_link5" pos="-0.0825 0.384 0" quat="0.707107 -0.707107 0 0">
                <joint name="right_joint5" range="-2.8973 2.8973" limited="true" />
                <geom name="right_link5_col0" size="0.065 0.06" pos="0 0 -0.2" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <geom name="right_link5_col1" size="0.04 0.065" pos="0 0.075 -0.095" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <geom name="right_link5_col2" size="0.055 0.03" pos="0 0 -0.03" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <body name="right_link6" quat="0.707107 0.707107 0 0">
                  <joint name="right_joint6" range="-0.0175 3.7525" limited="true" />
                  <geom name="right_link6_col0" size="0.055 0.02" pos="0 0 -0.01" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                  <geom name="right_link6_col1" size="0.055 0.03" pos="0.088 0.01 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                  <body name="right_link7" pos="0.088 0 0" quat="0.707107 0.707107 0 0">
                    <joint name="right_joint7" range="-2.8973 2.8973" limited="true" />
                    <geom name="right_link7_col0" size="0.05 0.03" pos="0 0 0.06" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                    <geom name="right_link7_col1" size="0.03" pos="0.042 0.042 0.085" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                    <site name="right_flange" pos="0 0 0.107" group="4" />
                    <body name="right_hand" pos="0 0 0.107" quat="0.92388 0 0 -0.382683">
                      <geom name="right_hand_col0" size="0.035 0.08" pos="0 0 0.03" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.3 0.3 0.3 1" />
                      <geom name="right_hand_col1" size="0.012 0.02" pos="0 -0.015 0.085" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.3 0.3 0.3 1" />
                      <geom name="right_hand_col2" size="0.012 0.02" pos="0 0.015 0.085" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.3 0.3 0.3 1" />
                      <site name="right_tcp" size="0.01" pos="0 0 0.1034" group="4" rgba="1 0 0 1" />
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
    <pair geom1="left_link0_col0" geom2="left_link3_col0" />
    <pair geom1="left_link0_col0" geom2="left_link3_col1" />
    <pair geom1="left_link0_col0" geom2="left_link4_col0" />
    <pair geom1="left_link0_col0" geom2="left_link4_col1" />
    <pair geom1="left_link0_col0" geom2="left_link5_col0" />
    <pair geom1="left_link0_col0" geom2="left_link5_col1" />
    <pair geom1="left_link0_col0" geom2="left_link5_col2" />
    <pair geom1="left_link0_col0" geom2="left_link6_col0" />
    <pair geom1="left_link0_col0" geom2="left_link6_col1" />
    <pair geom1="left_link0_col0" geom2="left_link7_col0" />
    <pair geom1="left_link0_col0" geom2="left_link7_col1" />
    <pair geom1="left_link0_col0" geom2="left_hand_col0" />
    <pair geom1="left_link0_col0" geom2="left_hand_col1" />
    <pair geom1="left_link0_col0" geom2="left_hand_col2" />
    <pair geom1="left_link0_col0" geom2="right_link0_col0" />
    <pair geom1="left_link0_col0" geom2="right_link0_col1" />
    <pair geom1="left_link0_col0" geom2="right_link1_col0" />
    <pair geom1="left_link0_col0" geom2="right_link1_col1" />
    <pair geom1="left_link0_col0" geom2="right_link2_col0" />
    <pair geom1="left_link0_col0" geom2="right_link2_col1" />
    <pair geom1="left_link0_col0" geom2="right_link3_col0" />
    <pair geom1="left_link0_col0" geom2="right_link3_col1" />
    <pair geom1="left_link0_col0" geom2="right_link4_col0" />
    <pair geom1="left_link0_col0" geom2="right_link4_col1" />
    <pair geom1="left_link0_col0" geom2="right_link5_col0" />
    <pair geom1="left_link0_col0" geom2="right_link5_col1" />
    <pair geom1="left_link0_col0" geom2="right_link5_col2" />
    <pair geom1="left_link0_col0" geom2="right_link6_col0" />
    <pair geom1="left_link0_col0" geom2="right_link6_col1" />
    <pair geom1="left_link0_col0" geom2="right_link7_col0" />
    <pair geom1="left_link0_col0" geom2="right_link7_col1" />
    <pair geom1="left_link0_col0" geom2="right_hand_col0" />
    <pair geom1="left_link0_col0" geom2="right_hand_col1" />
    <pair geom1="left_link0_col0" geom2="right_hand_col2" />
    <pair geom1="left_link0_col0" geom2="bar_rod" />
    <pair geom1="left_link0_col0" geom2="bar_weight" />
    <pair geom1="left_link0_col0" geom2="bar_plate" />
    <pair geom1="left_link0_col1" geom2="left_link3_col0" />
    <pair geom1="left_link0_col1" geom2="left_link3_col1" />
    <pair geom1="left_link0_col1" geom2="left_link4_col0" />
    <pair geom1="left_link0_col1" geom2="left_link4_col1" />
    <pair geom1="left_link0_col1" geom2="left_link5_col0" />
    <pair geom1="left_link0_col1" geom2="left_link5_col1" />
    <pair geom1="left_link0_col1" geom2="left_link5_col2" />
    <pair geom1="left_link0_col1" geom2="left_link6_col0" />
    <pair geom1="left_link0_col1" geom2="left_link6_col1" />
    <pair geom1="left_link0_col1" geom2="left_link7_col0" />
    <pair geom1="left_link0_col1" geom2="left_link7_col1" />
    <pair geom1="left_link0_col1" geom2="left_hand_col0" />
    <pair geom1="left_link0_col1" geom2="left_hand_col1" />
    <pair geom1="left_link0_col1" geom2="left_hand_col2" />
    <pair geom1="left_link0_col1" geom2="right_link0_col0" />
    <pair geom1="left_link0_col1" geom2="right_link0_col1" />
    <pair geom1="left_link0_col1" geom2="right_link1_col0" />
    <pair geom1="left_link0_col1" geom2="right_link1_col1" />
    <pair geom1="left_link0_col1" geom2="right_link2_col0" />
    <pair geom1="left_link0_col1" geom2="right_link2_col1" />
    <pair geom1="left_link0_col1" geom2="right_link3_col0" />
    <pair geom1="left_link0_col1" geom2="right_link3_col1" />
    <pair geom1="left_link0_col1" geom2="right_link4_col0" />
    <pair geom1="left_link0_col1" geom2="right_link4_col1" />
    <pair geom1="left_link0_col1" geom2="right_link5_col0" />
    <pair geom1="left_link0_col1" geom2="right_link5_col1" />
    <pair geom1="left_link0_col1" geom2="right_link5_col2" />
    <pair geom1="left_link0_col1" geom2="right_link6_col0" />
    <pair geom1="left_link0_col1" geom2="right_link6_col1" />
    <pair geom1="left_link0_col1" geom2="right_link7_col0" />
    <pair geom1="left_link0_col1" geom2="right_link7_col1" />
    <pair geom1="left_link0_col1" geom2="right_hand_col0" />
    <pair geom1="left_link0_col1" geom2="right_hand_col1" />
    <pair geom1="left_link0_col1" geom2="right_hand_col2" />
    <pair geom1="left_link0_col1" geom2="bar_rod" />
    <pair geom1="left_link0_col1" geom2="bar_weight" />
    <pair geom1="left_link0_col1" geom2="bar_plate" />
    <pair geom1="left_link1_col0" geom2="left_link4_col0" />
    <pair geom1="left_link1_col0" geom2="left_link4_col1" />
    <pair geom1="left_link1_col0" geom2="left_link5_col0" />
    <pair geom1="left_link1_col0" geom2="left_link5_col1" />
    <pair geom1="left_link1_col0" geom2="left_link5_col2" />
    <pair geom1="left_link1_col0" geom2="left_link6_col0" />
    <pair geom1="left_link1_col0" geom2="left_link6_col1" />
    <pair geom1="left_link1_col0" geom2="left_link7_col0" />
    <pair geom1="left_link1_col0" geom2="left_link7_col1" />
    <pair geom1="left_link1_col0" geom2="left_hand_col0" />
    <pair geom1="left_link1_col0" geom2="left_hand_col1" />
    <pair geom1="left_link1_col0" geom2="left_hand_col2" />
    <pair geom1="left_link1_col0" geom2="right_link0_col0" />
    <pair geom1="left_link1_col0" geom2="right_link0_col1" />
    <pair geom1="left_link1_col0" geom2="right_link1_col0" />
    <pair geom1="left_link1_col0" geom2="right_link1_col1" />
    <pair geom1="left_link1_col0" geom2="right_link2_col0" />
    <pair geom1="left_link1_col0" geom2="right_link2_col1" />
    <pair geom1="left_link1_col0" geom2="right_link3_col0" />
    <pair geom1="left_link1_col0" geom2="right_link3_col1" />
    <pair geom1="left_link1_col0" geom2="right_link4_col0" />
    <pair geom1="left_link1_col0" geom2="right_link4_col1" />
    <pair geom1="left_link1_col0" geom2="right_link5_col0" />
    <pair geom1="left_link1_col0" geom2="right_link5_col1" />
    <pair geom1="left_link1_col0" geom2="right_link5_col2" />
    <pair geom1="left_link1_col0" geom2="right_link6_col0" />
    <pair geom1="left_link1_col0" geom2="right_link6_col1" />
    <pair geom1="left_link1_col0" geom2="right_link7_col0" />
    <pair geom1="left_link1_col0" geom2="right_link7_col1" />
    <pair geom1="left_link1_col0" geom2="right_hand_col0" />
    <pair geom1="left_link1_col0" geom2="right_hand_col1" />
    <pair geom1="left_link1_col0" geom2="right_hand_col2" />
    <pair geom1="left_link1_col0" geom2="bar_rod" />
    <pair geom1="left_link1_col0" geom2="bar_weight" />
    <pair geom1="left_link1_col0" geom2="bar_plate" />
    <pair geom1="left_link1_col1" geom2="left_link4_col0" />
    <pair geom1="left_link1_col1" geom2="left_link4_col1" />
    <pair geom1="left_link1_col1" geom2="left_link5_col0" />
    <pair geom1="left_link1_col1" geom2="left_link5_col1" />
    <pair geom1="left_link1_col1" geom2="left_link5_col2" />
    <pair geom1="left_link1_col1" geom2="left_link6_col0" />
    <pair geom1="left_link1_col1" geom2="left_link6_col1" />
    <pair geom1="left_link1_col1" geom2="left_link7_col0" />
    <pair geom1="left_link1_col1" geom2="left_link7_col1" />
    <pair geom1="left_link1_col1" geom2="left_hand_col0" />
    <pair geom1="left_link1_col1" geom2="left_hand_col1" />
    <pair geom1="left_link1_col1" geom2="left_hand_col2" />
    <pair geom1="left_link1_col1" geom2="right_link0_col0" />
    <pair geom1="left_link1_col1" geom2="right_link0_col1" />
    <pair geom1="left_link1_col1" geom2="right_link1_col0" />
    <pair geom1="left_link1_col1" geom2="right_link1_col1" />
    <pair geom1="left_link1_col1" geom2="right_link2_col0" />
    <pair geom1="left_link1_col1" geom2="right_link2_col1" />
    <pair geom1="left_link1_col1" geom2="right_link3_col0" />
    <pair geom1="left_link1_col1" geom2="right_link3_col1" />
    <pair geom1="left_link1_col1" geom2="right_link4_col0" />
    <pair geom1="left_link1_col1" geom2="right_link4_col1" />
    <pair geom1="left_link1_col1" geom2="right_link5_col0" />
    <pair geom1="left_link1_col1" geom2="right_link5_col1" />
    <pair geom1="left_link1_col1" geom2="right_link5_col2" />
    <pair geom1="left_link1_col1" geom2="right_link6_col0" />
    <pair geom1="left_link1_col1" geom2="right_link6_col1" />
    <pair geom1="left_link1_col1" geom2="right_link7_col0" />
    <pair geom1="left_link1_col1" geom2="right_link7_col1" />
    <pair geom1="left_link1_col1" geom2="right_hand_col0" />
    <pair geom1="left_link1_col1" geom2="right_hand_col1" />
    <pair geom1="left_link1_col1" geom2="right_hand_col2" />
    <pair geom1="left_link1_col1" geom2="bar_rod" />
    <pair geom1="left_link1_col1" geom2="bar_weight" />
    <pair geom1="left_link1_col1" geom2="bar_plate" />
    <pair geom1="left_link2_col0" geom2="left_link5_col0" />
    <pair geom1="left_link2_col0" geom2="left_link5_col1" />
    <pair geom1="left_link2_col0" geom2="left_link5_col2" />
    <pair geom1="left_link2_col0" geom2="left_link6_col0" />
    <pair geom1="left_link2_col0" geom2="left_link6_col1" />
    <pair geom1="left_link2_col0" geom2="left_link7_col0" />
    <pair geom1="left_link2_col0" geom2="left_link7_col1" />
    <pair geom1="left_link2_col0" geom2="left_hand_col0" />
    <pair geom1="left_link2_col0" geom2="left_hand_col1" />
    <pair geom1="left_link2_col0" geom2="left_hand_col2" />
    <pair geom1="left_link2_col0" geom2="right_link0_col0" />
    <pair geom1="left_link2_col0" geom2="right_link0_col1" />
    <pair geom1="left_link2_col0" geom2="right_link1_col0" />
    <pair geom1="left_link2_col0" geom2="right_link1_col1" />
    <pair geom1="left_link2_col0" geom2="right_link2_col0" />
    <pair geom1="left_link2_col0" geom2="right_link2_col1" />
    <pair geom1="left_link2_col0" geom2="right_link3_col0" />
    <pair geom1="left_link2_col0" geom2="right_link3_col1" />
    <pair geom1="left_link2_col0" geom2="right_link4_col0" />
    <pair geom1="left_link2_col0" geom2="right_link4_col1" />
    <pair geom1="left_link2_col0" geom2="right_link5_col0" />
    <pair geom1="left_link2_col0" geom2="right_link5_col1" />
    <pair geom1="left_link2_col0" geom2="right_link5_col2" />
    <pair geom1="left_link2_col0" geom2="right_link6_col0" />
    <pair geom1="left_link2_col0" geom2="right_link6_col1" />
    <pair geom1="left_link2_col0" geom2="right_link7_col0" />
    <pair geom1="left_link2_col0" geom2="right_link7_col1" />
    <pair geom1="left_link2_col0" geom2="right_hand_col0" />
    <pair geom1="left_link2_col0" geom2="right_hand_col1" />
    <pair geom1="left_link2_col0" geom2="right_hand_col2" />
    <pair geom1="left_link2_col0" geom2="bar_rod" />
    <pair geom1="left_link2_col0" geom2="bar_weight" />
    <pair geom1="left_link2_col0" geom2="bar_plate" />
    <pair geom1="left_link2_col1" geom2="left_link5_col0" />
    <pair geom1="left_link2_col1" geom2="left_link5_col1" />
    <pair geom1="left_link2_col1" geom2="left_link5_col2" />
    <pair geom1="left_link2_col1" geom2="left_link6_col0" />
    <pair geom1="left_link2_col1" geom2="left_link6_col1" />
    <pair geom1="left_link2_col1" geom2="left_link7_col0" />
    <pair geom1="left_link2_col1" geom2="left_link7_col1" />
    <pair geom1="left_link2_col1" geom2="left_hand_col0" />
    <pair geom1="left_link2_col1" geom2="left_hand_col1" />
    <pair geom1="left_link2_col1" geom2="left_hand_col2" />
    <pair geom1="left_link2_col1" geom2="right_link0_col0" />
    <pair geom1="left_link2_col1" geom2="right_link0_col1" />
    <pair geom1="left_link2_col1" geom2="right_link1_col0" />
    <pair geom1="left_link2_col1" geom2="right_link1_col1" />
    <pair geom1="left_link2_col1" geom2="right_link2_col0" />
    <pair geom1="left_link2_col1" geom2="right_link2_col1" />
    <pair geom1="left_link2_col1" geom2="right_link3_col0" />
    <pair geom1="left_link2_col1" geom2="right_link3_col1" />
    <pair geom1="left_link2_col1" geom2="right_link4_col0" />
    <pair geom1="left_link2_col1" geom2="right_link4_col1" />
    <pair geom1="left_link2_col1" geom2="right_link5_col0" />
    <pair geom1="left_link2_col1" geom2="right_link5_col1" />
    <pair geom1="left_link2_col1" geom2="right_link5_col2" />
    <pair geom1="left_link2_col1" geom2="right_link6_col0" />
    <pair geom1="left_link2_col1" geom2="right_link6_col1" />
    <pair geom1="left_link2_col1" geom2="right_link7_col0" />
    <pair geom1="left_link2_col1" geom2="right_link7_col1" />
    <pair geom1="left_link2_col1" geom2="right_hand_col0" />
    <pair geom1="left_link2_col1" geom2="right_hand_col1" />
    <pair geom1="left_link2_col1" geom2="right_hand_col2" />
    <pair geom1="left_link2_col1" geom2="bar_rod" />
    <pair geom1="left_link2_col1" geom2="bar_weight" />
    <pair geom1="left_link2_col1" geom2="bar_plate" />
    <pair geom1="left_link3_col0" geom2="left_link6_col0" />
    <pair geom1="left_link3_col0" geom2="left_link6_col1" />
    <pair geom1="left_link3_col0" geom2="left_link7_col0" />
    <pair geom1="left_link3_col0" geom2="left_link7_col1" />
    <pair geom1="left_link3_col0" geom2="left_hand_col0" />
    <pair geom1="left_link3_col0" geom2="left_hand_col1" />
    <pair geom1="left_link3_col0" geom2="left_hand_col2" />
    <pair geom1="left_link3_col0" geom2="right_link0_col0" />
    <pair geom1="left_link3_col0" geom2="right_link0_col1" />
    <pair geom1="left_link3_col0" geom2="right_link1_col0" />
    <pair geom1="left_link3_col0" geom2="right_link1_col1" />
    <pair geom1="left_link3_col0" geom2="right_link2_col0" />
    <pair geom1="left_link3_col0" geom2="right_link2_col1" />
    <pair geom1="left_link3_col0" geom2="right_link3_col0" />
    <pair geom1="left_link3_col0" geom2="right_link3_col1" />
    <pair geom1="left_link3_col0" geom2="right_link4_col0" />
    <pair geom1="left_link3_col0" geom2="right_link4_col1" />
    <pair geom1="left_link3_col0" geom2="right_link5_col0" />
    <pair geom1="left_link3_col0" geom2="right_link5_col1" />
    <pair geom1="left_link3_col0" geom2="right_link5_col2" />
    <pair geom1="left_link3_col0" geom2="right_link6_col0" />
    <pair geom1="left_link3_col0" geom2="right_link6_col1" />
    <pair geom1="left_link3_col0" geom2="right_link7_col0" />
    <pair geom1="left_link3_col0" geom2="right_link7_col1" />
    <pair geom1="left_link3_col0" geom2="right_hand_col0" />
    <pair geom1="left_link3_col0" geom2="right_hand_col1" />
    <pair geom1="left_link3_col0" geom2="right_hand_col2" />
    <pair geom1="left_link3_col0" geom2="bar_rod" />
    <pair geom1="left_link3_col0" geom2="bar_weight" />
    <pair geom1="left_link3_col0" geom2="bar_plate" />
    <pair geom1="left_link3_col1" geom2="left_link6_col0" />
    <pair geom1="left_link3_col1" geom2="left_link6_col1" />
    <pair geom1="left_link3_col1" geom2="left_link7_col0" />
    <pair geom1="left_link3_col1" geom2="left_link7_col1" />
    <pair geom1="left_link3_col1" geom2="left_hand_col0" />
    <pair geom1="left_link3_col1" geom2="left_hand_col1" />
    <pair geom1="left_link3_col1" geom2="left_hand_col2" />
    <pair geom1="left_link3_col1" geom2="right_link0_col0" />
    <pair geom1="left_link3_col1" geom2="right_link0_col1" />
    <pair geom1="left_link3_col1" geom2="right_link1_col0" />
    <pair geom1="left_link3_col1" geom2="right_link1_col1" />
    <pair geom1="left_link3_col1" geom2="right_link2_col0" />
    <pair geom1="left_link3_col1" geom2="right_link2_col1" />
    <pair geom1="left_link3_col1" geom2="right_link3_col0" />
    <pair geom1="left_link3_col1" geom2="right_link3_col1" />
    <pair geom1="left_link3_col1" geom2="right_link4_col0" />
    <pair geom1="left_link3_col1" geom2="right_link4_col1" />
    <pair geom1="left_link3_col1" geom2="right_link5_col0" />
    <pair geom1="left_link3_col1" geom2="right_link5_col1" />
    <pair geom1="left_link3_col1" geom2="right_link5_col2" />
    <pair geom1="left_link3_col1" geom2="right_link6_col0" />
    <pair geom1="left_link3_col1" geom2="right_link6_col1" />
    <pair geom1="left_link3_col1" geom2="right_link7_col0" />
    <pair geom1="left_link3_col1" geom2="right_link7_col1" />
    <pair geom1="left_link3_col1" geom2="right_hand_col0" />
    <pair geom1="left_link3_col1" geom2="right_hand_col1" />
    <pair geom1="left_link3_col1" geom2="right_hand_col2" />
    <pair geom1="left_link3_col1" geom2="bar_rod" />
    <pair geom1="left_link3_col1" geom2="bar_weight" />
    <pair geom1="left_link3_col1" geom2="bar_plate" />
    <pair geom1="left_link4_col0" geom2="left_link7_col0" />
    <pair geom1="left_link4_col0" geom2="left_link7_col1" />
    <pair geom1="left_link4_col0" geom2="left_hand_col0" />
    <pair geom1="left_link4_col0" geom2="left_hand_col1" />
    <pair geom1="left_link4_col0" geom2="left_hand_col2" />
    <pair geom1="left_link4_col0" geom2="right_link0_col0" />
    <pair geom1="left_link4_col0" geom2="right_link0_col1" />
    <pair geom1="left_link4_col0" geom2="right_link1_col0" />
    <pair geom1="left_link4_col0" geom2="right_link1_col1" />
    <pair geom1="left_link4_col0" geom2="right_link2_col0" />
    <pair geom1="left_link4_col0" geom2="right_link2_col1" />
    <pair geom1="left_link4_col0" geom2="right_link3_col0" />
    <pair geom1="left_link4_col0" geom2="right_link3_col1" />
    <pair geom1="left_link4_col0" geom2="right_link4_col0" />
    <pair geom1="left_link4_col0" geom2="right_link4_col1" />
    <pair geom1="left_link4_col0" geom2="right_link5_col0" />
    <pair geom1="left_link4_col0" geom2="right_link5_col1" />
    <pair geom1="left_link4_col0" geom2="right_link5_col2" />
    <pair geom1="left_link4_col0" geom2="right_link6_col0" />
    <pair geom1="left_link4_col0" geom2="right_link6_col1" />
    <pair geom1="left_link4_col0" geom2="right_link7_col0" />
    <pair geom1="left_link4_col0" geom2="right_link7_col1" />
    <pair geom1="left_link4_col0" geom2="right_hand_col0" />
    <pair geom1="left_link4_col0" geom2="right_hand_col1" />
    <pair geom1="left_link4_col0" geom2="right_hand_col2" />
    <pair geom1="left_link4_col0" geom2="bar_rod" />
    <pair geom1="left_link4_col0" geom2="bar_weight" />
    <pair geom1="left_link4_col0" geom2="bar_plate" />
    <pair geom1="left_link4_col1" geom2="left_link7_col0" />
    <pair geom1="left_link4_col1" geom2="left_link7_col1" />
    <pair geom1="left_link4_col1" geom2="left_hand_col0" />
    <pair geom1="left_link4_col1" geom2="left_hand_col1" />
    <pair geom1="left_link4_col1" geom2="left_hand_col2" />
    <pair geom1="left_link4_col1" geom2="right_link0_col0" />
    <pair geom1="left_link4_col1" geom2="right_link0_col1" />
    <pair geom1="left_link4_col1" geom2="right_link1_col0" />
    <pair geom1="left_link4_col1" geom2="right_link1_col1" />
    <pair geom1="left_link4_col1" geom2="right_link2_col0" />
    <pair geom1="left_link4_col1" geom2="right_link2_col1" />
    <pair geom1="left_link4_col1" geom2="right_link3_col0" />
    <pair geom1="left_link4_col1" geom2="right_link3_col1" />
    <pair geom1="left_link4_col1" geom2="right_link4_col0" />
    <pair geom1="left_link4_col1" geom2="right_link4_col1" />
    <pair geom1="left_link4_col1" geom2="right_link5_col0" />
    <pair geom1="left_link4_col1" geom2="right_link5_col1" />
    <pair geom1="left_link4_col1" geom2="right_link5_col2" />
    <pair geom1="left_link4_col1" geom2="right_link6_col0" />
    <pair geom1="left_link4_col1" geom2="right_link6_col1" />
    <pair geom1="left_link4_col1" geom2="right_link7_col0" />
    <pair geom1="left_link4_col1" geom2="right_link7_col1" />
    <pair geom1="left_link4_col1" geom2="right_hand_col0" />
    <pair geom1="left_link4_col1" geom2="right_hand_col1" />
    <pair geom1="left_link4_col1" geom2="right_hand_col2" />
    <pair geom1="left_link4_col1" geom2="bar_rod" />
    <pair geom1="left_link4_col1" geom2="bar_weight" />
    <pair geom1="left_link4_col1" geom2="bar_plate" />
    <pair geom1="left_link5_col0" geom2="left_hand_col0" />
    <pair geom1="left_link5_col0" geom2="left_hand_col1" />
    <pair geom1="left_link5_col0" geom2="left_hand_col2" />
    <pair geom1="left_link5_col0" geom2="right_link0_col0" />
    <pair geom1="left_link5_col0" geom2="right_link0_col1" />
    <pair geom1="left_link5_col0" geom2="right_link1_col0" />
    <pair geom1="left_link5_col0" geom2="right_link1_col1" />
    <pair geom1="left_link5_col0" geom2="right_link2_col0" />
    <pair geom1="left_link5_col0" geom2="right_link2_col1" />
    <pair geom1="left_link5_col0" geom2="right_link3_col0" />
    <pair geom1="left_link5_col0" geom2="right_link3_col1" />
    <pair geom1="left_link5_col0" geom2="right_link4_col0" />
    <pair geom1="left_link5_col0" geom2="right_link4_col1" />
    <pair geom1="left_link5_col0" geom2="right_link5_col0" />
    <pair geom1="left_link5_col0" geom2="right_link5_col1" />
    <pair geom1="left_link5_col0" geom2="right_link5_col2" />
    <pair geom1="left_link5_col0" geom2="right_link6_col0" />
    <pair geom1="left_link5_col0" geom2="right_link6_col1" />
    <pair geom1="left_link5_col0" geom2="right_link7_col0" />
    <pair geom1="left_link5_col0" geom2="right_link7_col1" />
    <pair geom1="left_link5_col0" geom2="right_hand_col0" />
    <pair geom1="left_link5_col0" geom2="right_hand_col1" />
    <pair geom1="left_link5_col0" geom2="right_hand_col2" />
    <pair geom1="left_link5_col0" geom2="bar_rod" />
    <pair geom1="left_link5_col0" geom2="bar_weight" />
    <pair geom1="left_link5_col0" geom2="bar_plate" />
    <pair geom1="left_link5_col1" geom2="left_hand_col0" />
    <pair geom1="left_link5_col1" geom2="left_hand_col1" />
    <pair geom1="left_link5_col1" geom2="left_hand_col2" />
    <pair geom1="left_link5_col1" geom2="right_link0_col0" />
    <pair geom1="left_link5_col1" geom2="right_link0_col1" />
    <pair geom1="left_link5_col1" geom2="right_link1_col0" />
    <pair geom1="left_link5_col1" geom2="right_link1_col1" />
    <pair geom1="left_link5_col1" geom2="right_link2_col0" />
    <pair geom1="left_link5_col1" geom2="right_link2_col1" />
    <pair geom1="left_link5_col1" geom2="right_link3_col0" />
    <pair geom1="left_link5_col1" geom2="right_link3_col1" />
    <pair geom1="left_link5_col1" geom2="right_link4_col0" />
    <pair geom1="left_link5_col1" geom2="right_link4_col1" />
    <pair geom1="left_link5_col1" geom2="right_link5_col0" />
    <pair geom1="left_link5_col1" geom2="right_link5_col1" />
    <pair geom1="left_link5_col1" geom2="right_link5_col2" />
    <pair geom1="left_link5_col1" geom2="right_link6_col0" />
    <pair geom1="left_link5_col1" geom2="right_link6_col1" />
    <pair geom1="left_link5_col1" geom2="right_link7_col0" />
    <pair geom1="left_link5_col1" geom2="right_link7_col1" />
    <pair geom1="left_link5_col1" geom2="right_hand_col0" />
    <pair geom1="left_link5_col1" geom2="right_hand_col1" />
    <pair geom1="left_link5_col1" geom2="right_hand_col2" />
    <pair geom1="left_link5_col1" geom2="bar_rod" />
    <pair geom1="left_link5_col1" geom2="bar_weight" />
    <pair geom1="left_link5_col1" geom2="bar_plate" />
    <pair geom1="left_link5_col2" geom2="left_hand_col0" />
    <pair geom1="left_link5_col2" geom2="left_hand_col1" />
    <pair geom1="left_link5_col2" geom2="left_hand_col2" />
    <pair geom1="left_link5_col2" geom2="right_link0_col0" />
    <pair geom1="left_link5_col2" geom2="right_link0_col1" />
    <pair geom1="left_link5_col2" geom2="right_link1_col0" />
    <pair geom1="left_link5_col2" geom2="right_link1_col1" />
    <pair geom1="left_link5_col2" geom2="right_link2_col0" />
    <pair geom1="left_link5_col2" geom2="right_link2_col1" />
    <pair geom1="left_link5_col2" geom2="right_link3_col0" />
    <pair geom1="left_link5_col2" geom2="right_link3_col1" />
    <pair geom1="left_link5_col2" geom2="right_link4_col0" />
    <pair geom1="left_link5_col2" geom2="right_link4_col1" />
    <pair geom1="left_link5_col2" geom2="right_link5_col0" />
    <pair geom1="left_link5_col2" geom2="right_link5_col1" />
    <pair geom1="left_link5_col2" geom2="right_link5_col2" />
    <pair geom1="left_link5_col2" geom2="right_link6_col0" />
    <pair geom1="left_link5_col2" geom2="right_link6_col1" />
    <pair geom1="left_link5_col2" geom2="right_link7_col0" />
    <pair geom1="left_link5_col2" geom2="right_link7_col1" />
    <pair geom1="left_link5_col2" geom2="right_hand_col0" />
    <pair geom1="left_link5_col2" geom2="right_hand_col1" />
    <pair geom1="left_link5_col2" geom2="right_hand_col2" />
    <pair geom1="left_link5_col2" geom2="bar_rod" />
    <pair geom1="left_link5_col2" geom2="bar_weight" />
    <pair geom1="left_link5_col2" geom2="bar_plate" />
    <pair geom1="left_link6_col0" geom2="right_link0_col0" />
    <pair geom1="left_link6_col0" geom2="right_link0_col1" />
    <pair geom1="left_link6_col0" geom2="right_link1_col0" />
    <pair geom1="left_link6_col0" geom2="right_link1_col1" />
    <pair geom1="left_link6_col0" geom2="right_link2_col0" />
    <pair geom1="left_link6_col0" geom2="right_link2_col1" />
    <pair geom1="left_link6_col0" geom2="right_link3_col0" />
    <pair geom1="left_link6_col0" geom2="right_link3_col1" />
    <pair geom1="left_link6_col0" geom2="right_link4_col0" />
    <pair geom1="left_link6_col0" geom2="right_link4_col1" />
    <pair geom1="left_link6_col0" geom2="right_link5_col0" />
    <pair geom1="left_link6_col0" geom2="right_link5_col1" />
    <pair geom1="left_link6_col0" geom2="right_link5_col2" />
    <pair geom1="left_link6_col0" geom2="right_link6_col0" />
    <pair geom1="left_link6_col0" geom2="right_link6_col1" />
    <pair geom1="left_link6_col0" geom2="right_link7_col0" />
    <pair geom1="left_link6_col0" geom2="right_link7_col1" />
    <pair geom1="left_link6_col0" geom2="right_hand_col0" />
    <pair geom1="left_link6_col0" geom2="right_hand_col1" />
    <pair geom1="left_link6_col0" geom2="right_hand_col2" />
    <pair geom1="left_link6_col0" geom2="bar_rod" />
    <pair geom1="left_link6_col0" geom2="bar_weight" />
    <pair geom1="left_link6_col0" geom2="bar_plate" />
    <pair geom1="left_link6_col1" geom2="right_link0_col0" />
    <pair geom1="left_link6_col1" geom2="right_link0_col1" />
    <pair geom1="left_link6_col1" geom2="right_link1_col0" />
    <pair geom1="left_link6_col1" geom2="right_link1_col1" />
    <pair geom1="left_link6_col1" geom2="right_link2_col0" />
    <pair geom1="left_link6_col1" geom2="right_link2_col1" />
    <pair geom1="left_link6_col1" geom2="right_link3_col0" />
    <pair geom1="left_link6_col1" geom2="right_link3_col1" />
    <pair geom1="left_link6_col1" geom2="right_link4_col0" />
    <pair geom1="left_link6_col1" geom2="right_link4_col1" />
    <pair geom1="left_link6_col1" geom2="right_link5_col0" />
    <pair geom1="left_link6_col1" geom2="right_link5_col1" />
    <pair geom1="left_link6_col1" geom2="right_link5_col2" />
    <pair geom1="left_link6_col1" geom2="right_link6_col0" />
    <pair geom1="left_link6_col1" geom2="right_link6_col1" />
    <pair geom1="left_link6_col1" geom2="right_link7_col0" />
    <pair geom1="left_link6_col1" geom2="right_link7_col1" />
    <pair geom1="left_link6_col1" geom2="right_hand_col0" />
    <pair geom1="left_link6_col1" geom2="right_hand_col1" />
    <pair geom1="left_link6_col1" geom2="right_hand_col2" />
    <pair geom1="left_link6_col1" geom2="bar_rod" />
    <pair geom1="left_link6_col1" geom2="bar_weight" />
    <pair geom1="left_link6_col1" geom2="bar_plate" />
    <pair geom1="left_link7_col0" geom2="right_link0_col0" />
    <pair geom1="left_link7_col0" geom2="right_link0_col1" />
    <pair geom1="left_link7_col0" geom2="right_link1_col0" />
    <pair geom1="left_link7_col0" geom2="right_link1_col1" />
    <pair geom1="left_link7_col0" geom2="right_link2_col0" />
    <pair geom1="left_link7_col0" geom2="right_link2_col1" />
    <pair geom1="left_link7_col0" geom2="right_link3_col0" />
    <pair geom1="left_link7_col0" geom2="right_link3_col1" />
    <pair geom1="left_link7_col0" geom2="right_link4_col0" />
    <pair geom1="left_link7_col0" geom2="right_link4_col1" />
    <pair geom1="left_link7_col0" geom2="right_link5_col0" />
    <pair geom1="left_link7_col0" geom2="right_link5_col1" />
    <pair geom1="left_link7_col0" geom2="right_link5_col2" />
    <pair geom1="left_link7_col0" geom2="right_link6_col0" />
    <pair geom1="left_link7_col0" geom2="right_link6_col1" />
    <pair geom1="left_link7_col0" geom2="right_link7_col0" />
    <pair geom1="left_link7_col0" geom2="right_link7_col1" />
    <pair geom1="left_link7_col0" geom2="right_hand_col0" />
    <pair geom1="left_link7_col0" geom2="right_hand_col1" />
    <pair geom1="left_link7_col0" geom2="right_hand_col2" />
    <pair geom1="left_link7_col0" geom2="bar_rod" />
    <pair geom1="left_link7_col0" geom2="bar_weight" />
    <pair geom1="left_link7_col0" geom2="bar_plate" />
    <pair geom1="left_link7_col1" geom2="right_link0_col0" />
    <pair geom1="left_link7_col1" geom2="right_link0_col1" />
    <pair geom1="left_link7_col1" geom2="right_link1_col0" />
    <pair geom1="left_link7_col1" geom2="right_link1_col1" />
    <pair geom1="left_link7_col1" geom2="right_link2_col0" />
    <pair geom1="left_link7_col1" geom2="right_link2_col1" />
    <pair geom1="left_link7_col1" geom2="right_link3_col0" />
    <pair geom1="left_link7_col1" geom2="right_link3_col1" />
    <pair geom1="left_link7_col1" geom2="right_link4_col0" />
    <pair geom1="left_link7_col1" geom2="right_link4_col1" />
    <pair geom1="left_link7_col1" geom2="right_link5_col0" />
    <pair geom1="left_link7_col1" geom2="right_link5_col1" />
    <pair geom1="left_link7_col1" geom2="right_link5_col2" />
    <pair geom1="left_link7_col1" geom2="right_link6_col0" />
    <pair geom1="left_link7_col1" geom2="right_link6_col1" />
    <pair geom1="left_link7_col1" geom2="right_link7_col0" />
    <pair geom1="left_link7_col1" geom2="right_link7_col1" />
    <pair geom1="left_link7_col1" geom2="right_hand_col0" />
    <pair geom1="left_link7_col1" geom2="right_hand_col1" />
    <pair geom1="left_link7_col1" geom2="right_hand_col2" />
    <pair geom1="left_link7_col1" geom2="bar_rod" />
    <pair geom1="left_link7_col1" geom2="bar_weight" />
    <pair geom1="left_link7_col1" geom2="bar_plate" />
    <pair geom1="left_hand_col0" geom2="right_link0_col0" />
    <pair geom1="left_hand_col0" geom2="right_link0_col1" />
    <pair geom1="left_hand_col0" geom2="right_link1_col0" />
    <pair geom1="left_hand_col0" geom2="right_link1_col1" />
    <pair geom1="left_hand_col0" geom2="right_link2_col0" />
    <pair geom1="left_hand_col0" geom2="right_link2_col1" />
    <pair geom1="left_hand_col0" geom2="right_link3_col0" />
    <pair geom1="left_hand_col0" geom2="right_link3_col1" />
    <pair geom1="left_hand_col0" geom2="right_link4_col0" />
    <pair geom1="left_hand_col0" geom2="right_link4_col1" />
    <pair geom1="left_hand_col0" geom2="right_link5_col0" />
    <pair geom1="left_hand_col0" geom2="right_link5_col1" />
    <pair geom1="left_hand_col0" geom2="right_link5_col2" />
    <pair geom1="left_hand_col0" geom2="right_link6_col0" />
    <pair geom1="left_hand_col0" geom2="right_link6_col1" />
    <pair geom1="left_hand_col0" geom2="right_link7_col0" />
    <pair geom1="left_hand_col0" geom2="right_link7_col1" />
    <pair geom1="left_hand_col0" geom2="right_hand_col0" />
    <pair geom1="left_hand_col0" geom2="right_hand_col1" />
    <pair geom1="left_hand_col0" geom2="right_hand_col2" />
    <pair geom1="left_hand_col1" geom2="right_link0_col0" />
    <pair geom1="left_hand_col1" geom2="right_link0_col1" />
    <pair geom1="left_hand_col1" geom2="right_link1_col0" />
    <pair geom1="left_hand_col1" geom2="right_link1_col1" />
    <pair geom1="left_hand_col1" geom2="right_link2_col0" />
    <pair geom1="left_hand_col1" geom2="right_link2_col1" />
    <pair geom1="left_hand_col1" geom2="right_link3_col0" />
    <pair geom1="left_hand_col1" geom2="right_link3_col1" />
    <pair geom1="left_hand_col1" geom2="right_link4_col0" />
    <pair geom1="left_hand_col1" geom2="right_link4_col1" />
    <pair geom1="left_hand_col1" geom2="right_link5_col0" />
    <pair geom1="left_hand_col1" geom2="right_link5_col1" />
    <pair geom1="left_hand_col1" geom2="right_link5_col2" />
    <pair geom1="left_hand_col1" geom2="right_link6_col0" />
    <pair geom1="left_hand_col1" geom2="right_link6_col1" />
    <pair geom1="left_hand_col1" geom2="right_link7_col0" />
    <pair geom1="left_hand_col1" geom2="right_link7_col1" />
    <pair geom1="left_hand_col1" geom2="right_hand_col0" />
    <pair geom1="left_hand_col1" geom2="right_hand_col1" />
    <pair geom1="left_hand_col1" geom2="right_hand_col2" />
    <pair geom1="left_hand_col2" geom2="right_link0_col0" />
    <pair geom1="left_hand_col2" geom2="right_link0_col1" />
    <pair geom1="left_hand_col2" geom2="right_link1_col0" />
    <pair geom1="left_hand_col2" geom2="right_link1_col1" />
    <pair geom1="left_hand_col2" geom2="right_link2_col0" />
    <pair geom1="left_hand_col2" geom2="right_link2_col1" />
    <pair geom1="left_hand_col2" geom2="right_link3_col0" />
    <pair geom1="left_hand_col2" geom2="right_link3_col1" />
    <pair geom1="left_hand_col2" geom2="right_link4_col0" />
    <pair geom1="left_hand_col2" geom2="right_link4_col1" />
    <pair geom1="left_hand_col2" geom2="right_link5_col0" />
    <pair geom1="left_hand_col2" geom2="right_link5_col1" />
    <pair geom1="left_hand_col2" geom2="right_link5_col2" />
    <pair geom1="left_hand_col2" geom2="right_link6_col0" />
    <pair geom1="left_hand_col2" geom2="right_link6_col1" />
    <pair geom1="left_hand_col2" geom2="right_link7_col0" />
    <pair geom1="left_hand_col2" geom2="right_link7_col1" />
    <pair geom1="left_hand_col2" geom2="right_hand_col0" />
    <pair geom1="left_hand_col2" geom2="right_hand_col1" />
    <pair geom1="left_hand_col2" geom2="right_hand_col2" />
    <pair geom1="right_link0_col0" geom2="right_link3_col0" />
    <pair geom1="right_link0_col0" geom2="right_link3_col1" />
    <pair geom1="right_link0_col0" geom2="right_link4_col0" />
    <pair geom1="right_link0_col0" geom2="right_link4_col1" />
    <pair geom1="right_link0_col0" geom2="right_link5_col0" />
    <pair geom1="right_link0_col0" geom2="right_link5_col1" />
    <pair geom1="right_link0_col0" geom2="right_link5_col2" />
    <pair geom1="right_link0_col0" geom2="right_link6_col0" />
    <pair geom1="right_link0_col0" geom2="right_link6_col1" />
    <pair geom1="right_link0_col0" geom2="right_link7_col0" />
    <pair geom1="right_link0_col0" geom2="right_link7_col1" />
    <pair geom1="right_link0_col0" geom2="right_hand_col0" />
    <pair geom1="right_link0_col0" geom2="right_hand_col1" />
    <pair geom1="right_link0_col0" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link0_col0" />
    <pair geom1="bar_weight" geom2="right_link0_col0" />
    <pair geom1="bar_plate" geom2="right_link0_col0" />
    <pair geom1="right_link0_col1" geom2="right_link3_col0" />
    <pair geom1="right_link0_col1" geom2="right_link3_col1" />
    <pair geom1="right_link0_col1" geom2="right_link4_col0" />
    <pair geom1="right_link0_col1" geom2="right_link4_col1" />
    <pair geom1="right_link0_col1" geom2="right_link5_col0" />
    <pair geom1="right_link0_col1" geom2="right_link5_col1" />
    <pair geom1="right_link0_col1" geom2="right_link5_col2" />
    <pair geom1="right_link0_col1" geom2="right_link6_col0" />
    <pair geom1="right_link0_col1" geom2="right_link6_col1" />
    <pair geom1="right_link0_col1" geom2="right_link7_col0" />
    <pair geom1="right_link0_col1" geom2="right_link7_col1" />
    <pair geom1="right_link0_col1" geom2="right_hand_col0" />
    <pair geom1="right_link0_col1" geom2="right_hand_col1" />
    <pair geom1="right_link0_col1" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link0_col1" />
    <pair geom1="bar_weight" geom2="right_link0_col1" />
    <pair geom1="bar_plate" geom2="right_link0_col1" />
    <pair geom1="right_link1_col0" geom2="right_link4_col0" />
    <pair geom1="right_link1_col0" geom2="right_link4_col1" />
    <pair geom1="right_link1_col0" geom2="right_link5_col0" />
    <pair geom1="right_link1_col0" geom2="right_link5_col1" />
    <pair geom1="right_link1_col0" geom2="right_link5_col2" />
    <pair geom1="right_link1_col0" geom2="right_link6_col0" />
    <pair geom1="right_link1_col0" geom2="right_link6_col1" />
    <pair geom1="right_link1_col0" geom2="right_link7_col0" />
    <pair geom1="right_link1_col0" geom2="right_link7_col1" />
    <pair geom1="right_link1_col0" geom2="right_hand_col0" />
    <pair geom1="right_link1_col0" geom2="right_hand_col1" />
    <pair geom1="right_link1_col0" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link1_col0" />
    <pair geom1="bar_weight" geom2="right_link1_col0" />
    <pair geom1="bar_plate" geom2="right_link1_col0" />
    <pair geom1="right_link1_col1" geom2="right_link4_col0" />
    <pair geom1="right_link1_col1" geom2="right_link4_col1" />
    <pair geom1="right_link1_col1" geom2="right_link5_col0" />
    <pair geom1="right_link1_col1" geom2="right_link5_col1" />
    <pair geom1="right_link1_col1" geom2="right_link5_col2" />
    <pair geom1="right_link1_col1" geom2="right_link6_col0" />
    <pair geom1="right_link1_col1" geom2="right_link6_col1" />
    <pair geom1="right_link1_col1" geom2="right_link7_col0" />
    <pair geom1="right_link1_col1" geom2="right_link7_col1" />
    <pair geom1="right_link1_col1" geom2="right_hand_col0" />
    <pair geom1="right_link1_col1" geom2="right_hand_col1" />
    <pair geom1="right_link1_col1" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link1_col1" />
    <pair geom1="bar_weight" geom2="right_link1_col1" />
    <pair geom1="bar_plate" geom2="right_link1_col1" />
    <pair geom1="right_link2_col0" geom2="right_link5_col0" />
    <pair geom1="right_link2_col0" geom2="right_link5_col1" />
    <pair geom1="right_link2_col0" geom2="right_link5_col2" />
    <pair geom1="right_link2_col0" geom2="right_link6_col0" />
    <pair geom1="right_link2_col0" geom2="right_link6_col1" />
    <pair geom1="right_link2_col0" geom2="right_link7_col0" />
    <pair geom1="right_link2_col0" geom2="right_link7_col1" />
    <pair geom1="right_link2_col0" geom2="right_hand_col0" />
    <pair geom1="right_link2_col0" geom2="right_hand_col1" />
    <pair geom1="right_link2_col0" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link2_col0" />
    <pair geom1="bar_weight" geom2="right_link2_col0" />
    <pair geom1="bar_plate" geom2="right_link2_col0" />
    <pair geom1="right_link2_col1" geom2="right_link5_col0" />
    <pair geom1="right_link2_col1" geom2="right_link5_col1" />
    <pair geom1="right_link2_col1" geom2="right_link5_col2" />
    <pair geom1="right_link2_col1" geom2="right_link6_col0" />
    <pair geom1="right_link2_col1" geom2="right_link6_col1" />
    <pair geom1="right_link2_col1" geom2="right_link7_col0" />
    <pair geom1="right_link2_col1" geom2="right_link7_col1" />
    <pair geom1="right_link2_col1" geom2="right_hand_col0" />
    <pair geom1="right_link2_col1" geom2="right_hand_col1" />
    <pair geom1="right_link2_col1" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link2_col1" />
    <pair geom1="bar_weight" geom2="right_link2_col1" />
    <pair geom1="bar_plate" geom2="right_link2_col1" />
    <pair geom1="right_link3_col0" geom2="right_link6_col0" />
    <pair geom1="right_link3_col0" geom2="right_link6_col1" />
    <pair geom1="right_link3_col0" geom2="right_link7_col0" />
    <pair geom1="right_link3_col0" geom2="right_link7_col1" />
    <pair geom1="right_link3_col0" geom2="right_hand_col0" />
    <pair geom1="right_link3_col0" geom2="right_hand_col1" />
    <pair geom1="right_link3_col0" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link3_col0" />
    <pair geom1="bar_weight" geom2="right_link3_col0" />
    <pair geom1="bar_plate" geom2="right_link3_col0" />
    <pair geom1="right_link3_col1" geom2="right_link6_col0" />
    <pair geom1="right_link3_col1" geom2="right_link6_col1" />
    <pair geom1="right_link3_col1" geom2="right_link7_col0" />
    <pair geom1="right_link3_col1" geom2="right_link7_col1" />
    <pair geom1="right_link3_col1" geom2="right_hand_col0" />
    <pair geom1="right_link3_col1" geom2="right_hand_col1" />
    <pair geom1="right_link3_col1" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link3_col1" />
    <pair geom1="bar_weight" geom2="right_link3_col1" />
    <pair geom1="bar_plate" geom2="right_link3_col1" />
    <pair geom1="right_link4_col0" geom2="right_link7_col0" />
    <pair geom1="right_link4_col0" geom2="right_link7_col1" />
    <pair geom1="right_link4_col0" geom2="right_hand_col0" />
    <pair geom1="right_link4_col0" geom2="right_hand_col1" />
    <pair geom1="right_link4_col0" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link4_col0" />
    <pair geom1="bar_weight" geom2="right_link4_col0" />
    <pair geom1="bar_plate" geom2="right_link4_col0" />
    <pair geom1="right_link4_col1" geom2="right_link7_col0" />
    <pair geom1="right_link4_col1" geom2="right_link7_col1" />
    <pair geom1="right_link4_col1" geom2="right_hand_col0" />
    <pair geom1="right_link4_col1" geom2="right_hand_col1" />
    <pair geom1="right_link4_col1" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link4_col1" />
    <pair geom1="bar_weight" geom2="right_link4_col1" />
    <pair geom1="bar_plate" geom2="right_link4_col1" />
    <pair geom1="right_link5_col0" geom2="right_hand_col0" />
    <pair geom1="right_link5_col0" geom2="right_hand_col1" />
    <pair geom1="right_link5_col0" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link5_col0" />
    <pair geom1="bar_weight" geom2="right_link5_col0" />
    <pair geom1="bar_plate" geom2="right_link5_col0" />
    <pair geom1="right_link5_col1" geom2="right_hand_col0" />
    <pair geom1="right_link5_col1" geom2="right_hand_col1" />
    <pair geom1="right_link5_col1" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link5_col1" />
    <pair geom1="bar_weight" geom2="right_link5_col1" />
    <pair geom1="bar_plate" geom2="right_link5_col1" />
    <pair geom1="right_link5_col2" geom2="right_hand_col0" />
    <pair geom1="right_link5_col2" geom2="right_hand_col1" />
    <pair geom1="right_link5_col2" geom2="right_hand_col2" />
    <pair geom1="bar_rod" geom2="right_link5_col2" />
    <pair geom1="bar_weight" geom2="right_link5_col2" />
    <pair geom1="bar_plate" geom2="right_link5_col2" />
    <pair geom1="bar_rod" geom2="right_link6_col0" />
    <pair geom1="bar_weight" geom2="right_link6_col0" />
    <pair geom1="bar_plate" geom2="right_link6_col0" />
    <pair geom1="bar_rod" geom2="right_link6_col1" />
    <pair geom1="bar_weight" geom2="right_link6_col1" />
    <pair geom1="bar_plate" geom2="right_link6_col1" />
    <pair geom1="bar_rod" geom2="right_link7_col0" />
    <pair geom1="bar_weight" geom2="right_link7_col0" />
    <pair geom1="bar_plate" geom2="right_link7_col0" />
    <pair geom1="bar_rod" geom2="right_link7_col1" />
    <pair geom1="bar_weight" geom2="right_link7_col1" />
    <pair geom1="bar_plate" geom2="right_link7_col1" />
    <pair geom1="base" geom2="left_link1_col0" />
    <pair geom1="table_r" geom2="left_link1_col0" />
    <pair geom1="table_l" geom2="left_link1_col0" />
    <pair geom1="base" geom2="left_link1_col1" />
    <pair geom1="table_r" geom2="left_link1_col1" />
    <pair geom1="table_l" geom2="left_link1_col1" />
    <pair geom1="base" geom2="left_link2_col0" />
    <pair geom1="table_r" geom2="left_link2_col0" />
    <pair geom1="table_l" geom2="left_link2_col0" />
    <pair geom1="base" geom2="left_link2_col1" />
    <pair geom1="table_r" geom2="left_link2_col1" />
    <pair geom1="table_l" geom2="left_link2_col1" />
    <pair geom1="base" geom2="left_link3_col0" />
    <pair geom1="table_r" geom2="left_link3_col0" />
    <pair geom1="table_l" geom2="left_link3_col0" />
    <pair geom1="base" geom2="left_link3_col1" />
    <pair geom1="table_r" geom2="left_link3_col1" />
    <pair geom1="table_l" geom2="left_link3_col1" />
    <pair geom1="base" geom2="left_link4_col0" />
    <pair geom1="table_r" geom2="left_link4_col0" />
    <pair geom1="table_l" geom2="left_link4_col0" />
    <pair geom1="base" geom2="left_link4_col1" />
    <pair geom1="table_r" geom2="left_link4_col1" />
    <pair geom1="table_l" geom2="left_link4_col1" />
    <pair geom1="base" geom2="left_link5_col0" />
    <pair geom1="table_r" geom2="left_link5_col0" />
    <pair geom1="table_l" geom2="left_link5_col0" />
    <pair geom1="base" geom2="left_link5_col1" />
    <pair geom1="table_r" geom2="left_link5_col1" />
    <pair geom1="table_l" geom2="left_link5_col1" />
    <pair geom1="base" geom2="left_link5_col2" />
    <pair geom1="table_r" geom2="left_link5_col2" />
    <pair geom1="table_l" geom2="left_link5_col2" />
    <pair geom1="base" geom2="left_link6_col0" />
    <pair geom1="table_r" geom2="left_link6_col0" />
    <pair geom1="table_l" geom2="left_link6_col0" />
    <pair geom1="base" geom2="left_link6_col1" />
    <pair geom1="table_r" geom2="left_link6_col1" />
    <pair geom1="table_l" geom2="left_link6_col1" />
    <pair geom1="base" geom2="left_link7_col0" />
    <pair geom1="table_r" geom2="left_link7_col0" />
    <pair geom1="table_l" geom2="left_link7_col0" />
    <pair geom1="base" geom2="left_link7_col1" />
    <pair geom1="table_r" geom2="left_link7_col1" />
    <pair geom1="table_l" geom2="left_link7_col1" />
    <pair geom1="base" geom2="left_hand_col0" />
    <pair geom1="table_r" geom2="left_hand_col0" />
    <pair geom1="table_l" geom2="left_hand_col0" />
    <pair geom1="base" geom2="left_hand_col1" />
    <pair geom1="table_r" geom2="left_hand_col1" />
    <pair geom1="table_l" geom2="left_hand_col1" />
    <pair geom1="base" geom2="left_hand_col2" />
    <pair geom1="table_r" geom2="left_hand_col2" />
    <pair geom1="table_l" geom2="left_hand_col2" />
    <pair geom1="base" geom2="right_link1_col0" />
    <pair geom1="table_r" geom2="right_link1_col0" />
    <pair geom1="table_l" geom2="right_link1_col0" />
    <pair geom1="base" geom2="right_link1_col1" />
    <pair geom1="table_r" geom2="right_link1_col1" />
    <pair geom1="table_l" geom2="right_link1_col1" />
    <pair geom1="base" geom2="right_link2_col0" />
    <pair geom1="table_r" geom2="right_link2_col0" />
    <pair geom1="table_l" geom2="right_link2_col0" />
    <pair geom1="base" geom2="right_link2_col1" />
    <pair geom1="table_r" geom2="right_link2_col1" />
    <pair geom1="table_l" geom2="right_link2_col1" />
    <pair geom1="base" geom2="right_link3_col0" />
    <pair geom1="table_r" geom2="right_link3_col0" />
    <pair geom1="table_l" geom2="right_link3_col0" />
    <pair geom1="base" geom2="right_link3_col1" />
    <pair geom1="table_r" geom2="right_link3_col1" />
    <pair geom1="table_l" geom2="right_link3_col1" />
    <pair geom1="base" geom2="right_link4_col0" />
    <pair geom1="table_r" geom2="right_link4_col0" />
    <pair geom1="table_l" geom2="right_link4_col0" />
    <pair geom1="base" geom2="right_link4_col1" />
    <pair geom1="table_r" geom2="right_link4_col1" />
    <pair geom1="table_l" geom2="right_link4_col1" />
    <pair geom1="base" geom2="right_link5_col0" />
    <pair geom1="table_r" geom2="right_link5_col0" />
    <pair geom1="table_l" geom2="right_link5_col0" />
    <pair geom1="base" geom2="right_link5_col1" />
    <pair geom1="table_r" geom2="right_link5_col1" />
    <pair geom1="table_l" geom2="right_link5_col1" />
    <pair geom1="base" geom2="right_link5_col2" />
    <pair geom1="table_r" geom2="right_link5_col2" />
    <pair geom1="table_l" geom2="right_link5_col2" />
    <pair geom1="base" geom2="right_link6_col0" />
    <pair geom1="table_r" geom2="right_link6_col0" />
    <pair geom1="table_l" geom2="right_link6_col0" />
    <pair geom1="base" geom2="right_link6_col1" />
    <pair geom1="table_r" geom2="right_link6_col1" />
    <pair geom1="table_l" geom2="right_link6_col1" />
    <pair geom1="base" geom2="right_link7_col0" />
    <pair geom1="table_r" geom2="right_link7_col0" />
    <pair geom1="table_l" geom2="right_link7_col0" />
    <pair geom1="base" geom2="right_link7_col1" />
    <pair geom1="table_r" geom2="right_link7_col1" />
    <pair geom1="table_l" geom2="right_link7_col1" />
    <pair geom1="base" geom2="right_hand_col0" />
    <pair geom1="table_r" geom2="right_hand_col0" />
    <pair geom1="table_l" geom2="right_hand_col0" />
    <pair geom1="base" geom2="right_hand_col1" />
    <pair geom1="table_r" geom2="right_hand_col1" />
    <pair geom1="table_l" geom2="right_hand_col1" />
    <pair geom1="base" geom2="right_hand_col2" />
    <pair geom1="table_r" geom2="right_hand_col2" />
    <pair geom1="table_l" geom2="right_hand_col2" />
    <pair geom1="base" geom2="bar_rod" />
    <pair geom1="table_r" geom2="bar_rod" />
    <pair geom1="table_l" geom2="bar_rod" />
    <pair geom1="base" geom2="bar_weight" />
    <pair geom1="table_r" geom2="bar_weight" />
    <pair geom1="table_l" geom2="bar_weight" />
    <pair geom1="base" geom2="bar_plate" />
    <pair geom1="table_r" geom2="bar_plate" />
    <pair geom1="table_l" geom2="bar_plate" />
  </contact>
</mujoco>
