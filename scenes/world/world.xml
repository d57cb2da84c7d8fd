<!--
  The handover world without the robot: floor, table, lights. The robot base frame is the world frame;
  the table top is the plane z = 0 and the floor is 0.76 m below it. Rendering cost on llvmpipe decides
  the looks: an untextured floor drawn as 1 m cells (the checker texture and 5 cm cells cost 7 of the
  11 ms of a 640x360 frame) and capsules of 16 slices. The scene builder
  (sim/mjcf/scene_builder.cc) adds the Panda from scenes/panda/panda.urdf, the RGBD camera and any extras.
-->
<mujoco model="handover_world">
  <compiler angle="radian" autolimits="true" inertiafromgeom="auto"/>
  <!-- noslip: without it a pinched object creeps out of the grasp at about 1 mm/s (soft friction). Its
       iterations decide whether it converges: a banana pinched on its tip and carried for 4 s moves 6.5 mm
       in the grasp with 4, 8.3 with 8, 0.17 with 16, 0.15 with 32 (tests/test_held_object_creep.cc). -->
  <option timestep="0.001" integrator="Euler" cone="elliptic" gravity="0 0 -9.81" noslip_iterations="16"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048" offsamples="0" numslices="16" numstacks="8"/>
    <map znear="0.01" zfar="50"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
  </visual>
  <asset>
    <material name="floor_mat" rgba="0.5 0.5 0.53 1"/>
    <material name="table_mat" rgba="0.62 0.48 0.34 1"/>
  </asset>
  <worldbody>
    <light name="key" pos="0.4 -0.6 2.2" dir="0 0.2 -1" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <light name="fill" pos="1.2 0.8 2.0" dir="-0.3 -0.2 -1" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" type="plane" pos="0 0 -0.76" size="4 4 1" material="floor_mat"/>
    <body name="table">
      <geom name="table_top" type="box" pos="0.35 0 -0.025" size="0.5 0.6 0.025" material="table_mat"/>
      <geom name="table_leg1" type="box" pos="-0.1 -0.55 -0.39" size="0.025 0.025 0.34" material="table_mat"/>
      <geom name="table_leg2" type="box" pos="-0.1 0.55 -0.39" size="0.025 0.025 0.34" material="table_mat"/>
      <geom name="table_leg3" type="box" pos="0.8 -0.55 -0.39" size="0.025 0.025 0.34" material="table_mat"/>
      <geom name="table_leg4" type="box" pos="0.8 0.55 -0.39" size="0.025 0.025 0.34" material="table_mat"/>
    </body>
  </worldbody>
</mujoco>
