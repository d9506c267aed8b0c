<mujoco model="sgolam_house_0000">
 <compiler angle="radian" autolimits="true" />
 <option timestep="0.01">
  <flag contact="disable" gravity="disable" constraint="disable" equality="disable" actuation="disable" />
 </option>
 <statistic extent="7.39138011" center="5 5.25 1.25" />
 <visual>
  <global offwidth="256" offheight="256" />
  <quality offsamples="0" shadowsize="0" numquads="1" numstacks="4" />
  <map znear="0.00270585462" zfar="2.70585462" />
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
  <material name="mat_floor_0" texture="tex_wood" texuniform="true" texrepeat="2 2" rgba="0.857279611 0.857279611 0.857279611 1" emission="0.193480021" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_0" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.749256388 0.687552921 0.572960767 1" emission="0.193480021" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_1" texture="tex_tiles" texuniform="true" texrepeat="3.33333333 3.33333333" rgba="0.811861749 0.811861749 0.811861749 1" emission="0.200592341" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_1" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.95 0.95 0.94 1" emission="0.200592341" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_2" texture="tex_fabric" texuniform="true" texrepeat="4 4" rgba="0.787300331 0.787300331 0.787300331 1" emission="0.228637581" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_2" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.95 0.95 0.94 1" emission="0.228637581" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_3" texture="tex_tiles" texuniform="true" texrepeat="3.33333333 3.33333333" rgba="0.625493847 0.625493847 0.625493847 1" emission="0.198909236" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_3" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.754958506 0.754958506 0.747011575 1" emission="0.198909236" specular="0" shininess="0" reflectance="0" />
  <material name="mat_shell" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.584825321 0.536663236 0.447219363 1" emission="0.193480021" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_mesh" texture="tex_floor" texuniform="false" texrepeat="0.5 0.5" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor" file="mesh_floor.obj" inertia="shell" />
  <material name="mat_floor_1_mesh" texture="tex_tiles" texuniform="false" texrepeat="1.66666667 1.66666667" rgba="0.649728852 0.649728852 0.649728852 1" emission="0.200592341" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor_1" file="mesh_floor_1.obj" inertia="shell" />
  <material name="mat_floor_2_mesh" texture="tex_fabric" texuniform="false" texrepeat="2 2" rgba="0.64013798 0.64013798 0.64013798 1" emission="0.228637581" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor_2" file="mesh_floor_2.obj" inertia="shell" />
  <material name="mat_ceiling_mesh" texture="tex_ceiling" texuniform="false" texrepeat="0.25 0.25" specular="0" shininess="0" reflectance="0" rgba="0.999999732 0.999999732 0.999999732 1" />
  <mesh name="mesh_ceiling" file="mesh_ceiling.obj" inertia="shell" />
  <material name="mat_ceiling_1_mesh" texture="tex_furniture" texuniform="false" texrepeat="0.25 0.25" rgba="0.754041539 0.754041539 0.746104259 1" emission="0.200592341" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_ceiling_1" file="mesh_ceiling_1.obj" inertia="shell" />
  <material name="mat_ceiling_2_mesh" texture="tex_furniture" texuniform="false" texrepeat="0.25 0.25" rgba="0.738997463 0.738997463 0.731218543 1" emission="0.228637581" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_ceiling_2" file="mesh_ceiling_2.obj" inertia="shell" />
  <material name="mat_shell_mesh" texture="tex_plaster" texuniform="false" texrepeat="0.4 0.4" rgba="0.566574308 0.519915247 0.433262706 1" emission="0.193480021" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_outer_shell" file="mesh_outer_shell.obj" inertia="shell" />
  <material name="mat_wall_0_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.585037461 0.536857905 0.447381588 1" emission="0.228637581" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_0_1" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.60526922 0.55542352 0.462852933 1" emission="0.228637581" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_1_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.581692867 0.575504645 0.556939979 1" emission="0.198909236" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_1_1" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.586526241 0.5802866 0.561567678 1" emission="0.198909236" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_2_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.638852998 0.63205669 0.611667764 1" emission="0.200592341" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_2_1" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.621274237 0.614664936 0.594837036 1" emission="0.200592341" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_0" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.086 0.499 0.121 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_0_4" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.245 0.3 0.395 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.545 0.778 0.771 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_1_5" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.051 0.051 0.046 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_2" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.888869262 0.865872644 0.865872644 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_2_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.686927028 0.68992671 0.694926179 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_3" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.53 0.444 0.706 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_4" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.764661834 0.774300429 0.761448969 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_4_4" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.468 0.218 0.307 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_5" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.705 0.606 0.528 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_6" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.554 0.499 0.47 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_6_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.679065811 0.680970624 0.682875437 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_7" texture="tex_furniture_carpet" texuniform="true" texrepeat="1 1" rgba="0.279 0.187 0.414 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_8" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.111 0.112 0.105 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_8_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.069 0.065 0.067 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_9" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.583 0.458 0.408 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_9_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.655793551 0.664777025 0.67974948 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_10" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.001 0.568 0.635 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_10_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.502 0.596 0.69 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_11" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.316 0.263 0.148 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_11_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.68523037 0.725154613 0.695007736 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_12" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.658593244 0.668364657 0.682044635 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_13" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.618 0.532 0.444 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_14" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.486 0.399 0.337 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_15" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.680171838 0 0.612694473 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_15_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.856388375 0.84104435 0.806520295 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_16" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.244 0.339 0.177 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_17" texture="tex_furniture_carpet" texuniform="true" texrepeat="1 1" rgba="0.693937474 0.0346968737 0.663205957 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_18" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.612998596 0.139999679 0.0779998214 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_19" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.168 0.308 0.286 1" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_furniture_19_0" file="mesh_furniture_19_0.obj" inertia="shell" />
  <material name="mat_furniture_20" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.555 0.456 0.732 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_20_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.693570027 0.67812616 0.687252082 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_21" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.71436208 0.700216296 0.727721987 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_22" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.711639108 0.69469532 0.704272244 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_23" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.083 0.07 0.077 1" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_contact_shadows" file="mesh_contact_shadows.obj" inertia="shell" />
 </asset>
 <worldbody>
  <light name="light_0" type="directional" castshadow="false" pos="0 0 9.89138011" dir="-1 0 -1" ambient="0.05 0.05 0.05" diffuse="0.375 0.375 0.375" specular="0 0 0" />
  <light name="light_1" type="directional" castshadow="false" pos="0 0 9.89138011" dir="0.5 1 0" ambient="0.05 0.05 0.05" diffuse="0.2 0.2 0.2" specular="0 0 0" />
  <light name="lamp_1" type="spot" castshadow="false" pos="2.45003841 1.77463914 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.304982013 0.289732912 0.259234711" specular="0 0 0" />
  <light name="lamp_2" type="spot" castshadow="false" pos="6.41284113 8.97052379 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.353810382 0.336119863 0.300738824" specular="0 0 0" />
  <light name="lamp_3" type="spot" castshadow="false" pos="1.5 9 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.304004701 0.288804466 0.258403996" specular="0 0 0" />
  <geom name="floor" type="mesh" mesh="mesh_floor" material="mat_floor_mesh" group="0" />
  <geom name="floor_0" type="box" pos="7.25 3.75 -0.05" quat="0.707106781 0 0 0.707106781" size="3.75 2.75 0.05" material="mat_floor_0" group="0" />
  <geom name="floor_1" type="mesh" mesh="mesh_floor_1" material="mat_floor_1_mesh" group="0" />
  <geom name="floor_2" type="mesh" mesh="mesh_floor_2" material="mat_floor_2_mesh" group="0" />
  <geom name="floor_3" type="box" pos="1.5 9 -0.05" quat="1 0 0 0" size="1.5 1.5 0.05" material="mat_floor_3" group="0" />
  <geom name="ceiling" type="mesh" mesh="mesh_ceiling" material="mat_ceiling_mesh" group="0" />
  <geom name="ceiling_0" type="box" pos="7.25 3.75 2.55" quat="0.707106781 0 0 0.707106781" size="3.75 2.75 0.05" material="mat_ceiling_0" group="0" />
  <geom name="ceiling_1" type="mesh" mesh="mesh_ceiling_1" material="mat_ceiling_1_mesh" group="0" />
  <geom name="ceiling_2" type="mesh" mesh="mesh_ceiling_2" material="mat_ceiling_2_mesh" group="0" />
  <geom name="ceiling_3" type="box" pos="1.5 9 2.55" quat="1 0 0 0" size="1.5 1.5 0.05" material="mat_ceiling_3" group="0" />
  <geom name="outer_shell" type="mesh" mesh="mesh_outer_shell" material="mat_shell_mesh" group="0" />
  <geom name="wall_0_0" type="box" pos="4.645 7.5 1.25" xyaxes="1 0 0 0 0 1" size="0.145 1.25 0.05" material="mat_wall_0_0" group="0" />
  <geom name="wall_0_1" type="box" pos="7.725 7.5 1.25" xyaxes="1 0 0 0 0 1" size="2.275 1.25 0.05" material="mat_wall_0_1" group="0" />
  <geom name="lintel_0_0" type="box" pos="5.12 7.5 2.25" xyaxes="1 0 0 0 0 1" size="0.33 0.25 0.05" material="mat_shell" group="0" />
  <geom name="wall_1_0" type="box" pos="3 7.9975 1.25" xyaxes="0 1 0 0 0 1" size="0.4975 1.25 0.05" material="mat_wall_1_0" group="0" />
  <geom name="wall_1_1" type="box" pos="3 9.8925 1.25" xyaxes="0 1 0 0 0 1" size="0.6075 1.25 0.05" material="mat_wall_1_1" group="0" />
  <geom name="lintel_1_0" type="box" pos="3 8.89 2.25" xyaxes="0 1 0 0 0 1" size="0.395 0.25 0.05" material="mat_shell" group="0" />
  <geom name="wall_2_0" type="box" pos="4.5 0.6575 1.25" xyaxes="0 1 0 0 0 1" size="0.6575 1.25 0.05" material="mat_wall_2_0" group="0" />
  <geom name="wall_2_1" type="box" pos="4.5 2.7125 1.25" xyaxes="0 1 0 0 0 1" size="0.7875 1.25 0.05" material="mat_wall_2_1" group="0" />
  <geom name="lintel_2_0" type="box" pos="4.5 1.62 2.25" xyaxes="0 1 0 0 0 1" size="0.305 0.25 0.05" material="mat_shell" group="0" />
  <geom name="furniture_0_0" type="box" pos="9.4990681 1.97727528 0.262164745" quat="0 0 0 1" size="0.4809319 1.09678019 0.159318922" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_1" type="box" pos="9.87465328 1.97727528 0.637241834" quat="0 0 0 1" size="0.105346718 1.09678019 0.215758166" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_2" type="box" pos="9.39372138 2.99406221 0.538219131" quat="0 0 0 1" size="0.375585183 0.0799932487 0.116735464" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_3" type="box" pos="9.39372138 0.96048834 0.538219131" quat="0 0 0 1" size="0.375585183 0.0799932487 0.116735464" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_4" type="box" pos="9.915 3.00905546 0.0514229119" quat="0 0 0 1" size="0.025 0.025 0.0514229119" material="mat_furniture_0_4" group="0" />
  <geom name="furniture_0_5" type="box" pos="9.0831362 3.00905546 0.0514229119" quat="0 0 0 1" size="0.025 0.025 0.0514229119" material="mat_furniture_0_4" group="0" />
  <geom name="furniture_0_6" type="box" pos="9.915 0.945495092 0.0514229119" quat="0 0 0 1" size="0.025 0.025 0.0514229119" material="mat_furniture_0_4" group="0" />
  <geom name="furniture_0_7" type="box" pos="9.0831362 0.945495092 0.0514229119" quat="0 0 0 1" size="0.025 0.025 0.0514229119" material="mat_furniture_0_4" group="0" />
  <geom name="furniture_1_0" type="box" pos="9.11967366 0.261432912 0.347578708" quat="0.707106781 0 0 0.707106781" size="0.241432912 0.811127771 0.216421292" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_1" type="box" pos="9.88116551 0.0696359191 0.0655787078" quat="0.707106781 0 0 0.707106781" size="0.0196359191 0.0196359191 0.0655787078" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_2" type="box" pos="9.88116551 0.453229906 0.0655787078" quat="0.707106781 0 0 0.707106781" size="0.0196359191 0.0196359191 0.0655787078" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_3" type="box" pos="8.35818181 0.0696359191 0.0655787078" quat="0.707106781 0 0 0.707106781" size="0.0196359191 0.0196359191 0.0655787078" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_4" type="box" pos="8.35818181 0.453229906 0.0655787078" quat="0.707106781 0 0 0.707106781" size="0.0196359191 0.0196359191 0.0655787078" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_5" type="box" pos="9.11967366 0.085 0.895832442" quat="0.707106781 0 0 0.707106781" size="0.025 0.556843646 0.331832442" material="mat_furniture_1_5" group="0" />
  <geom name="furniture_2_0" type="box" pos="8.22074696 1.4988618 0.406740142" quat="0.970292164 0 0 0.241936182" size="0.56596661 0.323139361 0.0202598584" material="mat_furniture_2" group="0" />
  <geom name="furniture_2_1" type="box" pos="7.92326092 1.11306539 0.193240142" quat="0.970292164 0 0 0.241936182" size="0.0289685649 0.0289685649 0.193240142" material="mat_furniture_2_1" group="0" />
  <geom name="furniture_2_2" type="box" pos="7.73455699 1.46794066 0.193240142" quat="0.970292164 0 0 0.241936182" size="0.0289685649 0.0289685649 0.193240142" material="mat_furniture_2_1" group="0" />
  <geom name="furniture_2_3" type="box" pos="8.70693694 1.52978293 0.193240142" quat="0.970292164 0 0 0.241936182" size="0.0289685649 0.0289685649 0.193240142" material="mat_furniture_2_1" group="0" />
  <geom name="furniture_2_4" type="box" pos="8.51823301 1.8846582 0.193240142" quat="0.970292164 0 0 0.241936182" size="0.0289685649 0.0289685649 0.193240142" material="mat_furniture_2_1" group="0" />
  <geom name="furniture_3_0" type="box" pos="9.80829793 5.06580319 0.6345" quat="0 0 0 1" size="0.171702067 0.0113945267 0.6345" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_1" type="box" pos="9.80829793 3.85516128 0.6345" quat="0 0 0 1" size="0.171702067 0.0113945267 0.6345" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_2" type="box" pos="9.80829793 4.46048223 0.0601438528" quat="0 0 0 1" size="0.171702067 0.59392643 0.0101438528" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_3" type="box" pos="9.80829793 4.46048223 0.359821926" quat="0 0 0 1" size="0.171702067 0.59392643 0.0101438528" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_4" type="box" pos="9.80829793 4.46048223 0.6595" quat="0 0 0 1" size="0.171702067 0.59392643 0.0101438528" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_5" type="box" pos="9.80829793 4.46048223 0.959178074" quat="0 0 0 1" size="0.171702067 0.59392643 0.0101438528" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_6" type="box" pos="9.80829793 4.46048223 1.25885615" quat="0 0 0 1" size="0.171702067 0.59392643 0.0101438528" material="mat_furniture_3" group="0" />
  <geom name="furniture_4_0" type="box" pos="7.32314643 5.08533305 0.23777937" quat="0.532953992 0 0 -0.846144221" size="0.400447025 0.384225418 0.181678971" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_1" type="box" pos="7.05722425 5.21268155 0.609229171" quat="0.532953992 0 0 -0.846144221" size="0.400447025 0.0893826757 0.189770829" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_2" type="box" pos="7.55361446 5.35964116 0.501507785" quat="0.532953992 0 0 -0.846144221" size="0.0535015131 0.294842742 0.0820494438" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_3" type="box" pos="7.25390899 4.7338126 0.501507785" quat="0.532953992 0 0 -0.846144221" size="0.0535015131 0.294842742 0.0820494438" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_4" type="box" pos="7.18011954 5.52575658 0.0280501994" quat="0.532953992 0 0 -0.846144221" size="0.025 0.025 0.0280501994" material="mat_furniture_4_4" group="0" />
  <geom name="furniture_4_5" type="box" pos="7.75594593 5.24999684 0.0280501994" quat="0.532953992 0 0 -0.846144221" size="0.025 0.025 0.0280501994" material="mat_furniture_4_4" group="0" />
  <geom name="furniture_4_6" type="box" pos="6.89034692 4.92066926 0.0280501994" quat="0.532953992 0 0 -0.846144221" size="0.025 0.025 0.0280501994" material="mat_furniture_4_4" group="0" />
  <geom name="furniture_4_7" type="box" pos="7.46617332 4.64490953 0.0280501994" quat="0.532953992 0 0 -0.846144221" size="0.025 0.025 0.0280501994" material="mat_furniture_4_4" group="0" />
  <geom name="furniture_5_0" type="box" pos="7.98211972 7.22229711 0.598137485" quat="0.707106781 0 0 -0.707106781" size="0.207702891 0.594198647 0.502862515" material="mat_furniture_5" group="0" />
  <geom name="furniture_5_1" type="box" pos="7.43589817 7.3820229 0.0476374852" quat="0.707106781 0 0 -0.707106781" size="0.0179771026 0.0179771026 0.0476374852" material="mat_furniture_5" group="0" />
  <geom name="furniture_5_2" type="box" pos="7.43589817 7.06257132 0.0476374852" quat="0.707106781 0 0 -0.707106781" size="0.0179771026 0.0179771026 0.0476374852" material="mat_furniture_5" group="0" />
  <geom name="furniture_5_3" type="box" pos="8.52834126 7.3820229 0.0476374852" quat="0.707106781 0 0 -0.707106781" size="0.0179771026 0.0179771026 0.0476374852" material="mat_furniture_5" group="0" />
  <geom name="furniture_5_4" type="box" pos="8.52834126 7.06257132 0.0476374852" quat="0.707106781 0 0 -0.707106781" size="0.0179771026 0.0179771026 0.0476374852" material="mat_furniture_5" group="0" />
  <geom name="furniture_6_0" type="box" pos="4.54415049 5.35717627 1.99039617" quat="1 0 0 0" size="0.003 0.319121158 0.217913007" material="mat_furniture_6" group="0" />
  <geom name="furniture_6_1" type="box" pos="4.53057524 5.35717627 1.99039617" quat="1 0 0 0" size="0.0105752449 0.355708151 0.2545" material="mat_furniture_6_1" group="0" />
  <geom name="furniture_7_0" type="box" pos="5.79928978 4.38918909 0.0035" quat="0.707106781 0 0 -0.707106781" size="0.997594953 0.601918331 0.0035" material="mat_furniture_7" group="0" />
  <geom name="furniture_8_0" type="box" pos="4.59699064 2.83140662 1.85867382" quat="1 0 0 0" size="0.003 0.382395986 0.120355851" material="mat_furniture_8" group="0" />
  <geom name="furniture_8_1" type="box" pos="4.58199532 2.83140662 1.85867382" quat="1 0 0 0" size="0.011995319 0.413040134 0.151" material="mat_furniture_8_1" group="0" />
  <geom name="furniture_9_0" type="box" pos="8.69011895 6.05432056 0.469783939" quat="0.707106781 0 0 -0.707106781" size="0.463298879 0.273080182 0.0212160613" material="mat_furniture_9" group="0" />
  <geom name="furniture_9_1" type="box" pos="8.51634329 6.41831492 0.224283939" quat="0.707106781 0 0 -0.707106781" size="0.0268055215 0.0268055215 0.224283939" material="mat_furniture_9_1" group="0" />
  <geom name="furniture_9_2" type="box" pos="8.86389461 6.41831492 0.224283939" quat="0.707106781 0 0 -0.707106781" size="0.0268055215 0.0268055215 0.224283939" material="mat_furniture_9_1" group="0" />
  <geom name="furniture_9_3" type="box" pos="8.51634329 5.6903262 0.224283939" quat="0.707106781 0 0 -0.707106781" size="0.0268055215 0.0268055215 0.224283939" material="mat_furniture_9_1" group="0" />
  <geom name="furniture_9_4" type="box" pos="8.86389461 5.6903262 0.224283939" quat="0.707106781 0 0 -0.707106781" size="0.0268055215 0.0268055215 0.224283939" material="mat_furniture_9_1" group="0" />
  <geom name="furniture_10_0" type="box" pos="9.03242127 0.0396024991 1.99793433" quat="0.707106781 0 0 0.707106781" size="0.003 0.161643161 0.204115512" material="mat_furniture_10" group="0" />
  <geom name="furniture_10_1" type="box" pos="9.03242127 0.0283012496 1.99793433" quat="0.707106781 0 0 0.707106781" size="0.00830124957 0.208027649 0.2505" material="mat_furniture_10_1" group="0" />
  <geom name="furniture_11_0" type="box" pos="2.75283755 3.17337516 0.432033617" quat="0.707106781 0 0 -0.707106781" size="0.306624837 1.09260699 0.432033617" material="mat_furniture_11" group="0" />
  <geom name="furniture_11_1" type="box" pos="2.75283755 3.15837516 0.882533617" quat="0.707106781 0 0 -0.707106781" size="0.321624837 1.09260699 0.0184663832" material="mat_furniture_11_1" group="0" />
  <geom name="furniture_11_2" type="box" pos="2.75283755 3.30742554 1.74891108" quat="0.707106781 0 0 -0.707106781" size="0.172574462 1.09260699 0.363503927" material="mat_furniture_11" group="0" />
  <geom name="furniture_12_0" type="box" pos="0.563700264 2.31197539 0.9305" quat="0.940661057 0 0 -0.339347573" size="0.348769113 0.357622108 0.9305" material="mat_furniture_12" group="0" />
  <geom name="furniture_13_0" type="box" pos="2.7427354 0.179062398 1.4291019" quat="0.707106781 0 0 0.707106781" size="0.159062398 0.41147019 0.2645" material="mat_furniture_13" group="0" />
  <geom name="furniture_14_0" type="box" pos="0.715050017 0.869033092 1.64203875" quat="0.876051693 0 0 0.482217203" size="0.192708135 0.346051847 0.29" material="mat_furniture_14" group="0" />
  <geom name="furniture_15_0" type="box" pos="4.51237148 9.4387689 0.471189963" quat="0.707106781 0 0 -0.707106781" size="0.988015784 0.709488847 0.0918100371" material="mat_furniture_15" group="0" />
  <geom name="furniture_15_1" type="box" pos="4.51237148 9.45037656 0.238157165" quat="0.707106781 0 0 -0.707106781" size="1.02962344 0.739488847 0.141222761" material="mat_furniture_15_1" group="0" />
  <geom name="furniture_15_2" type="box" pos="4.51237148 10.4533923 0.508738408" quat="0.707106781 0 0 -0.707106781" size="0.0266076582 0.739488847 0.411804004" material="mat_furniture_15_1" group="0" />
  <geom name="furniture_15_3" type="box" pos="3.82288263 10.43 0.0484672022" quat="0.707106781 0 0 -0.707106781" size="0.03 0.03 0.0484672022" material="mat_furniture_15_1" group="0" />
  <geom name="furniture_15_4" type="box" pos="3.82288263 8.47075312 0.0484672022" quat="0.707106781 0 0 -0.707106781" size="0.03 0.03 0.0484672022" material="mat_furniture_15_1" group="0" />
  <geom name="furniture_15_5" type="box" pos="5.20186033 10.43 0.0484672022" quat="0.707106781 0 0 -0.707106781" size="0.03 0.03 0.0484672022" material="mat_furniture_15_1" group="0" />
  <geom name="furniture_15_6" type="box" pos="5.20186033 8.47075312 0.0484672022" quat="0.707106781 0 0 -0.707106781" size="0.03 0.03 0.0484672022" material="mat_furniture_15_1" group="0" />
  <geom name="furniture_16_0" type="box" pos="7.62988252 7.87318752 1.00612315" quat="0.707106781 0 0 0.707106781" size="0.303187521 0.925415359 0.91587685" material="mat_furniture_16" group="0" />
  <geom name="furniture_16_1" type="box" pos="8.50367696 7.62162092 0.0451231503" quat="0.707106781 0 0 0.707106781" size="0.0216209219 0.0216209219 0.0451231503" material="mat_furniture_16" group="0" />
  <geom name="furniture_16_2" type="box" pos="8.50367696 8.12475412 0.0451231503" quat="0.707106781 0 0 0.707106781" size="0.0216209219 0.0216209219 0.0451231503" material="mat_furniture_16" group="0" />
  <geom name="furniture_16_3" type="box" pos="6.75608808 7.62162092 0.0451231503" quat="0.707106781 0 0 0.707106781" size="0.0216209219 0.0216209219 0.0451231503" material="mat_furniture_16" group="0" />
  <geom name="furniture_16_4" type="box" pos="6.75608808 8.12475412 0.0451231503" quat="0.707106781 0 0 0.707106781" size="0.0216209219 0.0216209219 0.0451231503" material="mat_furniture_16" group="0" />
  <geom name="furniture_17_0" type="box" pos="8.48339399 8.91145702 0.0035" quat="0.707106781 0 0 0.707106781" size="0.890524153 0.583827638 0.0035" material="mat_furniture_17" group="0" />
  <geom name="furniture_18_0" type="box" pos="8.30939414 8.41960246 0.107" quat="0.791431551 0 0 0.611257802" size="0.154307164 0.0917070215 0.107" material="mat_furniture_18" group="0" />
  <geom name="furniture_19_0" type="mesh" mesh="mesh_furniture_19_0" material="mat_furniture_19" group="0" />
  <geom name="furniture_20_0" type="box" pos="1.60713733 7.74352756 0.399825865" quat="0.707106781 0 0 0.707106781" size="0.223527562 0.492784 0.399825865" material="mat_furniture_20" group="0" />
  <geom name="furniture_20_1" type="box" pos="1.60713733 7.75852756 0.815325865" quat="0.707106781 0 0 0.707106781" size="0.238527562 0.492784 0.0156741348" material="mat_furniture_20_1" group="0" />
  <geom name="furniture_21_0" type="box" pos="1.44907159 10.0133077 0.209" quat="0.707106781 0 0 -0.707106781" size="0.275216004 0.175541715 0.209" material="mat_furniture_21" group="0" />
  <geom name="furniture_21_1" type="box" pos="1.44907159 10.3842618 0.36039451" quat="0.707106781 0 0 -0.707106781" size="0.0957381703 0.215541715 0.36039451" material="mat_furniture_21" group="0" />
  <geom name="furniture_22_0" type="box" pos="0.387462945 8.68287692 0.2735" quat="1 0 0 0" size="0.367462945 0.755479581 0.2735" material="mat_furniture_22" group="0" />
  <geom name="furniture_23_0" type="box" pos="1.74617831 7.68797406 1.65849887" quat="0.707106781 0 0 0.707106781" size="0.16797406 0.316258383 0.2625" material="mat_furniture_23" group="0" />
  <geom name="window_0" type="box" pos="4.405 5.5 1.5" quat="0.707106781 0 0 -0.707106781" size="0.424239478 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_0" type="box" pos="7.25 3.75 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_1" type="box" pos="2.45003841 1.77463914 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_2" type="box" pos="6.41284113 8.97052379 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_3" type="box" pos="1.5 9 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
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
