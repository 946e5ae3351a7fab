<mujoco model="compliant_module">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" integrator="implicitfast" gravity="0.0 0.0 -9.81" noslip_iterations="20">
    <flag contact="enable" energy="enable"/>
  </option>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="0" offsamples="0"/></visual>
  <default>
    <joint damping="0.3" armature="1e-6"/>
    <geom contype="0" conaffinity="0" mass="0"/>
  </default>
  <worldbody>
    <light pos="0 0 1" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="plane" size="2 0.5 0.1" condim="1" friction="1.0 0.005 0.0001" contype="0" conaffinity="1" rgba="0.8 0.85 0.9 1"/>
    <body name="tail" pos="0 0 0.031">
      <joint name="root_x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="root_z" type="slide" axis="0 0 1" damping="0"/>
      <inertial pos="0 0 0" mass="0.005" diaginertia="5.000000000000001e-07 5.000000000000001e-07 5.000000000000001e-07"/>
      <geom type="box" size="0.004 0.03 0.004" rgba="0.2 0.6 0.3 1"/>
      <geom name="skid_tail" type="sphere" size="0.004" pos="0 0 -0.026" condim="1" contype="1" conaffinity="0" mass="0" rgba="0.5 0.5 0.5 1"/>
      <body name="pad_inner1" pos="0 0 -0.0278984924797627" gravcomp="1">
        <joint name="pad_inner1" type="slide" axis="0 0 1" damping="0.5"/>
        <geom name="pad_inner1" type="sphere" size="0.004" mass="0.001" friction="1.0 0.005 0.0001" condim="3" contype="1" conaffinity="0" rgba="0.9 0.3 0.6 1"/>
        <site name="pad_inner1" type="sphere" size="0.005200000000000001" rgba="0 0 0 0"/>
      </body>
      <body name="outer_l2" pos="0 0.02 0.0" quat="-0.4356047303733052 0.0 0.0 0.9001380554539399">
        <joint name="outer_N1" type="hinge" axis="0 0 1" stiffness="0.0" springref="0.1469873719481205" damping="3e-05"/>
        <inertial pos="0 -0.016 0" mass="0.0005" diaginertia="4.266666666666667e-08 4.2666666666666674e-11 4.266666666666667e-08"/>
        <geom type="capsule" fromto="0 0 0 0 -0.032 0" size="0.0015" rgba="0.3 0.3 0.8 1"/>
      </body>
      <body name="inner1_l2" pos="0 0.02 0.01" quat="-0.5332067227973877 0.0 0.0 0.8459849825875574">
        <joint name="inner1_N1" type="hinge" axis="0 0 1" stiffness="0.0" springref="-0.076365807556809" damping="3e-05"/>
        <inertial pos="0 -0.01 0" mass="0.0005" diaginertia="1.6666666666666667e-08 1.6666666666666667e-11 1.6666666666666667e-08"/>
        <geom type="capsule" fromto="0 0 0 0 -0.02 0" size="0.0015" rgba="0.3 0.3 0.8 1"/>
      </body>
      <body name="mid" pos="0.021015075202373015 0 0">
        <joint name="inner1_length" type="slide" axis="1 0 0" range="-0.0006150752023730138 0.038584924797626985" solreflimit="0.002 1"/>
        <inertial pos="0 0 0" mass="0.005" diaginertia="5.000000000000001e-07 5.000000000000001e-07 5.000000000000001e-07"/>
        <geom type="box" size="0.003 0.02 0.003" pos="0 0.02 0.01" rgba="0.2 0.6 0.3 1"/>
        <body name="pad_inner2" pos="0 0 -0.027898492479661054" gravcomp="1">
          <joint name="pad_inner2" type="slide" axis="0 0 1" damping="0.5"/>
          <geom name="pad_inner2" type="sphere" size="0.004" mass="0.001" friction="1.0 0.005 0.0001" condim="3" contype="1" conaffinity="0" rgba="0.9 0.3 0.6 1"/>
          <site name="pad_inner2" type="sphere" size="0.005200000000000001" rgba="0 0 0 0"/>
        </body>
        <body name="inner1_l3" pos="0 0.02 0.01" quat="0.7796443390301984 0.0 0.0 0.6262225679566054">
          <joint name="inner1_N3" type="hinge" axis="0 0 1" stiffness="0.1" springref="-0.03474005467558028" damping="3e-05"/>
          <inertial pos="0 0.02 0" mass="0.0005" diaginertia="6.666666666666667e-08 6.666666666666667e-11 6.666666666666667e-08"/>
          <geom type="capsule" fromto="0 0 0 0 0.04 0" size="0.0012" rgba="0.8 0.4 0.2 1"/>
        </body>
        <body name="inner2_l2" pos="0 0.02 0.01" quat="-0.5332067227047667 0.0 0.0 0.8459849826459345">
          <joint name="inner2_N1" type="hinge" axis="0 0 1" stiffness="0.0" springref="-0.07636580733784282" damping="3e-05"/>
          <inertial pos="0 -0.01 0" mass="0.0005" diaginertia="1.6666666666666667e-08 1.6666666666666667e-11 1.6666666666666667e-08"/>
          <geom type="capsule" fromto="0 0 0 0 -0.02 0" size="0.0015" rgba="0.3 0.3 0.8 1"/>
        </body>
      </body>
      <body name="segI_end" pos="0.042030150405762474 0 0">
        <joint name="segI_length" type="slide" axis="1 0 0" range="-0.003390150405762467 0.05932984959423753" solreflimit="0.002 1"/>
        <inertial pos="0 0 0" mass="0.005" diaginertia="5.000000000000001e-07 5.000000000000001e-07 5.000000000000001e-07"/>
        <geom type="box" size="0.004 0.03 0.004" rgba="0.2 0.6 0.3 1"/>
        <body name="outer_l3" pos="0 0.02 0.0" quat="0.801141619405394 0.0 0.0 0.5984748162257981">
          <joint name="outer_N3" type="hinge" axis="0 0 1" stiffness="0.2" springref="0.05748645961344945" damping="3e-05"/>
          <inertial pos="0 0.035 0" mass="0.0005" diaginertia="2.041666666666667e-07 2.0416666666666669e-10 2.041666666666667e-07"/>
          <geom type="capsule" fromto="0 0 0 0 0.07 0" size="0.0012" rgba="0.8 0.4 0.2 1"/>
        </body>
        <body name="inner2_l3" pos="0 0.02 0.01" quat="0.7796443390618706 0.0 0.0 0.6262225679171736">
          <joint name="inner2_N3" type="hinge" axis="0 0 1" stiffness="0.1" springref="-0.03474005457442697" damping="3e-05"/>
          <inertial pos="0 0.02 0" mass="0.0005" diaginertia="6.666666666666667e-08 6.666666666666667e-11 6.666666666666667e-08"/>
          <geom type="capsule" fromto="0 0 0 0 0.04 0" size="0.0012" rgba="0.8 0.4 0.2 1"/>
        </body>
        <body name="segII_l2" pos="0 0.02 0.0" quat="-0.5005237651869584 0.0 0.0 0.8657227965596554">
          <joint name="segII_N1" type="hinge" axis="0 0 1" stiffness="0.0" springref="8.881784197001252e-16" damping="3e-05"/>
          <inertial pos="0 -0.01 0" mass="0.0005" diaginertia="1.6666666666666667e-08 1.6666666666666667e-11 1.6666666666666667e-08"/>
          <geom type="capsule" fromto="0 0 0 0 -0.02 0" size="0.0015" rgba="0.3 0.3 0.8 1"/>
        </body>
        <body name="head" pos="0.05800941878315556 0 0">
          <joint name="segII_length" type="slide" axis="1 0 0" range="-0.0016094187831555695 0.03759058121684444" solreflimit="0.002 1"/>
          <inertial pos="0 0 0" mass="0.005" diaginertia="5.000000000000001e-07 5.000000000000001e-07 5.000000000000001e-07"/>
          <geom type="box" size="0.004 0.03 0.004" rgba="0.2 0.6 0.3 1"/>
          <geom name="skid_head" type="sphere" size="0.004" pos="0 0 -0.026" condim="1" contype="1" conaffinity="0" mass="0" rgba="0.5 0.5 0.5 1"/>
          <body name="pad_segII" pos="0 0 -0.03109717436505333" gravcomp="1">
            <joint name="pad_segII" type="slide" axis="0 0 1" damping="0.5"/>
            <geom name="pad_segII" type="sphere" size="0.004" mass="0.001" friction="1.0 0.005 0.0001" condim="3" contype="1" conaffinity="0" rgba="0.9 0.3 0.6 1"/>
            <site name="pad_segII" type="sphere" size="0.005200000000000001" rgba="0 0 0 0"/>
          </body>
          <body name="segII_l3" pos="0 0.02 0.0" quat="0.7520981109856455 0.0 0.0 0.6590511599654639">
            <joint name="segII_N3" type="hinge" axis="0 0 1" stiffness="0.55" springref="0.0" damping="3e-05"/>
            <inertial pos="0 0.038 0" mass="0.0005" diaginertia="2.406666666666667e-07 2.4066666666666666e-10 2.406666666666667e-07"/>
            <geom type="capsule" fromto="0 0 0 0 0.076 0" size="0.0012" rgba="0.8 0.4 0.2 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="total_length"><joint joint="segI_length" coef="1"/><joint joint="segII_length" coef="1"/></fixed>
    <fixed name="inner2_length" range="-0.0006150752033894577 0.03858492479661054" solreflimit="0.002 1"><joint joint="segI_length" coef="1"/><joint joint="inner1_length" coef="-1"/></fixed>
    <fixed name="inner1_length"><joint joint="inner1_length" coef="1"/></fixed>
    <fixed name="segII_length"><joint joint="segII_length" coef="1"/></fixed>
    <fixed name="pad_inner1"><joint joint="pad_inner1" coef="1"/></fixed>
    <fixed name="pad_inner2"><joint joint="pad_inner2" coef="1"/></fixed>
    <fixed name="pad_segII"><joint joint="pad_segII" coef="1"/></fixed>
  </tendon>
  <equality>
    <connect name="outer_N2" body1="outer_l2" body2="outer_l3" anchor="0 -0.032 0" solref="0.002 1.0"/>
    <connect name="inner1_N2" body1="inner1_l2" body2="inner1_l3" anchor="0 -0.02 0" solref="0.002 1.0"/>
    <connect name="inner2_N2" body1="inner2_l2" body2="inner2_l3" anchor="0 -0.02 0" solref="0.002 1.0"/>
    <connect name="segII_N2" body1="segII_l2" body2="segII_l3" anchor="0 -0.02 0" solref="0.002 1.0"/>
    <tendon tendon1="pad_inner1" tendon2="inner1_length" polycoef="0 0.1 0 0 0" solref="0.004 1"/>
    <tendon tendon1="pad_inner2" tendon2="inner2_length" polycoef="0 0.1 0 0 0" solref="0.004 1"/>
    <tendon tendon1="pad_segII" tendon2="segII_length" polycoef="0 0.3 0 0 0" solref="0.004 1"/>
  </equality>
  <actuator>
    <position name="total_length" tendon="total_length" kp="5000.0" kv="20.0"/>
  </actuator>
  <sensor>
    <touch name="pad_inner1" site="pad_inner1"/>
    <touch name="pad_inner2" site="pad_inner2"/>
    <touch name="pad_segII" site="pad_segII"/>
  </sensor>
</mujoco>
