<mujoco model="fixed_orientation">
  <compiler angle="radian" />
  <worldbody>
    <geom name="floor" size="3 3 0.05" type="plane" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <geom name="shelf_board0" size="0.25 0.35 0.01" pos="0.8 0 0.01" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="shelf_board1" size="0.25 0.35 0.01" pos="0.8 0 0.38" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="shelf_board2" size="0.25 0.35 0.01" pos="0.8 0 0.75" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="shelf_board3" size="0.25 0.35 0.01" pos="0.8 0 1.12" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="shelf_board4" size="0.25 0.35 0.01" pos="0.8 0 1.49" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="shelf_side_l" size="0.25 0.01 0.75" pos="0.8 0.35 0.75" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="shelf_side_r" size="0.25 0.01 0.75" pos="0.8 -0.35 0.75" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <geom name="shelf_back" size="0.01 0.35 0.75" pos="1.04 0 0.75" type="box" contype="0" conaffinity="0" group="1" rgba="0.75 0.7 0.6 1" />
    <light name="top" pos="0 0 3" />
    <body name="link0">
      <geom name="link0_col0" size="0.088 0.03" pos="0 0 0.08" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
      <geom name="link0_col1" size="0.07" pos="-0.08 0 0.06" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
      <body name="link1" pos="0 0 0.333">
        <joint name="joint1" range="-2.8973 2.8973" limited="true" />
        <geom name="link1_col0" size="0.066 0.075" pos="0 0 -0.125" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
        <geom name="link1_col1" size="0.062 0.035" pos="0 -0.05 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
        <body name="link2" quat="0.707107 -0.707107 0 0">
          <joint name="joint2" range="-1.7628 1.7628" limited="true" />
          <geom name="link2_col0" size="0.058 0.04" pos="0 0 0.04" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
          <geom name="link2_col1" size="0.058 0.085" pos="0 -0.115 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
          <body name="link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
            <joint name="joint3" range="-2.8973 2.8973" limited="true" />
            <geom name="link3_col0" size="0.063 0.055" pos="0 0 -0.085" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
            <geom name="link3_col1" size="0.055 0.035" pos="0.08 0.035 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
            <body name="link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
              <joint name="joint4" range="-3.0718 -0.0698" limited="true" />
              <geom name="link4_col0" size="0.055 0.035" pos="0 0 0.035" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
              <geom name="link4_col1" size="0.055 0.03" pos="-0.08 0.08 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
              <body name="link5" pos="-0.0825 0.384 0" quat="0.707107 -0.707107 0 0">
                <joint name="joint5" range="-2.8973 2.8973" limited="true" />
                <geom name="link5_col0" size="0.065 0.06" pos="0 0 -0.2" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <geom name="link5_col1" size="0.04 0.065" pos="0 0.075 -0.095" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <geom name="link5_col2" size="0.055 0.03" pos="0 0 -0.03" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                <body name="link6" quat="0.707107 0.707107 0 0">
                  <joint name="joint6" range="-0.0175 3.7525" limited="true" />
                  <geom name="link6_col0" size="0.055 0.02" pos="0 0 -0.01" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                  <geom name="link6_col1" size="0.055 0.03" pos="0.088 0.01 0" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                  <body name="link7" pos="0.088 0 0" quat="0.707107 0.707107 0 0">
                    <joint name="joint7" range="-2.8973 2.8973" limited="true" />
                    <geom name="link7_col0" size="0.05 0.03" pos="0 0 0.06" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                    <geom name="link7_col1" size="0.03" pos="0.042 0.042 0.085" contype="0" conaffinity="0" group="3" rgba="0.9 0.9 0.9 1" />
                    <site name="flange" pos="0 0 0.107" group="4" />
                    <body name="hand" pos="0 0 0.107" quat="0.92388 0 0 -0.382683">
                      <geom name="hand_col0" size="0.035 0.08" pos="0 0 0.03" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.3 0.3 0.3 1" />
                      <geom name="hand_col1" size="0.012 0.02" pos="0 -0.015 0.085" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.3 0.3 0.3 1" />
                      <geom name="hand_col2" size="0.012 0.02" pos="0 0.015 0.085" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="3" rgba="0.3 0.3 0.3 1" />
                      <site name="tcp" size="0.01" pos="0 0 0.1034" group="4" rgba="1 0 0 1" />
                      <body name="object_body" pos="0 0 0.1034">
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
      </body>
    </body>
  </worldbody>
  <contact>
    <pair geom1="link0_col0" geom2="link3_col0" />
    <pair geom1="link0_col0" geom2="link3_col1" />
    <pair geom1="link0_col0" geom2="link4_col0" />
    <pair geom1="link0_col0" geom2="link4_col1" />
    <pair geom1="link0_col0" geom2="link5_col0" />
    <pair geom1="link0_col0" geom2="link5_col1" />
    <pair geom1="link0_col0" geom2="link5_col2" />
    <pair geom1="link0_col0" geom2="link6_col0" />
    <pair geom1="link0_col0" geom2="link6_col1" />
    <pair geom1="link0_col0" geom2="link7_col0" />
    <pair geom1="link0_col0" geom2="link7_col1" />
    <pair geom1="link0_col0" geom2="hand_col0" />
    <pair geom1="link0_col0" geom2="hand_col1" />
    <pair geom1="link0_col0" geom2="hand_col2" />
    <pair geom1="link0_col0" geom2="cup" />
    <pair geom1="link0_col1" geom2="link3_col0" />
    <pair geom1="link0_col1" geom2="link3_col1" />
    <pair geom1="link0_col1" geom2="link4_col0" />
    <pair geom1="link0_col1" geom2="link4_col1" />
    <pair geom1="link0_col1" geom2="link5_col0" />
    <pair geom1="link0_col1" geom2="link5_col1" />
    <pair geom1="link0_col1" geom2="link5_col2" />
    <pair geom1="link0_col1" geom2="link6_col0" />
    <pair geom1="link0_col1" geom2="link6_col1" />
    <pair geom1="link0_col1" geom2="link7_col0" />
    <pair geom1="link0_col1" geom2="link7_col1" />
    <pair geom1="link0_col1" geom2="hand_col0" />
    <pair geom1="link0_col1" geom2="hand_col1" />
    <pair geom1="link0_col1" geom2="hand_col2" />
    <pair geom1="link0_col1" geom2="cup" />
    <pair geom1="link1_col0" geom2="link4_col0" />
    <pair geom1="link1_col0" geom2="link4_col1" />
    <pair geom1="link1_col0" geom2="link5_col0" />
    <pair geom1="link1_col0" geom2="link5_col1" />
    <pair geom1="link1_col0" geom2="link5_col2" />
    <pair geom1="link1_col0" geom2="link6_col0" />
    <pair geom1="link1_col0" geom2="link6_col1" />
    <pair geom1="link1_col0" geom2="link7_col0" />
    <pair geom1="link1_col0" geom2="link7_col1" />
    <pair geom1="link1_col0" geom2="hand_col0" />
    <pair geom1="link1_col0" geom2="hand_col1" />
    <pair geom1="link1_col0" geom2="hand_col2" />
    <pair geom1="link1_col0" geom2="cup" />
    <pair geom1="link1_col1" geom2="link4_col0" />
    <pair geom1="link1_col1" geom2="link4_col1" />
    <pair geom1="link1_col1" geom2="link5_col0" />
    <pair geom1="link1_col1" geom2="link5_col1" />
    <pair geom1="link1_col1" geom2="link5_col2" />
    <pair geom1="link1_col1" geom2="link6_col0" />
    <pair geom1="link1_col1" geom2="link6_col1" />
    <pair geom1="link1_col1" geom2="link7_col0" />
    <pair geom1="link1_col1" geom2="link7_col1" />
    <pair geom1="link1_col1" geom2="hand_col0" />
    <pair geom1="link1_col1" geom2="hand_col1" />
    <pair geom1="link1_col1" geom2="hand_col2" />
    <pair geom1="link1_col1" geom2="cup" />
    <pair geom1="link2_col0" geom2="link5_col0" />
    <pair geom1="link2_col0" geom2="link5_col1" />
    <pair geom1="link2_col0" geom2="link5_col2" />
    <pair geom1="link2_col0" geom2="link6_col0" />
    <pair geom1="link2_col0" geom2="link6_col1" />
    <pair geom1="link2_col0" geom2="link7_col0" />
    <pair geom1="link2_col0" geom2="link7_col1" />
    <pair geom1="link2_col0" geom2="hand_col0" />
    <pair geom1="link2_col0" geom2="hand_col1" />
    <pair geom1="link2_col0" geom2="hand_col2" />
    <pair geom1="link2_col0" geom2="cup" />
    <pair geom1="link2_col1" geom2="link5_col0" />
    <pair geom1="link2_col1" geom2="link5_col1" />
    <pair geom1="link2_col1" geom2="link5_col2" />
    <pair geom1="link2_col1" geom2="link6_col0" />
    <pair geom1="link2_col1" geom2="link6_col1" />
    <pair geom1="link2_col1" geom2="link7_col0" />
    <pair geom1="link2_col1" geom2="link7_col1" />
    <pair geom1="link2_col1" geom2="hand_col0" />
    <pair geom1="link2_col1" geom2="hand_col1" />
    <pair geom1="link2_col1" geom2="hand_col2" />
    <pair geom1="link2_col1" geom2="cup" />
    <pair geom1="link3_col0" geom2="link6_col0" />
    <pair geom1="link3_col0" geom2="link6_col1" />
    <pair geom1="link3_col0" geom2="link7_col0" />
    <pair geom1="link3_col0" geom2="link7_col1" />
    <pair geom1="link3_col0" geom2="hand_col0" />
    <pair geom1="link3_col0" geom2="hand_col1" />
    <pair geom1="link3_col0" geom2="hand_col2" />
    <pair geom1="link3_col0" geom2="cup" />
    <pair geom1="link3_col1" geom2="link6_col0" />
    <pair geom1="link3_col1" geom2="link6_col1" />
    <pair geom1="link3_col1" geom2="link7_col0" />
    <pair geom1="link3_col1" geom2="link7_col1" />
    <pair geom1="link3_col1" geom2="hand_col0" />
    <pair geom1="link3_col1" geom2="hand_col1" />
    <pair geom1="link3_col1" geom2="hand_col2" />
    <pair geom1="link3_col1" geom2="cup" />
    <pair geom1="link4_col0" geom2="link7_col0" />
    <pair geom1="link4_col0" geom2="link7_col1" />
    <pair geom1="link4_col0" geom2="hand_col0" />
    <pair geom1="link4_col0" geom2="hand_col1" />
    <pair geom1="link4_col0" geom2="hand_col2" />
    <pair geom1="link4_col0" geom2="cup" />
    <pair geom1="link4_col1" geom2="link7_col0" />
    <pair geom1="link4_col1" geom2="link7_col1" />
    <pair geom1="link4_col1" geom2="hand_col0" />
    <pair geom1="link4_col1" geom2="hand_col1" />
    <pair geom1="link4_col1" geom2="hand_col2" />
    <pair geom1="link4_col1" geom2="cup" />
    <pair geom1="link5_col0" geom2="hand_col0" />
    <pair geom1="link5_col0" geom2="hand_col1" />
    <pair geom1="link5_col0" geom2="hand_col2" />
    <pair geom1="link5_col0" geom2="cup" />
    <pair geom1="link5_col1" geom2="hand_col0" />
    <pair geom1="link5_col1" geom2="hand_col1" />
    <pair geom1="link5_col1" geom2="hand_col2" />
    <pair geom1="link5_col1" geom2="cup" />
    <pair geom1="link5_col2" geom2="hand_col0" />
    <pair geom1="link5_col2" geom2="hand_col1" />
    <pair geom1="link5_col2" geom2="hand_col2" />
    <pair geom1="link5_col2" geom2="cup" />
    <pair geom1="link6_col0" geom2="cup" />
    <pair geom1="link6_col1" geom2="cup" />
    <pair geom1="link7_col0" geom2="cup" />
    <pair geom1="link7_col1" geom2="cup" />
    <pair geom1="shelf_board0" geom2="link1_col0" />
    <pair geom1="shelf_board1" geom2="link1_col0" />
    <pair geom1="shelf_board2" geom2="link1_col0" />
    <pair geom1="shelf_board3" geom2="link1_col0" />
    <pair geom1="shelf_board4" geom2="link1_col0" />
    <pair geom1="shelf_side_l" geom2="link1_col0" />
    <pair geom1="shelf_side_r" geom2="link1_col0" />
    <pair geom1="shelf_back" geom2="link1_col0" />
    <pair geom1="shelf_board0" geom2="link1_col1" />
    <pair geom1="shelf_board1" geom2="link1_col1" />
    <pair geom1="shelf_board2" geom2="link1_col1" />
    <pair geom1="shelf_board3" geom2="link1_col1" />
    <pair geom1="shelf_board4" geom2="link1_col1" />
    <pair geom1="shelf_side_l" geom2="link1_col1" />
    <pair geom1="shelf_side_r" geom2="link1_col1" />
    <pair geom1="shelf_back" geom2="link1_col1" />
    <pair geom1="shelf_board0" geom2="link2_col0" />
    <pair geom1="shelf_board1" geom2="link2_col0" />
    <pair geom1="shelf_board2" geom2="link2_col0" />
    <pair geom1="shelf_board3" geom2="link2_col0" />
    <pair geom1="shelf_board4" geom2="link2_col0" />
    <pair geom1="shelf_side_l" geom2="link2_col0" />
    <pair geom1="shelf_side_r" geom2="link2_col0" />
    <pair geom1="shelf_back" geom2="link2_col0" />
    <pair geom1="shelf_board0" geom2="link2_col1" />
    <pair geom1="shelf_board1" geom2="link2_col1" />
    <pair geom1="shelf_board2" geom2="link2_col1" />
    <pair geom1="shelf_board3" geom2="link2_col1" />
    <pair geom1="shelf_board4" geom2="link2_col1" />
    <pair geom1="shelf_side_l" geom2="link2_col1" />
    <pair geom1="shelf_side_r" geom2="link2_col1" />
    <pair geom1="shelf_back" geom2="link2_col1" />
    <pair geom1="shelf_board0" geom2="link3_col0" />
    <pair geom1="shelf_board1" geom2="link3_col0" />
    <pair geom1="shelf_board2" geom2="link3_col0" />
    <pair geom1="shelf_board3" geom2="link3_col0" />
    <pair geom1="shelf_board4" geom2="link3_col0" />
    <pair geom1="shelf_side_l" geom2="link3_col0" />
    <pair geom1="shelf_side_r" geom2="link3_col0" />
    <pair geom1="shelf_back" geom2="link3_col0" />
    <pair geom1="shelf_board0" geom2="link3_col1" />
    <pair geom1="shelf_board1" geom2="link3_col1" />
    <pair geom1="shelf_board2" geom2="link3_col1" />
    <pair geom1="shelf_board3" geom2="link3_col1" />
    <pair geom1="shelf_board4" geom2="link3_col1" />
    <pair geom1="shelf_side_l" geom2="link3_col1" />
    <pair geom1="shelf_side_r" geom2="link3_col1" />
    <pair geom1="shelf_back" geom2="link3_col1" />
    <pair geom1="shelf_board0" geom2="link4_col0" />
    <pair geom1="shelf_board1" geom2="link4_col0" />
    <pair geom1="shelf_board2" geom2="link4_col0" />
    <pair geom1="shelf_board3" geom2="link4_col0" />
    <pair geom1="shelf_board4" geom2="link4_col0" />
    <pair geom1="shelf_side_l" geom2="link4_col0" />
    <pair geom1="shelf_side_r" geom2="link4_col0" />
    <pair geom1="shelf_back" geom2="link4_col0" />
    <pair geom1="shelf_board0" geom2="link4_col1" />
    <pair geom1="shelf_board1" geom2="link4_col1" />
    <pair geom1="shelf_board2" geom2="link4_col1" />
    <pair geom1="shelf_board3" geom2="link4_col1" />
    <pair geom1="shelf_board4" geom2="link4_col1" />
    <pair geom1="shelf_side_l" geom2="link4_col1" />
    <pair geom1="shelf_side_r" geom2="link4_col1" />
    <pair geom1="shelf_back" geom2="link4_col1" />
    <pair geom1="shelf_board0" geom2="link5_col0" />
    <pair geom1="shelf_board1" geom2="link5_col0" />
    <pair geom1="shelf_board2" geom2="link5_col0" />
    <pair geom1="shelf_board3" geom2="link5_col0" />
    <pair geom1="shelf_board4" geom2="link5_col0" />
    <pair geom1="shelf_side_l" geom2="link5_col0" />
    <pair geom1="shelf_side_r" geom2="link5_col0" />
    <pair geom1="shelf_back" geom2="link5_col0" />
    <pair geom1="shelf_board0" geom2="link5_col1" />
    <pair geom1="shelf_board1" geom2="link5_col1" />
    <pair geom1="shelf_board2" geom2="link5_col1" />
    <pair geom1="shelf_board3" geom2="link5_col1" />
    <pair geom1="shelf_board4" geom2="link5_col1" />
    <pair geom1="shelf_side_l" geom2="link5_col1" />
    <pair geom1="shelf_side_r" geom2="link5_col1" />
    <pair geom1="shelf_back" geom2="link5_col1" />
    <pair geom1="shelf_board0" geom2="link5_col2" />
    <pair geom1="shelf_board1" geom2="link5_col2" />
    <pair geom1="shelf_board2" geom2="link5_col2" />
    <pair geom1="shelf_board3" geom2="link5_col2" />
    <pair geom1="shelf_board4" geom2="link5_col2" />
    <pair geom1="shelf_side_l" geom2="link5_col2" />
    <pair geom1="shelf_side_r" geom2="link5_col2" />
    <pair geom1="shelf_back" geom2="link5_col2" />
    <pair geom1="shelf_board0" geom2="link6_col0" />
    <pair geom1="shelf_board1" geom2="link6_col0" />
    <pair geom1="shelf_board2" geom2="link6_col0" />
    <pair geom1="shelf_board3" geom2="link6_col0" />
    <pair geom1="shelf_board4" geom2="link6_col0" />
    <pair geom1="shelf_side_l" geom2="link6_col0" />
    <pair geom1="shelf_side_r" geom2="link6_col0" />
    <pair geom1="shelf_back" geom2="link6_col0" />
    <pair geom1="shelf_board0" geom2="link6_col1" />
    <pair geom1="shelf_board1" geom2="link6_col1" />
    <pair geom1="shelf_board2" geom2="link6_col1" />
    <pair geom1="shelf_board3" geom2="link6_col1" />
    <pair geom1="shelf_board4" geom2="link6_col1" />
    <pair geom1="shelf_side_l" geom2="link6_col1" />
    <pair geom1="shelf_side_r" geom2="link6_col1" />
    <pair geom1="shelf_back" geom2="link6_col1" />
    <pair geom1="shelf_board0" geom2="link7_col0" />
    <pair geom1="shelf_board1" geom2="link7_col0" />
    <pair geom1="shelf_board2" geom2="link7_col0" />
    <pair geom1="shelf_board3" geom2="link7_col0" />
    <pair geom1="shelf_board4" geom2="link7_col0" />
    <pair geom1="shelf_side_l" geom2="link7_col0" />
    <pair geom1="shelf_side_r" geom2="link7_col0" />
    <pair geom1="shelf_back" geom2="link7_col0" />
    <pair geom1="shelf_board0" geom2="link7_col1" />
    <pair geom1="shelf_board1" geom2="link7_col1" />
    <pair geom1="shelf_board2" geom2="link7_col1" />
    <pair geom1="shelf_board3" geom2="link7_col1" />
    <pair geom1="shelf_board4" geom2="link7_col1" />
    <pair geom1="shelf_side_l" geom2="link7_col1" />
    <pair geom1="shelf_side_r" geom2="link7_col1" />
    <pair geom1="shelf_back" geom2="link7_col1" />
    <pair geom1="shelf_board0" geom2="hand_col0" />
    <pair geom1="shelf_board1" geom2="hand_col0" />
    <pair geom1="shelf_board2" geom2="hand_col0" />
    <pair geom1="shelf_board3" geom2="hand_col0" />
    <pair geom1="shelf_board4" geom2="hand_col0" />
    <pair geom1="shelf_side_l" geom2="hand_col0" />
    <pair geom1="shelf_side_r" geom2="hand_col0" />
    <pair geom1="shelf_back" geom2="hand_col0" />
    <pair geom1="shelf_board0" geom2="hand_col1" />
    <pair geom1="shelf_board1" geom2="hand_col1" />
    <pair geom1="shelf_board2" geom2="hand_col1" />
    <pair geom1="shelf_board3" geom2="hand_col1" />
    <pair geom1="shelf_board4" geom2="hand_col1" />
    <pair geom1="shelf_side_l" geom2="hand_col1" />
    <pair geom1="shelf_side_r" geom2="hand_col1" />
    <pair geom1="shelf_back" geom2="hand_col1" />
    <pair geom1="shelf_board0" geom2="hand_col2" />
    <pair geom1="shelf_board1" geom2="hand_col2" />
    <pair geom1="shelf_board2" geom2="hand_col2" />
    <pair geom1="shelf_board3" geom2="hand_col2" />
    <pair geom1="shelf_board4" geom2="hand_col2" />
    <pair geom1="shelf_side_l" geom2="hand_col2" />
    <pair geom1="shelf_side_r" geom2="hand_col2" />
    <pair geom1="shelf_back" geom2="hand_col2" />
    <pair geom1="shelf_board0" geom2="cup" />
    <pair geom1="shelf_board1" geom2="cup" />
    <pair geom1="shelf_board2" geom2="cup" />
    <pair geom1="shelf_board3" geom2="cup" />
    <pair geom1="shelf_board4" geom2="cup" />
    <pair geom1="shelf_side_l" geom2="cup" />
    <pair geom1="shelf_side_r" geom2="cup" />
    <pair geom1="shelf_back" geom2="cup" />
  </contact>
</mujoco>
