<mujoco model="miura_9x9">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" integrator="RK4" gravity="0 0 0">
    <flag contact="disable" constraint="disable" gravity="disable" sensor="enable" equality="disable" frictionloss="disable" limit="disable" actuation="disable" damper="disable" autoreset="disable" island="disable"/>
  </option>
  <statistic extent="0.10436684746017894" center="0.020475557500849926 0.05170617282044747 0.004717610298090227"/>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="0" offsamples="0"/></visual>
  <extension>
    <plugin plugin="origami.lattice">
      <instance name="lattice">
        <config key="nnode" value="81"/>
        <config key="node_body0" value="1"/>
        <config key="bars" value="0 1 0.01 100 1 2 0.01 100 0 3 0.016 100 0 4 0.023700042934553783 100 1 4 0.016 100 2 4 0.023700042934553783 100 3 4 0.01 100 2 5 0.016 100 4 5 0.01 100 3 6 0.016 100 3 7 0.023700042934553783 100 4 7 0.016 100 5 7 0.023700042934553783 100 6 7 0.01 100 5 8 0.016 100 7 8 0.01 100 2 9 0.01 100 9 12 0.01 100 10 12 0.01 100 10 13 0.01 100 11 13 0.01 100 11 14 0.01 100 2 15 0.023700042934553783 100 5 15 0.010000000000000002 100 9 15 0.016 100 12 15 0.023700042934553783 100 10 16 0.016 100 12 16 0.023700042934553783 100 13 16 0.023700042934553783 100 11 17 0.016 100 13 17 0.023700042934553783 100 14 17 0.023700042934553783 100 12 18 0.016 100 15 18 0.01 100 16 18 0.01 100 13 19 0.016 100 16 19 0.010000000000000002 100 17 19 0.01 100 14 20 0.016 100 17 20 0.01 100 5 21 0.023700042934553783 100 8 21 0.010000000000000002 100 15 21 0.016 100 18 21 0.023700042934553783 100 16 22 0.016 100 18 22 0.023700042934553783 100 19 22 0.023700042934553783 100 17 23 0.016 100 19 23 0.023700042934553783 100 20 23 0.023700042934553783 100 18 24 0.016 100 21 24 0.01 100 22 24 0.01 100 19 25 0.016 100 22 25 0.010000000000000002 100 23 25 0.01 100 20 26 0.016 100 23 26 0.01 100 6 27 0.016 100 27 28 0.016 100 6 29 0.023700042934553783 100 7 29 0.016 100 8 29 0.023700042934553783 100 27 29 0.01 100 27 30 0.023700042934553783 100 28 30 0.01 100 29 30 0.016 100 8 31 0.016 100 29 31 0.01 100 30 31 0.023700042934553783 100 30 32 0.01 100 31 32 0.016 100 8 33 0.023700042934553783 100 21 33 0.016 100 24 33 0.023700042934553783 100 31 33 0.010000000000000002 100 22 34 0.016 100 24 34 0.023700042934553783 100 25 34 0.023700042934553783 100 23 35 0.016 100 25 35 0.023700042934553783 100 26 35 0.023700042934553783 100 24 36 0.016 100 33 36 0.01 100 34 36 0.01 100 25 37 0.016 100 34 37 0.010000000000000002 100 35 37 0.01 100 26 38 0.016 100 35 38 0.01 100 31 39 0.023700042934553783 100 32 39 0.010000000000000002 100 33 39 0.016 100 36 39 0.023700042934553783 100 34 40 0.016 100 36 40 0.023700042934553783 100 37 40 0.023700042934553783 100 35 41 0.016 100 37 41 0.023700042934553783 100 38 41 0.023700042934553783 100 36 42 0.016 100 39 42 0.01 100 40 42 0.01 100 37 43 0.016 100 40 43 0.010000000000000002 100 41 43 0.01 100 38 44 0.016 100 41 44 0.01 100 28 45 0.016 100 45 46 0.016 100 28 47 0.023700042934553783 100 30 47 0.016 100 32 47 0.023700042934553783 100 45 47 0.01 100 45 48 0.023700042934553783 100 46 48 0.01 100 47 48 0.016 100 32 49 0.016 100 47 49 0.01 100 48 49 0.023700042934553783 100 48 50 0.01 100 49 50 0.016 100 32 51 0.023700042934553783 100 39 51 0.016 100 42 51 0.023700042934553783 100 49 51 0.010000000000000002 100 40 52 0.016 100 42 52 0.023700042934553783 100 43 52 0.023700042934553783 100 41 53 0.016 100 43 53 0.023700042934553783 100 44 53 0.023700042934553783 100 42 54 0.016 100 51 54 0.01 100 52 54 0.01 100 43 55 0.016 100 52 55 0.010000000000000002 100 53 55 0.01 100 44 56 0.016 100 53 56 0.01 100 49 57 0.023700042934553783 100 50 57 0.010000000000000002 100 51 57 0.016 100 54 57 0.023700042934553783 100 52 58 0.016 100 54 58 0.023700042934553783 100 55 58 0.023700042934553783 100 53 59 0.016 100 55 59 0.023700042934553783 100 56 59 0.023700042934553783 100 54 60 0.016 100 57 60 0.01 100 58 60 0.01 100 55 61 0.016 100 58 61 0.010000000000000002 100 59 61 0.01 100 56 62 0.016 100 59 62 0.01 100 46 63 0.016 100 63 64 0.016 100 46 65 0.023700042934553783 100 48 65 0.016 100 50 65 0.023700042934553783 100 63 65 0.01 100 63 66 0.023700042934553783 100 64 66 0.01 100 65 66 0.016 100 50 67 0.016 100 65 67 0.01 100 66 67 0.023700042934553783 100 66 68 0.01 100 67 68 0.016 100 50 69 0.023700042934553783 100 57 69 0.016 100 60 69 0.023700042934553783 100 67 69 0.010000000000000002 100 58 70 0.016 100 60 70 0.023700042934553783 100 61 70 0.023700042934553783 100 59 71 0.016 100 61 71 0.023700042934553783 100 62 71 0.023700042934553783 100 60 72 0.016 100 69 72 0.01 100 70 72 0.01 100 61 73 0.016 100 70 73 0.010000000000000002 100 71 73 0.01 100 62 74 0.016 100 71 74 0.01 100 67 75 0.023700042934553783 100 68 75 0.010000000000000002 100 69 75 0.016 100 72 75 0.023700042934553783 100 70 76 0.016 100 72 76 0.023700042934553783 100 73 76 0.023700042934553783 100 71 77 0.016 100 73 77 0.023700042934553783 100 74 77 0.023700042934553783 100 72 78 0.016 100 75 78 0.01 100 76 78 0.01 100 73 79 0.016 100 76 79 0.010000000000000002 100 77 79 0.01 100 74 80 0.016 100 77 80 0.01 100"/>
        <config key="hinges" value="3 0 4 1 10 0.023700042934553783 3.141592653589793 -1 0 0 1 4 2 0.2525 0.016 1.4636367825440608 -1 0 1 2 4 5 10 0.023700042934553783 3.141592653589793 -1 0 7 3 4 0 1 0.01 5.235987755982988 0 0.5 4 2 5 15 0.2525 0.016 4.819548524635525 -1 0 7 4 5 2 0.2525 0.01 5.235987755982988 -1 0 6 3 7 4 10 0.023700042934553783 3.141592653589793 -1 0 3 4 7 5 1 0.016 4.819548524635525 0 0.5 4 5 7 8 10 0.023700042934553783 3.141592653589793 -1 0 29 6 7 3 0.2525 0.01 1.0471975511965979 -1 0 7 5 8 21 0.2525 0.016 1.4636367825440608 -1 0 29 7 8 5 1 0.01 1.0471975511965979 0 0.5 5 2 15 9 10 0.023700042934553783 3.141592653589793 -1 0 21 5 15 2 0.2525 0.010000000000000002 5.235987755982988 -1 0 2 9 15 12 0.2525 0.016 1.4636367825440608 -1 0 9 12 15 18 10 0.023700042934553783 3.141592653589793 -1 0 12 10 16 13 0.2525 0.016 1.463636782544061 -1 0 18 12 16 10 10 0.023700042934553783 3.141592653589793 -1 0 10 13 16 19 10 0.023700042934553783 3.141592653589793 -1 0 13 11 17 14 0.2525 0.016 1.4636367825440608 -1 0 19 13 17 11 10 0.023700042934553783 3.141592653589793 -1 0 11 14 17 20 10 0.023700042934553783 3.141592653589793 -1 0 15 12 18 16 0.2525 0.016 4.819548524635525 -1 0 21 15 18 12 0.2525 0.01 5.235987755982988 -1 0 12 16 18 22 0.2525 0.01 5.235987755982988 -1 0 16 13 19 17 0.2525 0.016 4.819548524635525 -1 0 22 16 19 13 0.2525 0.010000000000000002 5.235987755982988 -1 0 13 17 19 23 0.2525 0.01 5.235987755982988 -1 0 23 17 20 14 1 0.01 5.235987755982988 0 0.5 8 5 21 15 10 0.023700042934553783 3.141592653589793 -1 0 33 8 21 5 0.2525 0.010000000000000002 1.0471975511965979 -1 0 5 15 21 18 0.2525 0.016 4.819548524635525 -1 0 15 18 21 24 10 0.023700042934553783 3.141592653589793 -1 0 18 16 22 19 0.2525 0.016 4.819548524635525 -1 0 24 18 22 16 10 0.023700042934553783 3.141592653589793 -1 0 16 19 22 25 10 0.023700042934553783 3.141592653589793 -1 0 19 17 23 20 0.2525 0.016 4.819548524635525 -1 0 25 19 23 17 10 0.023700042934553783 3.141592653589793 -1 0 17 20 23 26 10 0.023700042934553783 3.141592653589793 -1 0 21 18 24 22 0.2525 0.016 1.4636367825440606 -1 0 33 21 24 18 0.2525 0.01 1.0471975511965979 -1 0 18 22 24 34 0.2525 0.01 1.0471975511965979 -1 0 22 19 25 23 1 0.016 1.463636782544061 0 0.5 34 22 25 19 0.2525 0.010000000000000002 1.0471975511965983 -1 0 19 23 25 35 0.2525 0.01 1.0471975511965979 -1 0 35 23 26 20 0.2525 0.01 1.0471975511965979 -1 0 27 6 29 7 10 0.023700042934553783 3.141592653589793 -1 0 6 7 29 8 1 0.016 1.4636367825440606 0 0.5 7 8 29 31 10 0.023700042934553783 3.141592653589793 -1 0 30 27 29 6 0.2525 0.01 5.235987755982988 -1 0 28 27 30 29 10 0.023700042934553783 3.141592653589793 -1 0 47 28 30 27 0.2525 0.01 1.0471975511965979 -1 0 27 29 30 31 0.2525 0.016 4.819548524635525 -1 0 29 8 31 33 0.2525 0.016 4.819548524635525 -1 0 30 29 31 8 0.2525 0.01 5.235987755982988 -1 0 32 30 31 29 10 0.023700042934553783 3.141592653589793 -1 0 47 30 32 31 0.2525 0.01 1.0471975511965979 -1 0 30 31 32 39 0.2525 0.016 1.4636367825440608 -1 0 31 8 33 21 10 0.023700042934553783 3.141592653589793 -1 0 8 21 33 24 0.2525 0.016 1.4636367825440606 -1 0 21 24 33 36 10 0.023700042934553783 3.141592653589793 -1 0 39 31 33 8 0.2525 0.010000000000000002 5.235987755982988 -1 0 24 22 34 25 0.2525 0.016 1.4636367825440608 -1 0 36 24 34 22 10 0.023700042934553783 3.141592653589793 -1 0 22 25 34 37 10 0.023700042934553783 3.141592653589793 -1 0 25 23 35 26 0.2525 0.016 1.4636367825440606 -1 0 37 25 35 23 10 0.023700042934553783 3.141592653589793 -1 0 23 26 35 38 10 0.023700042934553783 3.141592653589793 -1 0 33 24 36 34 0.2525 0.016 4.819548524635525 -1 0 39 33 36 24 0.2525 0.01 5.235987755982988 -1 0 24 34 36 40 0.2525 0.01 5.235987755982988 -1 0 34 25 37 35 0.2525 0.016 4.819548524635525 -1 0 40 34 37 25 0.2525 0.010000000000000002 5.235987755982988 -1 0 25 35 37 41 0.2525 0.01 5.235987755982988 -1 0 41 35 38 26 0.2525 0.01 5.235987755982988 -1 0 32 31 39 33 10 0.023700042934553783 3.141592653589793 -1 0 51 32 39 31 0.2525 0.010000000000000002 1.0471975511965979 -1 0 31 33 39 36 1 0.016 4.819548524635525 0 0.5 33 36 39 42 10 0.023700042934553783 3.141592653589793 -1 0 36 34 40 37 0.2525 0.016 4.819548524635525 -1 0 42 36 40 34 10 0.023700042934553783 3.141592653589793 -1 0 34 37 40 43 10 0.023700042934553783 3.141592653589793 -1 0 37 35 41 38 0.2525 0.016 4.819548524635525 -1 0 43 37 41 35 10 0.023700042934553783 3.141592653589793 -1 0 35 38 41 44 10 0.023700042934553783 3.141592653589793 -1 0 39 36 42 40 0.2525 0.016 1.4636367825440606 -1 0 51 39 42 36 1 0.01 1.0471975511965979 0 0.5 36 40 42 52 0.2525 0.01 1.0471975511965979 -1 0 40 37 43 41 0.2525 0.016 1.463636782544061 -1 0 52 40 43 37 0.2525 0.010000000000000002 1.0471975511965983 -1 0 37 41 43 53 0.2525 0.01 1.0471975511965979 -1 0 53 41 44 38 0.2525 0.01 1.0471975511965979 -1 0 45 28 47 30 10 0.023700042934553783 3.141592653589793 -1 0 28 30 47 32 0.2525 0.016 1.4636367825440606 -1 0 30 32 47 49 10 0.023700042934553783 3.141592653589793 -1 0 48 45 47 28 1 0.01 5.235987755982988 0 0.5 46 45 48 47 10 0.023700042934553783 3.141592653589793 -1 0 65 46 48 45 0.2525 0.01 1.0471975511965979 -1 0 45 47 48 49 0.2525 0.016 4.819548524635525 -1 0 47 32 49 51 0.2525 0.016 4.819548524635525 -1 0 48 47 49 32 0.2525 0.01 5.235987755982988 -1 0 50 48 49 47 10 0.023700042934553783 3.141592653589793 -1 0 65 48 50 49 1 0.01 1.0471975511965979 0 0.5 48 49 50 57 0.2525 0.016 1.4636367825440608 -1 0 49 32 51 39 10 0.023700042934553783 3.141592653589793 -1 0 32 39 51 42 1 0.016 1.4636367825440606 0 0.5 39 42 51 54 10 0.023700042934553783 3.141592653589793 -1 0 57 49 51 32 0.2525 0.010000000000000002 5.235987755982988 -1 0 42 40 52 43 1 0.016 1.4636367825440608 0 0.5 54 42 52 40 10 0.023700042934553783 3.141592653589793 -1 0 40 43 52 55 10 0.023700042934553783 3.141592653589793 -1 0 43 41 53 44 0.2525 0.016 1.4636367825440606 -1 0 55 43 53 41 10 0.023700042934553783 3.141592653589793 -1 0 41 44 53 56 10 0.023700042934553783 3.141592653589793 -1 0 51 42 54 52 0.2525 0.016 4.819548524635525 -1 0 57 51 54 42 0.2525 0.01 5.235987755982988 -1 0 42 52 54 58 0.2525 0.01 5.235987755982988 -1 0 52 43 55 53 0.2525 0.016 4.819548524635525 -1 0 58 52 55 43 0.2525 0.010000000000000002 5.235987755982988 -1 0 43 53 55 59 0.2525 0.01 5.235987755982988 -1 0 59 53 56 44 0.2525 0.01 5.235987755982988 -1 0 50 49 57 51 10 0.023700042934553783 3.141592653589793 -1 0 69 50 57 49 0.2525 0.010000000000000002 1.0471975511965979 -1 0 49 51 57 54 1 0.016 4.819548524635525 0 0.5 51 54 57 60 10 0.023700042934553783 3.141592653589793 -1 0 54 52 58 55 1 0.016 4.819548524635525 0 0.5 60 54 58 52 10 0.023700042934553783 3.141592653589793 -1 0 52 55 58 61 10 0.023700042934553783 3.141592653589793 -1 0 55 53 59 56 0.2525 0.016 4.819548524635525 -1 0 61 55 59 53 10 0.023700042934553783 3.141592653589793 -1 0 53 56 59 62 10 0.023700042934553783 3.141592653589793 -1 0 57 54 60 58 0.2525 0.016 1.4636367825440606 -1 0 69 57 60 54 0.2525 0.01 1.0471975511965979 -1 0 54 58 60 70 1 0.01 1.0471975511965979 0 0.5 58 55 61 59 0.2525 0.016 1.463636782544061 -1 0 70 58 61 55 0.2525 0.010000000000000002 1.0471975511965983 -1 0 55 59 61 71 0.2525 0.01 1.0471975511965979 -1 0 71 59 62 56 0.2525 0.01 1.0471975511965979 -1 0 63 46 65 48 10 0.023700042934553783 3.141592653589793 -1 0 46 48 65 50 0.2525 0.016 1.4636367825440606 -1 0 48 50 65 67 10 0.023700042934553783 3.141592653589793 -1 0 66 63 65 46 0.2525 0.01 5.235987755982988 -1 0 64 63 66 65 10 0.023700042934553783 3.141592653589793 -1 0 63 65 66 67 0.2525 0.016 4.819548524635525 -1 0 65 50 67 69 0.2525 0.016 4.819548524635525 -1 0 66 65 67 50 0.2525 0.01 5.235987755982988 -1 0 68 66 67 65 10 0.023700042934553783 3.141592653589793 -1 0 66 67 68 75 0.2525 0.016 1.4636367825440608 -1 0 67 50 69 57 10 0.023700042934553783 3.141592653589793 -1 0 50 57 69 60 0.2525 0.016 1.4636367825440606 -1 0 57 60 69 72 10 0.023700042934553783 3.141592653589793 -1 0 75 67 69 50 1 0.010000000000000002 5.235987755982988 0 0.5 60 58 70 61 0.2525 0.016 1.4636367825440608 -1 0 72 60 70 58 10 0.023700042934553783 3.141592653589793 -1 0 58 61 70 73 10 0.023700042934553783 3.141592653589793 -1 0 61 59 71 62 0.2525 0.016 1.4636367825440606 -1 0 73 61 71 59 10 0.023700042934553783 3.141592653589793 -1 0 59 62 71 74 10 0.023700042934553783 3.141592653589793 -1 0 69 60 72 70 0.2525 0.016 4.819548524635525 -1 0 75 69 72 60 0.2525 0.01 5.235987755982988 -1 0 60 70 72 76 0.2525 0.01 5.235987755982988 -1 0 70 61 73 71 0.2525 0.016 4.819548524635525 -1 0 76 70 73 61 0.2525 0.010000000000000002 5.235987755982988 -1 0 61 71 73 77 0.2525 0.01 5.235987755982988 -1 0 77 71 74 62 1 0.01 5.235987755982988 0 0.5 68 67 75 69 10 0.023700042934553783 3.141592653589793 -1 0 67 69 75 72 0.2525 0.016 4.819548524635525 -1 0 69 72 75 78 10 0.023700042934553783 3.141592653589793 -1 0 72 70 76 73 0.2525 0.016 4.819548524635525 -1 0 78 72 76 70 10 0.023700042934553783 3.141592653589793 -1 0 70 73 76 79 10 0.023700042934553783 3.141592653589793 -1 0 73 71 77 74 0.2525 0.016 4.819548524635525 -1 0 79 73 77 71 10 0.023700042934553783 3.141592653589793 -1 0 71 74 77 80 10 0.023700042934553783 3.141592653589793 -1 0 75 72 78 76 0.2525 0.016 1.4636367825440606 -1 0 76 73 79 77 0.2525 0.016 1.463636782544061 -1 0"/>
        <config key="zeta" value="0.2"/>
        <config key="bar_law" value="current"/>
        <config key="hinge_law" value="rest"/>
        <config key="sensors" value="1 3 4 5 7 9 10 11 13 14 16 19 22 23 24 25 26 27 28 30 31 33 36 39 40 41 42 43 44 45 47 49 51 52 53 54 56 57 59 61 62 65 68 69 70 71 72 73 74 76 77 79 82 85 86 87 88 89 90 91 93 95 97 98 99 100 102 103 105 107 108 111 114 115 116 117 118 119 120 122 123 125 128 131 132 133 134 135 136 137 139 141 143 144 145 147 149 151 152 155 158 159 160 161 162 163 164 166 168 171 174 175"/>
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
    <body name="node0" pos="0 0 0">
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node1" pos="0.0051188893752124815 0.008590516373556177 0">
      <joint name="node1_x" type="slide" axis="1 0 0"/>
      <joint name="node1_y" type="slide" axis="0 1 0"/>
      <joint name="node1_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node2" pos="0.010237778750424963 0 0">
      <joint name="node2_x" type="slide" axis="1 0 0"/>
      <joint name="node2_y" type="slide" axis="0 1 0"/>
      <joint name="node2_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node3" pos="0 0.011972041385827845 0.010614623170703014">
      <joint name="node3_x" type="slide" axis="1 0 0"/>
      <joint name="node3_y" type="slide" axis="0 1 0"/>
      <joint name="node3_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node4" pos="0.0051188893752124815 0.020562557759384023 0.010614623170703014">
      <joint name="node4_x" type="slide" axis="1 0 0"/>
      <joint name="node4_y" type="slide" axis="0 1 0"/>
      <joint name="node4_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node5" pos="0.010237778750424963 0.011972041385827845 0.010614623170703014">
      <joint name="node5_x" type="slide" axis="1 0 0"/>
      <joint name="node5_y" type="slide" axis="0 1 0"/>
      <joint name="node5_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node6" pos="0 0.02394408277165569 0">
      <joint name="node6_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node7" pos="0.0051188893752124815 0.03253459914521187 0">
      <joint name="node7_x" type="slide" axis="1 0 0"/>
      <joint name="node7_y" type="slide" axis="0 1 0"/>
      <joint name="node7_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node8" pos="0.010237778750424963 0.02394408277165569 0">
      <joint name="node8_x" type="slide" axis="1 0 0"/>
      <joint name="node8_y" type="slide" axis="0 1 0"/>
      <joint name="node8_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node9" pos="0.015356668125637445 0.008590516373556177 0">
      <joint name="node9_x" type="slide" axis="1 0 0"/>
      <joint name="node9_y" type="slide" axis="0 1 0"/>
      <joint name="node9_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node10" pos="0.025594446876062407 0.008590516373556177 0">
      <joint name="node10_x" type="slide" axis="1 0 0"/>
      <joint name="node10_y" type="slide" axis="0 1 0"/>
      <joint name="node10_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node11" pos="0.03583222562648737 0.008590516373556177 0">
      <joint name="node11_x" type="slide" axis="1 0 0"/>
      <joint name="node11_y" type="slide" axis="0 1 0"/>
      <joint name="node11_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node12" pos="0.020475557500849926 0 0">
      <joint name="node12_x" type="slide" axis="1 0 0"/>
      <joint name="node12_y" type="slide" axis="0 1 0"/>
      <joint name="node12_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node13" pos="0.03071333625127489 0 0">
      <joint name="node13_x" type="slide" axis="1 0 0"/>
      <joint name="node13_y" type="slide" axis="0 1 0"/>
      <joint name="node13_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node14" pos="0.04095111500169985 0 0">
      <joint name="node14_x" type="slide" axis="1 0 0"/>
      <joint name="node14_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node15" pos="0.015356668125637445 0.020562557759384023 0.010614623170703014">
      <joint name="node15_x" type="slide" axis="1 0 0"/>
      <joint name="node15_y" type="slide" axis="0 1 0"/>
      <joint name="node15_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node16" pos="0.025594446876062407 0.020562557759384023 0.010614623170703014">
      <joint name="node16_x" type="slide" axis="1 0 0"/>
      <joint name="node16_y" type="slide" axis="0 1 0"/>
      <joint name="node16_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node17" pos="0.03583222562648737 0.020562557759384023 0.010614623170703014">
      <joint name="node17_x" type="slide" axis="1 0 0"/>
      <joint name="node17_y" type="slide" axis="0 1 0"/>
      <joint name="node17_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node18" pos="0.020475557500849926 0.011972041385827845 0.010614623170703014">
      <joint name="node18_x" type="slide" axis="1 0 0"/>
      <joint name="node18_y" type="slide" axis="0 1 0"/>
      <joint name="node18_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node19" pos="0.03071333625127489 0.011972041385827845 0.010614623170703014">
      <joint name="node19_x" type="slide" axis="1 0 0"/>
      <joint name="node19_y" type="slide" axis="0 1 0"/>
      <joint name="node19_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node20" pos="0.04095111500169985 0.011972041385827845 0.010614623170703014">
      <joint name="node20_x" type="slide" axis="1 0 0"/>
      <joint name="node20_y" type="slide" axis="0 1 0"/>
      <joint name="node20_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node21" pos="0.015356668125637445 0.03253459914521187 0">
      <joint name="node21_x" type="slide" axis="1 0 0"/>
      <joint name="node21_y" type="slide" axis="0 1 0"/>
      <joint name="node21_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node22" pos="0.025594446876062407 0.03253459914521187 0">
      <joint name="node22_x" type="slide" axis="1 0 0"/>
      <joint name="node22_y" type="slide" axis="0 1 0"/>
      <joint name="node22_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node23" pos="0.03583222562648737 0.03253459914521187 0">
      <joint name="node23_x" type="slide" axis="1 0 0"/>
      <joint name="node23_y" type="slide" axis="0 1 0"/>
      <joint name="node23_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node24" pos="0.020475557500849926 0.02394408277165569 0">
      <joint name="node24_x" type="slide" axis="1 0 0"/>
      <joint name="node24_y" type="slide" axis="0 1 0"/>
      <joint name="node24_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node25" pos="0.03071333625127489 0.02394408277165569 0">
      <joint name="node25_x" type="slide" axis="1 0 0"/>
      <joint name="node25_y" type="slide" axis="0 1 0"/>
      <joint name="node25_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node26" pos="0.04095111500169985 0.02394408277165569 0">
      <joint name="node26_x" type="slide" axis="1 0 0"/>
      <joint name="node26_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node27" pos="0 0.035916124157483534 0.010614623170703014">
      <joint name="node27_x" type="slide" axis="1 0 0"/>
      <joint name="node27_y" type="slide" axis="0 1 0"/>
      <joint name="node27_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node28" pos="0 0.04788816554331138 0">
      <joint name="node28_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node29" pos="0.0051188893752124815 0.04450664053103971 0.010614623170703014">
      <joint name="node29_x" type="slide" axis="1 0 0"/>
      <joint name="node29_y" type="slide" axis="0 1 0"/>
      <joint name="node29_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node30" pos="0.0051188893752124815 0.05647868191686756 0">
      <joint name="node30_x" type="slide" axis="1 0 0"/>
      <joint name="node30_y" type="slide" axis="0 1 0"/>
      <joint name="node30_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node31" pos="0.010237778750424963 0.035916124157483534 0.010614623170703014">
      <joint name="node31_x" type="slide" axis="1 0 0"/>
      <joint name="node31_y" type="slide" axis="0 1 0"/>
      <joint name="node31_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node32" pos="0.010237778750424963 0.04788816554331138 0">
      <joint name="node32_x" type="slide" axis="1 0 0"/>
      <joint name="node32_y" type="slide" axis="0 1 0"/>
      <joint name="node32_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node33" pos="0.015356668125637445 0.04450664053103971 0.010614623170703014">
      <joint name="node33_x" type="slide" axis="1 0 0"/>
      <joint name="node33_y" type="slide" axis="0 1 0"/>
      <joint name="node33_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node34" pos="0.025594446876062407 0.04450664053103971 0.010614623170703014">
      <joint name="node34_x" type="slide" axis="1 0 0"/>
      <joint name="node34_y" type="slide" axis="0 1 0"/>
      <joint name="node34_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node35" pos="0.03583222562648737 0.04450664053103971 0.010614623170703014">
      <joint name="node35_x" type="slide" axis="1 0 0"/>
      <joint name="node35_y" type="slide" axis="0 1 0"/>
      <joint name="node35_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node36" pos="0.020475557500849926 0.035916124157483534 0.010614623170703014">
      <joint name="node36_x" type="slide" axis="1 0 0"/>
      <joint name="node36_y" type="slide" axis="0 1 0"/>
      <joint name="node36_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node37" pos="0.03071333625127489 0.035916124157483534 0.010614623170703014">
      <joint name="node37_x" type="slide" axis="1 0 0"/>
      <joint name="node37_y" type="slide" axis="0 1 0"/>
      <joint name="node37_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node38" pos="0.04095111500169985 0.035916124157483534 0.010614623170703014">
      <joint name="node38_x" type="slide" axis="1 0 0"/>
      <joint name="node38_y" type="slide" axis="0 1 0"/>
      <joint name="node38_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node39" pos="0.015356668125637445 0.05647868191686756 0">
      <joint name="node39_x" type="slide" axis="1 0 0"/>
      <joint name="node39_y" type="slide" axis="0 1 0"/>
      <joint name="node39_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node40" pos="0.025594446876062407 0.05647868191686756 0">
      <joint name="node40_x" type="slide" axis="1 0 0"/>
      <joint name="node40_y" type="slide" axis="0 1 0"/>
      <joint name="node40_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node41" pos="0.03583222562648737 0.05647868191686756 0">
      <joint name="node41_x" type="slide" axis="1 0 0"/>
      <joint name="node41_y" type="slide" axis="0 1 0"/>
      <joint name="node41_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node42" pos="0.020475557500849926 0.04788816554331138 0">
      <joint name="node42_x" type="slide" axis="1 0 0"/>
      <joint name="node42_y" type="slide" axis="0 1 0"/>
      <joint name="node42_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node43" pos="0.03071333625127489 0.04788816554331138 0">
      <joint name="node43_x" type="slide" axis="1 0 0"/>
      <joint name="node43_y" type="slide" axis="0 1 0"/>
      <joint name="node43_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node44" pos="0.04095111500169985 0.04788816554331138 0">
      <joint name="node44_x" type="slide" axis="1 0 0"/>
      <joint name="node44_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node45" pos="0 0.05986020692913922 0.010614623170703014">
      <joint name="node45_x" type="slide" axis="1 0 0"/>
      <joint name="node45_y" type="slide" axis="0 1 0"/>
      <joint name="node45_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node46" pos="0 0.07183224831496707 0">
      <joint name="node46_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node47" pos="0.0051188893752124815 0.0684507233026954 0.010614623170703014">
      <joint name="node47_x" type="slide" axis="1 0 0"/>
      <joint name="node47_y" type="slide" axis="0 1 0"/>
      <joint name="node47_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node48" pos="0.0051188893752124815 0.08042276468852325 0">
      <joint name="node48_x" type="slide" axis="1 0 0"/>
      <joint name="node48_y" type="slide" axis="0 1 0"/>
      <joint name="node48_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node49" pos="0.010237778750424963 0.05986020692913922 0.010614623170703014">
      <joint name="node49_x" type="slide" axis="1 0 0"/>
      <joint name="node49_y" type="slide" axis="0 1 0"/>
      <joint name="node49_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node50" pos="0.010237778750424963 0.07183224831496707 0">
      <joint name="node50_x" type="slide" axis="1 0 0"/>
      <joint name="node50_y" type="slide" axis="0 1 0"/>
      <joint name="node50_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node51" pos="0.015356668125637445 0.0684507233026954 0.010614623170703014">
      <joint name="node51_x" type="slide" axis="1 0 0"/>
      <joint name="node51_y" type="slide" axis="0 1 0"/>
      <joint name="node51_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node52" pos="0.025594446876062407 0.0684507233026954 0.010614623170703014">
      <joint name="node52_x" type="slide" axis="1 0 0"/>
      <joint name="node52_y" type="slide" axis="0 1 0"/>
      <joint name="node52_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node53" pos="0.03583222562648737 0.0684507233026954 0.010614623170703014">
      <joint name="node53_x" type="slide" axis="1 0 0"/>
      <joint name="node53_y" type="slide" axis="0 1 0"/>
      <joint name="node53_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node54" pos="0.020475557500849926 0.05986020692913922 0.010614623170703014">
      <joint name="node54_x" type="slide" axis="1 0 0"/>
      <joint name="node54_y" type="slide" axis="0 1 0"/>
      <joint name="node54_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node55" pos="0.03071333625127489 0.05986020692913922 0.010614623170703014">
      <joint name="node55_x" type="slide" axis="1 0 0"/>
      <joint name="node55_y" type="slide" axis="0 1 0"/>
      <joint name="node55_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node56" pos="0.04095111500169985 0.05986020692913922 0.010614623170703014">
      <joint name="node56_x" type="slide" axis="1 0 0"/>
      <joint name="node56_y" type="slide" axis="0 1 0"/>
      <joint name="node56_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node57" pos="0.015356668125637445 0.08042276468852325 0">
      <joint name="node57_x" type="slide" axis="1 0 0"/>
      <joint name="node57_y" type="slide" axis="0 1 0"/>
      <joint name="node57_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node58" pos="0.025594446876062407 0.08042276468852325 0">
      <joint name="node58_x" type="slide" axis="1 0 0"/>
      <joint name="node58_y" type="slide" axis="0 1 0"/>
      <joint name="node58_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node59" pos="0.03583222562648737 0.08042276468852325 0">
      <joint name="node59_x" type="slide" axis="1 0 0"/>
      <joint name="node59_y" type="slide" axis="0 1 0"/>
      <joint name="node59_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node60" pos="0.020475557500849926 0.07183224831496707 0">
      <joint name="node60_x" type="slide" axis="1 0 0"/>
      <joint name="node60_y" type="slide" axis="0 1 0"/>
      <joint name="node60_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node61" pos="0.03071333625127489 0.07183224831496707 0">
      <joint name="node61_x" type="slide" axis="1 0 0"/>
      <joint name="node61_y" type="slide" axis="0 1 0"/>
      <joint name="node61_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node62" pos="0.04095111500169985 0.07183224831496707 0">
      <joint name="node62_x" type="slide" axis="1 0 0"/>
      <joint name="node62_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node63" pos="0 0.08380428970079491 0.010614623170703014">
      <joint name="node63_x" type="slide" axis="1 0 0"/>
      <joint name="node63_y" type="slide" axis="0 1 0"/>
      <joint name="node63_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node64" pos="0 0.09577633108662276 0">
      <joint name="node64_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node65" pos="0.0051188893752124815 0.09239480607435109 0.010614623170703014">
      <joint name="node65_x" type="slide" axis="1 0 0"/>
      <joint name="node65_y" type="slide" axis="0 1 0"/>
      <joint name="node65_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node66" pos="0.0051188893752124815 0.10436684746017894 0">
      <joint name="node66_x" type="slide" axis="1 0 0"/>
      <joint name="node66_y" type="slide" axis="0 1 0"/>
      <joint name="node66_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node67" pos="0.010237778750424963 0.08380428970079491 0.010614623170703014">
      <joint name="node67_x" type="slide" axis="1 0 0"/>
      <joint name="node67_y" type="slide" axis="0 1 0"/>
      <joint name="node67_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node68" pos="0.010237778750424963 0.09577633108662276 0">
      <joint name="node68_x" type="slide" axis="1 0 0"/>
      <joint name="node68_y" type="slide" axis="0 1 0"/>
      <joint name="node68_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node69" pos="0.015356668125637445 0.09239480607435109 0.010614623170703014">
      <joint name="node69_x" type="slide" axis="1 0 0"/>
      <joint name="node69_y" type="slide" axis="0 1 0"/>
      <joint name="node69_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node70" pos="0.025594446876062407 0.09239480607435109 0.010614623170703014">
      <joint name="node70_x" type="slide" axis="1 0 0"/>
      <joint name="node70_y" type="slide" axis="0 1 0"/>
      <joint name="node70_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node71" pos="0.03583222562648737 0.09239480607435109 0.010614623170703014">
      <joint name="node71_x" type="slide" axis="1 0 0"/>
      <joint name="node71_y" type="slide" axis="0 1 0"/>
      <joint name="node71_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node72" pos="0.020475557500849926 0.08380428970079491 0.010614623170703014">
      <joint name="node72_x" type="slide" axis="1 0 0"/>
      <joint name="node72_y" type="slide" axis="0 1 0"/>
      <joint name="node72_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node73" pos="0.03071333625127489 0.08380428970079491 0.010614623170703014">
      <joint name="node73_x" type="slide" axis="1 0 0"/>
      <joint name="node73_y" type="slide" axis="0 1 0"/>
      <joint name="node73_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node74" pos="0.04095111500169985 0.08380428970079491 0.010614623170703014">
      <joint name="node74_x" type="slide" axis="1 0 0"/>
      <joint name="node74_y" type="slide" axis="0 1 0"/>
      <joint name="node74_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node75" pos="0.015356668125637445 0.10436684746017894 0">
      <joint name="node75_x" type="slide" axis="1 0 0"/>
      <joint name="node75_y" type="slide" axis="0 1 0"/>
      <joint name="node75_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node76" pos="0.025594446876062407 0.10436684746017894 0">
      <joint name="node76_x" type="slide" axis="1 0 0"/>
      <joint name="node76_y" type="slide" axis="0 1 0"/>
      <joint name="node76_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node77" pos="0.03583222562648737 0.10436684746017894 0">
      <joint name="node77_x" type="slide" axis="1 0 0"/>
      <joint name="node77_y" type="slide" axis="0 1 0"/>
      <joint name="node77_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node78" pos="0.020475557500849926 0.09577633108662276 0">
      <joint name="node78_x" type="slide" axis="1 0 0"/>
      <joint name="node78_y" type="slide" axis="0 1 0"/>
      <joint name="node78_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node79" pos="0.03071333625127489 0.09577633108662276 0">
      <joint name="node79_x" type="slide" axis="1 0 0"/>
      <joint name="node79_y" type="slide" axis="0 1 0"/>
      <joint name="node79_z" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <body name="node80" pos="0.04095111500169985 0.09577633108662276 0">
      <joint name="node80_x" type="slide" axis="1 0 0"/>
      <joint name="node80_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="0.007" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
    <light pos="0.020475557500849926 0.05170617282044747 0.42218500013880594" dir="0 0 -1" directional="true"/>
  </worldbody>
  <deformable>
    <flex name="facets" dim="2" body="node0 node1 node2 node3 node4 node5 node6 node7 node8 node9 node10 node11 node12 node13 node14 node15 node16 node17 node18 node19 node20 node21 node22 node23 node24 node25 node26 node27 node28 node29 node30 node31 node32 node33 node34 node35 node36 node37 node38 node39 node40 node41 node42 node43 node44 node45 node46 node47 node48 node49 node50 node51 node52 node53 node54 node55 node56 node57 node58 node59 node60 node61 node62 node63 node64 node65 node66 node67 node68 node69 node70 node71 node72 node73 node74 node75 node76 node77 node78 node79 node80" element="0 1 4 0 4 3 3 4 7 3 7 6 6 7 29 6 29 27 27 29 30 27 30 28 28 30 47 28 47 45 45 47 48 45 48 46 46 48 65 46 65 63 63 65 66 63 66 64 1 2 4 2 5 4 4 5 7 5 8 7 7 8 29 8 31 29 29 31 30 31 32 30 30 32 47 32 49 47 47 49 48 49 50 48 48 50 65 50 67 65 65 67 66 67 68 66 2 9 15 2 15 5 5 15 21 5 21 8 8 21 33 8 33 31 31 33 39 31 39 32 32 39 51 32 51 49 49 51 57 49 57 50 50 57 69 50 69 67 67 69 75 67 75 68 9 12 15 12 18 15 15 18 21 18 24 21 21 24 33 24 36 33 33 36 39 36 42 39 39 42 51 42 54 51 51 54 57 54 60 57 57 60 69 60 72 69 69 72 75 72 78 75 12 10 16 12 16 18 18 16 22 18 22 24 24 22 34 24 34 36 36 34 40 36 40 42 42 40 52 42 52 54 54 52 58 54 58 60 60 58 70 60 70 72 72 70 76 72 76 78 10 13 16 13 19 16 16 19 22 19 25 22 22 25 34 25 37 34 34 37 40 37 43 40 40 43 52 43 55 52 52 55 58 55 61 58 58 61 70 61 73 70 70 73 76 73 79 76 13 11 17 13 17 19 19 17 23 19 23 25 25 23 35 25 35 37 37 35 41 37 41 43 43 41 53 43 53 55 55 53 59 55 59 61 61 59 71 61 71 73 73 71 77 73 77 79 11 14 17 14 20 17 17 20 23 20 26 23 23 26 35 26 38 35 35 38 41 38 44 41 41 44 53 44 56 53 53 56 59 56 62 59 59 62 71 62 74 71 71 74 77 74 80 77" rgba="0.95 0.8 0.45 1" radius="0.0005">
      <edge stiffness="0" damping="0"/>
      <contact contype="0" conaffinity="0" selfcollide="none" condim="3" friction="1.0 0.005 0.0001"/>
    </flex>
  </deformable>
  <actuator>
    <general name="input" joint="node1_x" gainprm="0" biasprm="0 0 0" ctrllimited="false"/>
  </actuator>
  <sensor>
    <plugin name="crease_angles" instance="lattice"/>
  </sensor>
</mujoco>
