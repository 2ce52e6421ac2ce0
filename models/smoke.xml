<mujoco model="smoke">
  <compiler angle="radian"/>

  <option gravity="0 0 0" solver="CG"/>

  <size nkey="1"/>

  <statistic extent="24"/>

  <visual>
    <global cameraid="0" offwidth="1280" offheight="720"/>
    <headlight diffuse="0.25 0.25 0.25"/>
  </visual>

  <asset>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" rgb1="0.3 0.32 0.36" rgb2="0.24 0.26 0.3" width="64" height="64"/>
    <material name="floor" texture="grid" texrepeat="0.5 0.5" texuniform="true"/>
  </asset>

  <worldbody>
    <geom name="floor" size="0 0 1" pos="0 0 -0.2" type="plane" contype="0" conaffinity="0" material="floor"/>
    <light name="sun" castshadow="false" pos="0 0 100" ambient="0.15 0.15 0.15" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1" type="directional"/>
    <body name="swarm">
      <camera name="top" pos="0.664195 -0.838668 16.6581" mode="trackcom"/>
      <body name="robot0" pos="1.64354 -2.76256 0">
        <joint name="robot0/x" type="slide" ref="1.64354" axis="1 0 0"/>
        <joint name="robot0/y" type="slide" ref="-2.76256" axis="0 1 0"/>
        <geom name="robot0/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot1" pos="-5.50832 -5.80167 0">
        <joint name="robot1/x" type="slide" ref="-5.50832" axis="1 0 0"/>
        <joint name="robot1/y" type="slide" ref="-5.80167" axis="0 1 0"/>
        <geom name="robot1/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot2" pos="3.75924 4.95307 0">
        <joint name="robot2/x" type="slide" ref="3.75924" axis="1 0 0"/>
        <joint name="robot2/y" type="slide" ref="4.95307" axis="0 1 0"/>
        <geom name="robot2/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot3" pos="1.27963 2.75396 0">
        <joint name="robot3/x" type="slide" ref="1.27963" axis="1 0 0"/>
        <joint name="robot3/y" type="slide" ref="2.75396" axis="0 1 0"/>
        <geom name="robot3/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot4" pos="0.5235 5.22087 0">
        <joint name="robot4/x" type="slide" ref="0.5235" axis="1 0 0"/>
        <joint name="robot4/y" type="slide" ref="5.22087" axis="0 1 0"/>
        <geom name="robot4/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot5" pos="3.79024 -5.96714 0">
        <joint name="robot5/x" type="slide" ref="3.79024" axis="1 0 0"/>
        <joint name="robot5/y" type="slide" ref="-5.96714" axis="0 1 0"/>
        <geom name="robot5/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot6" pos="2.75587 -3.89213 0">
        <joint name="robot6/x" type="slide" ref="2.75587" axis="1 0 0"/>
        <joint name="robot6/y" type="slide" ref="-3.89213" axis="0 1 0"/>
        <geom name="robot6/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot7" pos="4.35815 0.497535 0">
        <joint name="robot7/x" type="slide" ref="4.35815" axis="1 0 0"/>
        <joint name="robot7/y" type="slide" ref="0.497535" axis="0 1 0"/>
        <geom name="robot7/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot8" pos="-2.40346 -0.927753 0">
        <joint name="robot8/x" type="slide" ref="-2.40346" axis="1 0 0"/>
        <joint name="robot8/y" type="slide" ref="-0.927753" axis="0 1 0"/>
        <geom name="robot8/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot9" pos="-5.66016 -4.5086 0">
        <joint name="robot9/x" type="slide" ref="-5.66016" axis="1 0 0"/>
        <joint name="robot9/y" type="slide" ref="-4.5086" axis="0 1 0"/>
        <geom name="robot9/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot10" pos="2.04749 1.76627 0">
        <joint name="robot10/x" type="slide" ref="2.04749" axis="1 0 0"/>
        <joint name="robot10/y" type="slide" ref="1.76627" axis="0 1 0"/>
        <geom name="robot10/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot11" pos="1.38462 -1.39587 0">
        <joint name="robot11/x" type="slide" ref="1.38462" axis="1 0 0"/>
        <joint name="robot11/y" type="slide" ref="-1.39587" axis="0 1 0"/>
        <geom name="robot11/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
    </body>
    <body name="wall0" pos="26 6 0">
      <geom name="wall0/box" size="2 3.5 0.5" type="box" condim="1" rgba="0.45 0.45 0.5 1"/>
    </body>
    <body name="wall1" pos="26 -6 0">
      <geom name="wall1/box" size="2 3.5 0.5" type="box" condim="1" rgba="0.45 0.45 0.5 1"/>
    </body>
  </worldbody>

  <actuator>
    <general name="robot0/ux" joint="robot0/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot0/uy" joint="robot0/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot1/ux" joint="robot1/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot1/uy" joint="robot1/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot2/ux" joint="robot2/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot2/uy" joint="robot2/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot3/ux" joint="robot3/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot3/uy" joint="robot3/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot4/ux" joint="robot4/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot4/uy" joint="robot4/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot5/ux" joint="robot5/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot5/uy" joint="robot5/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot6/ux" joint="robot6/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot6/uy" joint="robot6/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot7/ux" joint="robot7/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot7/uy" joint="robot7/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot8/ux" joint="robot8/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot8/uy" joint="robot8/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot9/ux" joint="robot9/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot9/uy" joint="robot9/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot10/ux" joint="robot10/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot10/uy" joint="robot10/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot11/ux" joint="robot11/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot11/uy" joint="robot11/y" ctrlrange="-30 30" ctrllimited="true"/>
  </actuator>

  <keyframe>
    <key name="start" qvel="-0.750891 -0.423338 0.172246 0.108181 0.619422 0.120952 -0.423158 -0.174207 0.636242 0.253013 0.918155 -0.261191 0.105223 0.187848 0.696582 -0.709053 -0.186979 0.819918 -0.913866 0.645413 -0.169232 0.659608 -0.980091 -0.269908"/>
  </keyframe>
</mujoco>
