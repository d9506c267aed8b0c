<mujoco model="sgolam_house_0006">
 <compiler angle="radian" autolimits="true" />
 <option timestep="0.01">
  <flag contact="disable" gravity="disable" constraint="disable" equality="disable" actuation="disable" />
 </option>
 <statistic extent="10.3414216" center="5.25 8.75 1.25" />
 <visual>
  <global offwidth="256" offheight="256" />
  <quality offsamples="0" shadowsize="0" numquads="1" numstacks="4" />
  <map znear="0.00193397009" zfar="2" />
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
  <material name="mat_floor_0" texture="tex_wood" texuniform="true" texrepeat="2 2" rgba="0.806605591 0.806605591 0.806605591 1" emission="0.249753779" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_0" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.727970416 0.727970416 0.720307569 1" emission="0.249753779" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_1" texture="tex_tiles" texuniform="true" texrepeat="3.33333333 3.33333333" rgba="0.661317137 0.661317137 0.661317137 1" emission="0.209286848" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_1" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.749329853 0.749329853 0.74144217 1" emission="0.209286848" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_2" texture="tex_wood" texuniform="true" texrepeat="2 2" rgba="0.633400631 0.633400631 0.633400631 1" emission="0.237134286" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_2" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.95 0.95 0.94 1" emission="0.237134286" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_3" texture="tex_tiles" texuniform="true" texrepeat="3.33333333 3.33333333" rgba="0.57009257 0.57009257 0.57009257 1" emission="0.247229668" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_3" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.729274744 0.729274744 0.721598168 1" emission="0.247229668" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_4" texture="tex_wood" texuniform="true" texrepeat="2 2" rgba="0.702575034 0.702575034 0.702575034 1" emission="0.205665082" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_4" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.95 0.95 0.94 1" emission="0.205665082" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_5" texture="tex_wood" texuniform="true" texrepeat="2 2" rgba="0.650968773 0.650968773 0.650968773 1" emission="0.244976575" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_5" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.730442198 0.730442198 0.722753332 1" emission="0.244976575" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_6" texture="tex_fabric" texuniform="true" texrepeat="4 4" rgba="0.606316317 0.606316317 0.606316317 1" emission="0.23801601" specular="0" shininess="0" reflectance="0" />
  <material name="mat_ceiling_6" texture="tex_furniture" texuniform="true" texrepeat="0.5 0.5" rgba="0.734067713 0.734067713 0.726340685 1" emission="0.23801601" specular="0" shininess="0" reflectance="0" />
  <material name="mat_shell" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.559341715 0.559341715 0.543360523 1" emission="0.237134286" specular="0" shininess="0" reflectance="0" />
  <material name="mat_floor_mesh" texture="tex_floor" texuniform="false" texrepeat="0.5 0.5" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor" file="mesh_floor.obj" inertia="shell" />
  <material name="mat_floor_2_mesh" texture="tex_wood" texuniform="false" texrepeat="1 1" rgba="0.633398509 0.633398509 0.633398509 1" emission="0.237134286" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor_2" file="mesh_floor_2.obj" inertia="shell" />
  <material name="mat_floor_4_mesh" texture="tex_wood" texuniform="false" texrepeat="1 1" rgba="0.699347503 0.699347503 0.699347503 1" emission="0.205665082" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_floor_4" file="mesh_floor_4.obj" inertia="shell" />
  <material name="mat_ceiling_mesh" texture="tex_ceiling" texuniform="false" texrepeat="0.25 0.25" specular="0" shininess="0" reflectance="0" rgba="0.999999732 0.999999732 0.999999732 1" />
  <mesh name="mesh_ceiling" file="mesh_ceiling.obj" inertia="shell" />
  <material name="mat_ceiling_2_mesh" texture="tex_furniture" texuniform="false" texrepeat="0.25 0.25" rgba="0.734529001 0.734529001 0.726797117 1" emission="0.237134286" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_ceiling_2" file="mesh_ceiling_2.obj" inertia="shell" />
  <material name="mat_ceiling_4_mesh" texture="tex_furniture" texuniform="false" texrepeat="0.25 0.25" rgba="0.751287399 0.751287399 0.74337911 1" emission="0.205665082" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_ceiling_4" file="mesh_ceiling_4.obj" inertia="shell" />
  <material name="mat_shell_mesh" texture="tex_plaster" texuniform="false" texrepeat="0.4 0.4" rgba="0.553058944 0.553058944 0.53725726 1" emission="0.237134286" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_outer_shell" file="mesh_outer_shell.obj" inertia="shell" />
  <material name="mat_wall_0_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.654741071 0.64777574 0.626879749 1" emission="0.209286848" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_1_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.593998509 0.587679377 0.568721977 1" emission="0.247229668" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_1_1" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.561538889 0.555565071 0.537643617 1" emission="0.247229668" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_2_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.590842429 0.584556871 0.565700198 1" emission="0.23801601" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_2_1" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.628676716 0.621988666 0.601924515 1" emission="0.23801601" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_3_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.572141163 0.525023655 0.437519713 1" emission="0.244976575" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_4_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.567071582 0.520371569 0.433642974 1" emission="0.249753779" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_4_1" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.614542882 0.563933468 0.469944556 1" emission="0.249753779" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_5_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.574705161 0.527376501 0.439480417 1" emission="0.205665082" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_6_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.519858876 0.514328463 0.497737222 1" emission="0.247229668" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_7_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.510876934 0.468804716 0.390670597 1" emission="0.244976575" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_7_1" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.557205458 0.51131795 0.426098292 1" emission="0.205665082" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_7_2" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.591697403 0.542969382 0.452474484 1" emission="0.205665082" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_8_0" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.583502997 0.583502997 0.566831483 1" emission="0.237134286" specular="0" shininess="0" reflectance="0" />
  <material name="mat_wall_8_1" texture="tex_plaster" texuniform="true" texrepeat="0.8 0.8" rgba="0.542112636 0.542112636 0.526623704 1" emission="0.237134286" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_0" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.242 0.314 0.4 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_0_4" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.68 0.491 0.532 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.884145344 0.870284163 0.860383319 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_1_5" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.079 0.086 0.073 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_2" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.334 0.274 0.242 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_3" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.105 0.097 0.099 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_4" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.346359589 0.327557212 0.633343249 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_4_4" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.117 0.115 0.116 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_5" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.722111182 0.649421844 0.0306060368 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_5_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.065 0.065 0.069 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_6" texture="tex_furniture_carpet" texuniform="true" texrepeat="1 1" rgba="0.36 0.429 0.197 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_7" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.728966441 0.676444635 0.553290056 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_7_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.741940457 0.715577091 0.710304417 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_8" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.338 0.489 0.424 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_8_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.083 0.083 0.074 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_9" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.305071457 0.624100431 0.550324981 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_9_4" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.652 0.646 0.381 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_10" texture="tex_furniture_carpet" texuniform="true" texrepeat="1 1" rgba="0.711607429 0.458965738 0.363804035 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_11" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.635328558 0.697311832 0.121231992 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_11_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.643529489 0.650427967 0.662253931 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_12" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.278 0.175 0.35 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_12_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.768609045 0.759399132 0.746840161 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_13" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.667470346 0.675076846 0.68458497 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_14" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.44 0.326 0.29 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_15" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.750889975 0.750889975 0.75006933 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_15_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.024 0.023 0.021 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_16" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.708714094 0.686907507 0.675225406 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_16_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.885941336 0.856702348 0.861575512 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_17" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.865282985 0.870564468 0.849438535 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_18" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.428 0.354 0.392 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_19" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.0902187495 0.788578699 0.0275668401 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_19_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.74274427 0.7446785 0.745645615 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_20" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.412 0.243 0.474 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_21" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.704182539 0.689843981 0.673912249 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_22" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.369 0.233 0.171 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_22_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.736646817 0.735859802 0.746091007 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_23" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.0714798526 0.721946511 0.140577043 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_23_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.700092511 0.701915668 0.703738826 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_24" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.677 0.383 0.774 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_25" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.753348977 0.763982567 0.732081796 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_26" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.911450276 0.893922386 0.891001071 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_26_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.026 0.024 0.027 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_27" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.688121489 0.709105214 0.677991414 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_28" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.882356647 0.852747363 0.877421766 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_29" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.406 0.369 0.353 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_30" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.49 0.459 0.425 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_30_5" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.678421656 0.600941745 0.46582434 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_31" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.76 0.671 0.698 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_32" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.837691089 0.612043668 0.816723851 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_33" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.641707061 0.737663256 0.564742195 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_34" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.140549492 0.637660781 0.157528625 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_34_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.607676717 0.616455354 0.629135606 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_35" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.515 0.409 0.366 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_36" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.727881034 0.329946073 0.404933817 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_37" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.791554081 0.696965858 0.524715724 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_38" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.728984372 0.671985594 0.592987287 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_39" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.303 0.223 0.143 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_39_5" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.681640044 0.679559759 0.680946616 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_40" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.324 0.267 0.184 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_41" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.150959647 0.106559751 0.684646398 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_41_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.642002987 0.677239155 0.672306092 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_42" texture="tex_furniture_carpet" texuniform="true" texrepeat="1 1" rgba="0.345 0.452 0.491 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_43" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.198378883 0.256626299 0.683774021 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_43_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.418 0.191 0.336 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_44" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.479 0.486 0.549 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_45" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.280986652 0.494976487 0.557973494 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_45_1" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.603764614 0.611593004 0.62333559 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_46" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.71871012 0.810021651 0.805112429 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_47" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.388 0.419 0.374 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_47_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.517 0.48 0.428 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_48" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.353 0.51 0.267 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_49" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.761335926 0.494568613 0.633447476 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_50" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.74566184 0.669797985 0.539032655 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_51" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.707784164 0.734652326 0.703178193 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_51_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.789585239 0.742609915 0.647659791 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_52" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.416 0.351 0.408 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_53" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.372812923 0.634889334 0.310062233 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_53_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.54 0.432 0.428 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_54" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.816816306 0.615861499 0.407908265 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_55" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.530166893 0.599058636 0.0609042946 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_56" texture="tex_furniture_fabric" texuniform="true" texrepeat="1 1" rgba="0.324 0.437 0.359 1" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_furniture_56_0" file="mesh_furniture_56_0.obj" inertia="shell" />
  <material name="mat_furniture_57" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.877246966 0.902797849 0.92929506 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_58" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.37270861 0.367712516 0.786385191 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_59" texture="tex_furniture" texuniform="true" texrepeat="1 1" rgba="0.542 0.113 0.582 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_59_1" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.384 0.347 0.259 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_60" texture="tex_furniture_carpet" texuniform="true" texrepeat="1 1" rgba="0.170207271 0.246607126 0.709841689 1" specular="0" shininess="0" reflectance="0" />
  <material name="mat_furniture_61" texture="tex_furniture_wood" texuniform="true" texrepeat="1 1" rgba="0.445 0.413 0.392 1" specular="0" shininess="0" reflectance="0" />
  <mesh name="mesh_contact_shadows" file="mesh_contact_shadows.obj" inertia="shell" />
 </asset>
 <worldbody>
  <light name="light_0" type="directional" castshadow="false" pos="0 0 12.8414216" dir="-1 0 -1" ambient="0.05 0.05 0.05" diffuse="0.375 0.375 0.375" specular="0 0 0" />
  <light name="light_1" type="directional" castshadow="false" pos="0 0 12.8414216" dir="0.5 1 0" ambient="0.05 0.05 0.05" diffuse="0.2 0.2 0.2" specular="0 0 0" />
  <light name="lamp_0" type="spot" castshadow="false" pos="8 14.5 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.260595197 0.247565438 0.221505918" specular="0 0 0" />
  <light name="lamp_2" type="spot" castshadow="false" pos="3.91326531 2.55612245 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.430745422 0.40920815 0.366133608" specular="0 0 0" />
  <light name="lamp_4" type="spot" castshadow="false" pos="2.80684103 14.9490749 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.265438768 0.25216683 0.225622953" specular="0 0 0" />
  <light name="lamp_5" type="spot" castshadow="false" pos="2.75 10 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.290555938 0.276028141 0.246972547" specular="0 0 0" />
  <light name="lamp_6" type="spot" castshadow="false" pos="8 8.75 2.45" dir="0 0 -1" cutoff="80" attenuation="1 0 0.15" ambient="0 0 0" diffuse="0.307452887 0.292080243 0.261334954" specular="0 0 0" />
  <geom name="floor" type="mesh" mesh="mesh_floor" material="mat_floor_mesh" group="0" />
  <geom name="floor_0" type="box" pos="8 14.5 -0.05" quat="1 0 0 0" size="2.5 3 0.05" material="mat_floor_0" group="0" />
  <geom name="floor_1" type="box" pos="8.25 3.5 -0.05" quat="1 0 0 0" size="2.25 2.5 0.05" material="mat_floor_1" group="0" />
  <geom name="floor_2" type="mesh" mesh="mesh_floor_2" material="mat_floor_2_mesh" group="0" />
  <geom name="floor_3" type="box" pos="2 6 -0.05" quat="0 0 0 1" size="2 1.5 0.05" material="mat_floor_3" group="0" />
  <geom name="floor_4" type="mesh" mesh="mesh_floor_4" material="mat_floor_4_mesh" group="0" />
  <geom name="floor_5" type="box" pos="2.75 10 -0.05" quat="0.707106781 0 0 -0.707106781" size="2.5 2.75 0.05" material="mat_floor_5" group="0" />
  <geom name="floor_6" type="box" pos="8 8.75 -0.05" quat="0.707106781 0 0 0.707106781" size="2.75 2.5 0.05" material="mat_floor_6" group="0" />
  <geom name="ceiling" type="mesh" mesh="mesh_ceiling" material="mat_ceiling_mesh" group="0" />
  <geom name="ceiling_0" type="box" pos="8 14.5 2.55" quat="1 0 0 0" size="2.5 3 0.05" material="mat_ceiling_0" group="0" />
  <geom name="ceiling_1" type="box" pos="8.25 3.5 2.55" quat="1 0 0 0" size="2.25 2.5 0.05" material="mat_ceiling_1" group="0" />
  <geom name="ceiling_2" type="mesh" mesh="mesh_ceiling_2" material="mat_ceiling_2_mesh" group="0" />
  <geom name="ceiling_3" type="box" pos="2 6 2.55" quat="0 0 0 1" size="2 1.5 0.05" material="mat_ceiling_3" group="0" />
  <geom name="ceiling_4" type="mesh" mesh="mesh_ceiling_4" material="mat_ceiling_4_mesh" group="0" />
  <geom name="ceiling_5" type="box" pos="2.75 10 2.55" quat="0.707106781 0 0 -0.707106781" size="2.5 2.75 0.05" material="mat_ceiling_5" group="0" />
  <geom name="ceiling_6" type="box" pos="8 8.75 2.55" quat="0.707106781 0 0 0.707106781" size="2.75 2.5 0.05" material="mat_ceiling_6" group="0" />
  <geom name="outer_shell" type="mesh" mesh="mesh_outer_shell" material="mat_shell_mesh" group="0" />
  <geom name="wall_0_0" type="box" pos="8.225 1 1.25" xyaxes="1 0 0 0 0 1" size="2.275 1.25 0.05" material="mat_wall_0_0" group="0" />
  <geom name="wall_1_0" type="box" pos="0.9525 4.5 1.25" xyaxes="1 0 0 0 0 1" size="0.9525 1.25 0.05" material="mat_wall_1_0" group="0" />
  <geom name="wall_1_1" type="box" pos="3.3125 4.5 1.25" xyaxes="1 0 0 0 0 1" size="0.7375 1.25 0.05" material="mat_wall_1_1" group="0" />
  <geom name="lintel_1_0" type="box" pos="2.24 4.5 2.25" xyaxes="1 0 0 0 0 1" size="0.335 0.25 0.05" material="mat_shell" group="0" />
  <geom name="wall_2_0" type="box" pos="6.06 6 1.25" xyaxes="1 0 0 0 0 1" size="0.61 1.25 0.05" material="mat_wall_2_0" group="0" />
  <geom name="wall_2_1" type="box" pos="8.985 6 1.25" xyaxes="1 0 0 0 0 1" size="1.515 1.25 0.05" material="mat_wall_2_1" group="0" />
  <geom name="lintel_2_0" type="box" pos="7.07 6 2.25" xyaxes="1 0 0 0 0 1" size="0.4 0.25 0.05" material="mat_shell" group="0" />
  <geom name="wall_3_0" type="box" pos="2.775 7.5 1.25" xyaxes="1 0 0 0 0 1" size="2.775 1.25 0.05" material="mat_wall_3_0" group="0" />
  <geom name="wall_4_0" type="box" pos="7.2975 11.5 1.25" xyaxes="1 0 0 0 0 1" size="1.8475 1.25 0.05" material="mat_wall_4_0" group="0" />
  <geom name="wall_4_1" type="box" pos="10.1575 11.5 1.25" xyaxes="1 0 0 0 0 1" size="0.3425 1.25 0.05" material="mat_wall_4_1" group="0" />
  <geom name="lintel_4_0" type="box" pos="9.48 11.5 2.25" xyaxes="1 0 0 0 0 1" size="0.335 0.25 0.05" material="mat_shell" group="0" />
  <geom name="wall_5_0" type="box" pos="2.775 12.5 1.25" xyaxes="1 0 0 0 0 1" size="2.775 1.25 0.05" material="mat_wall_5_0" group="0" />
  <geom name="wall_6_0" type="box" pos="4 6 1.25" xyaxes="0 1 0 0 0 1" size="1.55 1.25 0.05" material="mat_wall_6_0" group="0" />
  <geom name="wall_7_0" type="box" pos="5.5 8.825 1.25" xyaxes="0 1 0 0 0 1" size="2.875 1.25 0.05" material="mat_wall_7_0" group="0" />
  <geom name="wall_7_1" type="box" pos="5.5 13.4 1.25" xyaxes="0 1 0 0 0 1" size="1.1 1.25 0.05" material="mat_wall_7_1" group="0" />
  <geom name="wall_7_2" type="box" pos="5.5 16.31 1.25" xyaxes="0 1 0 0 0 1" size="1.19 1.25 0.05" material="mat_wall_7_2" group="0" />
  <geom name="lintel_7_0" type="box" pos="5.5 12 2.25" xyaxes="0 1 0 0 0 1" size="0.3 0.25 0.05" material="mat_shell" group="0" />
  <geom name="lintel_7_1" type="box" pos="5.5 14.81 2.25" xyaxes="0 1 0 0 0 1" size="0.31 0.25 0.05" material="mat_shell" group="0" />
  <geom name="wall_8_0" type="box" pos="6 1.6125 1.25" xyaxes="0 1 0 0 0 1" size="0.6625 1.25 0.05" material="mat_wall_8_0" group="0" />
  <geom name="wall_8_1" type="box" pos="6 4.5375 1.25" xyaxes="0 1 0 0 0 1" size="1.5125 1.25 0.05" material="mat_wall_8_1" group="0" />
  <geom name="lintel_8_0" type="box" pos="6 2.65 2.25" xyaxes="0 1 0 0 0 1" size="0.375 0.25 0.05" material="mat_shell" group="0" />
  <geom name="furniture_0_0" type="box" pos="6.75848255 17.0042192 0.25482677" quat="0.707106781 0 0 -0.707106781" size="0.4757808 1.03849508 0.203954269" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_1" type="box" pos="6.75848255 17.3810081 0.59389052" quat="0.707106781 0 0 -0.707106781" size="0.0989918962 1.03849508 0.13510948" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_2" type="box" pos="5.78419456 16.9052273 0.554021545" quat="0.707106781 0 0 -0.707106781" size="0.376788904 0.0642070856 0.095240506" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_3" type="box" pos="7.73277055 16.9052273 0.554021545" quat="0.707106781 0 0 -0.707106781" size="0.376788904 0.0642070856 0.095240506" material="mat_furniture_0" group="0" />
  <geom name="furniture_0_4" type="box" pos="5.78498747 17.415 0.0254362503" quat="0.707106781 0 0 -0.707106781" size="0.025 0.025 0.0254362503" material="mat_furniture_0_4" group="0" />
  <geom name="furniture_0_5" type="box" pos="5.78498747 16.5934384 0.0254362503" quat="0.707106781 0 0 -0.707106781" size="0.025 0.025 0.0254362503" material="mat_furniture_0_4" group="0" />
  <geom name="furniture_0_6" type="box" pos="7.73197764 17.415 0.0254362503" quat="0.707106781 0 0 -0.707106781" size="0.025 0.025 0.0254362503" material="mat_furniture_0_4" group="0" />
  <geom name="furniture_0_7" type="box" pos="7.73197764 16.5934384 0.0254362503" quat="0.707106781 0 0 -0.707106781" size="0.025 0.025 0.0254362503" material="mat_furniture_0_4" group="0" />
  <geom name="furniture_1_0" type="box" pos="10.2348345 13.8515773 0.331639398" quat="0 0 0 1" size="0.245165523 0.776067931 0.191360602" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_1" type="box" pos="10.4251128 14.572758 0.0701393978" quat="0 0 0 1" size="0.0248871713 0.0248871713 0.0701393978" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_2" type="box" pos="10.0445561 14.572758 0.0701393978" quat="0 0 0 1" size="0.0248871713 0.0248871713 0.0701393978" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_3" type="box" pos="10.4251128 13.1303965 0.0701393978" quat="0 0 0 1" size="0.0248871713 0.0248871713 0.0701393978" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_4" type="box" pos="10.0445561 13.1303965 0.0701393978" quat="0 0 0 1" size="0.0248871713 0.0248871713 0.0701393978" material="mat_furniture_1" group="0" />
  <geom name="furniture_1_5" type="box" pos="10.415 13.8515773 0.785213641" quat="0 0 0 1" size="0.025 0.43252436 0.262213641" material="mat_furniture_1_5" group="0" />
  <geom name="furniture_2_0" type="box" pos="9.86514563 15.5517237 0.408541237" quat="0.707106781 0 0 -0.707106781" size="0.549434063 0.34620565 0.0154587628" material="mat_furniture_2" group="0" />
  <geom name="furniture_2_1" type="box" pos="9.64215065 15.9779471 0.196541237" quat="0.707106781 0 0 -0.707106781" size="0.0267277548 0.0267277548 0.196541237" material="mat_furniture_2" group="0" />
  <geom name="furniture_2_2" type="box" pos="10.0881406 15.9779471 0.196541237" quat="0.707106781 0 0 -0.707106781" size="0.0267277548 0.0267277548 0.196541237" material="mat_furniture_2" group="0" />
  <geom name="furniture_2_3" type="box" pos="9.64215065 15.1255003 0.196541237" quat="0.707106781 0 0 -0.707106781" size="0.0267277548 0.0267277548 0.196541237" material="mat_furniture_2" group="0" />
  <geom name="furniture_2_4" type="box" pos="10.0881406 15.1255003 0.196541237" quat="0.707106781 0 0 -0.707106781" size="0.0267277548 0.0267277548 0.196541237" material="mat_furniture_2" group="0" />
  <geom name="furniture_3_0" type="box" pos="8.84830833 17.2877884 0.8155" quat="0.707106781 0 0 -0.707106781" size="0.192211575 0.0101485959 0.8155" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_1" type="box" pos="9.88267395 17.2877884 0.8155" quat="0.707106781 0 0 -0.707106781" size="0.192211575 0.0101485959 0.8155" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_2" type="box" pos="9.36549114 17.2877884 0.0595324521" quat="0.707106781 0 0 -0.707106781" size="0.192211575 0.50703421 0.00953245212" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_3" type="box" pos="9.36549114 17.2877884 0.371919471" quat="0.707106781 0 0 -0.707106781" size="0.192211575 0.50703421 0.00953245212" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_4" type="box" pos="9.36549114 17.2877884 0.68430649" quat="0.707106781 0 0 -0.707106781" size="0.192211575 0.50703421 0.00953245212" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_5" type="box" pos="9.36549114 17.2877884 0.99669351" quat="0.707106781 0 0 -0.707106781" size="0.192211575 0.50703421 0.00953245212" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_6" type="box" pos="9.36549114 17.2877884 1.30908053" quat="0.707106781 0 0 -0.707106781" size="0.192211575 0.50703421 0.00953245212" material="mat_furniture_3" group="0" />
  <geom name="furniture_3_7" type="box" pos="9.36549114 17.2877884 1.62146755" quat="0.707106781 0 0 -0.707106781" size="0.192211575 0.50703421 0.00953245212" material="mat_furniture_3" group="0" />
  <geom name="furniture_4_0" type="box" pos="7.58940888 14.4275756 0.252807319" quat="0.707106781 0 0 -0.707106781" size="0.4388389 0.404917832 0.198782554" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_1" type="box" pos="7.26238892 14.4275756 0.647794937" quat="0.707106781 0 0 -0.707106781" size="0.4388389 0.0778978696 0.196205063" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_2" type="box" pos="7.66730675 14.7895384 0.528875214" quat="0.707106781 0 0 -0.707106781" size="0.0768760906 0.327019962 0.0772853404" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_3" type="box" pos="7.66730675 14.0656128 0.528875214" quat="0.707106781 0 0 -0.707106781" size="0.0768760906 0.327019962 0.0772853404" material="mat_furniture_4" group="0" />
  <geom name="furniture_4_4" type="box" pos="7.24949105 14.8014145 0.0270123827" quat="0.707106781 0 0 -0.707106781" size="0.025 0.025 0.0270123827" material="mat_furniture_4_4" group="0" />
  <geom name="furniture_4_5" type="box" pos="7.92932671 14.8014145 0.0270123827" quat="0.707106781 0 0 -0.707106781" size="0.025 0.025 0.0270123827" material="mat_furniture_4_4" group="0" />
  <geom name="furniture_4_6" type="box" pos="7.24949105 14.0537367 0.0270123827" quat="0.707106781 0 0 -0.707106781" size="0.025 0.025 0.0270123827" material="mat_furniture_4_4" group="0" />
  <geom name="furniture_4_7" type="box" pos="7.92932671 14.0537367 0.0270123827" quat="0.707106781 0 0 -0.707106781" size="0.025 0.025 0.0270123827" material="mat_furniture_4_4" group="0" />
  <geom name="furniture_5_0" type="box" pos="8.77061689 17.4555792 1.83991343" quat="0.707106781 0 0 -0.707106781" size="0.003 0.152133288 0.138970586" material="mat_furniture_5" group="0" />
  <geom name="furniture_5_1" type="box" pos="8.77061689 17.4692896 1.83991343" quat="0.707106781 0 0 -0.707106781" size="0.0107103755 0.195162702 0.182" material="mat_furniture_5_1" group="0" />
  <geom name="furniture_6_0" type="box" pos="8.39658268 13.2878457 0.004" quat="1 0 0 0" size="1.08740674 0.845869897 0.004" material="mat_furniture_6" group="0" />
  <geom name="furniture_7_0" type="box" pos="9.25617067 15.685973 0.190321427" quat="1 0 0 0" size="0.227250711 0.204713154 0.0626785735" material="mat_furniture_7" group="0" />
  <geom name="furniture_7_1" type="box" pos="9.12486014 15.5772 0.0638214265" quat="1 0 0 0" size="0.0277024697 0.0277024697 0.0638214265" material="mat_furniture_7_1" group="0" />
  <geom name="furniture_7_2" type="box" pos="9.12486014 15.7947459 0.0638214265" quat="1 0 0 0" size="0.0277024697 0.0277024697 0.0638214265" material="mat_furniture_7_1" group="0" />
  <geom name="furniture_7_3" type="box" pos="9.38748119 15.5772 0.0638214265" quat="1 0 0 0" size="0.0277024697 0.0277024697 0.0638214265" material="mat_furniture_7_1" group="0" />
  <geom name="furniture_7_4" type="box" pos="9.38748119 15.7947459 0.0638214265" quat="1 0 0 0" size="0.0277024697 0.0277024697 0.0638214265" material="mat_furniture_7_1" group="0" />
  <geom name="furniture_8_0" type="box" pos="8.81577069 13.0479908 0.434195042" quat="0.707106781 0 0 -0.707106781" size="0.612381459 0.254779073 0.0168049585" material="mat_furniture_8" group="0" />
  <geom name="furniture_8_1" type="box" pos="8.62499643 13.5963674 0.208695042" quat="0.707106781 0 0 -0.707106781" size="0.0230277684 0.0230277684 0.208695042" material="mat_furniture_8_1" group="0" />
  <geom name="furniture_8_2" type="box" pos="9.00654495 13.5963674 0.208695042" quat="0.707106781 0 0 -0.707106781" size="0.0230277684 0.0230277684 0.208695042" material="mat_furniture_8_1" group="0" />
  <geom name="furniture_8_3" type="box" pos="8.62499643 12.4996141 0.208695042" quat="0.707106781 0 0 -0.707106781" size="0.0230277684 0.0230277684 0.208695042" material="mat_furniture_8_1" group="0" />
  <geom name="furniture_8_4" type="box" pos="9.00654495 12.4996141 0.208695042" quat="0.707106781 0 0 -0.707106781" size="0.0230277684 0.0230277684 0.208695042" material="mat_furniture_8_1" group="0" />
  <geom name="furniture_9_0" type="box" pos="9.30191188 14.3699685 0.233642968" quat="1 0 0 0" size="0.431771631 0.379947481 0.168729222" material="mat_furniture_9" group="0" />
  <geom name="furniture_9_1" type="box" pos="9.30191188 14.0873996 0.674686095" quat="1 0 0 0" size="0.431771631 0.097378486 0.272313905" material="mat_furniture_9" group="0" />
  <geom name="furniture_9_2" type="box" pos="8.95099644 14.467347 0.486820252" quat="1 0 0 0" size="0.0808561897 0.282568995 0.084448061" material="mat_furniture_9" group="0" />
  <geom name="furniture_9_3" type="box" pos="9.65282733 14.467347 0.486820252" quat="1 0 0 0" size="0.0808561897 0.282568995 0.084448061" material="mat_furniture_9" group="0" />
  <geom name="furniture_9_4" type="box" pos="8.93514025 14.0550211 0.0324568729" quat="1 0 0 0" size="0.025 0.025 0.0324568729" material="mat_furniture_9_4" group="0" />
  <geom name="furniture_9_5" type="box" pos="8.93514025 14.684916 0.0324568729" quat="1 0 0 0" size="0.025 0.025 0.0324568729" material="mat_furniture_9_4" group="0" />
  <geom name="furniture_9_6" type="box" pos="9.66868352 14.0550211 0.0324568729" quat="1 0 0 0" size="0.025 0.025 0.0324568729" material="mat_furniture_9_4" group="0" />
  <geom name="furniture_9_7" type="box" pos="9.66868352 14.684916 0.0324568729" quat="1 0 0 0" size="0.025 0.025 0.0324568729" material="mat_furniture_9_4" group="0" />
  <geom name="furniture_10_0" type="box" pos="7.21489993 16.0232724 0.0035" quat="0.747412658 0 0 -0.664360082" size="1.16201717 0.472297079 0.0035" material="mat_furniture_10" group="0" />
  <geom name="furniture_11_0" type="box" pos="5.59520494 16.6488109 1.82863318" quat="1 0 0 0" size="0.003 0.301758852 0.145723313" material="mat_furniture_11" group="0" />
  <geom name="furniture_11_1" type="box" pos="5.58110247 16.6488109 1.82863318" quat="1 0 0 0" size="0.0111024723 0.33203554 0.176" material="mat_furniture_11_1" group="0" />
  <geom name="furniture_12_0" type="box" pos="10.1776916 3.58161669 0.432226539" quat="0 0 0 1" size="0.302308447 1.31719099 0.432226539" material="mat_furniture_12" group="0" />
  <geom name="furniture_12_1" type="box" pos="10.1626916 3.58161669 0.888226539" quat="0 0 0 1" size="0.317308447 1.31719099 0.0237734607" material="mat_furniture_12_1" group="0" />
  <geom name="furniture_12_2" type="box" pos="10.3170868 3.58161669 1.67496559" quat="0 0 0 1" size="0.162913168 1.31719099 0.31958319" material="mat_furniture_12" group="0" />
  <geom name="furniture_13_0" type="box" pos="6.43299397 4.18983373 0.853" quat="1 0 0 0" size="0.362993967 0.325148094 0.853" material="mat_furniture_13" group="0" />
  <geom name="furniture_14_0" type="box" pos="9.33659356 5.77959946 1.41764035" quat="0.707106781 0 0 -0.707106781" size="0.15040054 0.445252272 0.3735" material="mat_furniture_14" group="0" />
  <geom name="furniture_15_0" type="box" pos="10.2159466 5.90363076 1.99214235" quat="0.707106781 0 0 -0.707106781" size="0.003 0.185842521 0.190789766" material="mat_furniture_15" group="0" />
  <geom name="furniture_15_1" type="box" pos="10.2159466 5.91831538 1.99214235" quat="0.707106781 0 0 -0.707106781" size="0.0116846193 0.225052755 0.23" material="mat_furniture_15_1" group="0" />
  <geom name="furniture_16_0" type="box" pos="1.06929184 2.17998274 0.377234956" quat="1 0 0 0" size="0.990682248 0.85814983 0.111765044" material="mat_furniture_16" group="0" />
  <geom name="furniture_16_1" type="box" pos="1.05498705 2.17998274 0.202180577" quat="1 0 0 0" size="1.03498705 0.88814983 0.0632893343" material="mat_furniture_16_1" group="0" />
  <geom name="furniture_16_2" type="box" pos="0.0493047977 2.17998274 0.560168424" quat="1 0 0 0" size="0.0293047977 0.88814983 0.421277182" material="mat_furniture_16_1" group="0" />
  <geom name="furniture_16_3" type="box" pos="0.07 1.34183291 0.0694456213" quat="1 0 0 0" size="0.03 0.03 0.0694456213" material="mat_furniture_16_1" group="0" />
  <geom name="furniture_16_4" type="box" pos="2.03997409 1.34183291 0.0694456213" quat="1 0 0 0" size="0.03 0.03 0.0694456213" material="mat_furniture_16_1" group="0" />
  <geom name="furniture_16_5" type="box" pos="0.07 3.01813257 0.0694456213" quat="1 0 0 0" size="0.03 0.03 0.0694456213" material="mat_furniture_16_1" group="0" />
  <geom name="furniture_16_6" type="box" pos="2.03997409 3.01813257 0.0694456213" quat="1 0 0 0" size="0.03 0.03 0.0694456213" material="mat_furniture_16_1" group="0" />
  <geom name="furniture_17_0" type="box" pos="4.39415687 5.8902458 1.00316909" quat="1 0 0 0" size="0.32415687 0.465241619 0.888830906" material="mat_furniture_17" group="0" />
  <geom name="furniture_17_1" type="box" pos="4.11963185 5.47463603 0.0571690937" quat="1 0 0 0" size="0.0196318516 0.0196318516 0.0571690937" material="mat_furniture_17" group="0" />
  <geom name="furniture_17_2" type="box" pos="4.66868189 5.47463603 0.0571690937" quat="1 0 0 0" size="0.0196318516 0.0196318516 0.0571690937" material="mat_furniture_17" group="0" />
  <geom name="furniture_17_3" type="box" pos="4.11963185 6.30585556 0.0571690937" quat="1 0 0 0" size="0.0196318516 0.0196318516 0.0571690937" material="mat_furniture_17" group="0" />
  <geom name="furniture_17_4" type="box" pos="4.66868189 6.30585556 0.0571690937" quat="1 0 0 0" size="0.0196318516 0.0196318516 0.0571690937" material="mat_furniture_17" group="0" />
  <geom name="furniture_18_0" type="box" pos="0.714670856 4.21492404 0.358390212" quat="0.707106781 0 0 -0.707106781" size="0.215075965 0.249918391 0.221609788" material="mat_furniture_18" group="0" />
  <geom name="furniture_18_1" type="box" pos="0.512836476 4.38191599 0.0683902119" quat="0.707106781 0 0 -0.707106781" size="0.0180840115 0.0180840115 0.0683902119" material="mat_furniture_18" group="0" />
  <geom name="furniture_18_2" type="box" pos="0.512836476 4.04793208 0.0683902119" quat="0.707106781 0 0 -0.707106781" size="0.0180840115 0.0180840115 0.0683902119" material="mat_furniture_18" group="0" />
  <geom name="furniture_18_3" type="box" pos="0.916505236 4.38191599 0.0683902119" quat="0.707106781 0 0 -0.707106781" size="0.0180840115 0.0180840115 0.0683902119" material="mat_furniture_18" group="0" />
  <geom name="furniture_18_4" type="box" pos="0.916505236 4.04793208 0.0683902119" quat="0.707106781 0 0 -0.707106781" size="0.0180840115 0.0180840115 0.0683902119" material="mat_furniture_18" group="0" />
  <geom name="furniture_19_0" type="box" pos="8.53007734 0.903678792 1.99848265" quat="0.707106781 0 0 -0.707106781" size="0.003 0.354379069 0.253489338" material="mat_furniture_19" group="0" />
  <geom name="furniture_19_1" type="box" pos="8.53007734 0.918339396 1.99848265" quat="0.707106781 0 0 -0.707106781" size="0.0116606038 0.375889731 0.275" material="mat_furniture_19_1" group="0" />
  <geom name="furniture_20_0" type="box" pos="0.858384782 0.151701719 1.13568461" quat="0.707106781 0 0 0.707106781" size="0.131701719 0.340860155 0.0133079318" material="mat_furniture_20" group="0" />
  <geom name="furniture_20_1" type="box" pos="0.858384782 0.151701719 1.69308505" quat="0.707106781 0 0 0.707106781" size="0.131701719 0.340860155 0.0133079318" material="mat_furniture_20" group="0" />
  <geom name="furniture_21_0" type="box" pos="4.65405259 5.14216973 0.0585" quat="0 0 0 1" size="0.137581711 0.12719706 0.0585" material="mat_furniture_21" group="0" />
  <geom name="furniture_22_0" type="box" pos="1.70433423 0.320987692 0.74071721" quat="0.707106781 0 0 0.707106781" size="0.300987692 0.721800632 0.0242827899" material="mat_furniture_22" group="0" />
  <geom name="furniture_22_1" type="box" pos="2.33082901 0.115305852 0.35821721" quat="0.707106781 0 0 0.707106781" size="0.0265395424 0.0265395424 0.35821721" material="mat_furniture_22_1" group="0" />
  <geom name="furniture_22_2" type="box" pos="2.33082901 0.526669532 0.35821721" quat="0.707106781 0 0 0.707106781" size="0.0265395424 0.0265395424 0.35821721" material="mat_furniture_22_1" group="0" />
  <geom name="furniture_22_3" type="box" pos="1.07783945 0.115305852 0.35821721" quat="0.707106781 0 0 0.707106781" size="0.0265395424 0.0265395424 0.35821721" material="mat_furniture_22_1" group="0" />
  <geom name="furniture_22_4" type="box" pos="1.07783945 0.526669532 0.35821721" quat="0.707106781 0 0 0.707106781" size="0.0265395424 0.0265395424 0.35821721" material="mat_furniture_22_1" group="0" />
  <geom name="furniture_23_0" type="box" pos="3.18409538 0.0447639225 1.97812989" quat="0.707106781 0 0 0.707106781" size="0.003 0.460374039 0.205201545" material="mat_furniture_23" group="0" />
  <geom name="furniture_23_1" type="box" pos="3.18409538 0.0308819612 1.97812989" quat="0.707106781 0 0 0.707106781" size="0.0108819612 0.494172494 0.239" material="mat_furniture_23_1" group="0" />
  <geom name="furniture_24_0" type="box" pos="1.84482318 0.134070761 1.22901702" quat="0.707106781 0 0 0.707106781" size="0.114070761 0.567595786 0.0107607335" material="mat_furniture_24" group="0" />
  <geom name="furniture_24_1" type="box" pos="1.84482318 0.134070761 1.65968424" quat="0.707106781 0 0 0.707106781" size="0.114070761 0.567595786 0.0107607335" material="mat_furniture_24" group="0" />
  <geom name="furniture_25_0" type="box" pos="0.295072237 3.92591228 0.041" quat="0.707106781 0 0 -0.707106781" size="0.119242758 0.0937526902 0.041" material="mat_furniture_25" group="0" />
  <geom name="furniture_26_0" type="box" pos="0.265965206 6.47166926 0.429104788" quat="1 0 0 0" size="0.245965206 0.476735097 0.429104788" material="mat_furniture_26" group="0" />
  <geom name="furniture_26_1" type="box" pos="0.280965206 6.47166926 0.876604788" quat="1 0 0 0" size="0.260965206 0.476735097 0.0183952119" material="mat_furniture_26_1" group="0" />
  <geom name="furniture_27_0" type="box" pos="2.34499798 6.96211012 0.2245" quat="0.707106781 0 0 -0.707106781" size="0.271263755 0.181175956 0.2245" material="mat_furniture_27" group="0" />
  <geom name="furniture_27_1" type="box" pos="2.34499798 7.33168694 0.383575261" quat="0.707106781 0 0 -0.707106781" size="0.0983130641 0.221175956 0.383575261" material="mat_furniture_27" group="0" />
  <geom name="furniture_28_0" type="box" pos="0.177809509 6.82969155 1.34480455" quat="1 0 0 0" size="0.157809509 0.450324056 0.2795" material="mat_furniture_28" group="0" />
  <geom name="furniture_29_0" type="box" pos="1.15738208 13.7924259 0.753517503" quat="0 0 0 1" size="0.706704629 0.475245878 0.0184824975" material="mat_furniture_29" group="0" />
  <geom name="furniture_29_1" type="box" pos="1.80277323 14.2063583 0.367517503" quat="0 0 0 1" size="0.0215815438 0.0215815438 0.367517503" material="mat_furniture_29" group="0" />
  <geom name="furniture_29_2" type="box" pos="1.80277323 13.3784935 0.367517503" quat="0 0 0 1" size="0.0215815438 0.0215815438 0.367517503" material="mat_furniture_29" group="0" />
  <geom name="furniture_29_3" type="box" pos="0.511990924 14.2063583 0.367517503" quat="0 0 0 1" size="0.0215815438 0.0215815438 0.367517503" material="mat_furniture_29" group="0" />
  <geom name="furniture_29_4" type="box" pos="0.511990924 13.3784935 0.367517503" quat="0 0 0 1" size="0.0215815438 0.0215815438 0.367517503" material="mat_furniture_29" group="0" />
  <geom name="furniture_30_0" type="box" pos="1.51073439 14.5659161 0.451679634" quat="0.707106781 0 0 0.707106781" size="0.218244356 0.218244356 0.0232355635" material="mat_furniture_30" group="0" />
  <geom name="furniture_30_1" type="box" pos="1.69254601 14.3841045 0.214222035" quat="0.707106781 0 0 0.707106781" size="0.0164327418 0.0164327418 0.214222035" material="mat_furniture_30" group="0" />
  <geom name="furniture_30_2" type="box" pos="1.69254601 14.7477277 0.214222035" quat="0.707106781 0 0 0.707106781" size="0.0164327418 0.0164327418 0.214222035" material="mat_furniture_30" group="0" />
  <geom name="furniture_30_3" type="box" pos="1.32892278 14.3841045 0.214222035" quat="0.707106781 0 0 0.707106781" size="0.0164327418 0.0164327418 0.214222035" material="mat_furniture_30" group="0" />
  <geom name="furniture_30_4" type="box" pos="1.32892278 14.7477277 0.214222035" quat="0.707106781 0 0 0.707106781" size="0.0164327418 0.0164327418 0.214222035" material="mat_furniture_30" group="0" />
  <geom name="furniture_30_5" type="box" pos="1.51073439 14.5459161 0.489915197" quat="0.707106781 0 0 0.707106781" size="0.178244356 0.198244356 0.015" material="mat_furniture_30_5" group="0" />
  <geom name="furniture_30_6" type="box" pos="1.51073439 14.7674018 0.722457599" quat="0.707106781 0 0 0.707106781" size="0.0167586458 0.218244356 0.247542401" material="mat_furniture_30" group="0" />
  <geom name="furniture_31_0" type="box" pos="0.804029764 14.5659161 0.473975798" quat="0.707106781 0 0 0.707106781" size="0.218244356 0.218244356 0.017272042" material="mat_furniture_31" group="0" />
  <geom name="furniture_31_1" type="box" pos="0.985118321 14.3848276 0.228351878" quat="0.707106781 0 0 0.707106781" size="0.0171557991 0.0171557991 0.228351878" material="mat_furniture_31" group="0" />
  <geom name="furniture_31_2" type="box" pos="0.985118321 14.7470047 0.228351878" quat="0.707106781 0 0 0.707106781" size="0.0171557991 0.0171557991 0.228351878" material="mat_furniture_31" group="0" />
  <geom name="furniture_31_3" type="box" pos="0.622941208 14.3848276 0.228351878" quat="0.707106781 0 0 0.707106781" size="0.0171557991 0.0171557991 0.228351878" material="mat_furniture_31" group="0" />
  <geom name="furniture_31_4" type="box" pos="0.622941208 14.7470047 0.228351878" quat="0.707106781 0 0 0.707106781" size="0.0171557991 0.0171557991 0.228351878" material="mat_furniture_31" group="0" />
  <geom name="furniture_31_5" type="box" pos="0.804029764 14.7618781 0.70112392" quat="0.707106781 0 0 0.707106781" size="0.0222824278 0.218244356 0.20987608" material="mat_furniture_31" group="0" />
  <geom name="furniture_32_0" type="box" pos="4.79910501 17.2309526 0.545746151" quat="0.707106781 0 0 -0.707106781" size="0.249047385 0.569273425 0.405253849" material="mat_furniture_32" group="0" />
  <geom name="furniture_32_1" type="box" pos="4.2814103 17.4284213 0.0702461512" quat="0.707106781 0 0 -0.707106781" size="0.0215787214 0.0215787214 0.0702461512" material="mat_furniture_32" group="0" />
  <geom name="furniture_32_2" type="box" pos="4.2814103 17.033484 0.0702461512" quat="0.707106781 0 0 -0.707106781" size="0.0215787214 0.0215787214 0.0702461512" material="mat_furniture_32" group="0" />
  <geom name="furniture_32_3" type="box" pos="5.31679971 17.4284213 0.0702461512" quat="0.707106781 0 0 -0.707106781" size="0.0215787214 0.0215787214 0.0702461512" material="mat_furniture_32" group="0" />
  <geom name="furniture_32_4" type="box" pos="5.31679971 17.033484 0.0702461512" quat="0.707106781 0 0 -0.707106781" size="0.0215787214 0.0215787214 0.0702461512" material="mat_furniture_32" group="0" />
  <geom name="furniture_33_0" type="box" pos="2.98344359 12.7576964 0.7605" quat="0.707106781 0 0 0.707106781" size="0.187696426 0.00919278926 0.7605" material="mat_furniture_33" group="0" />
  <geom name="furniture_33_1" type="box" pos="2.27572091 12.7576964 0.7605" quat="0.707106781 0 0 0.707106781" size="0.187696426 0.00919278926 0.7605" material="mat_furniture_33" group="0" />
  <geom name="furniture_33_2" type="box" pos="2.62958225 12.7576964 0.0612503804" quat="0.707106781 0 0 0.707106781" size="0.187696426 0.344668551 0.0112503804" material="mat_furniture_33" group="0" />
  <geom name="furniture_33_3" type="box" pos="2.62958225 12.7576964 0.42337519" quat="0.707106781 0 0 0.707106781" size="0.187696426 0.344668551 0.0112503804" material="mat_furniture_33" group="0" />
  <geom name="furniture_33_4" type="box" pos="2.62958225 12.7576964 0.7855" quat="0.707106781 0 0 0.707106781" size="0.187696426 0.344668551 0.0112503804" material="mat_furniture_33" group="0" />
  <geom name="furniture_33_5" type="box" pos="2.62958225 12.7576964 1.14762481" quat="0.707106781 0 0 0.707106781" size="0.187696426 0.344668551 0.0112503804" material="mat_furniture_33" group="0" />
  <geom name="furniture_33_6" type="box" pos="2.62958225 12.7576964 1.50974962" quat="0.707106781 0 0 0.707106781" size="0.187696426 0.344668551 0.0112503804" material="mat_furniture_33" group="0" />
  <geom name="furniture_34_0" type="box" pos="2.59909403 12.5945328 1.91763262" quat="0.707106781 0 0 0.707106781" size="0.003 0.294441757 0.233771953" material="mat_furniture_34" group="0" />
  <geom name="furniture_34_1" type="box" pos="2.59909403 12.5807664 1.91763262" quat="0.707106781 0 0 0.707106781" size="0.0107664195 0.329169804 0.2685" material="mat_furniture_34_1" group="0" />
  <geom name="furniture_35_0" type="box" pos="4.93852001 17.3603461 1.2304055" quat="0.707106781 0 0 -0.707106781" size="0.119653921 0.31151642 0.0126326269" material="mat_furniture_35" group="0" />
  <geom name="furniture_35_1" type="box" pos="4.93852001 17.3603461 1.72236885" quat="0.707106781 0 0 -0.707106781" size="0.119653921 0.31151642 0.0126326269" material="mat_furniture_35" group="0" />
  <geom name="furniture_36_0" type="box" pos="3.32486589 14.1768718 0.732716165" quat="0.707106781 0 0 -0.707106781" size="0.925344728 0.457295772 0.0222838352" material="mat_furniture_36" group="0" />
  <geom name="furniture_36_1" type="box" pos="2.92982915 15.0399575 0.355216165" quat="0.707106781 0 0 -0.707106781" size="0.0189558306 0.0189558306 0.355216165" material="mat_furniture_36" group="0" />
  <geom name="furniture_36_2" type="box" pos="3.71990263 15.0399575 0.355216165" quat="0.707106781 0 0 -0.707106781" size="0.0189558306 0.0189558306 0.355216165" material="mat_furniture_36" group="0" />
  <geom name="furniture_36_3" type="box" pos="2.92982915 13.3137861 0.355216165" quat="0.707106781 0 0 -0.707106781" size="0.0189558306 0.0189558306 0.355216165" material="mat_furniture_36" group="0" />
  <geom name="furniture_36_4" type="box" pos="3.71990263 13.3137861 0.355216165" quat="0.707106781 0 0 -0.707106781" size="0.0189558306 0.0189558306 0.355216165" material="mat_furniture_36" group="0" />
  <geom name="furniture_37_0" type="box" pos="4.08295763 14.7937683 0.451839046" quat="0.707106781 0 0 -0.707106781" size="0.220795965 0.220795965 0.0158624137" material="mat_furniture_37" group="0" />
  <geom name="furniture_37_1" type="box" pos="3.89775696 14.978969 0.217988316" quat="0.707106781 0 0 -0.707106781" size="0.0155952945 0.0155952945 0.217988316" material="mat_furniture_37" group="0" />
  <geom name="furniture_37_2" type="box" pos="4.2681583 14.978969 0.217988316" quat="0.707106781 0 0 -0.707106781" size="0.0155952945 0.0155952945 0.217988316" material="mat_furniture_37" group="0" />
  <geom name="furniture_37_3" type="box" pos="3.89775696 14.6085677 0.217988316" quat="0.707106781 0 0 -0.707106781" size="0.0155952945 0.0155952945 0.217988316" material="mat_furniture_37" group="0" />
  <geom name="furniture_37_4" type="box" pos="4.2681583 14.6085677 0.217988316" quat="0.707106781 0 0 -0.707106781" size="0.0155952945 0.0155952945 0.217988316" material="mat_furniture_37" group="0" />
  <geom name="furniture_37_5" type="box" pos="4.28542892 14.7937683 0.71085073" quat="0.707106781 0 0 -0.707106781" size="0.220795965 0.0183246748 0.24314927" material="mat_furniture_37" group="0" />
  <geom name="furniture_38_0" type="box" pos="4.08295763 14.1768718 0.454777455" quat="0.707106781 0 0 -0.707106781" size="0.220795965 0.220795965 0.0152006046" material="mat_furniture_38" group="0" />
  <geom name="furniture_38_1" type="box" pos="3.89983947 14.35999 0.219788425" quat="0.707106781 0 0 -0.707106781" size="0.0176778026 0.0176778026 0.219788425" material="mat_furniture_38" group="0" />
  <geom name="furniture_38_2" type="box" pos="4.26607579 14.35999 0.219788425" quat="0.707106781 0 0 -0.707106781" size="0.0176778026 0.0176778026 0.219788425" material="mat_furniture_38" group="0" />
  <geom name="furniture_38_3" type="box" pos="3.89983947 13.9937537 0.219788425" quat="0.707106781 0 0 -0.707106781" size="0.0176778026 0.0176778026 0.219788425" material="mat_furniture_38" group="0" />
  <geom name="furniture_38_4" type="box" pos="4.26607579 13.9937537 0.219788425" quat="0.707106781 0 0 -0.707106781" size="0.0176778026 0.0176778026 0.219788425" material="mat_furniture_38" group="0" />
  <geom name="furniture_38_5" type="box" pos="4.281334 14.1768718 0.71248903" quat="0.707106781 0 0 -0.707106781" size="0.220795965 0.0224195921 0.24251097" material="mat_furniture_38" group="0" />
  <geom name="furniture_39_0" type="box" pos="4.08295763 13.5599754 0.465642366" quat="0.707106781 0 0 -0.707106781" size="0.220795965 0.220795965 0.0226104711" material="mat_furniture_39" group="0" />
  <geom name="furniture_39_1" type="box" pos="3.89809087 13.7448421 0.221515947" quat="0.707106781 0 0 -0.707106781" size="0.0159292043 0.0159292043 0.221515947" material="mat_furniture_39" group="0" />
  <geom name="furniture_39_2" type="box" pos="4.26782439 13.7448421 0.221515947" quat="0.707106781 0 0 -0.707106781" size="0.0159292043 0.0159292043 0.221515947" material="mat_furniture_39" group="0" />
  <geom name="furniture_39_3" type="box" pos="3.89809087 13.3751086 0.221515947" quat="0.707106781 0 0 -0.707106781" size="0.0159292043 0.0159292043 0.221515947" material="mat_furniture_39" group="0" />
  <geom name="furniture_39_4" type="box" pos="4.26782439 13.3751086 0.221515947" quat="0.707106781 0 0 -0.707106781" size="0.0159292043 0.0159292043 0.221515947" material="mat_furniture_39" group="0" />
  <geom name="furniture_39_5" type="box" pos="4.06295763 13.5599754 0.503252837" quat="0.707106781 0 0 -0.707106781" size="0.200795965 0.180795965 0.015" material="mat_furniture_39_5" group="0" />
  <geom name="furniture_39_6" type="box" pos="4.28062124 13.5599754 0.730126418" quat="0.707106781 0 0 -0.707106781" size="0.220795965 0.0231323556 0.241873582" material="mat_furniture_39" group="0" />
  <geom name="furniture_40_0" type="box" pos="2.56677416 14.7937683 0.467757353" quat="0 0 0 1" size="0.220795965 0.220795965 0.0206355853" material="mat_furniture_40" group="0" />
  <geom name="furniture_40_1" type="box" pos="2.75136584 14.97836 0.223560884" quat="0 0 0 1" size="0.016204279 0.016204279 0.223560884" material="mat_furniture_40" group="0" />
  <geom name="furniture_40_2" type="box" pos="2.38218247 14.97836 0.223560884" quat="0 0 0 1" size="0.016204279 0.016204279 0.223560884" material="mat_furniture_40" group="0" />
  <geom name="furniture_40_3" type="box" pos="2.75136584 14.6091766 0.223560884" quat="0 0 0 1" size="0.016204279 0.016204279 0.223560884" material="mat_furniture_40" group="0" />
  <geom name="furniture_40_4" type="box" pos="2.38218247 14.6091766 0.223560884" quat="0 0 0 1" size="0.016204279 0.016204279 0.223560884" material="mat_furniture_40" group="0" />
  <geom name="furniture_40_5" type="box" pos="2.36928023 14.7937683 0.722196469" quat="0 0 0 1" size="0.0233020368 0.220795965 0.233803531" material="mat_furniture_40" group="0" />
  <geom name="furniture_41_0" type="box" pos="1.63898535 12.5952957 1.85398196" quat="0.707106781 0 0 0.707106781" size="0.003 0.323086943 0.189310708" material="mat_furniture_41" group="0" />
  <geom name="furniture_41_1" type="box" pos="1.63898535 12.5811479 1.85398196" quat="0.707106781 0 0 0.707106781" size="0.0111478531 0.352276235 0.2185" material="mat_furniture_41_1" group="0" />
  <geom name="furniture_42_0" type="box" pos="3.01434729 14.7698614 0.004" quat="0.707106781 0 0 -0.707106781" size="0.922121437 0.88760958 0.004" material="mat_furniture_42" group="0" />
  <geom name="furniture_43_0" type="box" pos="4.50286266 8.57260432 0.452532553" quat="0.707106781 0 0 0.707106781" size="0.930767812 0.63855585 0.112467447" material="mat_furniture_43" group="0" />
  <geom name="furniture_43_1" type="box" pos="4.50286266 8.55168607 0.217472995" quat="0.707106781 0 0 0.707106781" size="0.981686069 0.66855585 0.122592112" material="mat_furniture_43_1" group="0" />
  <geom name="furniture_43_2" type="box" pos="4.50286266 7.60591826 0.615030694" quat="0.707106781 0 0 0.707106781" size="0.0359182564 0.66855585 0.52014981" material="mat_furniture_43_1" group="0" />
  <geom name="furniture_43_3" type="box" pos="5.12141851 7.62 0.0474404419" quat="0.707106781 0 0 0.707106781" size="0.03 0.03 0.0474404419" material="mat_furniture_43_1" group="0" />
  <geom name="furniture_43_4" type="box" pos="5.12141851 9.48337214 0.0474404419" quat="0.707106781 0 0 0.707106781" size="0.03 0.03 0.0474404419" material="mat_furniture_43_1" group="0" />
  <geom name="furniture_43_5" type="box" pos="3.88430681 7.62 0.0474404419" quat="0.707106781 0 0 0.707106781" size="0.03 0.03 0.0474404419" material="mat_furniture_43_1" group="0" />
  <geom name="furniture_43_6" type="box" pos="3.88430681 9.48337214 0.0474404419" quat="0.707106781 0 0 0.707106781" size="0.03 0.03 0.0474404419" material="mat_furniture_43_1" group="0" />
  <geom name="furniture_44_0" type="box" pos="1.04314351 12.1276327 1.00593005" quat="0.707106781 0 0 -0.707106781" size="0.302367274 0.48200364 0.884069955" material="mat_furniture_44" group="0" />
  <geom name="furniture_44_1" type="box" pos="0.609885633 12.3812542 0.0609300453" quat="0.707106781 0 0 -0.707106781" size="0.0187457668 0.0187457668 0.0609300453" material="mat_furniture_44" group="0" />
  <geom name="furniture_44_2" type="box" pos="0.609885633 11.8740112 0.0609300453" quat="0.707106781 0 0 -0.707106781" size="0.0187457668 0.0187457668 0.0609300453" material="mat_furniture_44" group="0" />
  <geom name="furniture_44_3" type="box" pos="1.47640138 12.3812542 0.0609300453" quat="0.707106781 0 0 -0.707106781" size="0.0187457668 0.0187457668 0.0609300453" material="mat_furniture_44" group="0" />
  <geom name="furniture_44_4" type="box" pos="1.47640138 11.8740112 0.0609300453" quat="0.707106781 0 0 -0.707106781" size="0.0187457668 0.0187457668 0.0609300453" material="mat_furniture_44" group="0" />
  <geom name="furniture_45_0" type="box" pos="3.70395238 12.4038141 2.03481845" quat="0.707106781 0 0 -0.707106781" size="0.003 0.195505772 0.246537884" material="mat_furniture_45" group="0" />
  <geom name="furniture_45_1" type="box" pos="3.70395238 12.4184071 2.03481845" quat="0.707106781 0 0 -0.707106781" size="0.0115929471 0.237467888 0.2885" material="mat_furniture_45_1" group="0" />
  <geom name="furniture_46_0" type="box" pos="3.05768356 12.2872815 1.39316372" quat="0.707106781 0 0 -0.707106781" size="0.142718535 0.405526541 0.0111071242" material="mat_furniture_46" group="0" />
  <geom name="furniture_47_0" type="box" pos="1.00588114 9.89379513 0.48145018" quat="1 0 0 0" size="0.928513593 0.786278784 0.11354982" material="mat_furniture_47" group="0" />
  <geom name="furniture_47_1" type="box" pos="0.992197368 9.89379513 0.234007062" quat="1 0 0 0" size="0.972197368 0.816278784 0.133893299" material="mat_furniture_47_1" group="0" />
  <geom name="furniture_47_2" type="box" pos="0.0486837749 9.89379513 0.620772742" quat="1 0 0 0" size="0.0286837749 0.816278784 0.520658978" material="mat_furniture_47_1" group="0" />
  <geom name="furniture_47_3" type="box" pos="0.07 9.12751634 0.0500568818" quat="1 0 0 0" size="0.03 0.03 0.0500568818" material="mat_furniture_47_1" group="0" />
  <geom name="furniture_47_4" type="box" pos="1.91439474 9.12751634 0.0500568818" quat="1 0 0 0" size="0.03 0.03 0.0500568818" material="mat_furniture_47_1" group="0" />
  <geom name="furniture_47_5" type="box" pos="0.07 10.6600739 0.0500568818" quat="1 0 0 0" size="0.03 0.03 0.0500568818" material="mat_furniture_47_1" group="0" />
  <geom name="furniture_47_6" type="box" pos="1.91439474 10.6600739 0.0500568818" quat="1 0 0 0" size="0.03 0.03 0.0500568818" material="mat_furniture_47_1" group="0" />
  <geom name="furniture_48_0" type="box" pos="1.95253253 7.88832914 0.963217738" quat="0.707106781 0 0 0.707106781" size="0.318329142 0.66965922 0.875782262" material="mat_furniture_48" group="0" />
  <geom name="furniture_48_1" type="box" pos="2.57143848 7.62075327 0.0437177378" quat="0.707106781 0 0 0.707106781" size="0.0207532714 0.0207532714 0.0437177378" material="mat_furniture_48" group="0" />
  <geom name="furniture_48_2" type="box" pos="2.57143848 8.15590501 0.0437177378" quat="0.707106781 0 0 0.707106781" size="0.0207532714 0.0207532714 0.0437177378" material="mat_furniture_48" group="0" />
  <geom name="furniture_48_3" type="box" pos="1.33362658 7.62075327 0.0437177378" quat="0.707106781 0 0 0.707106781" size="0.0207532714 0.0207532714 0.0437177378" material="mat_furniture_48" group="0" />
  <geom name="furniture_48_4" type="box" pos="1.33362658 8.15590501 0.0437177378" quat="0.707106781 0 0 0.707106781" size="0.0207532714 0.0207532714 0.0437177378" material="mat_furniture_48" group="0" />
  <geom name="furniture_49_0" type="box" pos="2.77301336 12.2097106 0.296764629" quat="0.707106781 0 0 -0.707106781" size="0.22028936 0.225934782 0.213235371" material="mat_furniture_49" group="0" />
  <geom name="furniture_49_1" type="box" pos="2.59385775 12.3832208 0.0417646288" quat="0.707106781 0 0 -0.707106781" size="0.0167791739 0.0167791739 0.0417646288" material="mat_furniture_49" group="0" />
  <geom name="furniture_49_2" type="box" pos="2.59385775 12.0362005 0.0417646288" quat="0.707106781 0 0 -0.707106781" size="0.0167791739 0.0167791739 0.0417646288" material="mat_furniture_49" group="0" />
  <geom name="furniture_49_3" type="box" pos="2.95216897 12.3832208 0.0417646288" quat="0.707106781 0 0 -0.707106781" size="0.0167791739 0.0167791739 0.0417646288" material="mat_furniture_49" group="0" />
  <geom name="furniture_49_4" type="box" pos="2.95216897 12.0362005 0.0417646288" quat="0.707106781 0 0 -0.707106781" size="0.0167791739 0.0167791739 0.0417646288" material="mat_furniture_49" group="0" />
  <geom name="furniture_50_0" type="box" pos="5.32577876 8.11600026 1.31839532" quat="0 0 0 1" size="0.104221238 0.384262896 0.0139511001" material="mat_furniture_50" group="0" />
  <geom name="furniture_50_1" type="box" pos="5.32577876 8.11600026 1.64445394" quat="0 0 0 1" size="0.104221238 0.384262896 0.0139511001" material="mat_furniture_50" group="0" />
  <geom name="furniture_51_0" type="box" pos="9.40709943 7.07201616 0.419454063" quat="0.707106781 0 0 0.707106781" size="0.945066315 0.791960842 0.104545937" material="mat_furniture_51" group="0" />
  <geom name="furniture_51_1" type="box" pos="9.40709943 7.05854124 0.230815907" quat="0.707106781 0 0 0.707106781" size="0.98854124 0.821960842 0.0840922179" material="mat_furniture_51_1" group="0" />
  <geom name="furniture_51_2" type="box" pos="9.40709943 6.09847492 0.633097647" quat="0.707106781 0 0 0.707106781" size="0.0284749244 0.821960842 0.486373958" material="mat_furniture_51_1" group="0" />
  <geom name="furniture_51_3" type="box" pos="10.1790603 6.12 0.0733618447" quat="0.707106781 0 0 0.707106781" size="0.03 0.03 0.0733618447" material="mat_furniture_51_1" group="0" />
  <geom name="furniture_51_4" type="box" pos="10.1790603 7.99708248 0.0733618447" quat="0.707106781 0 0 0.707106781" size="0.03 0.03 0.0733618447" material="mat_furniture_51_1" group="0" />
  <geom name="furniture_51_5" type="box" pos="8.63513859 6.12 0.0733618447" quat="0.707106781 0 0 0.707106781" size="0.03 0.03 0.0733618447" material="mat_furniture_51_1" group="0" />
  <geom name="furniture_51_6" type="box" pos="8.63513859 7.99708248 0.0733618447" quat="0.707106781 0 0 0.707106781" size="0.03 0.03 0.0733618447" material="mat_furniture_51_1" group="0" />
  <geom name="furniture_52_0" type="box" pos="5.89411925 8.75058204 0.940530112" quat="1 0 0 0" size="0.324119254 0.776391846 0.847469888" material="mat_furniture_52" group="0" />
  <geom name="furniture_52_1" type="box" pos="5.6195675 8.0237577 0.0465301121" quat="1 0 0 0" size="0.0195675035 0.0195675035 0.0465301121" material="mat_furniture_52" group="0" />
  <geom name="furniture_52_2" type="box" pos="6.168671 8.0237577 0.0465301121" quat="1 0 0 0" size="0.0195675035 0.0195675035 0.0465301121" material="mat_furniture_52" group="0" />
  <geom name="furniture_52_3" type="box" pos="5.6195675 9.47740638 0.0465301121" quat="1 0 0 0" size="0.0195675035 0.0195675035 0.0465301121" material="mat_furniture_52" group="0" />
  <geom name="furniture_52_4" type="box" pos="6.168671 9.47740638 0.0465301121" quat="1 0 0 0" size="0.0195675035 0.0195675035 0.0465301121" material="mat_furniture_52" group="0" />
  <geom name="furniture_53_0" type="box" pos="5.58731769 10.9895825 2.0549368" quat="1 0 0 0" size="0.003 0.284323929 0.253236364" material="mat_furniture_53" group="0" />
  <geom name="furniture_53_1" type="box" pos="5.57715884 10.9895825 2.0549368" quat="1 0 0 0" size="0.00715884271 0.318087565 0.287" material="mat_furniture_53_1" group="0" />
  <geom name="furniture_54_0" type="box" pos="9.40226916 6.19179065 1.29247438" quat="0.707106781 0 0 0.707106781" size="0.121790653 0.487778585 0.0139358777" material="mat_furniture_54" group="0" />
  <geom name="furniture_55_0" type="box" pos="6.65680379 7.97042533 0.0655" quat="0.707106781 0 0 0.707106781" size="0.172992355 0.136789246 0.0655" material="mat_furniture_55" group="0" />
  <geom name="furniture_56_0" type="mesh" mesh="mesh_furniture_56_0" material="mat_furniture_56" group="0" />
  <geom name="furniture_57_0" type="box" pos="10.1805859 9.23443592 0.977709073" quat="0 0 0 1" size="0.299414101 0.888309301 0.876290927" material="mat_furniture_57" group="0" />
  <geom name="furniture_57_1" type="box" pos="10.4287619 10.0715071 0.0507090727" quat="0 0 0 1" size="0.0212380714 0.0212380714 0.0507090727" material="mat_furniture_57" group="0" />
  <geom name="furniture_57_2" type="box" pos="9.93240987 10.0715071 0.0507090727" quat="0 0 0 1" size="0.0212380714 0.0212380714 0.0507090727" material="mat_furniture_57" group="0" />
  <geom name="furniture_57_3" type="box" pos="10.4287619 8.39736469 0.0507090727" quat="0 0 0 1" size="0.0212380714 0.0212380714 0.0507090727" material="mat_furniture_57" group="0" />
  <geom name="furniture_57_4" type="box" pos="9.93240987 8.39736469 0.0507090727" quat="0 0 0 1" size="0.0212380714 0.0212380714 0.0507090727" material="mat_furniture_57" group="0" />
  <geom name="furniture_58_0" type="box" pos="5.78628456 10.103597 0.321861431" quat="1 0 0 0" size="0.216284565 0.203065322 0.197138569" material="mat_furniture_58" group="0" />
  <geom name="furniture_58_1" type="box" pos="5.62191005 9.95244169 0.0623614307" quat="1 0 0 0" size="0.0219100524 0.0219100524 0.0623614307" material="mat_furniture_58" group="0" />
  <geom name="furniture_58_2" type="box" pos="5.95065908 9.95244169 0.0623614307" quat="1 0 0 0" size="0.0219100524 0.0219100524 0.0623614307" material="mat_furniture_58" group="0" />
  <geom name="furniture_58_3" type="box" pos="5.62191005 10.2547522 0.0623614307" quat="1 0 0 0" size="0.0219100524 0.0219100524 0.0623614307" material="mat_furniture_58" group="0" />
  <geom name="furniture_58_4" type="box" pos="5.95065908 10.2547522 0.0623614307" quat="1 0 0 0" size="0.0219100524 0.0219100524 0.0623614307" material="mat_furniture_58" group="0" />
  <geom name="furniture_59_0" type="box" pos="9.78305771 6.08832661 1.85890733" quat="0.707106781 0 0 0.707106781" size="0.003 0.31655303 0.17526609" material="mat_furniture_59" group="0" />
  <geom name="furniture_59_1" type="box" pos="9.78305771 6.07766331 1.85890733" quat="0.707106781 0 0 0.707106781" size="0.00766330573 0.35728694 0.216" material="mat_furniture_59_1" group="0" />
  <geom name="furniture_60_0" type="box" pos="9.2118045 8.08072794 0.004" quat="0 0 0 1" size="0.870470558 0.672110915 0.004" material="mat_furniture_60" group="0" />
  <geom name="furniture_61_0" type="box" pos="5.7155493 7.17230625 1.26285346" quat="1 0 0 0" size="0.145549296 0.551367296 0.012466595" material="mat_furniture_61" group="0" />
  <geom name="furniture_61_1" type="box" pos="5.7155493 7.17230625 1.66891124" quat="1 0 0 0" size="0.145549296 0.551367296 0.012466595" material="mat_furniture_61" group="0" />
  <geom name="window_0" type="box" pos="3.68 17.595 1.5" quat="0 0 0 1" size="0.695774178 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_1" type="box" pos="-0.095 1.957 1.5" quat="0.707106781 0 0 -0.707106781" size="0.633900948 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_2" type="box" pos="8.48333333 -0.095 1.5" quat="1 0 0 0" size="0.615124101 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_3" type="box" pos="10.595 8.75 1.5" quat="0.707106781 0 0 0.707106781" size="0.400817714 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="window_4" type="box" pos="10.595 15.43 1.5" quat="0.707106781 0 0 0.707106781" size="0.725313996 0.005 0.6" material="mat_window" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_0" type="box" pos="8 14.5 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_1" type="box" pos="8.25 3.5 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_2" type="box" pos="3.91326531 2.55612245 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_3" type="box" pos="2 6 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_4" type="box" pos="2.80684103 14.9490749 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_5" type="box" pos="2.75 10 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="lamp_6" type="box" pos="8 8.75 2.475" quat="1 0 0 0" size="0.2 0.2 0.025" material="mat_lamp" contype="0" conaffinity="0" group="3" />
  <geom name="screen_0" type="box" pos="7.2975 11.565 1.15" quat="0 0 0 -1" size="0.631434166 0.015 0.355181718" material="mat_screen" contype="0" conaffinity="0" group="3" />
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
