<mujoco model="miura_crawler_3x9">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="Euler" gravity="0 0 -0.009810000000000001">
    <flag contact="enable" constraint="enable" gravity="enable" sensor="enable" equality="enable" frictionloss="disable" limit="disable" actuation="disable" damper="disable" autoreset="disable" island="disable"/>
  </option>
  <statistic extent="0.07443674399560932" center="0.015356668125637442 0.03660476368540779 0.003743357079937034"/>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="0" offsamples="0"/></visual>
  <extension>
    <plugin plugin="origami.lattice">
      <instance name="lattice">
        <config key="nnode" value="63"/>
        <config key="node_body0" value="1"/>
        <config key="bars" value="0 1 0.01 0.1 1 2 0.01 0.1 0 3 0.011 0.1 0 4 0.019037155095524082 0.1 1 4 0.010999999999999998 0.1 2 4 0.019037155095524082 0.1 3 4 0.009999999999999998 0.1 2 5 0.011 0.1 4 5 0.009999999999999998 0.1 3 6 0.011 0.1 3 7 0.019037155095524085 0.1 4 7 0.011000000000000001 0.1 5 7 0.019037155095524085 0.1 6 7 0.01 0.1 5 8 0.011 0.1 7 8 0.01 0.1 2 9 0.01 0.1 9 11 0.01 0.1 10 11 0.01 0.1 10 12 0.01 0.1 2 13 0.019037155095524082 0.1 5 13 0.009999999999999998 0.1 9 13 0.010999999999999998 0.1 11 13 0.019037155095524082 0.1 10 14 0.010999999999999998 0.1 11 14 0.019037155095524082 0.1 12 14 0.019037155095524082 0.1 11 15 0.011 0.1 13 15 0.009999999999999998 0.1 14 15 0.009999999999999998 0.1 12 16 0.011 0.1 14 16 0.01 0.1 5 17 0.019037155095524085 0.1 8 17 0.010000000000000002 0.1 13 17 0.011000000000000001 0.1 15 17 0.019037155095524085 0.1 14 18 0.011000000000000001 0.1 15 18 0.019037155095524085 0.1 16 18 0.019037155095524085 0.1 15 19 0.011 0.1 17 19 0.01 0.1 18 19 0.01 0.1 16 20 0.011 0.1 18 20 0.010000000000000002 0.1 6 21 0.011 0.1 21 22 0.011 0.1 6 23 0.019037155095524082 0.1 7 23 0.010999999999999996 0.1 8 23 0.019037155095524082 0.1 21 23 0.009999999999999998 0.1 21 24 0.019037155095524085 0.1 22 24 0.01 0.1 23 24 0.011000000000000001 0.1 8 25 0.011 0.1 23 25 0.009999999999999998 0.1 24 25 0.019037155095524085 0.1 24 26 0.01 0.1 25 26 0.011 0.1 8 27 0.019037155095524082 0.1 17 27 0.010999999999999996 0.1 19 27 0.019037155095524082 0.1 25 27 0.009999999999999998 0.1 18 28 0.010999999999999996 0.1 19 28 0.019037155095524082 0.1 20 28 0.019037155095524082 0.1 19 29 0.011 0.1 27 29 0.009999999999999998 0.1 28 29 0.009999999999999998 0.1 20 30 0.011 0.1 28 30 0.01 0.1 25 31 0.019037155095524085 0.1 26 31 0.010000000000000002 0.1 27 31 0.011000000000000001 0.1 29 31 0.019037155095524085 0.1 28 32 0.011000000000000001 0.1 29 32 0.019037155095524085 0.1 30 32 0.019037155095524085 0.1 29 33 0.011 0.1 31 33 0.01 0.1 32 33 0.01 0.1 30 34 0.011 0.1 32 34 0.010000000000000002 0.1 22 35 0.011000000000000001 0.1 35 36 0.010999999999999996 0.1 22 37 0.01903715509552409 0.1 24 37 0.011000000000000001 0.1 26 37 0.01903715509552409 0.1 35 37 0.01 0.1 35 38 0.019037155095524082 0.1 36 38 0.01 0.1 37 38 0.010999999999999996 0.1 26 39 0.011000000000000001 0.1 37 39 0.01 0.1 38 39 0.019037155095524082 0.1 38 40 0.01 0.1 39 40 0.010999999999999996 0.1 26 41 0.01903715509552409 0.1 31 41 0.011000000000000001 0.1 33 41 0.01903715509552409 0.1 39 41 0.010000000000000002 0.1 32 42 0.011000000000000001 0.1 33 42 0.01903715509552409 0.1 34 42 0.01903715509552409 0.1 33 43 0.011000000000000001 0.1 41 43 0.01 0.1 42 43 0.01 0.1 34 44 0.011000000000000001 0.1 42 44 0.010000000000000002 0.1 39 45 0.019037155095524082 0.1 40 45 0.010000000000000002 0.1 41 45 0.010999999999999996 0.1 43 45 0.019037155095524082 0.1 42 46 0.010999999999999996 0.1 43 46 0.019037155095524082 0.1 44 46 0.019037155095524082 0.1 43 47 0.010999999999999996 0.1 45 47 0.01 0.1 46 47 0.01 0.1 44 48 0.010999999999999996 0.1 46 48 0.010000000000000002 0.1 36 49 0.010999999999999996 0.1 49 50 0.011000000000000001 0.1 36 51 0.019037155095524082 0.1 38 51 0.010999999999999996 0.1 40 51 0.019037155095524082 0.1 49 51 0.01 0.1 49 52 0.01903715509552409 0.1 50 52 0.01 0.1 51 52 0.011000000000000001 0.1 40 53 0.010999999999999996 0.1 51 53 0.01 0.1 52 53 0.01903715509552409 0.1 52 54 0.01 0.1 53 54 0.011000000000000001 0.1 40 55 0.019037155095524082 0.1 45 55 0.010999999999999996 0.1 47 55 0.019037155095524082 0.1 53 55 0.010000000000000002 0.1 46 56 0.010999999999999996 0.1 47 56 0.019037155095524082 0.1 48 56 0.019037155095524082 0.1 47 57 0.010999999999999996 0.1 55 57 0.01 0.1 56 57 0.01 0.1 48 58 0.010999999999999996 0.1 56 58 0.010000000000000002 0.1 53 59 0.01903715509552409 0.1 54 59 0.010000000000000002 0.1 55 59 0.011000000000000001 0.1 57 59 0.01903715509552409 0.1 56 60 0.011000000000000001 0.1 57 60 0.01903715509552409 0.1 58 60 0.01903715509552409 0.1 57 61 0.011000000000000001 0.1 59 61 0.01 0.1 60 61 0.01 0.1 58 62 0.011000000000000001 0.1 60 62 0.010000000000000002 0.1"/>
        <config key="hinges" value="3 0 4 1 0.01 0.019037155095524082 3.141592653589793 -1 0 0 1 4 2 0.00032029603522411987 0.010999999999999998 1.463636782544061 -1 0 1 2 4 5 0.01 0.019037155095524082 3.141592653589793 -1 0 7 3 4 0 0.001 0.009999999999999998 5.235987755982988 0 0.8471975511965983 4 2 5 13 2.528189434841637e-05 0.011 4.819548524635525 -1 0 7 4 5 2 0.001 0.009999999999999998 5.235987755982988 0 0.8471975511965983 6 3 7 4 0.01 0.019037155095524085 3.1415926535897936 -1 0 3 4 7 5 0.0004075687684041349 0.011000000000000001 4.8195485246355245 -1 0 4 5 7 8 0.01 0.019037155095524085 3.1415926535897936 -1 0 23 6 7 3 0.00045681401075247226 0.01 1.0471975511965979 -1 0 7 5 8 17 0.000305284709004754 0.011 1.4636367825440608 -1 0 23 7 8 5 0.0003661007976870792 0.01 1.0471975511965979 -1 0 5 2 13 9 0.01 0.019037155095524082 3.141592653589793 -1 0 17 5 13 2 0.00027409437077538436 0.009999999999999998 5.235987755982988 -1 0 2 9 13 11 0.004678608497749453 0.010999999999999998 1.463636782544061 -1 0 9 11 13 15 0.01 0.019037155095524082 3.141592653589793 -1 0 11 10 14 12 0.0004088475092901584 0.010999999999999998 1.4636367825440613 -1 0 15 11 14 10 0.01 0.019037155095524082 3.141592653589793 -1 0 10 12 14 16 0.01 0.019037155095524082 3.141592653589793 -1 0 13 11 15 14 6.355557584223308e-06 0.011 4.819548524635525 -1 0 17 13 15 11 0.00042941511691084683 0.009999999999999998 5.235987755982988 -1 0 11 14 15 18 0.001 0.009999999999999998 5.235987755982988 1 0.8471975511965983 18 14 16 12 0.001 0.01 5.235987755982988 1 0.8471975511965983 8 5 17 13 0.01 0.019037155095524085 3.1415926535897936 -1 0 27 8 17 5 9.194953219826672e-05 0.010000000000000002 1.0471975511965979 -1 0 5 13 17 15 0.004322735665631939 0.011000000000000001 4.8195485246355245 -1 0 13 15 17 19 0.01 0.019037155095524085 3.1415926535897936 -1 0 15 14 18 16 0.0002730233040233004 0.011000000000000001 4.8195485246355245 -1 0 19 15 18 14 0.01 0.019037155095524085 3.1415926535897936 -1 0 14 16 18 20 0.01 0.019037155095524085 3.1415926535897936 -1 0 17 15 19 18 0.00015335738581600546 0.011 1.4636367825440606 -1 0 27 17 19 15 0.00021423017449284093 0.01 1.0471975511965979 -1 0 15 18 19 28 1.9018237217004167e-05 0.01 1.0471975511965979 -1 0 28 18 20 16 6.652022186728415e-05 0.010000000000000002 1.0471975511965979 -1 0 21 6 23 7 0.01 0.019037155095524082 3.141592653589793 -1 0 6 7 23 8 0.000336959085273347 0.010999999999999996 1.4636367825440606 -1 0 7 8 23 25 0.01 0.019037155095524082 3.141592653589793 -1 0 24 21 23 6 0.001 0.009999999999999998 5.235987755982988 2 0.8471975511965983 22 21 24 23 0.01 0.019037155095524085 3.1415926535897936 -1 0 37 22 24 21 0.00030961563018322067 0.01 1.0471975511965983 -1 0 21 23 24 25 0.0001949203893596323 0.011000000000000001 4.8195485246355245 -1 0 23 8 25 27 0.0004986189182156595 0.011 4.819548524635525 -1 0 24 23 25 8 0.001 0.009999999999999998 5.235987755982988 2 0.8471975511965983 26 24 25 23 0.01 0.019037155095524085 3.1415926535897936 -1 0 37 24 26 25 0.00034434328231794386 0.01 1.0471975511965983 -1 0 24 25 26 31 0.0003269773417525691 0.011 1.4636367825440608 -1 0 25 8 27 17 0.01 0.019037155095524082 3.141592653589793 -1 0 8 17 27 19 0.0034578113163261535 0.010999999999999996 1.4636367825440606 -1 0 17 19 27 29 0.01 0.019037155095524082 3.141592653589793 -1 0 31 25 27 8 0.00019751610486965637 0.009999999999999998 5.235987755982988 -1 0 19 18 28 20 7.187276998609355e-05 0.010999999999999996 1.4636367825440608 -1 0 29 19 28 18 0.01 0.019037155095524082 3.141592653589793 -1 0 18 20 28 30 0.01 0.019037155095524082 3.1415926535897936 -1 0 27 19 29 28 0.00036213672839607045 0.011 4.819548524635525 -1 0 31 27 29 19 0.00026505038962548435 0.009999999999999998 5.235987755982988 -1 0 19 28 29 32 0.001 0.009999999999999998 5.235987755982988 3 0.8471975511965983 32 28 30 20 0.001 0.01 5.235987755982988 3 0.8471975511965983 26 25 31 27 0.01 0.019037155095524085 3.1415926535897936 -1 0 41 26 31 25 0.00044529647800275514 0.010000000000000002 1.0471975511965983 -1 0 25 27 31 29 0.004673515403983436 0.011000000000000001 4.8195485246355245 -1 0 27 29 31 33 0.01 0.019037155095524085 3.1415926535897936 -1 0 29 28 32 30 0.00018210862237098976 0.011000000000000001 4.8195485246355245 -1 0 33 29 32 28 0.01 0.019037155095524085 3.1415926535897936 -1 0 28 30 32 34 0.01 0.019037155095524085 3.1415926535897936 -1 0 31 29 33 32 0.00028790726621123167 0.011 1.4636367825440606 -1 0 41 31 33 29 0.0001643253485825914 0.01 1.0471975511965979 -1 0 29 32 33 42 0.0002991785149488499 0.01 1.0471975511965979 -1 0 42 32 34 30 0.00017226605662603098 0.010000000000000002 1.0471975511965983 -1 0 35 22 37 24 0.01 0.01903715509552409 3.141592653589793 -1 0 22 24 37 26 0.00019885140526143983 0.011000000000000001 1.4636367825440613 -1 0 24 26 37 39 0.01 0.01903715509552409 3.141592653589793 -1 0 38 35 37 22 0.001 0.01 5.235987755982988 4 0.8471975511965983 36 35 38 37 0.01 0.019037155095524082 3.141592653589793 -1 0 51 36 38 35 0.00011744300879902296 0.01 1.0471975511965974 -1 0 35 37 38 39 0.000313477636619591 0.010999999999999996 4.819548524635525 -1 0 37 26 39 41 4.658759507328049e-05 0.011000000000000001 4.819548524635525 -1 0 38 37 39 26 0.001 0.01 5.235987755982988 4 0.8471975511965983 40 38 39 37 0.01 0.019037155095524082 3.141592653589793 -1 0 51 38 40 39 0.00039461366220689824 0.01 1.0471975511965974 -1 0 38 39 40 45 0.00012348787428151131 0.010999999999999996 1.4636367825440606 -1 0 39 26 41 31 0.01 0.01903715509552409 3.141592653589793 -1 0 26 31 41 33 0.004388596942512984 0.011000000000000001 1.4636367825440613 -1 0 31 33 41 43 0.01 0.01903715509552409 3.141592653589793 -1 0 45 39 41 26 3.39911772285712e-05 0.010000000000000002 5.235987755982988 -1 0 33 32 42 34 0.0001713779449701019 0.011000000000000001 1.4636367825440613 -1 0 43 33 42 32 0.01 0.01903715509552409 3.141592653589793 -1 0 32 34 42 44 0.01 0.01903715509552409 3.141592653589793 -1 0 41 33 43 42 7.938833611294534e-05 0.011000000000000001 4.819548524635525 -1 0 45 41 43 33 0.00022791798649139707 0.01 5.235987755982988 -1 0 33 42 43 46 0.001 0.01 5.235987755982988 5 0.8471975511965983 46 42 44 34 0.001 0.010000000000000002 5.235987755982988 5 0.8471975511965983 40 39 45 41 0.01 0.019037155095524082 3.141592653589793 -1 0 55 40 45 39 3.0750544026882756e-05 0.010000000000000002 1.0471975511965979 -1 0 39 41 45 43 0.0020525316071165647 0.010999999999999996 4.819548524635525 -1 0 41 43 45 47 0.01 0.019037155095524082 3.141592653589793 -1 0 43 42 46 44 0.0001032639570320814 0.010999999999999996 4.819548524635525 -1 0 47 43 46 42 0.01 0.019037155095524082 3.141592653589793 -1 0 42 44 46 48 0.01 0.019037155095524082 3.141592653589793 -1 0 45 43 47 46 4.992275758146534e-05 0.010999999999999996 1.4636367825440604 -1 0 55 45 47 43 0.0002922645310634911 0.01 1.0471975511965974 -1 0 43 46 47 56 0.0001528545857453667 0.01 1.0471975511965974 -1 0 56 46 48 44 0.00033763746458839787 0.010000000000000002 1.0471975511965979 -1 0 49 36 51 38 0.01 0.019037155095524082 3.141592653589793 -1 0 36 38 51 40 0.0001037601447642656 0.010999999999999996 1.4636367825440606 -1 0 38 40 51 53 0.01 0.019037155095524082 3.141592653589793 -1 0 52 49 51 36 0.001 0.01 5.235987755982988 6 0.8471975511965983 50 49 52 51 0.01 0.01903715509552409 3.141592653589793 -1 0 49 51 52 53 0.00018572953328119013 0.011000000000000001 4.819548524635525 -1 0 51 40 53 55 5.7220163387263616e-05 0.010999999999999996 4.819548524635525 -1 0 52 51 53 40 0.001 0.01 5.235987755982988 6 0.8471975511965983 54 52 53 51 0.01 0.01903715509552409 3.141592653589793 -1 0 52 53 54 59 0.0004639415037685944 0.011000000000000001 1.463636782544061 -1 0 53 40 55 45 0.01 0.019037155095524082 3.141592653589793 -1 0 40 45 55 47 0.002229866915843131 0.010999999999999996 1.4636367825440606 -1 0 45 47 55 57 0.01 0.019037155095524082 3.141592653589793 -1 0 59 53 55 40 0.0004775222943769149 0.010000000000000002 5.235987755982988 -1 0 47 46 56 48 0.00025244842777538527 0.010999999999999996 1.4636367825440608 -1 0 57 47 56 46 0.01 0.019037155095524082 3.141592653589793 -1 0 46 48 56 58 0.01 0.019037155095524082 3.141592653589793 -1 0 55 47 57 56 0.00021548816930029238 0.010999999999999996 4.819548524635525 -1 0 59 55 57 47 0.000312005658747612 0.01 5.235987755982988 -1 0 47 56 57 60 0.001 0.01 5.235987755982988 7 0.8471975511965983 60 56 58 48 0.001 0.010000000000000002 5.235987755982988 7 0.8471975511965983 54 53 59 55 0.01 0.01903715509552409 3.141592653589793 -1 0 53 55 59 57 0.002327223439580026 0.011000000000000001 4.819548524635525 -1 0 55 57 59 61 0.01 0.01903715509552409 3.141592653589793 -1 0 57 56 60 58 0.0003800757784276043 0.011000000000000001 4.819548524635525 -1 0 61 57 60 56 0.01 0.01903715509552409 3.141592653589793 -1 0 56 58 60 62 0.01 0.01903715509552409 3.141592653589793 -1 0 59 57 61 60 0.00025122423426637136 0.011000000000000001 1.4636367825440608 -1 0"/>
        <config key="zeta" value="0.2"/>
        <config key="bar_law" value="current"/>
        <config key="hinge_law" value="current"/>
        <config key="sensors" value="1 3 4 5 7 9 10 11 13 14 16 19 20 21 22 24 25 27 30 31 32 33 35 37 39 40 41 42 44 45 47 49 50 53 54 55 56 58 59 61 64 65 66 67 69 71 73 74 75 76 78 79 81 83 84 87 88 89 90 92 93 95 98 99 100 101 103 105 107 108 109 111 113 115 116 119 120 121 122 124 126 129"/>
        <config key="hinge_forces" value="on"/>
        <config key="damping_law" value="mean"/>
      </instance>
    </plugin>
  </extension>
  <custom>
    <numeric name="origami_max_strain" data="0.2"/>
    <numeric name="origami_max_excursion" data="3.141592653589793"/>
  </custom>
  <worldbody>
    <body name="node0" pos="0 0 0.0005">
      <joint name="node0_x" type="slide" axis="1 0 0"/>
      <joint name="node0_y" type="slide" axis="0 1 0"/>
      <joint name="node0_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot0" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node1" pos="0.0051188893752124815 0.008590516373556177 0.0005">
      <joint name="node1_x" type="slide" axis="1 0 0"/>
      <joint name="node1_y" type="slide" axis="0 1 0"/>
      <joint name="node1_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot1" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node2" pos="0.010237778750424963 0 0.0005">
      <joint name="node2_x" type="slide" axis="1 0 0"/>
      <joint name="node2_y" type="slide" axis="0 1 0"/>
      <joint name="node2_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot2" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node3" pos="0 0.008230778452756642 0.007797553429858321">
      <joint name="node3_x" type="slide" axis="1 0 0"/>
      <joint name="node3_y" type="slide" axis="0 1 0"/>
      <joint name="node3_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot3" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node4" pos="0.0051188893752124815 0.016821294826312817 0.007797553429858321">
      <joint name="node4_x" type="slide" axis="1 0 0"/>
      <joint name="node4_y" type="slide" axis="0 1 0"/>
      <joint name="node4_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot4" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node5" pos="0.010237778750424963 0.008230778452756642 0.007797553429858321">
      <joint name="node5_x" type="slide" axis="1 0 0"/>
      <joint name="node5_y" type="slide" axis="0 1 0"/>
      <joint name="node5_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot5" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node6" pos="0 0.016461556905513285 0.0005">
      <joint name="node6_x" type="slide" axis="1 0 0"/>
      <joint name="node6_y" type="slide" axis="0 1 0"/>
      <joint name="node6_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot6" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip6" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node7" pos="0.0051188893752124815 0.025052073279069463 0.0005">
      <joint name="node7_x" type="slide" axis="1 0 0"/>
      <joint name="node7_y" type="slide" axis="0 1 0"/>
      <joint name="node7_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot7" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip7" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node8" pos="0.010237778750424963 0.016461556905513285 0.0005">
      <joint name="node8_x" type="slide" axis="1 0 0"/>
      <joint name="node8_y" type="slide" axis="0 1 0"/>
      <joint name="node8_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot8" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip8" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node9" pos="0.015356668125637445 0.008590516373556177 0.0005">
      <joint name="node9_x" type="slide" axis="1 0 0"/>
      <joint name="node9_y" type="slide" axis="0 1 0"/>
      <joint name="node9_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot9" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node10" pos="0.025594446876062407 0.008590516373556177 0.0005">
      <joint name="node10_x" type="slide" axis="1 0 0"/>
      <joint name="node10_y" type="slide" axis="0 1 0"/>
      <joint name="node10_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot10" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node11" pos="0.020475557500849926 0 0.0005">
      <joint name="node11_x" type="slide" axis="1 0 0"/>
      <joint name="node11_y" type="slide" axis="0 1 0"/>
      <joint name="node11_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot11" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node12" pos="0.03071333625127489 0 0.0005">
      <joint name="node12_x" type="slide" axis="1 0 0"/>
      <joint name="node12_y" type="slide" axis="0 1 0"/>
      <joint name="node12_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot12" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node13" pos="0.015356668125637445 0.016821294826312817 0.007797553429858321">
      <joint name="node13_x" type="slide" axis="1 0 0"/>
      <joint name="node13_y" type="slide" axis="0 1 0"/>
      <joint name="node13_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot13" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node14" pos="0.025594446876062407 0.016821294826312817 0.007797553429858321">
      <joint name="node14_x" type="slide" axis="1 0 0"/>
      <joint name="node14_y" type="slide" axis="0 1 0"/>
      <joint name="node14_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot14" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node15" pos="0.020475557500849926 0.008230778452756642 0.007797553429858321">
      <joint name="node15_x" type="slide" axis="1 0 0"/>
      <joint name="node15_y" type="slide" axis="0 1 0"/>
      <joint name="node15_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot15" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node16" pos="0.03071333625127489 0.008230778452756642 0.007797553429858321">
      <joint name="node16_x" type="slide" axis="1 0 0"/>
      <joint name="node16_y" type="slide" axis="0 1 0"/>
      <joint name="node16_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot16" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node17" pos="0.015356668125637445 0.025052073279069463 0.0005">
      <joint name="node17_x" type="slide" axis="1 0 0"/>
      <joint name="node17_y" type="slide" axis="0 1 0"/>
      <joint name="node17_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot17" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node18" pos="0.025594446876062407 0.025052073279069463 0.0005">
      <joint name="node18_x" type="slide" axis="1 0 0"/>
      <joint name="node18_y" type="slide" axis="0 1 0"/>
      <joint name="node18_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot18" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip18" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node19" pos="0.020475557500849926 0.016461556905513285 0.0005">
      <joint name="node19_x" type="slide" axis="1 0 0"/>
      <joint name="node19_y" type="slide" axis="0 1 0"/>
      <joint name="node19_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot19" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip19" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node20" pos="0.03071333625127489 0.016461556905513285 0.0005">
      <joint name="node20_x" type="slide" axis="1 0 0"/>
      <joint name="node20_y" type="slide" axis="0 1 0"/>
      <joint name="node20_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot20" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip20" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node21" pos="0 0.024692335358269927 0.007797553429858321">
      <joint name="node21_x" type="slide" axis="1 0 0"/>
      <joint name="node21_y" type="slide" axis="0 1 0"/>
      <joint name="node21_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot21" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node22" pos="0 0.03292311381102657 0.0005">
      <joint name="node22_x" type="slide" axis="1 0 0"/>
      <joint name="node22_y" type="slide" axis="0 1 0"/>
      <joint name="node22_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot22" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip22" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node23" pos="0.0051188893752124815 0.0332828517318261 0.007797553429858321">
      <joint name="node23_x" type="slide" axis="1 0 0"/>
      <joint name="node23_y" type="slide" axis="0 1 0"/>
      <joint name="node23_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot23" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node24" pos="0.0051188893752124815 0.04151363018458275 0.0005">
      <joint name="node24_x" type="slide" axis="1 0 0"/>
      <joint name="node24_y" type="slide" axis="0 1 0"/>
      <joint name="node24_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot24" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip24" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node25" pos="0.010237778750424963 0.024692335358269927 0.007797553429858321">
      <joint name="node25_x" type="slide" axis="1 0 0"/>
      <joint name="node25_y" type="slide" axis="0 1 0"/>
      <joint name="node25_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot25" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node26" pos="0.010237778750424963 0.03292311381102657 0.0005">
      <joint name="node26_x" type="slide" axis="1 0 0"/>
      <joint name="node26_y" type="slide" axis="0 1 0"/>
      <joint name="node26_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot26" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip26" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node27" pos="0.015356668125637445 0.0332828517318261 0.007797553429858321">
      <joint name="node27_x" type="slide" axis="1 0 0"/>
      <joint name="node27_y" type="slide" axis="0 1 0"/>
      <joint name="node27_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot27" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node28" pos="0.025594446876062407 0.0332828517318261 0.007797553429858321">
      <joint name="node28_x" type="slide" axis="1 0 0"/>
      <joint name="node28_y" type="slide" axis="0 1 0"/>
      <joint name="node28_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot28" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node29" pos="0.020475557500849926 0.024692335358269927 0.007797553429858321">
      <joint name="node29_x" type="slide" axis="1 0 0"/>
      <joint name="node29_y" type="slide" axis="0 1 0"/>
      <joint name="node29_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot29" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node30" pos="0.03071333625127489 0.024692335358269927 0.007797553429858321">
      <joint name="node30_x" type="slide" axis="1 0 0"/>
      <joint name="node30_y" type="slide" axis="0 1 0"/>
      <joint name="node30_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot30" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node31" pos="0.015356668125637445 0.04151363018458275 0.0005">
      <joint name="node31_x" type="slide" axis="1 0 0"/>
      <joint name="node31_y" type="slide" axis="0 1 0"/>
      <joint name="node31_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot31" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node32" pos="0.025594446876062407 0.04151363018458275 0.0005">
      <joint name="node32_x" type="slide" axis="1 0 0"/>
      <joint name="node32_y" type="slide" axis="0 1 0"/>
      <joint name="node32_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot32" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip32" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node33" pos="0.020475557500849926 0.03292311381102657 0.0005">
      <joint name="node33_x" type="slide" axis="1 0 0"/>
      <joint name="node33_y" type="slide" axis="0 1 0"/>
      <joint name="node33_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot33" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip33" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node34" pos="0.03071333625127489 0.03292311381102657 0.0005">
      <joint name="node34_x" type="slide" axis="1 0 0"/>
      <joint name="node34_y" type="slide" axis="0 1 0"/>
      <joint name="node34_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot34" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip34" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node35" pos="0 0.041153892263783215 0.007797553429858321">
      <joint name="node35_x" type="slide" axis="1 0 0"/>
      <joint name="node35_y" type="slide" axis="0 1 0"/>
      <joint name="node35_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot35" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node36" pos="0 0.049384670716539854 0.0005">
      <joint name="node36_x" type="slide" axis="1 0 0"/>
      <joint name="node36_y" type="slide" axis="0 1 0"/>
      <joint name="node36_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot36" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip36" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node37" pos="0.0051188893752124815 0.04974440863733939 0.007797553429858321">
      <joint name="node37_x" type="slide" axis="1 0 0"/>
      <joint name="node37_y" type="slide" axis="0 1 0"/>
      <joint name="node37_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot37" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node38" pos="0.0051188893752124815 0.05797518709009603 0.0005">
      <joint name="node38_x" type="slide" axis="1 0 0"/>
      <joint name="node38_y" type="slide" axis="0 1 0"/>
      <joint name="node38_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot38" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip38" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node39" pos="0.010237778750424963 0.041153892263783215 0.007797553429858321">
      <joint name="node39_x" type="slide" axis="1 0 0"/>
      <joint name="node39_y" type="slide" axis="0 1 0"/>
      <joint name="node39_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot39" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node40" pos="0.010237778750424963 0.049384670716539854 0.0005">
      <joint name="node40_x" type="slide" axis="1 0 0"/>
      <joint name="node40_y" type="slide" axis="0 1 0"/>
      <joint name="node40_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot40" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip40" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node41" pos="0.015356668125637445 0.04974440863733939 0.007797553429858321">
      <joint name="node41_x" type="slide" axis="1 0 0"/>
      <joint name="node41_y" type="slide" axis="0 1 0"/>
      <joint name="node41_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot41" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node42" pos="0.025594446876062407 0.04974440863733939 0.007797553429858321">
      <joint name="node42_x" type="slide" axis="1 0 0"/>
      <joint name="node42_y" type="slide" axis="0 1 0"/>
      <joint name="node42_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot42" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node43" pos="0.020475557500849926 0.041153892263783215 0.007797553429858321">
      <joint name="node43_x" type="slide" axis="1 0 0"/>
      <joint name="node43_y" type="slide" axis="0 1 0"/>
      <joint name="node43_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot43" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node44" pos="0.03071333625127489 0.041153892263783215 0.007797553429858321">
      <joint name="node44_x" type="slide" axis="1 0 0"/>
      <joint name="node44_y" type="slide" axis="0 1 0"/>
      <joint name="node44_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot44" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node45" pos="0.015356668125637445 0.05797518709009603 0.0005">
      <joint name="node45_x" type="slide" axis="1 0 0"/>
      <joint name="node45_y" type="slide" axis="0 1 0"/>
      <joint name="node45_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot45" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node46" pos="0.025594446876062407 0.05797518709009603 0.0005">
      <joint name="node46_x" type="slide" axis="1 0 0"/>
      <joint name="node46_y" type="slide" axis="0 1 0"/>
      <joint name="node46_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot46" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip46" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node47" pos="0.020475557500849926 0.049384670716539854 0.0005">
      <joint name="node47_x" type="slide" axis="1 0 0"/>
      <joint name="node47_y" type="slide" axis="0 1 0"/>
      <joint name="node47_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot47" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip47" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node48" pos="0.03071333625127489 0.049384670716539854 0.0005">
      <joint name="node48_x" type="slide" axis="1 0 0"/>
      <joint name="node48_y" type="slide" axis="0 1 0"/>
      <joint name="node48_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot48" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
      <site name="grip48" pos="0 0 0" size="0.0005" group="4"/>
    </body>
    <body name="node49" pos="0 0.05761544916929649 0.007797553429858321">
      <joint name="node49_x" type="slide" axis="1 0 0"/>
      <joint name="node49_y" type="slide" axis="0 1 0"/>
      <joint name="node49_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot49" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node50" pos="0 0.06584622762205314 0.0005">
      <joint name="node50_x" type="slide" axis="1 0 0"/>
      <joint name="node50_y" type="slide" axis="0 1 0"/>
      <joint name="node50_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot50" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node51" pos="0.0051188893752124815 0.06620596554285267 0.007797553429858321">
      <joint name="node51_x" type="slide" axis="1 0 0"/>
      <joint name="node51_y" type="slide" axis="0 1 0"/>
      <joint name="node51_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot51" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node52" pos="0.0051188893752124815 0.07443674399560932 0.0005">
      <joint name="node52_x" type="slide" axis="1 0 0"/>
      <joint name="node52_y" type="slide" axis="0 1 0"/>
      <joint name="node52_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot52" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node53" pos="0.010237778750424963 0.05761544916929649 0.007797553429858321">
      <joint name="node53_x" type="slide" axis="1 0 0"/>
      <joint name="node53_y" type="slide" axis="0 1 0"/>
      <joint name="node53_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot53" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node54" pos="0.010237778750424963 0.06584622762205314 0.0005">
      <joint name="node54_x" type="slide" axis="1 0 0"/>
      <joint name="node54_y" type="slide" axis="0 1 0"/>
      <joint name="node54_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot54" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node55" pos="0.015356668125637445 0.06620596554285267 0.007797553429858321">
      <joint name="node55_x" type="slide" axis="1 0 0"/>
      <joint name="node55_y" type="slide" axis="0 1 0"/>
      <joint name="node55_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot55" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node56" pos="0.025594446876062407 0.06620596554285267 0.007797553429858321">
      <joint name="node56_x" type="slide" axis="1 0 0"/>
      <joint name="node56_y" type="slide" axis="0 1 0"/>
      <joint name="node56_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot56" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node57" pos="0.020475557500849926 0.05761544916929649 0.007797553429858321">
      <joint name="node57_x" type="slide" axis="1 0 0"/>
      <joint name="node57_y" type="slide" axis="0 1 0"/>
      <joint name="node57_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot57" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node58" pos="0.03071333625127489 0.05761544916929649 0.007797553429858321">
      <joint name="node58_x" type="slide" axis="1 0 0"/>
      <joint name="node58_y" type="slide" axis="0 1 0"/>
      <joint name="node58_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot58" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node59" pos="0.015356668125637445 0.07443674399560932 0.0005">
      <joint name="node59_x" type="slide" axis="1 0 0"/>
      <joint name="node59_y" type="slide" axis="0 1 0"/>
      <joint name="node59_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot59" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node60" pos="0.025594446876062407 0.07443674399560932 0.0005">
      <joint name="node60_x" type="slide" axis="1 0 0"/>
      <joint name="node60_y" type="slide" axis="0 1 0"/>
      <joint name="node60_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot60" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node61" pos="0.020475557500849926 0.06584622762205314 0.0005">
      <joint name="node61_x" type="slide" axis="1 0 0"/>
      <joint name="node61_y" type="slide" axis="0 1 0"/>
      <joint name="node61_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot61" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <body name="node62" pos="0.03071333625127489 0.06584622762205314 0.0005">
      <joint name="node62_x" type="slide" axis="1 0 0"/>
      <joint name="node62_y" type="slide" axis="0 1 0"/>
      <joint name="node62_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-9 1e-9 1e-9"/>
      <geom name="foot62" type="sphere" size="0.0005" contype="2" conaffinity="0" condim="3" mass="0" group="3" friction="0.05 0.005 0.0001"/>
    </body>
    <light pos="0.015356668125637442 0.03660476368540779 0.3014903330623743" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="plane" size="0 0 1" contype="1" conaffinity="3" condim="3" pos="0 0 0.0" friction="0.05 0.005 0.0001" rgba="0.8 0.8 0.8 1"/>
    <site name="ground6" pos="0 0.016461556905513285 0.0005" size="0.0005" group="4"/>
    <site name="ground7" pos="0.0051188893752124815 0.025052073279069463 0.0005" size="0.0005" group="4"/>
    <site name="ground8" pos="0.010237778750424963 0.016461556905513285 0.0005" size="0.0005" group="4"/>
    <site name="ground18" pos="0.025594446876062407 0.025052073279069463 0.0005" size="0.0005" group="4"/>
    <site name="ground19" pos="0.020475557500849926 0.016461556905513285 0.0005" size="0.0005" group="4"/>
    <site name="ground20" pos="0.03071333625127489 0.016461556905513285 0.0005" size="0.0005" group="4"/>
    <site name="ground22" pos="0 0.03292311381102657 0.0005" size="0.0005" group="4"/>
    <site name="ground24" pos="0.0051188893752124815 0.04151363018458275 0.0005" size="0.0005" group="4"/>
    <site name="ground26" pos="0.010237778750424963 0.03292311381102657 0.0005" size="0.0005" group="4"/>
    <site name="ground32" pos="0.025594446876062407 0.04151363018458275 0.0005" size="0.0005" group="4"/>
    <site name="ground33" pos="0.020475557500849926 0.03292311381102657 0.0005" size="0.0005" group="4"/>
    <site name="ground34" pos="0.03071333625127489 0.03292311381102657 0.0005" size="0.0005" group="4"/>
    <site name="ground36" pos="0 0.049384670716539854 0.0005" size="0.0005" group="4"/>
    <site name="ground38" pos="0.0051188893752124815 0.05797518709009603 0.0005" size="0.0005" group="4"/>
    <site name="ground40" pos="0.010237778750424963 0.049384670716539854 0.0005" size="0.0005" group="4"/>
    <site name="ground46" pos="0.025594446876062407 0.05797518709009603 0.0005" size="0.0005" group="4"/>
    <site name="ground47" pos="0.020475557500849926 0.049384670716539854 0.0005" size="0.0005" group="4"/>
    <site name="ground48" pos="0.03071333625127489 0.049384670716539854 0.0005" size="0.0005" group="4"/>
  </worldbody>
  <equality>
    <connect name="anchor6" site1="grip6" site2="ground6" active="false" solref="0.004 1"/>
    <connect name="anchor7" site1="grip7" site2="ground7" active="false" solref="0.004 1"/>
    <connect name="anchor8" site1="grip8" site2="ground8" active="false" solref="0.004 1"/>
    <connect name="anchor18" site1="grip18" site2="ground18" active="false" solref="0.004 1"/>
    <connect name="anchor19" site1="grip19" site2="ground19" active="false" solref="0.004 1"/>
    <connect name="anchor20" site1="grip20" site2="ground20" active="false" solref="0.004 1"/>
    <connect name="anchor22" site1="grip22" site2="ground22" active="false" solref="0.004 1"/>
    <connect name="anchor24" site1="grip24" site2="ground24" active="false" solref="0.004 1"/>
    <connect name="anchor26" site1="grip26" site2="ground26" active="false" solref="0.004 1"/>
    <connect name="anchor32" site1="grip32" site2="ground32" active="false" solref="0.004 1"/>
    <connect name="anchor33" site1="grip33" site2="ground33" active="false" solref="0.004 1"/>
    <connect name="anchor34" site1="grip34" site2="ground34" active="false" solref="0.004 1"/>
    <connect name="anchor36" site1="grip36" site2="ground36" active="false" solref="0.004 1"/>
    <connect name="anchor38" site1="grip38" site2="ground38" active="false" solref="0.004 1"/>
    <connect name="anchor40" site1="grip40" site2="ground40" active="false" solref="0.004 1"/>
    <connect name="anchor46" site1="grip46" site2="ground46" active="false" solref="0.004 1"/>
    <connect name="anchor47" site1="grip47" site2="ground47" active="false" solref="0.004 1"/>
    <connect name="anchor48" site1="grip48" site2="ground48" active="false" solref="0.004 1"/>
  </equality>
  <deformable>
    <flex name="facets" dim="2" body="node0 node1 node2 node3 node4 node5 node6 node7 node8 node9 node10 node11 node12 node13 node14 node15 node16 node17 node18 node19 node20 node21 node22 node23 node24 node25 node26 node27 node28 node29 node30 node31 node32 node33 node34 node35 node36 node37 node38 node39 node40 node41 node42 node43 node44 node45 node46 node47 node48 node49 node50 node51 node52 node53 node54 node55 node56 node57 node58 node59 node60 node61 node62" element="0 1 4 0 4 3 3 4 7 3 7 6 6 7 23 6 23 21 21 23 24 21 24 22 22 24 37 22 37 35 35 37 38 35 38 36 36 38 51 36 51 49 49 51 52 49 52 50 1 2 4 2 5 4 4 5 7 5 8 7 7 8 23 8 25 23 23 25 24 25 26 24 24 26 37 26 39 37 37 39 38 39 40 38 38 40 51 40 53 51 51 53 52 53 54 52 2 9 13 2 13 5 5 13 17 5 17 8 8 17 27 8 27 25 25 27 31 25 31 26 26 31 41 26 41 39 39 41 45 39 45 40 40 45 55 40 55 53 53 55 59 53 59 54 9 11 13 11 15 13 13 15 17 15 19 17 17 19 27 19 29 27 27 29 31 29 33 31 31 33 41 33 43 41 41 43 45 43 47 45 45 47 55 47 57 55 55 57 59 57 61 59 11 10 14 11 14 15 15 14 18 15 18 19 19 18 28 19 28 29 29 28 32 29 32 33 33 32 42 33 42 43 43 42 46 43 46 47 47 46 56 47 56 57 57 56 60 57 60 61 10 12 14 12 16 14 14 16 18 16 20 18 18 20 28 20 30 28 28 30 32 30 34 32 32 34 42 34 44 42 42 44 46 44 48 46 46 48 56 48 58 56 56 58 60 58 62 60" rgba="0.95 0.8 0.45 1" radius="0.0005">
      <edge stiffness="0" damping="0"/>
      <contact contype="0" conaffinity="0" selfcollide="none" condim="3" friction="0.05 0.005 0.0001"/>
    </flex>
  </deformable>
  <actuator>
    <general name="segment0_left" joint="node0_x" gainprm="0" biasprm="0 0 0" ctrllimited="false"/>
    <general name="segment0_right" joint="node0_x" gainprm="0" biasprm="0 0 0" ctrllimited="false"/>
    <general name="segment1_left" joint="node0_x" gainprm="0" biasprm="0 0 0" ctrllimited="false"/>
    <general name="segment1_right" joint="node0_x" gainprm="0" biasprm="0 0 0" ctrllimited="false"/>
    <general name="segment2_left" joint="node0_x" gainprm="0" biasprm="0 0 0" ctrllimited="false"/>
    <general name="segment2_right" joint="node0_x" gainprm="0" biasprm="0 0 0" ctrllimited="false"/>
    <general name="segment3_left" joint="node0_x" gainprm="0" biasprm="0 0 0" ctrllimited="false"/>
    <general name="segment3_right" joint="node0_x" gainprm="0" biasprm="0 0 0" ctrllimited="false"/>
  </actuator>
  <sensor>
    <plugin name="crease_angles" instance="lattice"/>
  </sensor>
</mujoco>
