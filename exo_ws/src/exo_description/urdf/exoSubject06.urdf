<!-- 48-DoF human model generated from anthropometrics (exo_estimation.model.anthropometric): height 1.79 m, mass 71.2 kg; Winter 2009 tables -->
<robot name="exoSubject06">
  <material name="color">
    <color rgba="0.1 0.1 0.1 1" />
  </material>
  <link name="Pelvis">
    <inertial>
      <mass value="10.1104" />
      <origin xyz="0 0 0.05232527999999999" rpy="0 0 0" />
      <inertia ixx="0.10770989254889785" iyy="0.04189189450757781" izz="0.1311473755319867" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.05232527999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.34189 0.10465055999999998" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.05232527999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.34189 0.10465055999999998" />
      </geometry>
    </collision>
  </link>
  <link name="L5_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="L5">
    <inertial>
      <mass value="5.2004632707774805" />
      <origin xyz="0 0 0.05052095999999999" rpy="0 0 0" />
      <inertia ixx="0.03997181361848327" iyy="0.02122615870684788" izz="0.05234897704952994" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.05052095999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.2864 0.10104191999999998" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.05052095999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.2864 0.10104191999999998" />
      </geometry>
    </collision>
  </link>
  <link name="L3_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="L3">
    <inertial>
      <mass value="4.69633672922252" />
      <origin xyz="0 0 0.04562351999999999" rpy="0 0 0" />
      <inertia ixx="0.03535988639483094" iyy="0.018431412316466323" izz="0.04727433131513673" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.04562351999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.2864 0.09124703999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.04562351999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.2864 0.09124703999999997" />
      </geometry>
    </collision>
  </link>
  <link name="T12_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="T12">
    <inertial>
      <mass value="5.007737603619593" />
      <origin xyz="0 0 0.04562351999999999" rpy="0 0 0" />
      <inertia ixx="0.037704500969296166" iyy="0.01965354740656894" izz="0.050408959208504925" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.04562351999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.2864 0.09124703999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.04562351999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.2864 0.09124703999999997" />
      </geometry>
    </collision>
  </link>
  <link name="T8_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="T8_f2">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="T8">
    <inertial>
      <mass value="7.86172365314008" />
      <origin xyz="0 0 0.06366671999999998" rpy="0 0 0" />
      <inertia ixx="0.07863469279578367" iyy="0.036022034481814465" izz="0.09341198497397189" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.06366671999999998" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.3222 0.12733343999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.06366671999999998" rpy="0 0 0" />
      <geometry>
        <box size="0.1969 0.3222 0.12733343999999996" />
      </geometry>
    </collision>
  </link>
  <link name="Neck_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="Neck_f2">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="Neck">
    <inertial>
      <mass value="0.4701521739130439" />
      <origin xyz="0 0 0.04654000000000004" rpy="0 0 0" />
      <inertia ixx="0.0005748226969842403" iyy="0.0005748226969842403" izz="0.0004707545563858701" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.04654000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.044750000000000005" length="0.09308000000000008" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.04654000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.044750000000000005" length="0.09308000000000008" />
      </geometry>
    </collision>
  </link>
  <link name="Head_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="Head">
    <inertial>
      <mass value="5.297047826086957" />
      <origin xyz="0 0 0.11635000000000001" rpy="0 0 0" />
      <inertia ixx="0.028683137887865223" iyy="0.028683137887865223" izz="0.028683137887865223" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.11635000000000001" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.11635000000000001" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.11635000000000001" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.11635000000000001" />
      </geometry>
    </collision>
  </link>
  <link name="RightShoulder">
    <inertial>
      <mass value="1.2548693716201644" />
      <origin xyz="0 -0.14592796000000002 0" rpy="0 0 0" />
      <inertia ixx="0.005020966548463069" iyy="0.001256477173002553" izz="0.005020966548463069" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.10247750000000001 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044750000000000005" length="0.20495500000000003" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.10247750000000001 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044750000000000005" length="0.20495500000000003" />
      </geometry>
    </collision>
  </link>
  <link name="RightUpperArm_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightUpperArm_f2">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightUpperArm">
    <inertial>
      <mass value="1.9936" />
      <origin xyz="0 -0.14516184000000001 0" rpy="0 0 0" />
      <inertia ixx="0.019303523751979076" iyy="0.001775605283798147" izz="0.019303523751979076" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.16647 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04220551458369184" length="0.33294" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.16647 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04220551458369184" length="0.33294" />
      </geometry>
    </collision>
  </link>
  <link name="RightForeArm_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightForeArm">
    <inertial>
      <mass value="1.1392" />
      <origin xyz="0 -0.11237619999999998 0" rpy="0 0 0" />
      <inertia ixx="0.0068335214959906335" iyy="0.0006994163073946028" izz="0.0068335214959906335" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.13066999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03504151599229516" length="0.26133999999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.13066999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03504151599229516" length="0.26133999999999996" />
      </geometry>
    </collision>
  </link>
  <link name="RightHand_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightHand">
    <inertial>
      <mass value="0.4272000000000001" />
      <origin xyz="0 -0.09781991999999999 0" rpy="0 0 0" />
      <inertia ixx="0.0013465939645979105" iyy="0.0003012935071579105" izz="0.0016156302574400004" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.09666 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08950000000000001 0.19332 0.021284989144057645" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.09666 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08950000000000001 0.19332 0.021284989144057645" />
      </geometry>
    </collision>
  </link>
  <link name="RightHandCOM">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftShoulder">
    <inertial>
      <mass value="1.2548693716201644" />
      <origin xyz="0 0.14592796000000002 0" rpy="0 0 0" />
      <inertia ixx="0.005020966548463069" iyy="0.001256477173002553" izz="0.005020966548463069" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.10247750000000001 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044750000000000005" length="0.20495500000000003" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.10247750000000001 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044750000000000005" length="0.20495500000000003" />
      </geometry>
    </collision>
  </link>
  <link name="LeftUpperArm_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftUpperArm_f2">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftUpperArm">
    <inertial>
      <mass value="1.9936" />
      <origin xyz="0 0.14516184000000001 0" rpy="0 0 0" />
      <inertia ixx="0.019303523751979076" iyy="0.001775605283798147" izz="0.019303523751979076" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.16647 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04220551458369184" length="0.33294" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.16647 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04220551458369184" length="0.33294" />
      </geometry>
    </collision>
  </link>
  <link name="LeftForeArm_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftForeArm">
    <inertial>
      <mass value="1.1392" />
      <origin xyz="0 0.11237619999999998 0" rpy="0 0 0" />
      <inertia ixx="0.0068335214959906335" iyy="0.0006994163073946028" izz="0.0068335214959906335" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.13066999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03504151599229516" length="0.26133999999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.13066999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03504151599229516" length="0.26133999999999996" />
      </geometry>
    </collision>
  </link>
  <link name="LeftHand_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftHand">
    <inertial>
      <mass value="0.4272000000000001" />
      <origin xyz="0 0.09781991999999999 0" rpy="0 0 0" />
      <inertia ixx="0.0013465939645979105" iyy="0.0003012935071579105" izz="0.0016156302574400004" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.09666 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08950000000000001 0.19332 0.021284989144057645" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.09666 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08950000000000001 0.19332 0.021284989144057645" />
      </geometry>
    </collision>
  </link>
  <link name="LeftHandCOM">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightUpperLeg_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightUpperLeg_f2">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightUpperLeg">
    <inertial>
      <mass value="7.120000000000002" />
      <origin xyz="0 0 -0.18989215" rpy="0 0 0" />
      <inertia ixx="0.12287424598627628" iyy="0.12287424598627628" izz="0.017521517005885813" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.219275" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07015535930957495" length="0.43855" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.219275" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07015535930957495" length="0.43855" />
      </geometry>
    </collision>
  </link>
  <link name="RightLowerLeg_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightLowerLeg">
    <inertial>
      <mass value="3.3108" />
      <origin xyz="0 0 -0.19066722" rpy="0 0 0" />
      <inertia ixx="0.05531418296499854" iyy="0.05531418296499854" izz="0.003634723581917087" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.22017" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04685805080415065" length="0.44034" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.22017" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04685805080415065" length="0.44034" />
      </geometry>
    </collision>
  </link>
  <link name="RightFoot_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightFoot_f2">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightFoot">
    <inertial>
      <mass value="0.9385454545454545" />
      <origin xyz="0.06121800000000001 0 -0.034905" rpy="0 0 0" />
      <inertia ixx="0.0011392251341393938" iyy="0.0036379523256272715" izz="0.004014853909821211" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.06121800000000001 0 -0.034905" rpy="0 0 0" />
      <geometry>
        <box size="0.20406 0.09845 0.06981" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.06121800000000001 0 -0.034905" rpy="0 0 0" />
      <geometry>
        <box size="0.20406 0.09845 0.06981" />
      </geometry>
    </collision>
  </link>
  <link name="RightToe">
    <inertial>
      <mass value="0.09385454545454547" />
      <origin xyz="0.03401 0 0" rpy="0 0 0" />
      <inertia ixx="7.923679189142122e-05" iyy="3.961701764869394e-05" izz="0.00011199289759060607" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.03401 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06802 0.09845 0.020943" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.03401 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06802 0.09845 0.020943" />
      </geometry>
    </collision>
  </link>
  <link name="RightFootSole">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightFoot_front_ft">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="RightFoot_rear_ft">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftUpperLeg_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftUpperLeg_f2">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftUpperLeg">
    <inertial>
      <mass value="7.120000000000002" />
      <origin xyz="0 0 -0.18989215" rpy="0 0 0" />
      <inertia ixx="0.12287424598627628" iyy="0.12287424598627628" izz="0.017521517005885813" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.219275" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07015535930957495" length="0.43855" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.219275" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07015535930957495" length="0.43855" />
      </geometry>
    </collision>
  </link>
  <link name="LeftLowerLeg_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftLowerLeg">
    <inertial>
      <mass value="3.3108" />
      <origin xyz="0 0 -0.19066722" rpy="0 0 0" />
      <inertia ixx="0.05531418296499854" iyy="0.05531418296499854" izz="0.003634723581917087" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.22017" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04685805080415065" length="0.44034" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.22017" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04685805080415065" length="0.44034" />
      </geometry>
    </collision>
  </link>
  <link name="LeftFoot_f1">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftFoot_f2">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftFoot">
    <inertial>
      <mass value="0.9385454545454545" />
      <origin xyz="0.06121800000000001 0 -0.034905" rpy="0 0 0" />
      <inertia ixx="0.0011392251341393938" iyy="0.0036379523256272715" izz="0.004014853909821211" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.06121800000000001 0 -0.034905" rpy="0 0 0" />
      <geometry>
        <box size="0.20406 0.09845 0.06981" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.06121800000000001 0 -0.034905" rpy="0 0 0" />
      <geometry>
        <box size="0.20406 0.09845 0.06981" />
      </geometry>
    </collision>
  </link>
  <link name="LeftToe">
    <inertial>
      <mass value="0.09385454545454547" />
      <origin xyz="0.03401 0 0" rpy="0 0 0" />
      <inertia ixx="7.923679189142122e-05" iyy="3.961701764869394e-05" izz="0.00011199289759060607" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.03401 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06802 0.09845 0.020943" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.03401 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06802 0.09845 0.020943" />
      </geometry>
    </collision>
  </link>
  <link name="LeftFootSole">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftFoot_front_ft">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="LeftFoot_rear_ft">
    <inertial>
      <mass value="0" />
      <origin xyz="0 0 0" rpy="0 0 0" />
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <joint name="jL5S1_rotx" type="revolute">
    <origin xyz="0 0 0.10465055999999998" rpy="0 0 0" />
    <parent link="Pelvis" />
    <child link="L5_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.610865" upper="0.610865" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jL5S1_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="L5_f1" />
    <child link="L5" />
    <limit effort="30.0" velocity="1.0" lower="-0.523599" upper="1.309" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jL4L3_rotx" type="revolute">
    <origin xyz="0 0 0.10104191999999998" rpy="0 0 0" />
    <parent link="L5" />
    <child link="L3_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.610865" upper="0.610865" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jL4L3_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="L3_f1" />
    <child link="L3" />
    <limit effort="30.0" velocity="1.0" lower="-0.523599" upper="1.309" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jL1T12_rotx" type="revolute">
    <origin xyz="0 0 0.09124703999999997" rpy="0 0 0" />
    <parent link="L3" />
    <child link="T12_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.610865" upper="0.610865" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jL1T12_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="T12_f1" />
    <child link="T12" />
    <limit effort="30.0" velocity="1.0" lower="-0.523599" upper="1.309" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jT9T8_rotx" type="revolute">
    <origin xyz="0 0 0.09124703999999997" rpy="0 0 0" />
    <parent link="T12" />
    <child link="T8_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.349066" upper="0.349066" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jT9T8_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="T8_f1" />
    <child link="T8_f2" />
    <limit effort="30.0" velocity="1.0" lower="-0.261799" upper="0.698132" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jT9T8_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="T8_f2" />
    <child link="T8" />
    <limit effort="30.0" velocity="1.0" lower="-0.610865" upper="0.610865" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jT1C7_rotx" type="revolute">
    <origin xyz="0 0 0.12733343999999996" rpy="0 0 0" />
    <parent link="T8" />
    <child link="Neck_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.610865" upper="0.610865" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jT1C7_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="Neck_f1" />
    <child link="Neck_f2" />
    <limit effort="30.0" velocity="1.0" lower="-0.959931" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jT1C7_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="Neck_f2" />
    <child link="Neck" />
    <limit effort="30.0" velocity="1.0" lower="-1.22173" upper="1.22173" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jC1Head_rotx" type="revolute">
    <origin xyz="0 0 0.09308000000000008" rpy="0 0 0" />
    <parent link="Neck" />
    <child link="Head_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.610865" upper="0.610865" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jC1Head_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="Head_f1" />
    <child link="Head" />
    <limit effort="30.0" velocity="1.0" lower="-0.436332" upper="0.174533" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightC7Shoulder_rotx" type="revolute">
    <origin xyz="0 -0.02685 0.12733343999999996" rpy="0 0 0" />
    <parent link="T8" />
    <child link="RightShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="0.0872665" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jRightShoulder_rotx" type="revolute">
    <origin xyz="0 -0.20495500000000003 0" rpy="0 0 0" />
    <parent link="RightShoulder" />
    <child link="RightUpperArm_f1" />
    <limit effort="30.0" velocity="1.0" lower="-2.35619" upper="1.5708" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jRightShoulder_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="RightUpperArm_f1" />
    <child link="RightUpperArm_f2" />
    <limit effort="30.0" velocity="1.0" lower="-1.5708" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightShoulder_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="RightUpperArm_f2" />
    <child link="RightUpperArm" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="3.14159" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jRightElbow_roty" type="revolute">
    <origin xyz="0 -0.33294 0" rpy="0 0 0" />
    <parent link="RightUpperArm" />
    <child link="RightForeArm_f1" />
    <limit effort="30.0" velocity="1.0" lower="-1.5708" upper="1.48353" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightElbow_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="RightForeArm_f1" />
    <child link="RightForeArm" />
    <limit effort="30.0" velocity="1.0" lower="0" upper="2.53073" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jRightWrist_rotx" type="revolute">
    <origin xyz="0 -0.26133999999999996 0" rpy="0 0 0" />
    <parent link="RightForeArm" />
    <child link="RightHand_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.872665" upper="1.0472" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jRightWrist_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="RightHand_f1" />
    <child link="RightHand" />
    <limit effort="30.0" velocity="1.0" lower="-0.523599" upper="0.349066" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jRightHandCOM" type="fixed">
    <origin xyz="0 -0.09781991999999999 0" rpy="0 0 0" />
    <parent link="RightHand" />
    <child link="RightHandCOM" />
  </joint>
  <joint name="jLeftC7Shoulder_rotx" type="revolute">
    <origin xyz="0 0.02685 0.12733343999999996" rpy="0 0 0" />
    <parent link="T8" />
    <child link="LeftShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.0872665" upper="0.785398" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jLeftShoulder_rotx" type="revolute">
    <origin xyz="0 0.20495500000000003 0" rpy="0 0 0" />
    <parent link="LeftShoulder" />
    <child link="LeftUpperArm_f1" />
    <limit effort="30.0" velocity="1.0" lower="-1.5708" upper="2.35619" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jLeftShoulder_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="LeftUpperArm_f1" />
    <child link="LeftUpperArm_f2" />
    <limit effort="30.0" velocity="1.0" lower="-1.5708" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftShoulder_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="LeftUpperArm_f2" />
    <child link="LeftUpperArm" />
    <limit effort="30.0" velocity="1.0" lower="-3.14159" upper="0.785398" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jLeftElbow_roty" type="revolute">
    <origin xyz="0 0.33294 0" rpy="0 0 0" />
    <parent link="LeftUpperArm" />
    <child link="LeftForeArm_f1" />
    <limit effort="30.0" velocity="1.0" lower="-1.5708" upper="1.48353" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftElbow_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="LeftForeArm_f1" />
    <child link="LeftForeArm" />
    <limit effort="30.0" velocity="1.0" lower="-2.53073" upper="0" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jLeftWrist_rotx" type="revolute">
    <origin xyz="0 0.26133999999999996 0" rpy="0 0 0" />
    <parent link="LeftForeArm" />
    <child link="LeftHand_f1" />
    <limit effort="30.0" velocity="1.0" lower="-1.0472" upper="0.872665" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jLeftWrist_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="LeftHand_f1" />
    <child link="LeftHand" />
    <limit effort="30.0" velocity="1.0" lower="-0.349066" upper="0.523599" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jLeftHandCOM" type="fixed">
    <origin xyz="0 0.09781991999999999 0" rpy="0 0 0" />
    <parent link="LeftHand" />
    <child link="LeftHandCOM" />
  </joint>
  <joint name="jRightHip_rotx" type="revolute">
    <origin xyz="0 -0.0854725 0" rpy="0 0 0" />
    <parent link="Pelvis" />
    <child link="RightUpperLeg_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="0.523599" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jRightHip_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="RightUpperLeg_f1" />
    <child link="RightUpperLeg_f2" />
    <limit effort="30.0" velocity="1.0" lower="-2.0944" upper="0.261799" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightHip_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="RightUpperLeg_f2" />
    <child link="RightUpperLeg" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="0.785398" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jRightKnee_roty" type="revolute">
    <origin xyz="0 0 -0.43855" rpy="0 0 0" />
    <parent link="RightUpperLeg" />
    <child link="RightLowerLeg_f1" />
    <limit effort="30.0" velocity="1.0" lower="0" upper="2.35619" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightKnee_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="RightLowerLeg_f1" />
    <child link="RightLowerLeg" />
    <limit effort="30.0" velocity="1.0" lower="-0.698132" upper="0.523599" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jRightAnkle_rotx" type="revolute">
    <origin xyz="0 0 -0.44034" rpy="0 0 0" />
    <parent link="RightLowerLeg" />
    <child link="RightFoot_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.610865" upper="0.785398" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jRightAnkle_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="RightFoot_f1" />
    <child link="RightFoot_f2" />
    <limit effort="30.0" velocity="1.0" lower="-0.523599" upper="0.872665" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightAnkle_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="RightFoot_f2" />
    <child link="RightFoot" />
    <limit effort="30.0" velocity="1.0" lower="-0.436332" upper="0.872665" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jRightBallFoot_roty" type="revolute">
    <origin xyz="0.163248 0 -0.059338499999999995" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightFootSole" type="fixed">
    <origin xyz="0 0 -0.06981" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFootSole" />
  </joint>
  <joint name="jRightFoot_front_ft" type="fixed">
    <origin xyz="0.11427359999999999 0 -0.08981" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_front_ft" />
  </joint>
  <joint name="jRightFoot_rear_ft" type="fixed">
    <origin xyz="-0.020405999999999997 0 -0.08981" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_rear_ft" />
  </joint>
  <joint name="jLeftHip_rotx" type="revolute">
    <origin xyz="0 0.0854725 0" rpy="0 0 0" />
    <parent link="Pelvis" />
    <child link="LeftUpperLeg_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.523599" upper="0.785398" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jLeftHip_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="LeftUpperLeg_f1" />
    <child link="LeftUpperLeg_f2" />
    <limit effort="30.0" velocity="1.0" lower="-2.0944" upper="0.261799" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftHip_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="LeftUpperLeg_f2" />
    <child link="LeftUpperLeg" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="0.785398" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jLeftKnee_roty" type="revolute">
    <origin xyz="0 0 -0.43855" rpy="0 0 0" />
    <parent link="LeftUpperLeg" />
    <child link="LeftLowerLeg_f1" />
    <limit effort="30.0" velocity="1.0" lower="0" upper="2.35619" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftKnee_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="LeftLowerLeg_f1" />
    <child link="LeftLowerLeg" />
    <limit effort="30.0" velocity="1.0" lower="-0.523599" upper="0.698132" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jLeftAnkle_rotx" type="revolute">
    <origin xyz="0 0 -0.44034" rpy="0 0 0" />
    <parent link="LeftLowerLeg" />
    <child link="LeftFoot_f1" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="0.610865" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jLeftAnkle_roty" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="LeftFoot_f1" />
    <child link="LeftFoot_f2" />
    <limit effort="30.0" velocity="1.0" lower="-0.523599" upper="0.872665" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftAnkle_rotz" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="LeftFoot_f2" />
    <child link="LeftFoot" />
    <limit effort="30.0" velocity="1.0" lower="-0.872665" upper="0.436332" />
    <axis xyz="0 0 1.0" />
  </joint>
  <joint name="jLeftBallFoot_roty" type="revolute">
    <origin xyz="0.163248 0 -0.059338499999999995" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftFootSole" type="fixed">
    <origin xyz="0 0 -0.06981" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFootSole" />
  </joint>
  <joint name="jLeftFoot_front_ft" type="fixed">
    <origin xyz="0.11427359999999999 0 -0.08981" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_front_ft" />
  </joint>
  <joint name="jLeftFoot_rear_ft" type="fixed">
    <origin xyz="-0.020405999999999997 0 -0.08981" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_rear_ft" />
  </joint>
  <sensor name="Pelvis_gyro" type="gyroscope">
    <parent link="Pelvis" />
    <origin xyz="-0.09845 0 0.05232527999999999" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Pelvis_accelerometer" type="accelerometer">
    <parent link="Pelvis" />
    <origin xyz="-0.09845 0 0.05232527999999999" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_gyro" type="gyroscope">
    <parent link="T8" />
    <origin xyz="0.09845 0 0.06366671999999998" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_accelerometer" type="accelerometer">
    <parent link="T8" />
    <origin xyz="0.09845 0 0.06366671999999998" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_gyro" type="gyroscope">
    <parent link="Head" />
    <origin xyz="-0.11635000000000001 0 0.11635000000000001" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_accelerometer" type="accelerometer">
    <parent link="Head" />
    <origin xyz="-0.11635000000000001 0 0.11635000000000001" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="RightShoulder_gyro" type="gyroscope">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.10247750000000001 0.044750000000000005" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightShoulder_accelerometer" type="accelerometer">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.10247750000000001 0.044750000000000005" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_gyro" type="gyroscope">
    <parent link="RightUpperArm" />
    <origin xyz="-0.02984380556559622 -0.16647 0.02984380556559622" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_accelerometer" type="accelerometer">
    <parent link="RightUpperArm" />
    <origin xyz="-0.02984380556559622 -0.16647 0.02984380556559622" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_gyro" type="gyroscope">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.19600499999999998 0.03504151599229516" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_accelerometer" type="accelerometer">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.19600499999999998 0.03504151599229516" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_gyro" type="gyroscope">
    <parent link="RightHand" />
    <origin xyz="0 -0.09781991999999999 0.010642494572028822" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_accelerometer" type="accelerometer">
    <parent link="RightHand" />
    <origin xyz="0 -0.09781991999999999 0.010642494572028822" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_gyro" type="gyroscope">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.10247750000000001 0.044750000000000005" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_accelerometer" type="accelerometer">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.10247750000000001 0.044750000000000005" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_gyro" type="gyroscope">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.02984380556559622 0.16647 0.02984380556559622" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_accelerometer" type="accelerometer">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.02984380556559622 0.16647 0.02984380556559622" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_gyro" type="gyroscope">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.19600499999999998 0.03504151599229516" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_accelerometer" type="accelerometer">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.19600499999999998 0.03504151599229516" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_gyro" type="gyroscope">
    <parent link="LeftHand" />
    <origin xyz="0 0.09781991999999999 0.010642494572028822" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_accelerometer" type="accelerometer">
    <parent link="LeftHand" />
    <origin xyz="0 0.09781991999999999 0.010642494572028822" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperLeg_gyro" type="gyroscope">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.07015535930957495 -0.219275" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightUpperLeg_accelerometer" type="accelerometer">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.07015535930957495 -0.219275" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_gyro" type="gyroscope">
    <parent link="RightLowerLeg" />
    <origin xyz="0.04685805080415065 0 -0.17613600000000001" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_accelerometer" type="accelerometer">
    <parent link="RightLowerLeg" />
    <origin xyz="0.04685805080415065 0 -0.17613600000000001" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightFoot_gyro" type="gyroscope">
    <parent link="RightFoot" />
    <origin xyz="0.06121800000000001 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="RightFoot_accelerometer" type="accelerometer">
    <parent link="RightFoot" />
    <origin xyz="0.06121800000000001 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftUpperLeg_gyro" type="gyroscope">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.07015535930957495 -0.219275" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftUpperLeg_accelerometer" type="accelerometer">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.07015535930957495 -0.219275" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_gyro" type="gyroscope">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.04685805080415065 0 -0.17613600000000001" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_accelerometer" type="accelerometer">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.04685805080415065 0 -0.17613600000000001" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftFoot_gyro" type="gyroscope">
    <parent link="LeftFoot" />
    <origin xyz="0.06121800000000001 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftFoot_accelerometer" type="accelerometer">
    <parent link="LeftFoot" />
    <origin xyz="0.06121800000000001 0 0" rpy="0 0 0" />
  </sensor>
</robot>
