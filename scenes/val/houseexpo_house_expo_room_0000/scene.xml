<mujoco model="sgolam_houseexpo_house_expo_room_0000">
 <compiler angle="radian" autolimits="true" />
 <option timestep="0.01">
  <flag contact="disable" gravity="disable" constraint="disable" equality="disable" actuation="disable" />
 </option>
 <statistic extent="6.5897734" center="5.1350008 4.1300004 1.25" />
 <visual>
  <global offwidth="256" offheight="256" />
  <quality offsamples="0" shadowsize="0" numquads="1" numstacks="4" />
  <map znear="0.00303500572" zfar="3.03500572" />
  <headlight ambient="0.45 0.45 0.45" diffuse="0.3 0.3 0.3" specular="0 0 0" active="1" />
 </visual>
 <custom>
  <numeric name="depth_holes" data="1" />
 </custom>
 <asset>
  <texture name="tex_wall" type="2d" builtin="flat" width="64" height="64" rgb1="0.74 0.7 0.62" mark="random" random="0.04" markrgb="0.6 0.56 0.49" />
  <material name="mat_wall" texture="tex_wall" texuniform="true" texrepeat="0.5 0.5" specular="0" shininess="0" reflectance="0" />
  <texture name="tex_floor" type="2d" builtin="checker" width="64" height="64" rgb1="0.52 0.4 0.29" rgb2="0.44 0.33 0.24" />
  <material name="mat_floor" texture="tex_floor" texuniform="true" texrepeat="1 1" specular="0" shininess="0" reflectance="0" />
  <texture name="tex_ceiling" type="2d" builtin="flat" width="64" height="64" rgb1="0.72 0.72 0.69" mark="random" random="0.04" markrgb="0.64 0.64 0.61" />
  <material name="mat_ceiling" texture="tex_ceiling" texuniform="true" texrepeat="0.5 0.5" specular="0" shininess="0" reflectance="0" />
  <texture name="tex_furniture" type="2d" builtin="flat" width="64" height="64" rgb1="1 1 1" mark="random" random="0.04" markrgb="0.86 0.86 0.86" />
  <material name="mat_goal_red" rgba="1 0 0.0018 1" emission="0.15" specular="0" shininess="0" reflectance="0" />
  <material name="mat_goal_green" rgba="0 0.1766 0 1" emission="0.15" specular="0" shininess="0" reflectance="0" />
  <material name="mat_goal_blue" rgba="0.0018 0.0022 0.4918 1" emission="0.15" specular="0" shininess="0" reflectance="0" />
  <material name="mat_goal_cyan" rgba="0.1572 0.8125 0.8091 1" emission="0.15" specular="0" shininess="0" reflectance="0" />
  <material name="mat_goal_magenta" rgba="0.9693 0.0016 1 1" emission="0.15" specular="0" shininess="0" reflectance="0" />
  <material name="mat_goal_yellow" rgba="1 0.8882 0 1" emission="0.15" specular="0" shininess="0" reflectance="0" />
  <material name="mat_goal_black" rgba="0 0 0 1" emission="0.15" specular="0" shininess="0" reflectance="0" />
  <material name="mat_goal_white" rgba="1 1 1 1" emission="0.15" specular="0" shininess="0" reflectance="0" />
  <texture name="tex_plaster" type="2d" file="tex_plaster.png" />
  <texture name="tex_wood" type="2d" file="tex_wood.png" />
  <texture name="tex_tiles" type="2d" file="tex_tiles.png" />
  <texture name="tex_fabric" type="2d" file="tex_fabric.png" />
  <texture name="tex_furniture_wood" type="2d" file="tex_wood.png" />
  <texture name="tex_furniture_fabric" type="2d" file="tex_fabric.png" />
  <texture name="tex_furniture_carpet" type="2d" file="tex_fabric.png" />
  <material name="mat_lamp" rgba="1 0.97 0.9 1" emission="1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_screen" rgba="0.025 0.025 0.03 1" emission="0" specular="0" shininess="0" reflectance="0" />
  <material name="mat_shadow" rgba="0.05 0.04 0.03 0.55" emission="0" specular="0" shininess="0" reflectance="0" />
  <material name="mat_window" rgba="0.93 0.96 1 0.99" emission="1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_0" texture="tex_wood" texuniform="true" texrepeat="2 2" rgba="0.93957913 0.93957913 0.93957913 1" emission="0.250822311" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_0" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.95 0.95 0.94 1" emission="0.250822311" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_1" texture="tex_wood" texuniform="true" texrepeat="2 2" rgba="0.791084664 0.791084664 0.791084664 1" emission="0.263415376" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_1" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.95 0.95 0.94 1" emission="0.263415376" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_2" texture="tex_wood" texuniform="true" texrepeat="2 2" rgba="0.676899536 0.676899536 0.676899536 1" emission="0.23182617" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_2" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.95 0.95 0.94 1" emission="0.23182617" specular="0" shininess="0" reflectance="0" />
  <material name="mat_shell" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.6 0.7 0.82 1" emission="0.250822311" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_mesh" texture="tex_floor" texuniform="false" texrepeat="0.5 0.5" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor" file="mesh_floor.obj" inertia="shell" />
  <material name="mat_floor_0_mesh" texture="tex_wood" texuniform="false" texrepeat="1 1" rgba="0.777996774 0.777996774 0.777996774 1" emission="0.250822311" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor_0" file="mesh_floor_0.obj" inertia="shell" />
  <material name="mat_floor_1_mesh" texture="tex_wood" texuniform="false" texrepeat="1 1" rgba="0.771094461 0.771094461 0.771094461 1" emission="0.263415376" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor_1" file="mesh_floor_1.obj" inertia="shell" />
  <material name="mat_floor_2_mesh" texture="tex_wood" texuniform="false" texrepeat="1 1" rgba="0.675837135 0.675837135 0.675837135 1" emission="0.23182617" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor_2" file="mesh_floor_2.obj" inertia="shell" />
  <material name="mat_ceiling_mesh" texture="tex_ceiling" texuniform="false" texrepeat="0.25 0.25" specular="0" shininess="0" reflectance="0" rgba="0.999999732 0.999999732 0.999999732 1" />
  <mesh name="mesh_ceiling" file="mesh_ceiling.obj" inertia="shell" />
  <material name="mat_ceiling_0_mesh" texture="tex_furniture" texuniform="false" texrepeat="0.25 0.25" rgba="0.727419387 0.727419387 0.71976234 1" emission="0.250822311" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_ceiling_0" file="mesh_ceiling_0.obj" inertia="shell" />
  <material name="mat_ceiling_1_mesh" texture="tex_furniture" texuniform="false" texrepeat="0.25 0.25" rgba="0.720976155 0.720976155 0.713386933 1" emission="0.263415376" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_ceiling_1" file="mesh_ceiling_1.obj" inertia="shell" />
  <material name="mat_ceiling_2_mesh" texture="tex_furniture" texuniform="false" texrepeat="0.25 0.25" rgba="0.737315633 0.737315633 0.729554416 1" emission="0.23182617" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_ceiling_2" file="mesh_ceiling_2.obj" inertia="shell" />
  <material name="mat_shell_mesh" texture="tex_plaster" texuniform="false" texrepeat="0.4 0.4" rgba="0.382278678 0.445991791 0.522447527 1" emission="0.250822311" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_outer_shell" file="mesh_outer_shell.obj" inertia="shell" />
  <material name="mat_furniture_0" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.039 0.035 0.039 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.412 0.356 0.328 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_2" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.862085816 0.853161532 0.862085816 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_3" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.669566369 0.658010401 0.660729453 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_3_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.873309556 0.876148049 0.876148049 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_4" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.585 0.561 0.498 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_5" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.916811346 0.906217937 0.919700457 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_6" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.201 0.382 0.433 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_7" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.592858282 0.560990646 0.563395751 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_7_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.416 0.36 0.57 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_8" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.429 0.585 0.44 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_9" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.64485067 0.100292692 0.132417695 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_10" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.667674916 0.682818059 0.6504668 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_11" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.533 0.418 0.353 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_12" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.421 0.725 0.708 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_12_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.641553952 0.603271926 0.61713266 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_13" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.044 0.051 0.048 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_14" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.094 0.1 0.089 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_15" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.478 0.439 0.409 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_16" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.613094484 0.0671648451 0.608789045 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_16_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.377 0.634 0.4 1" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_contact_shadows" file="mesh_contact_shadows.obj" inertia="shell" />
 </asset>
 <worldbody>
  <light name="light_0" type="directional" castshadow="false" pos="0 0 9.0897734" dir="-1 0 -1" ambient="0.05 0.05 0.05" diffuse="0.375 0.375 0.375" specular="0 0 0" />
  <light name="light_1" type="directional" castshadow="false" pos="0 0 9.0897734" dir="0.5 1 0" ambient="0.05 0.05 0.05" diffuse="0.2 0.2 0.2" specular="0 0 0" />
  <light name="lamp_0" type="spot" castshadow="false" pos="3.98231496 2.6 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.262100823 0.248995781 0.222785699" specular="0 0 0" />
  <light name="lamp_1" type="spot" castshadow="false" pos="7.70282787 1.58661175 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.367382038 0.349012936 0.312274732" specular="0 0 0" />
  <light name="lamp_2" type="spot" castshadow="false" pos="7.24419856 5.23361498 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.439491956 0.417517358 0.373568162" specular="0 0 0" />
  <geom name="floor" type="mesh" mesh="mesh_floor" material="mat_floor_mesh" group="0" />
  <geom name="floor_0" type="mesh" mesh="mesh_floor_0" material="mat_floor_0_mesh" group="0" />
  <geom name="floor_1" type="mesh" mesh="mesh_floor_1" material="mat_floor_1_mesh" group="0" />
  <geom name="floor_2" type="mesh" mesh="mesh_floor_2" material="mat_floor_2_mesh" group="0" />
  <geom name="ceiling" type="mesh" mesh="mesh_ceiling" material="mat_ceiling_mesh" group="0" />
  <geom name="ceiling_0" type="mesh" mesh="mesh_ceiling_0" material="mat_ceiling_0_mesh" group="0" />
  <geom name="ceiling_1" type="mesh" mesh="mesh_ceiling_1" material="mat_ceiling_1_mesh" group="0" />
  <geom name="ceiling_2" type="mesh" mesh="mesh_ceiling_2" material="mat_ceiling_2_mesh" group="0" />
  <geom name="outer_shell" type="mesh" mesh="mesh_outer_shell" material="mat_shell_mesh" group="0" />
  <geom name="furniture_0_0" type="box" pos="0.338051019 2.74109673 0.748" quat="0.999965572 0 0 -0.00829789804" size="0.176346022 0.0102513008 0.748" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_1" type="box" pos="0.356814599 3.87160245 0.748" quat="0.999965572 0 0 -0.00829789804" size="0.176346022 0.0102513008 0.748" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_2" type="box" pos="0.347432809 3.30634959 0.0598454497" quat="0.999965572 0 0 -0.00829789804" size="0.176346022 0.555079407 0.00984544966" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_3" type="box" pos="0.347432809 3.30634959 0.416422725" quat="0.999965572 0 0 -0.00829789804" size="0.176346022 0.555079407 0.00984544966" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_4" type="box" pos="0.347432809 3.30634959 0.773" quat="0.999965572 0 0 -0.00829789804" size="0.176346022 0.555079407 0.00984544966" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_5" type="box" pos="0.347432809 3.30634959 1.12957728" quat="0.999965572 0 0 -0.00829789804" size="0.176346022 0.555079407 0.00984544966" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_6" type="box" pos="0.347432809 3.30634959 1.48615455" quat="0.999965572 0 0 -0.00829789804" size="0.176346022 0.555079407 0.00984544966" material="mat_furniture_0" group="0" />
  <geom name="furniture_1_0" type="box" pos="3.5565188 4.86514712 0.6345" quat="0.703747736 0 0 -0.710449944" size="0.198904478 0.0124760732 0.6345" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_1" type="box" pos="4.37206534 4.85741682 0.6345" quat="0.703747736 0 0 -0.710449944" size="0.198904478 0.0124760732 0.6345" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_2" type="box" pos="3.96429207 4.86128197 0.0597667697" quat="0.703747736 0 0 -0.710449944" size="0.198904478 0.395315517 0.00976676972" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_3" type="box" pos="3.96429207 4.86128197 0.359633385" quat="0.703747736 0 0 -0.710449944" size="0.198904478 0.395315517 0.00976676972" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_4" type="box" pos="3.96429207 4.86128197 0.6595" quat="0.703747736 0 0 -0.710449944" size="0.198904478 0.395315517 0.00976676972" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_5" type="box" pos="3.96429207 4.86128197 0.959366615" quat="0.703747736 0 0 -0.710449944" size="0.198904478 0.395315517 0.00976676972" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_6" type="box" pos="3.96429207 4.86128197 1.25923323" quat="0.703747736 0 0 -0.710449944" size="0.198904478 0.395315517 0.00976676972" material="mat_furniture_1" group="0" />
  <geom name="furniture_2_0" type="box" pos="4.80874624 1.66596408 0.514771023" quat="0.0190208124 0 0 -0.999819088" size="0.242220964 0.459635741 0.406228977" material="mat_furniture_2" group="0" />
  <geom name="furniture_2_1" type="box" pos="4.98520103 2.0825641 0.0542710228" quat="0.0190208124 0 0 -0.999819088" size="0.0200485715 0.0200485715 0.0542710228" material="mat_furniture_2" group="0" />
  <geom name="furniture_2_2" type="box" pos="4.60113435 2.06794565 0.0542710228" quat="0.0190208124 0 0 -0.999819088" size="0.0200485715 0.0200485715 0.0542710228" material="mat_furniture_2" group="0" />
  <geom name="furniture_2_3" type="box" pos="5.01635812 1.26398251 0.0542710228" quat="0.0190208124 0 0 -0.999819088" size="0.0200485715 0.0200485715 0.0542710228" material="mat_furniture_2" group="0" />
  <geom name="furniture_2_4" type="box" pos="4.63229144 1.24936405 0.0542710228" quat="0.0190208124 0 0 -0.999819088" size="0.0200485715 0.0200485715 0.0542710228" material="mat_furniture_2" group="0" />
  <geom name="furniture_3_0" type="box" pos="8.5111589 1.15757972 0.352589954" quat="0.708539611 0 0 0.705671042" size="0.963370098 0.503429948 0.107410046" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_1" type="box" pos="8.51108289 1.13884417 0.197556692" quat="0.708539611 0 0 0.705671042" size="1.01210579 0.533429948 0.0476232157" material="mat_furniture_3_1" group="0" />
  <geom name="furniture_3_2" type="box" pos="8.50711388 0.160482127 0.656478371" quat="0.708539611 0 0 0.705671042" size="0.0337356962 0.533429948 0.506544895" material="mat_furniture_3_1" group="0" />
  <geom name="furniture_3_3" type="box" pos="8.99060583 0.174785137 0.074966738" quat="0.708539611 0 0 0.705671042" size="0.03 0.03 0.074966738" material="mat_furniture_3_1" group="0" />
  <geom name="furniture_3_4" type="box" pos="8.9984119 2.09898089 0.074966738" quat="0.708539611 0 0 0.705671042" size="0.03 0.03 0.074966738" material="mat_furniture_3_1" group="0" />
  <geom name="furniture_3_5" type="box" pos="8.02375389 0.178707457 0.074966738" quat="0.708539611 0 0 0.705671042" size="0.03 0.03 0.074966738" material="mat_furniture_3_1" group="0" />
  <geom name="furniture_3_6" type="box" pos="8.03155996 2.10290321 0.074966738" quat="0.708539611 0 0 0.705671042" size="0.03 0.03 0.074966738" material="mat_furniture_3_1" group="0" />
  <geom name="furniture_4_0" type="box" pos="6.86196254 0.424560702 1.00325433" quat="0.708539611 0 0 0.705671042" size="0.291138112 0.99533031 0.873745675" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_1" type="box" pos="7.8070696 0.178820611 0.0647543251" quat="0.708539611 0 0 0.705671042" size="0.0192341167 0.0192341167 0.0647543251" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_2" type="box" pos="7.80903229 0.66262462 0.0647543251" quat="0.708539611 0 0 0.705671042" size="0.0192341167 0.0192341167 0.0647543251" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_3" type="box" pos="5.91489278 0.186496785 0.0647543251" quat="0.708539611 0 0 0.705671042" size="0.0192341167 0.0192341167 0.0647543251" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_4" type="box" pos="5.91685547 0.670300794 0.0647543251" quat="0.708539611 0 0 0.705671042" size="0.0192341167 0.0192341167 0.0647543251" material="mat_furniture_4" group="0" />
  <geom name="furniture_5_0" type="box" pos="9.92685458 2.74012646 0.318515065" quat="0 0 0 1" size="0.223145421 0.229759939 0.169484935" material="mat_furniture_5" group="0" />
  <geom name="furniture_5_1" type="box" pos="10.1025112 2.9223976 0.0745150649" quat="0 0 0 1" size="0.0174888038 0.0174888038 0.0745150649" material="mat_furniture_5" group="0" />
  <geom name="furniture_5_2" type="box" pos="9.75119796 2.9223976 0.0745150649" quat="0 0 0 1" size="0.0174888038 0.0174888038 0.0745150649" material="mat_furniture_5" group="0" />
  <geom name="furniture_5_3" type="box" pos="10.1025112 2.55785533 0.0745150649" quat="0 0 0 1" size="0.0174888038 0.0174888038 0.0745150649" material="mat_furniture_5" group="0" />
  <geom name="furniture_5_4" type="box" pos="9.75119796 2.55785533 0.0745150649" quat="0 0 0 1" size="0.0174888038 0.0174888038 0.0745150649" material="mat_furniture_5" group="0" />
  <geom name="furniture_6_0" type="box" pos="9.96028912 1.22023185 0.676" quat="0 0 0 1" size="0.189710884 0.00941228824 0.676" material="mat_furniture_6" group="0" />
  <geom name="furniture_6_1" type="box" pos="9.96028912 0.189700663 0.676" quat="0 0 0 1" size="0.189710884 0.00941228824 0.676" material="mat_furniture_6" group="0" />
  <geom name="furniture_6_2" type="box" pos="9.96028912 0.704966256 0.0590736529" quat="0 0 0 1" size="0.189710884 0.505853305 0.00907365291" material="mat_furniture_6" group="0" />
  <geom name="furniture_6_3" type="box" pos="9.96028912 0.704966256 0.380036826" quat="0 0 0 1" size="0.189710884 0.505853305 0.00907365291" material="mat_furniture_6" group="0" />
  <geom name="furniture_6_4" type="box" pos="9.96028912 0.704966256 0.701" quat="0 0 0 1" size="0.189710884 0.505853305 0.00907365291" material="mat_furniture_6" group="0" />
  <geom name="furniture_6_5" type="box" pos="9.96028912 0.704966256 1.02196317" quat="0 0 0 1" size="0.189710884 0.505853305 0.00907365291" material="mat_furniture_6" group="0" />
  <geom name="furniture_6_6" type="box" pos="9.96028912 0.704966256 1.34292635" quat="0 0 0 1" size="0.189710884 0.505853305 0.00907365291" material="mat_furniture_6" group="0" />
  <geom name="furniture_7_0" type="box" pos="5.25953647 2.33761091 2.01926197" quat="0.999986897 0 0 0.00511925268" size="0.003 0.239693132 0.227505213" material="mat_furniture_7" group="0" />
  <geom name="furniture_7_1" type="box" pos="5.24691705 2.3374817 2.01926197" quat="0.999986897 0 0 0.00511925268" size="0.00962008541 0.27818792 0.266" material="mat_furniture_7_1" group="0" />
  <geom name="furniture_8_0" type="box" pos="10.0420105 2.13136995 1.01611682" quat="0 0 0 1" size="0.107989461 0.308346238 0.0126015128" material="mat_furniture_8" group="0" />
  <geom name="furniture_8_1" type="box" pos="10.0420105 2.13136995 1.80727004" quat="0 0 0 1" size="0.107989461 0.308346238 0.0126015128" material="mat_furniture_8" group="0" />
  <geom name="furniture_9_0" type="box" pos="6.84596819 1.99073791 0.12" quat="0.705671042 0 0 -0.708539611" size="0.153066572 0.102155068 0.12" material="mat_furniture_9" group="0" />
  <geom name="furniture_10_0" type="box" pos="5.42253187 1.31084206 0.071" quat="0.705671042 0 0 -0.708539611" size="0.18324671 0.148517445 0.071" material="mat_furniture_10" group="0" />
  <geom name="furniture_11_0" type="box" pos="6.68204583 7.89212347 0.561396302" quat="0.707106781 0 0 -0.707106781" size="0.247876532 0.416711842 0.486603698" material="mat_furniture_11" group="0" />
  <geom name="furniture_11_1" type="box" pos="6.31491253 8.09042146 0.0373963016" quat="0.707106781 0 0 -0.707106781" size="0.0195785363 0.0195785363 0.0373963016" material="mat_furniture_11" group="0" />
  <geom name="furniture_11_2" type="box" pos="6.31491253 7.69382547 0.0373963016" quat="0.707106781 0 0 -0.707106781" size="0.0195785363 0.0195785363 0.0373963016" material="mat_furniture_11" group="0" />
  <geom name="furniture_11_3" type="box" pos="7.04917914 8.09042146 0.0373963016" quat="0.707106781 0 0 -0.707106781" size="0.0195785363 0.0195785363 0.0373963016" material="mat_furniture_11" group="0" />
  <geom name="furniture_11_4" type="box" pos="7.04917914 7.69382547 0.0373963016" quat="0.707106781 0 0 -0.707106781" size="0.0195785363 0.0195785363 0.0373963016" material="mat_furniture_11" group="0" />
  <geom name="furniture_12_0" type="box" pos="8.59658437 4.83149692 0.722298722" quat="0.707106781 0 0 -0.707106781" size="0.313949571 0.328436168 0.0217012783" material="mat_furniture_12" group="0" />
  <geom name="furniture_12_1" type="box" pos="8.36921949 5.0443752 0.350298722" quat="0.707106781 0 0 -0.707106781" size="0.0266510728 0.0266510728 0.350298722" material="mat_furniture_12_1" group="0" />
  <geom name="furniture_12_2" type="box" pos="8.82394925 5.0443752 0.350298722" quat="0.707106781 0 0 -0.707106781" size="0.0266510728 0.0266510728 0.350298722" material="mat_furniture_12_1" group="0" />
  <geom name="furniture_12_3" type="box" pos="8.36921949 4.61861864 0.350298722" quat="0.707106781 0 0 -0.707106781" size="0.0266510728 0.0266510728 0.350298722" material="mat_furniture_12_1" group="0" />
  <geom name="furniture_12_4" type="box" pos="8.82394925 4.61861864 0.350298722" quat="0.707106781 0 0 -0.707106781" size="0.0266510728 0.0266510728 0.350298722" material="mat_furniture_12_1" group="0" />
  <geom name="furniture_13_0" type="box" pos="9.24243379 4.83149692 0.441343318" quat="0.707106781 0 0 -0.707106781" size="0.237413254 0.237413254 0.0246822555" material="mat_furniture_13" group="0" />
  <geom name="furniture_13_1" type="box" pos="9.04190718 5.03202353 0.208330531" quat="0.707106781 0 0 -0.707106781" size="0.0168866426 0.0168866426 0.208330531" material="mat_furniture_13" group="0" />
  <geom name="furniture_13_2" type="box" pos="9.4429604 5.03202353 0.208330531" quat="0.707106781 0 0 -0.707106781" size="0.0168866426 0.0168866426 0.208330531" material="mat_furniture_13" group="0" />
  <geom name="furniture_13_3" type="box" pos="9.04190718 4.63097031 0.208330531" quat="0.707106781 0 0 -0.707106781" size="0.0168866426 0.0168866426 0.208330531" material="mat_furniture_13" group="0" />
  <geom name="furniture_13_4" type="box" pos="9.4429604 4.63097031 0.208330531" quat="0.707106781 0 0 -0.707106781" size="0.0168866426 0.0168866426 0.208330531" material="mat_furniture_13" group="0" />
  <geom name="furniture_13_5" type="box" pos="9.45779753 4.83149692 0.694512787" quat="0.707106781 0 0 -0.707106781" size="0.237413254 0.022049515 0.228487213" material="mat_furniture_13" group="0" />
  <geom name="furniture_14_0" type="box" pos="7.95073495 4.83149692 0.463956623" quat="0 0 0 1" size="0.237413254 0.237413254 0.0153809572" material="mat_furniture_14" group="0" />
  <geom name="furniture_14_1" type="box" pos="8.15015187 5.03091384 0.224287833" quat="0 0 0 1" size="0.0179963365 0.0179963365 0.224287833" material="mat_furniture_14" group="0" />
  <geom name="furniture_14_2" type="box" pos="7.75131803 5.03091384 0.224287833" quat="0 0 0 1" size="0.0179963365 0.0179963365 0.224287833" material="mat_furniture_14" group="0" />
  <geom name="furniture_14_3" type="box" pos="8.15015187 4.63208 0.224287833" quat="0 0 0 1" size="0.0179963365 0.0179963365 0.224287833" material="mat_furniture_14" group="0" />
  <geom name="furniture_14_4" type="box" pos="7.75131803 4.63208 0.224287833" quat="0 0 0 1" size="0.0179963365 0.0179963365 0.224287833" material="mat_furniture_14" group="0" />
  <geom name="furniture_14_5" type="box" pos="7.73525319 4.83149692 0.66316879" quat="0 0 0 1" size="0.0219314933 0.237413254 0.18383121" material="mat_furniture_14" group="0" />
  <geom name="furniture_15_0" type="box" pos="9.9595935 4.70349378 0.8145" quat="0 0 0 1" size="0.190406504 0.00993432937 0.8145" material="mat_furniture_15" group="0" />
  <geom name="furniture_15_1" type="box" pos="9.9595935 3.35386973 0.8145" quat="0 0 0 1" size="0.190406504 0.00993432937 0.8145" material="mat_furniture_15" group="0" />
  <geom name="furniture_15_2" type="box" pos="9.9595935 4.02868175 0.0600954916" quat="0 0 0 1" size="0.190406504 0.664877695 0.0100954916" material="mat_furniture_15" group="0" />
  <geom name="furniture_15_3" type="box" pos="9.9595935 4.02868175 0.371857295" quat="0 0 0 1" size="0.190406504 0.664877695 0.0100954916" material="mat_furniture_15" group="0" />
  <geom name="furniture_15_4" type="box" pos="9.9595935 4.02868175 0.683619098" quat="0 0 0 1" size="0.190406504 0.664877695 0.0100954916" material="mat_furniture_15" group="0" />
  <geom name="furniture_15_5" type="box" pos="9.9595935 4.02868175 0.995380902" quat="0 0 0 1" size="0.190406504 0.664877695 0.0100954916" material="mat_furniture_15" group="0" />
  <geom name="furniture_15_6" type="box" pos="9.9595935 4.02868175 1.30714271" quat="0 0 0 1" size="0.190406504 0.664877695 0.0100954916" material="mat_furniture_15" group="0" />
  <geom name="furniture_15_7" type="box" pos="9.9595935 4.02868175 1.61890451" quat="0 0 0 1" size="0.190406504 0.664877695 0.0100954916" material="mat_furniture_15" group="0" />
  <geom name="furniture_16_0" type="box" pos="8.29016796 5.6226782 1.84900205" quat="0.707106781 0 0 -0.707106781" size="0.003 0.218991798 0.15053286" material="mat_furniture_16" group="0" />
  <geom name="furniture_16_1" type="box" pos="8.29016796 5.6328391 1.84900205" quat="0.707106781 0 0 -0.707106781" size="0.00716090043 0.269458939 0.201" material="mat_furniture_16_1" group="0" />
  <geom name="window_0" type="box" pos="2.62037848 0.0150007539 1.5" quat="0.999998016 0 0 0.00199202002" size="0.7396433 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_1" type="box" pos="5.16993126 1.5686133 1.5" quat="0.693529112 0 0 0.720428602" size="0.701349775 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_2" type="box" pos="7.70461461 0.0150007817 1.5" quat="0.999997943 0 0 -0.00202838505" size="0.608842545 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_3" type="box" pos="10.265 1.585 1.5" quat="0.707106781 0 0 0.707106781" size="0.600026476 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_4" type="box" pos="9.06457014 3.15999903 1.5" quat="0.00226242607 0 0 -0.999997441" size="0.454332496 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_5" type="box" pos="10.265 4.42 1.5" quat="0.707106781 0 0 0.707106781" size="0.470026752 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_6" type="box" pos="6.435 8.255 1.5" quat="0 0 0 1" size="0.72859736 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_7" type="box" pos="5.08500885 6.69629681 1.5" quat="0.70226398 0 0 -0.71191664" size="0.435606001 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_8" type="box" pos="3.98590043 5.17499573 1.5" quat="0.00473917682 0 0 0.99998877" size="0.534027739 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_9" type="box" pos="0.0650130825 3.84657655 1.5" quat="0.701214937 0 0 -0.712949937" size="0.562655206 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_10" type="box" pos="1.48070894 2.55500265 1.5" quat="0.999993039 0 0 0.00373126536" size="0.603018686 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_11" type="box" pos="1.51931656 2.62499754 1.5" quat="0.00359705249 0 0 -0.999993531" size="0.43768702 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_0" type="box" pos="3.98231496 2.6 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_1" type="box" pos="7.70282787 1.58661175 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_2" type="box" pos="7.24419856 5.23361498 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="screen_0" type="box" pos="5.23999921 1.58515358 1.15" quat="0.703477657 0 0 0.710717374" size="0.400497526 0.015 0.225279859" material="mat_screen" contype="0" conaffinity="0" group="3" />
  <geom name="contact_shadows" type="mesh" mesh="mesh_contact_shadows" material="mat_shadow" contype="0" conaffinity="0" group="3" />
  <body name="cylinder_red" mocap="true" pos="0 0 -50">
   <geom name="cylinder_red" type="cylinder" size="0.15 0.5" pos="0 0 0.5" material="mat_goal_red" group="1" />
  </body>
  <body name="cylinder_green" mocap="true" pos="1 0 -50">
   <geom name="cylinder_green" type="cylinder" size="0.15 0.5" pos="0 0 0.5" material="mat_goal_green" group="1" />
  </body>
  <body name="cylinder_blue" mocap="true" pos="2 0 -50">
   <geom name="cylinder_blue" type="cylinder" size="0.15 0.5" pos="0 0 0.5" material="mat_goal_blue" group="1" />
  </body>
  <body name="cylinder_cyan" mocap="true" pos="3 0 -50">
   <geom name="cylinder_cyan" type="cylinder" size="0.15 0.5" pos="0 0 0.5" material="mat_goal_cyan" group="1" />
  </body>
  <body name="cylinder_magenta" mocap="true" pos="4 0 -50">
   <geom name="cylinder_magenta" type="cylinder" size="0.15 0.5" pos="0 0 0.5" material="mat_goal_magenta" group="1" />
  </body>
  <body name="cylinder_yellow" mocap="true" pos="5 0 -50">
   <geom name="cylinder_yellow" type="cylinder" size="0.15 0.5" pos="0 0 0.5" material="mat_goal_yellow" group="1" />
  </body>
  <body name="cylinder_black" mocap="true" pos="6 0 -50">
   <geom name="cylinder_black" type="cylinder" size="0.15 0.5" pos="0 0 0.5" material="mat_goal_black" group="1" />
  </body>
  <body name="cylinder_white" mocap="true" pos="7 0 -50">
   <geom name="cylinder_white" type="cylinder" size="0.15 0.5" pos="0 0 0.5" material="mat_goal_white" group="1" />
  </body>
  <body name="agent" mocap="true" pos="0 0 0">
   <camera name="agent_camera" pos="0 0 0.88" xyaxes="0 -1 0 0 0 1" fovy="79" />
  </body>
 </worldbody>
</mujoco>
