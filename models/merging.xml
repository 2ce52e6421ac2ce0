<mujoco model="merging">
  <compiler angle="radian"/>

  <option gravity="0 0 0" solver="CG"/>

  <size nkey="1"/>

  <statistic extent="80"/>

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
      <camera name="top" pos="0.915895 -2.60208 63.8559" mode="trackcom"/>
      <body name="robot0" pos="4.93062 -4.44597 0">
        <joint name="robot0/x" type="slide" ref="4.93062" axis="1 0 0"/>
        <joint name="robot0/y" type="slide" ref="-4.44597" axis="0 1 0"/>
        <geom name="robot0/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot1" pos="-16.525 -11.5372 0">
        <joint name="robot1/x" type="slide" ref="-16.525" axis="1 0 0"/>
        <joint name="robot1/y" type="slide" ref="-11.5372" axis="0 1 0"/>
        <geom name="robot1/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot2" pos="11.2777 13.5572 0">
        <joint name="robot2/x" type="slide" ref="11.2777" axis="1 0 0"/>
        <joint name="robot2/y" type="slide" ref="13.5572" axis="0 1 0"/>
        <geom name="robot2/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot3" pos="3.83889 8.4259 0">
        <joint name="robot3/x" type="slide" ref="3.83889" axis="1 0 0"/>
        <joint name="robot3/y" type="slide" ref="8.4259" axis="0 1 0"/>
        <geom name="robot3/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot4" pos="1.5705 14.182 0">
        <joint name="robot4/x" type="slide" ref="1.5705" axis="1 0 0"/>
        <joint name="robot4/y" type="slide" ref="14.182" axis="0 1 0"/>
        <geom name="robot4/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot5" pos="11.3707 -11.9233 0">
        <joint name="robot5/x" type="slide" ref="11.3707" axis="1 0 0"/>
        <joint name="robot5/y" type="slide" ref="-11.9233" axis="0 1 0"/>
        <geom name="robot5/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot6" pos="12.8666 -11.0596 0">
        <joint name="robot6/x" type="slide" ref="12.8666" axis="1 0 0"/>
        <joint name="robot6/y" type="slide" ref="-11.0596" axis="0 1 0"/>
        <geom name="robot6/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot7" pos="8.2676 -7.08164 0">
        <joint name="robot7/x" type="slide" ref="8.2676" axis="1 0 0"/>
        <joint name="robot7/y" type="slide" ref="-7.08164" axis="0 1 0"/>
        <geom name="robot7/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot8" pos="13.0744 3.16091 0">
        <joint name="robot8/x" type="slide" ref="13.0744" axis="1 0 0"/>
        <joint name="robot8/y" type="slide" ref="3.16091" axis="0 1 0"/>
        <geom name="robot8/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot9" pos="-7.21037 -0.164758 0">
        <joint name="robot9/x" type="slide" ref="-7.21037" axis="1 0 0"/>
        <joint name="robot9/y" type="slide" ref="-0.164758" axis="0 1 0"/>
        <geom name="robot9/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot10" pos="-16.9805 -8.52007 0">
        <joint name="robot10/x" type="slide" ref="-16.9805" axis="1 0 0"/>
        <joint name="robot10/y" type="slide" ref="-8.52007" axis="0 1 0"/>
        <geom name="robot10/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot11" pos="6.14248 6.12131 0">
        <joint name="robot11/x" type="slide" ref="6.14248" axis="1 0 0"/>
        <joint name="robot11/y" type="slide" ref="6.12131" axis="0 1 0"/>
        <geom name="robot11/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot12" pos="4.15386 -1.25703 0">
        <joint name="robot12/x" type="slide" ref="4.15386" axis="1 0 0"/>
        <joint name="robot12/y" type="slide" ref="-1.25703" axis="0 1 0"/>
        <geom name="robot12/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot13" pos="17.8996 15.4634 0">
        <joint name="robot13/x" type="slide" ref="17.8996" axis="1 0 0"/>
        <joint name="robot13/y" type="slide" ref="15.4634" axis="0 1 0"/>
        <geom name="robot13/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot14" pos="6.78408 -1.1102 0">
        <joint name="robot14/x" type="slide" ref="6.78408" axis="1 0 0"/>
        <joint name="robot14/y" type="slide" ref="-1.1102" axis="0 1 0"/>
        <geom name="robot14/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot15" pos="-13.1365 8.20167 0">
        <joint name="robot15/x" type="slide" ref="-13.1365" axis="1 0 0"/>
        <joint name="robot15/y" type="slide" ref="8.20167" axis="0 1 0"/>
        <geom name="robot15/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot16" pos="0.912756 -3.31323 0">
        <joint name="robot16/x" type="slide" ref="0.912756" axis="1 0 0"/>
        <joint name="robot16/y" type="slide" ref="-3.31323" axis="0 1 0"/>
        <geom name="robot16/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot17" pos="-0.509927 12.9057 0">
        <joint name="robot17/x" type="slide" ref="-0.509927" axis="1 0 0"/>
        <joint name="robot17/y" type="slide" ref="12.9057" axis="0 1 0"/>
        <geom name="robot17/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot18" pos="15.6256 -1.98173 0">
        <joint name="robot18/x" type="slide" ref="15.6256" axis="1 0 0"/>
        <joint name="robot18/y" type="slide" ref="-1.98173" axis="0 1 0"/>
        <geom name="robot18/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot19" pos="2.57507 -2.98766 0">
        <joint name="robot19/x" type="slide" ref="2.57507" axis="1 0 0"/>
        <joint name="robot19/y" type="slide" ref="-2.98766" axis="0 1 0"/>
        <geom name="robot19/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot20" pos="3.3948 -2.53849 0">
        <joint name="robot20/x" type="slide" ref="3.3948" axis="1 0 0"/>
        <joint name="robot20/y" type="slide" ref="-2.53849" axis="0 1 0"/>
        <geom name="robot20/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot21" pos="-3.90172 12.9277 0">
        <joint name="robot21/x" type="slide" ref="-3.90172" axis="1 0 0"/>
        <joint name="robot21/y" type="slide" ref="12.9277" axis="0 1 0"/>
        <geom name="robot21/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot22" pos="-9.82233 5.44924 0">
        <joint name="robot22/x" type="slide" ref="-9.82233" axis="1 0 0"/>
        <joint name="robot22/y" type="slide" ref="5.44924" axis="0 1 0"/>
        <geom name="robot22/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot23" pos="-14.9754 11.314 0">
        <joint name="robot23/x" type="slide" ref="-14.9754" axis="1 0 0"/>
        <joint name="robot23/y" type="slide" ref="11.314" axis="0 1 0"/>
        <geom name="robot23/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot24" pos="10.3355 -5.29766 0">
        <joint name="robot24/x" type="slide" ref="10.3355" axis="1 0 0"/>
        <joint name="robot24/y" type="slide" ref="-5.29766" axis="0 1 0"/>
        <geom name="robot24/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot25" pos="13.5534 -10.3601 0">
        <joint name="robot25/x" type="slide" ref="13.5534" axis="1 0 0"/>
        <joint name="robot25/y" type="slide" ref="-10.3601" axis="0 1 0"/>
        <geom name="robot25/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot26" pos="-5.89979 -7.79217 0">
        <joint name="robot26/x" type="slide" ref="-5.89979" axis="1 0 0"/>
        <joint name="robot26/y" type="slide" ref="-7.79217" axis="0 1 0"/>
        <geom name="robot26/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot27" pos="-1.78778 10.2971 0">
        <joint name="robot27/x" type="slide" ref="-1.78778" axis="1 0 0"/>
        <joint name="robot27/y" type="slide" ref="10.2971" axis="0 1 0"/>
        <geom name="robot27/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot28" pos="-9.69688 -10.5434 0">
        <joint name="robot28/x" type="slide" ref="-9.69688" axis="1 0 0"/>
        <joint name="robot28/y" type="slide" ref="-10.5434" axis="0 1 0"/>
        <geom name="robot28/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot29" pos="-3.43613 -6.44163 0">
        <joint name="robot29/x" type="slide" ref="-3.43613" axis="1 0 0"/>
        <joint name="robot29/y" type="slide" ref="-6.44163" axis="0 1 0"/>
        <geom name="robot29/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot30" pos="-14.7329 4.24931 0">
        <joint name="robot30/x" type="slide" ref="-14.7329" axis="1 0 0"/>
        <joint name="robot30/y" type="slide" ref="4.24931" axis="0 1 0"/>
        <geom name="robot30/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot31" pos="-7.24694 6.81586 0">
        <joint name="robot31/x" type="slide" ref="-7.24694" axis="1 0 0"/>
        <joint name="robot31/y" type="slide" ref="6.81586" axis="0 1 0"/>
        <geom name="robot31/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot32" pos="-10.8174 14.3792 0">
        <joint name="robot32/x" type="slide" ref="-10.8174" axis="1 0 0"/>
        <joint name="robot32/y" type="slide" ref="14.3792" axis="0 1 0"/>
        <geom name="robot32/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot33" pos="-4.85603 -9.04613 0">
        <joint name="robot33/x" type="slide" ref="-4.85603" axis="1 0 0"/>
        <joint name="robot33/y" type="slide" ref="-9.04613" axis="0 1 0"/>
        <geom name="robot33/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot34" pos="4.64789 13.9603 0">
        <joint name="robot34/x" type="slide" ref="4.64789" axis="1 0 0"/>
        <joint name="robot34/y" type="slide" ref="13.9603" axis="0 1 0"/>
        <geom name="robot34/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot35" pos="-2.14642 14.7285 0">
        <joint name="robot35/x" type="slide" ref="-2.14642" axis="1 0 0"/>
        <joint name="robot35/y" type="slide" ref="14.7285" axis="0 1 0"/>
        <geom name="robot35/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot36" pos="-0.00375071 -0.0935985 0">
        <joint name="robot36/x" type="slide" ref="-0.00375071" axis="1 0 0"/>
        <joint name="robot36/y" type="slide" ref="-0.0935985" axis="0 1 0"/>
        <geom name="robot36/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot37" pos="4.32768 15.8627 0">
        <joint name="robot37/x" type="slide" ref="4.32768" axis="1 0 0"/>
        <joint name="robot37/y" type="slide" ref="15.8627" axis="0 1 0"/>
        <geom name="robot37/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot38" pos="16.162 0.881264 0">
        <joint name="robot38/x" type="slide" ref="16.162" axis="1 0 0"/>
        <joint name="robot38/y" type="slide" ref="0.881264" axis="0 1 0"/>
        <geom name="robot38/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot39" pos="9.27824 1.92784 0">
        <joint name="robot39/x" type="slide" ref="9.27824" axis="1 0 0"/>
        <joint name="robot39/y" type="slide" ref="1.92784" axis="0 1 0"/>
        <geom name="robot39/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot40" pos="1.05524 10.002 0">
        <joint name="robot40/x" type="slide" ref="1.05524" axis="1 0 0"/>
        <joint name="robot40/y" type="slide" ref="10.002" axis="0 1 0"/>
        <geom name="robot40/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot41" pos="-3.07239 8.56554 0">
        <joint name="robot41/x" type="slide" ref="-3.07239" axis="1 0 0"/>
        <joint name="robot41/y" type="slide" ref="8.56554" axis="0 1 0"/>
        <geom name="robot41/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot42" pos="7.60114 14.0977 0">
        <joint name="robot42/x" type="slide" ref="7.60114" axis="1 0 0"/>
        <joint name="robot42/y" type="slide" ref="14.0977" axis="0 1 0"/>
        <geom name="robot42/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot43" pos="-13.8624 8.41242 0">
        <joint name="robot43/x" type="slide" ref="-13.8624" axis="1 0 0"/>
        <joint name="robot43/y" type="slide" ref="8.41242" axis="0 1 0"/>
        <geom name="robot43/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot44" pos="15.3873 15.1019 0">
        <joint name="robot44/x" type="slide" ref="15.3873" axis="1 0 0"/>
        <joint name="robot44/y" type="slide" ref="15.1019" axis="0 1 0"/>
        <geom name="robot44/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot45" pos="-17.4706 12.1819 0">
        <joint name="robot45/x" type="slide" ref="-17.4706" axis="1 0 0"/>
        <joint name="robot45/y" type="slide" ref="12.1819" axis="0 1 0"/>
        <geom name="robot45/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot46" pos="17.323 14.8019 0">
        <joint name="robot46/x" type="slide" ref="17.323" axis="1 0 0"/>
        <joint name="robot46/y" type="slide" ref="14.8019" axis="0 1 0"/>
        <geom name="robot46/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot47" pos="-12.6445 15.2336 0">
        <joint name="robot47/x" type="slide" ref="-12.6445" axis="1 0 0"/>
        <joint name="robot47/y" type="slide" ref="15.2336" axis="0 1 0"/>
        <geom name="robot47/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot48" pos="14.0377 11.0265 0">
        <joint name="robot48/x" type="slide" ref="14.0377" axis="1 0 0"/>
        <joint name="robot48/y" type="slide" ref="11.0265" axis="0 1 0"/>
        <geom name="robot48/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot49" pos="-0.720435 -5.49356 0">
        <joint name="robot49/x" type="slide" ref="-0.720435" axis="1 0 0"/>
        <joint name="robot49/y" type="slide" ref="-5.49356" axis="0 1 0"/>
        <geom name="robot49/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot50" pos="-8.41931 3.09016 0">
        <joint name="robot50/x" type="slide" ref="-8.41931" axis="1 0 0"/>
        <joint name="robot50/y" type="slide" ref="3.09016" axis="0 1 0"/>
        <geom name="robot50/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot51" pos="-2.0609 14.0685 0">
        <joint name="robot51/x" type="slide" ref="-2.0609" axis="1 0 0"/>
        <joint name="robot51/y" type="slide" ref="14.0685" axis="0 1 0"/>
        <geom name="robot51/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot52" pos="-16.5416 8.49617 0">
        <joint name="robot52/x" type="slide" ref="-16.5416" axis="1 0 0"/>
        <joint name="robot52/y" type="slide" ref="8.49617" axis="0 1 0"/>
        <geom name="robot52/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot53" pos="4.11744 -11.2058 0">
        <joint name="robot53/x" type="slide" ref="4.11744" axis="1 0 0"/>
        <joint name="robot53/y" type="slide" ref="-11.2058" axis="0 1 0"/>
        <geom name="robot53/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot54" pos="7.89191 -11.5522 0">
        <joint name="robot54/x" type="slide" ref="7.89191" axis="1 0 0"/>
        <joint name="robot54/y" type="slide" ref="-11.5522" axis="0 1 0"/>
        <geom name="robot54/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot55" pos="15.4478 -10.1497 0">
        <joint name="robot55/x" type="slide" ref="15.4478" axis="1 0 0"/>
        <joint name="robot55/y" type="slide" ref="-10.1497" axis="0 1 0"/>
        <geom name="robot55/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot56" pos="12.2874 -10.1327 0">
        <joint name="robot56/x" type="slide" ref="12.2874" axis="1 0 0"/>
        <joint name="robot56/y" type="slide" ref="-10.1327" axis="0 1 0"/>
        <geom name="robot56/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot57" pos="-5.60484 0.0483645 0">
        <joint name="robot57/x" type="slide" ref="-5.60484" axis="1 0 0"/>
        <joint name="robot57/y" type="slide" ref="0.0483645" axis="0 1 0"/>
        <geom name="robot57/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot58" pos="16.7782 3.74249 0">
        <joint name="robot58/x" type="slide" ref="16.7782" axis="1 0 0"/>
        <joint name="robot58/y" type="slide" ref="3.74249" axis="0 1 0"/>
        <geom name="robot58/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot59" pos="-8.68087 -5.23308 0">
        <joint name="robot59/x" type="slide" ref="-8.68087" axis="1 0 0"/>
        <joint name="robot59/y" type="slide" ref="-5.23308" axis="0 1 0"/>
        <geom name="robot59/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot60" pos="13.9723 -5.67566 0">
        <joint name="robot60/x" type="slide" ref="13.9723" axis="1 0 0"/>
        <joint name="robot60/y" type="slide" ref="-5.67566" axis="0 1 0"/>
        <geom name="robot60/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot61" pos="-13.516 -3.92674 0">
        <joint name="robot61/x" type="slide" ref="-13.516" axis="1 0 0"/>
        <joint name="robot61/y" type="slide" ref="-3.92674" axis="0 1 0"/>
        <geom name="robot61/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot62" pos="3.10043 3.51453 0">
        <joint name="robot62/x" type="slide" ref="3.10043" axis="1 0 0"/>
        <joint name="robot62/y" type="slide" ref="3.51453" axis="0 1 0"/>
        <geom name="robot62/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot63" pos="11.1496 3.69333 0">
        <joint name="robot63/x" type="slide" ref="11.1496" axis="1 0 0"/>
        <joint name="robot63/y" type="slide" ref="3.69333" axis="0 1 0"/>
        <geom name="robot63/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot64" pos="11.4524 5.54218 0">
        <joint name="robot64/x" type="slide" ref="11.4524" axis="1 0 0"/>
        <joint name="robot64/y" type="slide" ref="5.54218" axis="0 1 0"/>
        <geom name="robot64/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot65" pos="16.5268 -1.65668 0">
        <joint name="robot65/x" type="slide" ref="16.5268" axis="1 0 0"/>
        <joint name="robot65/y" type="slide" ref="-1.65668" axis="0 1 0"/>
        <geom name="robot65/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot66" pos="1.89401 4.62988 0">
        <joint name="robot66/x" type="slide" ref="1.89401" axis="1 0 0"/>
        <joint name="robot66/y" type="slide" ref="4.62988" axis="0 1 0"/>
        <geom name="robot66/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot67" pos="12.5385 -7.92674 0">
        <joint name="robot67/x" type="slide" ref="12.5385" axis="1 0 0"/>
        <joint name="robot67/y" type="slide" ref="-7.92674" axis="0 1 0"/>
        <geom name="robot67/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot68" pos="-3.36563 13.4789 0">
        <joint name="robot68/x" type="slide" ref="-3.36563" axis="1 0 0"/>
        <joint name="robot68/y" type="slide" ref="13.4789" axis="0 1 0"/>
        <geom name="robot68/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot69" pos="-16.4496 11.0358 0">
        <joint name="robot69/x" type="slide" ref="-16.4496" axis="1 0 0"/>
        <joint name="robot69/y" type="slide" ref="11.0358" axis="0 1 0"/>
        <geom name="robot69/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot70" pos="-3.04617 11.2345 0">
        <joint name="robot70/x" type="slide" ref="-3.04617" axis="1 0 0"/>
        <joint name="robot70/y" type="slide" ref="11.2345" axis="0 1 0"/>
        <geom name="robot70/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot71" pos="-17.6416 -1.77871 0">
        <joint name="robot71/x" type="slide" ref="-17.6416" axis="1 0 0"/>
        <joint name="robot71/y" type="slide" ref="-1.77871" axis="0 1 0"/>
        <geom name="robot71/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot72" pos="-15.1693 6.27321 0">
        <joint name="robot72/x" type="slide" ref="-15.1693" axis="1 0 0"/>
        <joint name="robot72/y" type="slide" ref="6.27321" axis="0 1 0"/>
        <geom name="robot72/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot73" pos="-8.14143 7.67426 0">
        <joint name="robot73/x" type="slide" ref="-8.14143" axis="1 0 0"/>
        <joint name="robot73/y" type="slide" ref="7.67426" axis="0 1 0"/>
        <geom name="robot73/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot74" pos="15.9769 -8.44912 0">
        <joint name="robot74/x" type="slide" ref="15.9769" axis="1 0 0"/>
        <joint name="robot74/y" type="slide" ref="-8.44912" axis="0 1 0"/>
        <geom name="robot74/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot75" pos="-4.29226 0.0336737 0">
        <joint name="robot75/x" type="slide" ref="-4.29226" axis="1 0 0"/>
        <joint name="robot75/y" type="slide" ref="0.0336737" axis="0 1 0"/>
        <geom name="robot75/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot76" pos="-0.401416 15.3409 0">
        <joint name="robot76/x" type="slide" ref="-0.401416" axis="1 0 0"/>
        <joint name="robot76/y" type="slide" ref="15.3409" axis="0 1 0"/>
        <geom name="robot76/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot77" pos="9.92488 -3.35199 0">
        <joint name="robot77/x" type="slide" ref="9.92488" axis="1 0 0"/>
        <joint name="robot77/y" type="slide" ref="-3.35199" axis="0 1 0"/>
        <geom name="robot77/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot78" pos="-8.28588 12.1674 0">
        <joint name="robot78/x" type="slide" ref="-8.28588" axis="1 0 0"/>
        <joint name="robot78/y" type="slide" ref="12.1674" axis="0 1 0"/>
        <geom name="robot78/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot79" pos="13.7271 2.29978 0">
        <joint name="robot79/x" type="slide" ref="13.7271" axis="1 0 0"/>
        <joint name="robot79/y" type="slide" ref="2.29978" axis="0 1 0"/>
        <geom name="robot79/body" size="0.2" condim="1" rgba="0.85 0.25 0.2 1" mass="1"/>
      </body>
      <body name="robot80" pos="1.03061 -24.186 0">
        <joint name="robot80/x" type="slide" ref="1.03061" axis="1 0 0"/>
        <joint name="robot80/y" type="slide" ref="-24.186" axis="0 1 0"/>
        <geom name="robot80/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot81" pos="6.38118 -28.9679 0">
        <joint name="robot81/x" type="slide" ref="6.38118" axis="1 0 0"/>
        <joint name="robot81/y" type="slide" ref="-28.9679" axis="0 1 0"/>
        <geom name="robot81/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot82" pos="3.13847 -26.0642 0">
        <joint name="robot82/x" type="slide" ref="3.13847" axis="1 0 0"/>
        <joint name="robot82/y" type="slide" ref="-26.0642" axis="0 1 0"/>
        <geom name="robot82/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot83" pos="-5.19344 -21.9024 0">
        <joint name="robot83/x" type="slide" ref="-5.19344" axis="1 0 0"/>
        <joint name="robot83/y" type="slide" ref="-21.9024" axis="0 1 0"/>
        <geom name="robot83/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot84" pos="-2.19485 -26.0413 0">
        <joint name="robot84/x" type="slide" ref="-2.19485" axis="1 0 0"/>
        <joint name="robot84/y" type="slide" ref="-26.0413" axis="0 1 0"/>
        <geom name="robot84/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot85" pos="7.09884 -27.6084 0">
        <joint name="robot85/x" type="slide" ref="7.09884" axis="1 0 0"/>
        <joint name="robot85/y" type="slide" ref="-27.6084" axis="0 1 0"/>
        <geom name="robot85/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot86" pos="0.194779 -29.7118 0">
        <joint name="robot86/x" type="slide" ref="0.194779" axis="1 0 0"/>
        <joint name="robot86/y" type="slide" ref="-29.7118" axis="0 1 0"/>
        <geom name="robot86/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot87" pos="-5.38611 -19.399 0">
        <joint name="robot87/x" type="slide" ref="-5.38611" axis="1 0 0"/>
        <joint name="robot87/y" type="slide" ref="-19.399" axis="0 1 0"/>
        <geom name="robot87/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot88" pos="4.62796 -23.318 0">
        <joint name="robot88/x" type="slide" ref="4.62796" axis="1 0 0"/>
        <joint name="robot88/y" type="slide" ref="-23.318" axis="0 1 0"/>
        <geom name="robot88/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot89" pos="-4.44075 -23.307 0">
        <joint name="robot89/x" type="slide" ref="-4.44075" axis="1 0 0"/>
        <joint name="robot89/y" type="slide" ref="-23.307" axis="0 1 0"/>
        <geom name="robot89/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot90" pos="-7.80566 -21.4441 0">
        <joint name="robot90/x" type="slide" ref="-7.80566" axis="1 0 0"/>
        <joint name="robot90/y" type="slide" ref="-21.4441" axis="0 1 0"/>
        <geom name="robot90/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot91" pos="3.46801 -22.2475 0">
        <joint name="robot91/x" type="slide" ref="3.46801" axis="1 0 0"/>
        <joint name="robot91/y" type="slide" ref="-22.2475" axis="0 1 0"/>
        <geom name="robot91/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot92" pos="1.78142 -29.1154 0">
        <joint name="robot92/x" type="slide" ref="1.78142" axis="1 0 0"/>
        <joint name="robot92/y" type="slide" ref="-29.1154" axis="0 1 0"/>
        <geom name="robot92/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot93" pos="-1.69301 -18.0957 0">
        <joint name="robot93/x" type="slide" ref="-1.69301" axis="1 0 0"/>
        <joint name="robot93/y" type="slide" ref="-18.0957" axis="0 1 0"/>
        <geom name="robot93/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot94" pos="6.77993 -28.1759 0">
        <joint name="robot94/x" type="slide" ref="6.77993" axis="1 0 0"/>
        <joint name="robot94/y" type="slide" ref="-28.1759" axis="0 1 0"/>
        <geom name="robot94/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot95" pos="1.43937 -21.6454 0">
        <joint name="robot95/x" type="slide" ref="1.43937" axis="1 0 0"/>
        <joint name="robot95/y" type="slide" ref="-21.6454" axis="0 1 0"/>
        <geom name="robot95/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot96" pos="-5.81531 -26.2489 0">
        <joint name="robot96/x" type="slide" ref="-5.81531" axis="1 0 0"/>
        <joint name="robot96/y" type="slide" ref="-26.2489" axis="0 1 0"/>
        <geom name="robot96/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot97" pos="3.45469 -19.1867 0">
        <joint name="robot97/x" type="slide" ref="3.45469" axis="1 0 0"/>
        <joint name="robot97/y" type="slide" ref="-19.1867" axis="0 1 0"/>
        <geom name="robot97/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot98" pos="-2.53212 -27.1327 0">
        <joint name="robot98/x" type="slide" ref="-2.53212" axis="1 0 0"/>
        <joint name="robot98/y" type="slide" ref="-27.1327" axis="0 1 0"/>
        <geom name="robot98/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
      <body name="robot99" pos="5.14867 -22.9802 0">
        <joint name="robot99/x" type="slide" ref="5.14867" axis="1 0 0"/>
        <joint name="robot99/y" type="slide" ref="-22.9802" axis="0 1 0"/>
        <geom name="robot99/body" size="0.2" condim="1" rgba="0.2 0.35 0.85 1" mass="1"/>
      </body>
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
    <general name="robot12/ux" joint="robot12/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot12/uy" joint="robot12/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot13/ux" joint="robot13/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot13/uy" joint="robot13/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot14/ux" joint="robot14/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot14/uy" joint="robot14/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot15/ux" joint="robot15/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot15/uy" joint="robot15/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot16/ux" joint="robot16/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot16/uy" joint="robot16/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot17/ux" joint="robot17/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot17/uy" joint="robot17/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot18/ux" joint="robot18/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot18/uy" joint="robot18/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot19/ux" joint="robot19/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot19/uy" joint="robot19/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot20/ux" joint="robot20/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot20/uy" joint="robot20/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot21/ux" joint="robot21/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot21/uy" joint="robot21/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot22/ux" joint="robot22/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot22/uy" joint="robot22/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot23/ux" joint="robot23/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot23/uy" joint="robot23/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot24/ux" joint="robot24/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot24/uy" joint="robot24/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot25/ux" joint="robot25/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot25/uy" joint="robot25/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot26/ux" joint="robot26/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot26/uy" joint="robot26/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot27/ux" joint="robot27/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot27/uy" joint="robot27/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot28/ux" joint="robot28/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot28/uy" joint="robot28/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot29/ux" joint="robot29/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot29/uy" joint="robot29/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot30/ux" joint="robot30/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot30/uy" joint="robot30/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot31/ux" joint="robot31/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot31/uy" joint="robot31/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot32/ux" joint="robot32/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot32/uy" joint="robot32/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot33/ux" joint="robot33/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot33/uy" joint="robot33/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot34/ux" joint="robot34/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot34/uy" joint="robot34/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot35/ux" joint="robot35/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot35/uy" joint="robot35/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot36/ux" joint="robot36/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot36/uy" joint="robot36/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot37/ux" joint="robot37/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot37/uy" joint="robot37/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot38/ux" joint="robot38/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot38/uy" joint="robot38/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot39/ux" joint="robot39/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot39/uy" joint="robot39/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot40/ux" joint="robot40/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot40/uy" joint="robot40/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot41/ux" joint="robot41/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot41/uy" joint="robot41/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot42/ux" joint="robot42/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot42/uy" joint="robot42/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot43/ux" joint="robot43/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot43/uy" joint="robot43/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot44/ux" joint="robot44/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot44/uy" joint="robot44/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot45/ux" joint="robot45/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot45/uy" joint="robot45/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot46/ux" joint="robot46/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot46/uy" joint="robot46/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot47/ux" joint="robot47/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot47/uy" joint="robot47/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot48/ux" joint="robot48/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot48/uy" joint="robot48/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot49/ux" joint="robot49/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot49/uy" joint="robot49/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot50/ux" joint="robot50/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot50/uy" joint="robot50/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot51/ux" joint="robot51/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot51/uy" joint="robot51/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot52/ux" joint="robot52/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot52/uy" joint="robot52/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot53/ux" joint="robot53/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot53/uy" joint="robot53/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot54/ux" joint="robot54/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot54/uy" joint="robot54/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot55/ux" joint="robot55/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot55/uy" joint="robot55/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot56/ux" joint="robot56/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot56/uy" joint="robot56/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot57/ux" joint="robot57/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot57/uy" joint="robot57/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot58/ux" joint="robot58/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot58/uy" joint="robot58/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot59/ux" joint="robot59/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot59/uy" joint="robot59/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot60/ux" joint="robot60/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot60/uy" joint="robot60/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot61/ux" joint="robot61/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot61/uy" joint="robot61/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot62/ux" joint="robot62/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot62/uy" joint="robot62/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot63/ux" joint="robot63/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot63/uy" joint="robot63/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot64/ux" joint="robot64/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot64/uy" joint="robot64/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot65/ux" joint="robot65/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot65/uy" joint="robot65/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot66/ux" joint="robot66/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot66/uy" joint="robot66/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot67/ux" joint="robot67/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot67/uy" joint="robot67/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot68/ux" joint="robot68/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot68/uy" joint="robot68/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot69/ux" joint="robot69/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot69/uy" joint="robot69/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot70/ux" joint="robot70/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot70/uy" joint="robot70/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot71/ux" joint="robot71/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot71/uy" joint="robot71/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot72/ux" joint="robot72/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot72/uy" joint="robot72/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot73/ux" joint="robot73/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot73/uy" joint="robot73/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot74/ux" joint="robot74/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot74/uy" joint="robot74/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot75/ux" joint="robot75/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot75/uy" joint="robot75/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot76/ux" joint="robot76/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot76/uy" joint="robot76/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot77/ux" joint="robot77/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot77/uy" joint="robot77/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot78/ux" joint="robot78/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot78/uy" joint="robot78/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot79/ux" joint="robot79/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot79/uy" joint="robot79/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot80/ux" joint="robot80/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot80/uy" joint="robot80/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot81/ux" joint="robot81/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot81/uy" joint="robot81/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot82/ux" joint="robot82/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot82/uy" joint="robot82/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot83/ux" joint="robot83/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot83/uy" joint="robot83/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot84/ux" joint="robot84/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot84/uy" joint="robot84/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot85/ux" joint="robot85/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot85/uy" joint="robot85/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot86/ux" joint="robot86/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot86/uy" joint="robot86/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot87/ux" joint="robot87/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot87/uy" joint="robot87/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot88/ux" joint="robot88/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot88/uy" joint="robot88/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot89/ux" joint="robot89/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot89/uy" joint="robot89/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot90/ux" joint="robot90/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot90/uy" joint="robot90/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot91/ux" joint="robot91/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot91/uy" joint="robot91/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot92/ux" joint="robot92/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot92/uy" joint="robot92/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot93/ux" joint="robot93/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot93/uy" joint="robot93/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot94/ux" joint="robot94/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot94/uy" joint="robot94/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot95/ux" joint="robot95/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot95/uy" joint="robot95/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot96/ux" joint="robot96/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot96/uy" joint="robot96/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot97/ux" joint="robot97/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot97/uy" joint="robot97/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot98/ux" joint="robot98/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot98/uy" joint="robot98/y" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot99/ux" joint="robot99/x" ctrlrange="-30 30" ctrllimited="true"/>
    <general name="robot99/uy" joint="robot99/y" ctrlrange="-30 30" ctrllimited="true"/>
  </actuator>

  <keyframe>
    <key name="start" qvel="-1.9338 -2.75092 1.69296 2.75289 1.42239 -1.04943 0.605777 0.5073 3.49253 -0.898606 -2.68174 3.01546 3.15783 -3.61388 -2.41421 1.09027 2.31076 0.85354 -2.46729 -3.05887 0.0477811 2.52408 -2.26346 -3.39894 0.40836 -2.46546 -3.46061 2.18612 2.56981 -0.813316 -1.64739 -1.78303 -1.11223 0.615261 0.222561 -1.15721 1.09937 1.40614 0.466232 -0.901641 0.991222 0.735222 -1.27741 -1.57439 0.365991 0.898734 0.886388 -0.937296 0.526191 3.88616 -0.575804 2.74412 -3.34941 3.00183 3.53365 -1.90509 -3.90319 -0.135933 -2.5383 3.77305 3.18159 3.68532 0.830957 0.121283 2.66174 1.21879 -2.01154 3.47429 -0.482404 2.18845 0.00750366 -2.53315 -1.63259 0.595286 -2.85598 -3.8901 -0.52887 2.09758 0.913258 -1.40683 1.73793 -0.123883 3.99601 2.20825 2.64505 -1.92361 -2.78164 -2.40557 -0.54188 0.097193 -2.44313 2.23956 2.94745 -1.47196 0.0645136 0.754997 1.77903 -2.82022 -1.75303 1.84565 0.545539 3.19957 -0.417133 -0.747097 -1.54794 -2.14902 1.20613 -1.88251 2.8982 -1.83481 1.38688 0.545473 1.02767 3.16333 -2.64009 -2.80148 -3.02478 -3.38849 0.273848 -2.67415 2.45734 -3.81912 -1.00314 -0.214368 -2.26777 -1.15275 -2.21767 -1.74538 3.41497 -0.662597 -0.91308 0.889396 1.31313 1.28221 -3.32193 0.655221 1.88739 2.36455 0.708274 -2.95542 -3.33008 -1.41557 3.42047 -0.21906 3.16379 -0.3226 2.04094 -0.118983 1.66962 -1.46257 3.11892 -1.87434 -3.95059 1.76933 1.41284 1.25521 1.49932 0.690114 -3.07777 1.35363 -2.96041 -1.90294 -0.47473 -0.729784 -2.28621 -0.438254 0.741703 -0.735219 1.251 -1.61447 -2.13705 1.4934 1.01237 -0.423776 -2.1794 0.982102 1.49973 -2.01634 1.13581 -0.866177 2.49071 1.50924 -1.35761 2.62816 -2.8486 -1.89106 -1.54858 1.39248 0.157008 -0.213748 -1.6648 1.5388 -2.29736 -1.51595 1.83816 -0.293715 2.26091 0.609985 1.73727 -1.87558"/>
  </keyframe>
</mujoco>
