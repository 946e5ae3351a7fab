<mujoco model="kresling_module">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" integrator="implicitfast" cone="elliptic" gravity="0.0 0.0 -9.81">
    <flag island="disable" contact="enable" gravity="enable"/>
  </option>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="0" offsamples="0"/></visual>
  <default>
    <joint damping="0.5" armature="1e-5"/>
    <site size="0.001" rgba="0.2 0.2 0.2 1"/>
    <tendon width="0.0008"/>
  </default>
  <worldbody>
    <light pos="0 0 0.6" dir="0 0 -1" directional="true"/>
    <geom name="pipe0" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.0495 0.0" quat="0.7071067811865476 -0.7071067811865475 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe1" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.048747983774104296 0.008595584794513052" quat="0.766044443118978 -0.6427876096865393 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe2" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.04651478472890247 0.0169299970946206" quat="0.8191520442889918 -0.573576436351046 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe3" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.04286825748732972 0.024749999999999998" quat="0.8660254037844386 -0.5 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe4" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.037919199934389414 0.03181798667948369" quat="0.9063077870366499 -0.42261826174069944 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe5" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.0318179866794837 0.037919199934389414" quat="0.9396926207859084 -0.3420201433256687 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe6" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.024750000000000008 0.04286825748732971" quat="0.9659258262890683 -0.2588190451025208 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe7" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.01692999709462061 0.04651478472890246" quat="0.984807753012208 -0.17364817766693036 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe8" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.008595584794513056 0.048747983774104296" quat="0.9961946980917455 -0.08715574274765818 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe9" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 3.0310008278896994e-18 0.0495" quat="1.0 0.0 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe10" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.00859558479451305 0.048747983774104296" quat="0.9961946980917455 0.08715574274765818 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe11" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.01692999709462059 0.04651478472890247" quat="0.984807753012208 0.17364817766693025 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe12" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.02474999999999999 0.04286825748732972" quat="0.9659258262890683 0.2588190451025207 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe13" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.0318179866794837 0.037919199934389414" quat="0.9396926207859083 0.34202014332566877 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe14" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.03791919993438941 0.031817986679483705" quat="0.9063077870366499 0.4226182617406994 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe15" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.042868257487329704 0.02475000000000002" quat="0.8660254037844387 0.49999999999999983 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe16" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.04651478472890246 0.01692999709462061" quat="0.8191520442889918 0.573576436351046 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe17" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.048747983774104296 0.008595584794513049" quat="0.766044443118978 0.6427876096865394 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe18" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.0495 6.062001655779399e-18" quat="0.7071067811865476 0.7071067811865475 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe19" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.0487479837741043 -0.008595584794513037" quat="0.6427876096865395 0.7660444431189779 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe20" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.04651478472890247 -0.016929997094620598" quat="0.5735764363510462 0.8191520442889918 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe21" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.04286825748732971 -0.024750000000000008" quat="0.4999999999999999 0.8660254037844387 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe22" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.03791919993438943 -0.03181798667948368" quat="0.4226182617406996 0.9063077870366498 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe23" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.031817986679483705 -0.03791919993438941" quat="0.3420201433256688 0.9396926207859083 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe24" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.024750000000000022 -0.042868257487329704" quat="0.25881904510252096 0.9659258262890682 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe25" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.016929997094620595 -0.04651478472890247" quat="0.17364817766693022 0.9848077530122081 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe26" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -0.008595584794513052 -0.048747983774104296" quat="0.08715574274765814 0.9961946980917455 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe27" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 -9.093002483669097e-18 -0.0495" quat="6.123233995736766e-17 1.0 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe28" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.008595584794513033 -0.0487479837741043" quat="-0.08715574274765801 0.9961946980917455 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe29" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.016929997094620616 -0.04651478472890246" quat="-0.17364817766693053 0.984807753012208 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe30" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.024749999999999966 -0.04286825748732973" quat="-0.2588190451025204 0.9659258262890684 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe31" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.03181798667948369 -0.03791919993438942" quat="-0.3420201433256687 0.9396926207859084 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe32" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.0379191999343894 -0.03181798667948371" quat="-0.42261826174069933 0.90630778703665 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe33" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.042868257487329725 -0.024749999999999984" quat="-0.5000000000000002 0.8660254037844385 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe34" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.04651478472890247 -0.016929997094620598" quat="-0.5735764363510462 0.8191520442889917 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="pipe35" type="box" size="0.5 0.0043634970933554606 0.002" pos="0.4 0.048747983774104296 -0.008595584794513054" quat="-0.6427876096865394 0.766044443118978 0.0 0.0" friction="1.0 0.005 0.0001" rgba="0.7 0.75 0.8 0.25" contype="0" conaffinity="0"/>
    <geom name="wall0" type="plane" size="0.5 0.005 0.001" pos="0.4 0.03358757210636101 0.033587572106361006" zaxis="0 -0.7071067811865476 -0.7071067811865475" contype="0" conaffinity="0" group="3" rgba="0 0 0 0"/>
    <geom name="wall1" type="plane" size="0.5 0.005 0.001" pos="0.4 -0.033587572106361006 0.03358757210636101" zaxis="0 0.7071067811865475 -0.7071067811865476" contype="0" conaffinity="0" group="3" rgba="0 0 0 0"/>
    <geom name="wall2" type="plane" size="0.5 0.005 0.001" pos="0.4 -0.03358757210636101 -0.033587572106361006" zaxis="0 0.7071067811865477 0.7071067811865475" contype="0" conaffinity="0" group="3" rgba="0 0 0 0"/>
    <geom name="wall3" type="plane" size="0.5 0.005 0.001" pos="0.4 0.033587572106361 -0.03358757210636101" zaxis="0 -0.7071067811865474 0.7071067811865477" contype="0" conaffinity="0" group="3" rgba="0 0 0 0"/>
    <body name="anchor0" pos="0 0 0">
      <joint name="ring0_x" type="slide" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="0.002" diaginertia="4.5125e-06 2.25625e-06 2.25625e-06"/>
      <body name="ring0" quat="1.0 0.0 0.0 0.0">
        <joint name="ring0_twist" type="hinge" axis="1 0 0" damping="0.0007681980515339464"/>
        <inertial pos="0 0 0" mass="0.02" diaginertia="3.0727922061357855e-05 1.5363961030678927e-05 1.5363961030678927e-05"/>
        <geom type="cylinder" size="0.039196888946291294 0.0008" euler="0 1.5707963 0" contype="0" conaffinity="0" rgba="0.85 0.55 0.2 0.6" mass="0"/>
        <site name="v0_0" pos="0 0.039196888946291294 0.0"/>
        <site name="v0_1" pos="0 0.027716385975338605 0.027716385975338598"/>
        <site name="v0_2" pos="0 2.400117229230495e-18 0.039196888946291294"/>
        <site name="v0_3" pos="0 -0.027716385975338598 0.027716385975338605"/>
        <site name="v0_4" pos="0 -0.039196888946291294 4.80023445846099e-18"/>
        <site name="v0_5" pos="0 -0.027716385975338608 -0.027716385975338598"/>
        <site name="v0_6" pos="0 -7.200351687691485e-18 -0.039196888946291294"/>
        <site name="v0_7" pos="0 0.027716385975338594 -0.027716385975338608"/>
      </body>
      <body name="pad0_0_body" pos="0 0.03232538650194302 0.03232538650194302" gravcomp="1">
        <joint name="pad0_0" type="slide" axis="0 0.7071067811865476 0.7071067811865475" damping="0.05"/>
        <geom name="pad0_0" type="sphere" size="0.003" mass="0.002" friction="1.0 0.005 0.0001" contype="0" conaffinity="0" condim="3" rgba="0.2 0.7 0.3 1"/>
        <site name="pad0_0" type="sphere" size="0.0039000000000000003" rgba="0 0 0 0"/>
      </body>
      <body name="pad0_1_body" pos="0 -0.03232538650194302 0.03232538650194302" gravcomp="1">
        <joint name="pad0_1" type="slide" axis="0 -0.7071067811865475 0.7071067811865476" damping="0.05"/>
        <geom name="pad0_1" type="sphere" size="0.003" mass="0.002" friction="1.0 0.005 0.0001" contype="0" conaffinity="0" condim="3" rgba="0.2 0.7 0.3 1"/>
        <site name="pad0_1" type="sphere" size="0.0039000000000000003" rgba="0 0 0 0"/>
      </body>
      <body name="pad0_2_body" pos="0 -0.032325386501943026 -0.03232538650194302" gravcomp="1">
        <joint name="pad0_2" type="slide" axis="0 -0.7071067811865477 -0.7071067811865475" damping="0.05"/>
        <geom name="pad0_2" type="sphere" size="0.003" mass="0.002" friction="1.0 0.005 0.0001" contype="0" conaffinity="0" condim="3" rgba="0.2 0.7 0.3 1"/>
        <site name="pad0_2" type="sphere" size="0.0039000000000000003" rgba="0 0 0 0"/>
      </body>
      <body name="pad0_3_body" pos="0 0.03232538650194301 -0.032325386501943026" gravcomp="1">
        <joint name="pad0_3" type="slide" axis="0 0.7071067811865474 -0.7071067811865477" damping="0.05"/>
        <geom name="pad0_3" type="sphere" size="0.003" mass="0.002" friction="1.0 0.005 0.0001" contype="0" conaffinity="0" condim="3" rgba="0.2 0.7 0.3 1"/>
        <site name="pad0_3" type="sphere" size="0.0039000000000000003" rgba="0 0 0 0"/>
      </body>
      <body name="anchor1" pos="0.015 0 0">
        <joint name="seg0_length" type="slide" axis="1 0 0" range="-0.002999999999999999 0.06261188571816492" solreflimit="0.001 1"/>
        <inertial pos="0 0 0" mass="0.002" diaginertia="4.5125e-06 2.25625e-06 2.25625e-06"/>
        <body name="ring1" quat="0.5877852522924731 0.8090169943749475 0.0 0.0">
          <joint name="ring1_twist" type="hinge" axis="1 0 0" damping="0.0"/>
          <inertial pos="0 0 0" mass="0.02" diaginertia="3.0727922061357855e-05 1.5363961030678927e-05 1.5363961030678927e-05"/>
          <geom type="cylinder" size="0.039196888946291294 0.0008" euler="0 1.5707963 0" contype="0" conaffinity="0" rgba="0.85 0.55 0.2 0.6" mass="0"/>
          <site name="v1_0" pos="0 0.039196888946291294 0.0"/>
          <site name="v1_1" pos="0 0.027716385975338605 0.027716385975338598"/>
          <site name="v1_2" pos="0 2.400117229230495e-18 0.039196888946291294"/>
          <site name="v1_3" pos="0 -0.027716385975338598 0.027716385975338605"/>
          <site name="v1_4" pos="0 -0.039196888946291294 4.80023445846099e-18"/>
          <site name="v1_5" pos="0 -0.027716385975338608 -0.027716385975338598"/>
          <site name="v1_6" pos="0 -7.200351687691485e-18 -0.039196888946291294"/>
          <site name="v1_7" pos="0 0.027716385975338594 -0.027716385975338608"/>
        </body>
        <body name="anchor2" pos="0.036748487549547196 0 0">
          <joint name="seg1_length" type="slide" axis="1 0 0" range="-0.03274848754954719 0.033209579775810474" solreflimit="0.001 1"/>
          <inertial pos="0 0 0" mass="0.002" diaginertia="4.5125e-06 2.25625e-06 2.25625e-06"/>
          <body name="ring2" quat="0.8910065241883679 0.45399049973954675 0.0 0.0">
            <joint name="ring2_twist" type="hinge" axis="1 0 0" damping="0.0"/>
            <inertial pos="0 0 0" mass="0.02" diaginertia="3.0727922061357855e-05 1.5363961030678927e-05 1.5363961030678927e-05"/>
            <geom type="cylinder" size="0.039196888946291294 0.0008" euler="0 1.5707963 0" contype="0" conaffinity="0" rgba="0.85 0.55 0.2 0.6" mass="0"/>
            <site name="v2_0" pos="0 0.039196888946291294 0.0"/>
            <site name="v2_1" pos="0 0.027716385975338605 0.027716385975338598"/>
            <site name="v2_2" pos="0 2.400117229230495e-18 0.039196888946291294"/>
            <site name="v2_3" pos="0 -0.027716385975338598 0.027716385975338605"/>
            <site name="v2_4" pos="0 -0.039196888946291294 4.80023445846099e-18"/>
            <site name="v2_5" pos="0 -0.027716385975338608 -0.027716385975338598"/>
            <site name="v2_6" pos="0 -7.200351687691485e-18 -0.039196888946291294"/>
            <site name="v2_7" pos="0 0.027716385975338594 -0.027716385975338608"/>
          </body>
          <body name="pad2_0_body" pos="0 0.030789250493013814 0.03078925049301381" gravcomp="1">
            <joint name="pad2_0" type="slide" axis="0 0.7071067811865476 0.7071067811865475" damping="0.05"/>
            <geom name="pad2_0" type="sphere" size="0.003" mass="0.002" friction="1.0 0.005 0.0001" contype="0" conaffinity="0" condim="3" rgba="0.2 0.7 0.3 1"/>
            <site name="pad2_0" type="sphere" size="0.0039000000000000003" rgba="0 0 0 0"/>
          </body>
          <body name="pad2_1_body" pos="0 -0.03078925049301381 0.030789250493013814" gravcomp="1">
            <joint name="pad2_1" type="slide" axis="0 -0.7071067811865475 0.7071067811865476" damping="0.05"/>
            <geom name="pad2_1" type="sphere" size="0.003" mass="0.002" friction="1.0 0.005 0.0001" contype="0" conaffinity="0" condim="3" rgba="0.2 0.7 0.3 1"/>
            <site name="pad2_1" type="sphere" size="0.0039000000000000003" rgba="0 0 0 0"/>
          </body>
          <body name="pad2_2_body" pos="0 -0.03078925049301382 -0.03078925049301381" gravcomp="1">
            <joint name="pad2_2" type="slide" axis="0 -0.7071067811865477 -0.7071067811865475" damping="0.05"/>
            <geom name="pad2_2" type="sphere" size="0.003" mass="0.002" friction="1.0 0.005 0.0001" contype="0" conaffinity="0" condim="3" rgba="0.2 0.7 0.3 1"/>
            <site name="pad2_2" type="sphere" size="0.0039000000000000003" rgba="0 0 0 0"/>
          </body>
          <body name="pad2_3_body" pos="0 0.030789250493013804 -0.03078925049301382" gravcomp="1">
            <joint name="pad2_3" type="slide" axis="0 0.7071067811865474 -0.7071067811865477" damping="0.05"/>
            <geom name="pad2_3" type="sphere" size="0.003" mass="0.002" friction="1.0 0.005 0.0001" contype="0" conaffinity="0" condim="3" rgba="0.2 0.7 0.3 1"/>
            <site name="pad2_3" type="sphere" size="0.0039000000000000003" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="mountain0_0" stiffness="2354.4163052526333" springlength="0.06517159824658766" rgba="0.8 0.1 0.1 1">
      <site site="v0_0"/><site site="v1_0"/></spatial>
    <spatial name="mountain0_1" rgba="0.8 0.1 0.1 1">
      <site site="v0_1"/><site site="v1_1"/></spatial>
    <spatial name="mountain0_2" rgba="0.8 0.1 0.1 1">
      <site site="v0_2"/><site site="v1_2"/></spatial>
    <spatial name="mountain0_3" rgba="0.8 0.1 0.1 1">
      <site site="v0_3"/><site site="v1_3"/></spatial>
    <spatial name="mountain0_4" rgba="0.8 0.1 0.1 1">
      <site site="v0_4"/><site site="v1_4"/></spatial>
    <spatial name="mountain0_5" rgba="0.8 0.1 0.1 1">
      <site site="v0_5"/><site site="v1_5"/></spatial>
    <spatial name="mountain0_6" rgba="0.8 0.1 0.1 1">
      <site site="v0_6"/><site site="v1_6"/></spatial>
    <spatial name="mountain0_7" rgba="0.8 0.1 0.1 1">
      <site site="v0_7"/><site site="v1_7"/></spatial>
    <spatial name="valley0_0" rgba="0.1 0.2 0.8 1">
      <site site="v0_0"/><site site="v1_1"/></spatial>
    <spatial name="valley0_1" rgba="0.1 0.2 0.8 1">
      <site site="v0_1"/><site site="v1_2"/></spatial>
    <spatial name="valley0_2" rgba="0.1 0.2 0.8 1">
      <site site="v0_2"/><site site="v1_3"/></spatial>
    <spatial name="valley0_3" rgba="0.1 0.2 0.8 1">
      <site site="v0_3"/><site site="v1_4"/></spatial>
    <spatial name="valley0_4" rgba="0.1 0.2 0.8 1">
      <site site="v0_4"/><site site="v1_5"/></spatial>
    <spatial name="valley0_5" rgba="0.1 0.2 0.8 1">
      <site site="v0_5"/><site site="v1_6"/></spatial>
    <spatial name="valley0_6" rgba="0.1 0.2 0.8 1">
      <site site="v0_6"/><site site="v1_7"/></spatial>
    <spatial name="valley0_7" rgba="0.1 0.2 0.8 1">
      <site site="v0_7"/><site site="v1_0"/></spatial>
    <spatial name="mountain1_0" stiffness="3821.020932261958" springlength="0.051157615280514615" rgba="0.8 0.1 0.1 1">
      <site site="v1_0"/><site site="v2_0"/></spatial>
    <spatial name="mountain1_1" rgba="0.8 0.1 0.1 1">
      <site site="v1_1"/><site site="v2_1"/></spatial>
    <spatial name="mountain1_2" rgba="0.8 0.1 0.1 1">
      <site site="v1_2"/><site site="v2_2"/></spatial>
    <spatial name="mountain1_3" rgba="0.8 0.1 0.1 1">
      <site site="v1_3"/><site site="v2_3"/></spatial>
    <spatial name="mountain1_4" rgba="0.8 0.1 0.1 1">
      <site site="v1_4"/><site site="v2_4"/></spatial>
    <spatial name="mountain1_5" rgba="0.8 0.1 0.1 1">
      <site site="v1_5"/><site site="v2_5"/></spatial>
    <spatial name="mountain1_6" rgba="0.8 0.1 0.1 1">
      <site site="v1_6"/><site site="v2_6"/></spatial>
    <spatial name="mountain1_7" rgba="0.8 0.1 0.1 1">
      <site site="v1_7"/><site site="v2_7"/></spatial>
    <spatial name="valley1_0" rgba="0.1 0.2 0.8 1">
      <site site="v1_1"/><site site="v2_0"/></spatial>
    <spatial name="valley1_1" rgba="0.1 0.2 0.8 1">
      <site site="v1_2"/><site site="v2_1"/></spatial>
    <spatial name="valley1_2" rgba="0.1 0.2 0.8 1">
      <site site="v1_3"/><site site="v2_2"/></spatial>
    <spatial name="valley1_3" rgba="0.1 0.2 0.8 1">
      <site site="v1_4"/><site site="v2_3"/></spatial>
    <spatial name="valley1_4" rgba="0.1 0.2 0.8 1">
      <site site="v1_5"/><site site="v2_4"/></spatial>
    <spatial name="valley1_5" rgba="0.1 0.2 0.8 1">
      <site site="v1_6"/><site site="v2_5"/></spatial>
    <spatial name="valley1_6" rgba="0.1 0.2 0.8 1">
      <site site="v1_7"/><site site="v2_6"/></spatial>
    <spatial name="valley1_7" rgba="0.1 0.2 0.8 1">
      <site site="v1_0"/><site site="v2_7"/></spatial>
    <fixed name="total_length">
      <joint joint="seg0_length" coef="1"/>
      <joint joint="seg1_length" coef="1"/>
    </fixed>
    <fixed name="twist0" damping="0.0007681980515339464">
      <joint joint="ring1_twist" coef="1"/><joint joint="ring0_twist" coef="-1"/>
    </fixed>
    <fixed name="twist1" damping="0.0007681980515339464">
      <joint joint="ring2_twist" coef="1"/><joint joint="ring1_twist" coef="-1"/>
    </fixed>
    <fixed name="deploy0_0" stiffness="1000.0" damping="2.8284271247461903" springlength="0">
      <joint joint="pad0_0" coef="1"/><joint joint="seg0_length" coef="0.05"/>
    </fixed>
    <fixed name="deploy0_1" stiffness="1000.0" damping="2.8284271247461903" springlength="0">
      <joint joint="pad0_1" coef="1"/><joint joint="seg0_length" coef="0.05"/>
    </fixed>
    <fixed name="deploy0_2" stiffness="1000.0" damping="2.8284271247461903" springlength="0">
      <joint joint="pad0_2" coef="1"/><joint joint="seg0_length" coef="0.05"/>
    </fixed>
    <fixed name="deploy0_3" stiffness="1000.0" damping="2.8284271247461903" springlength="0">
      <joint joint="pad0_3" coef="1"/><joint joint="seg0_length" coef="0.05"/>
    </fixed>
    <fixed name="deploy2_0" stiffness="1000.0" damping="2.8284271247461903" springlength="0">
      <joint joint="pad2_0" coef="1"/><joint joint="seg1_length" coef="0.05"/>
    </fixed>
    <fixed name="deploy2_1" stiffness="1000.0" damping="2.8284271247461903" springlength="0">
      <joint joint="pad2_1" coef="1"/><joint joint="seg1_length" coef="0.05"/>
    </fixed>
    <fixed name="deploy2_2" stiffness="1000.0" damping="2.8284271247461903" springlength="0">
      <joint joint="pad2_2" coef="1"/><joint joint="seg1_length" coef="0.05"/>
    </fixed>
    <fixed name="deploy2_3" stiffness="1000.0" damping="2.8284271247461903" springlength="0">
      <joint joint="pad2_3" coef="1"/><joint joint="seg1_length" coef="0.05"/>
    </fixed>
  </tendon>
  <equality>
    <tendon tendon1="valley0_0" solref="0.002 1"/>
    <tendon tendon1="valley1_0" solref="0.002 1"/>
  </equality>
  <contact>
    <pair geom1="pad0_0" geom2="wall0" condim="3" friction="1.0 1.0 0.005 0.0001 0.0001"/>
    <pair geom1="pad0_1" geom2="wall1" condim="3" friction="1.0 1.0 0.005 0.0001 0.0001"/>
    <pair geom1="pad0_2" geom2="wall2" condim="3" friction="1.0 1.0 0.005 0.0001 0.0001"/>
    <pair geom1="pad0_3" geom2="wall3" condim="3" friction="1.0 1.0 0.005 0.0001 0.0001"/>
    <pair geom1="pad2_0" geom2="wall0" condim="3" friction="1.0 1.0 0.005 0.0001 0.0001"/>
    <pair geom1="pad2_1" geom2="wall1" condim="3" friction="1.0 1.0 0.005 0.0001 0.0001"/>
    <pair geom1="pad2_2" geom2="wall2" condim="3" friction="1.0 1.0 0.005 0.0001 0.0001"/>
    <pair geom1="pad2_3" geom2="wall3" condim="3" friction="1.0 1.0 0.005 0.0001 0.0001"/>
  </contact>
  <actuator>
    <position name="total_length" tendon="total_length" kp="3000.0" kv="30.0" ctrlrange="-0.05 0.08"/>
  </actuator>
  <sensor>
    <jointpos name="seg0_length" joint="seg0_length"/>
    <jointpos name="seg1_length" joint="seg1_length"/>
    <jointpos name="tail_x" joint="ring0_x"/>
    <touch name="pad0_0" site="pad0_0"/>
    <touch name="pad0_1" site="pad0_1"/>
    <touch name="pad0_2" site="pad0_2"/>
    <touch name="pad0_3" site="pad0_3"/>
    <touch name="pad2_0" site="pad2_0"/>
    <touch name="pad2_1" site="pad2_1"/>
    <touch name="pad2_2" site="pad2_2"/>
    <touch name="pad2_3" site="pad2_3"/>
  </sensor>
</mujoco>
