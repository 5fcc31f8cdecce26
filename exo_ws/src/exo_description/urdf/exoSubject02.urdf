<!-- 48-DoF human model generated from anthropometrics (exo_estimation.model.anthropometric): height 1.76 m, mass 79.4 kg; Winter 2009 tables -->
<robot name="exoSubject02">
  <material name="color">
    <color rgba="0.1 0.1 0.1 1" />
  </material>
  <link name="Pelvis">
    <inertial>
      <mass value="11.274799999999999" />
      <origin xyz="0 0 0.05144831999999999" rpy="0 0 0" />
      <inertia ixx="0.11612223206143879" iyy="0.04516372805119879" izz="0.14139022531157333" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.05144831999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.33616 0.10289663999999998" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.05144831999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.33616 0.10289663999999998" />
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
      <mass value="5.799393029490617" />
      <origin xyz="0 0 0.04967423999999999" rpy="0 0 0" />
      <inertia ixx="0.04309368533456578" iyy="0.02288396050539688" izz="0.05643752785627167" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.04967423999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.2816 0.09934847999999998" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.04967423999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.2816 0.09934847999999998" />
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
      <mass value="5.237206970509384" />
      <origin xyz="0 0 0.04485887999999999" rpy="0 0 0" />
      <inertia ixx="0.0381215581636813" iyy="0.019870939312850194" izz="0.05096654301306167" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.04485887999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.2816 0.08971775999999998" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.04485887999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.2816 0.08971775999999998" />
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
      <mass value="5.584471428755557" />
      <origin xyz="0 0 0.04485887999999999" rpy="0 0 0" />
      <inertia ixx="0.04064929142260254" iyy="0.021188525387675176" izz="0.054345991075315674" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.04485887999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.2816 0.08971775999999998" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.04485887999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.2816 0.08971775999999998" />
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
      <mass value="8.767146882855652" />
      <origin xyz="0 0 0.06259967999999999" rpy="0 0 0" />
      <inertia ixx="0.08477620605522904" iyy="0.03883542122673127" izz="0.10070763176690399" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.06259967999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.31679999999999997 0.12519935999999998" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.06259967999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.1936 0.31679999999999997 0.12519935999999998" />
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
      <mass value="0.5242989130434789" />
      <origin xyz="0 0 0.045760000000000044" rpy="0 0 0" />
      <inertia ixx="0.0006197174004521753" iyy="0.0006197174004521753" izz="0.0005075213478260876" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.045760000000000044" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.044000000000000004" length="0.09152000000000009" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.045760000000000044" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.044000000000000004" length="0.09152000000000009" />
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
      <mass value="5.907101086956522" />
      <origin xyz="0 0 0.1144" rpy="0 0 0" />
      <inertia ixx="0.030923343392556524" iyy="0.030923343392556524" izz="0.030923343392556524" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.1144" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.1144" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.1144" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.1144" />
      </geometry>
    </collision>
  </link>
  <link name="RightShoulder">
    <inertial>
      <mass value="1.3993908441943963" />
      <origin xyz="0 -0.14348223999999998 0" rpy="0 0 0" />
      <inertia ixx="0.005413113214727794" iyy="0.001354610337180176" izz="0.005413113214727794" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.10076 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044000000000000004" length="0.20152" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.10076 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044000000000000004" length="0.20152" />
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
      <mass value="2.2232000000000003" />
      <origin xyz="0 -0.14272896 0" rpy="0 0 0" />
      <inertia ixx="0.020976914144849836" iyy="0.0022457831005796704" izz="0.020976914144849836" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.16368 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04494792377348505" length="0.32736" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.16368 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04494792377348505" length="0.32736" />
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
      <mass value="1.2704000000000002" />
      <origin xyz="0 -0.11049279999999999 0" rpy="0 0 0" />
      <inertia ixx="0.007432521405215856" iyy="0.0008846207756583799" izz="0.007432521405215856" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.12847999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.037318426401502396" length="0.25695999999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.12847999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.037318426401502396" length="0.25695999999999997" />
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
      <mass value="0.47640000000000005" />
      <origin xyz="0 -0.09618048 0" rpy="0 0 0" />
      <inertia ixx="0.0014583091808567736" iyy="0.00033136884677677355" izz="0.0017418139340800005" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.09504 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08800000000000001 0.19008 0.024552440549697605" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.09504 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08800000000000001 0.19008 0.024552440549697605" />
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
      <mass value="1.3993908441943963" />
      <origin xyz="0 0.14348223999999998 0" rpy="0 0 0" />
      <inertia ixx="0.005413113214727794" iyy="0.001354610337180176" izz="0.005413113214727794" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.10076 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044000000000000004" length="0.20152" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.10076 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044000000000000004" length="0.20152" />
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
      <mass value="2.2232000000000003" />
      <origin xyz="0 0.14272896 0" rpy="0 0 0" />
      <inertia ixx="0.020976914144849836" iyy="0.0022457831005796704" izz="0.020976914144849836" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.16368 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04494792377348505" length="0.32736" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.16368 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04494792377348505" length="0.32736" />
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
      <mass value="1.2704000000000002" />
      <origin xyz="0 0.11049279999999999 0" rpy="0 0 0" />
      <inertia ixx="0.007432521405215856" iyy="0.0008846207756583799" izz="0.007432521405215856" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.12847999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.037318426401502396" length="0.25695999999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.12847999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.037318426401502396" length="0.25695999999999997" />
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
      <mass value="0.47640000000000005" />
      <origin xyz="0 0.09618048 0" rpy="0 0 0" />
      <inertia ixx="0.0014583091808567736" iyy="0.00033136884677677355" izz="0.0017418139340800005" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.09504 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08800000000000001 0.19008 0.024552440549697605" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.09504 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08800000000000001 0.19008 0.024552440549697605" />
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
      <mass value="7.94" />
      <origin xyz="0 0 -0.18670959999999998" rpy="0 0 0" />
      <inertia ixx="0.13410655467197216" iyy="0.13410655467197216" izz="0.022161190410610956" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.21559999999999999" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0747138797773757" length="0.43119999999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.21559999999999999" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0747138797773757" length="0.43119999999999997" />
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
      <mass value="3.6921" />
      <origin xyz="0 0 -0.18747168" rpy="0 0 0" />
      <inertia ixx="0.059973617378209186" iyy="0.059973617378209186" izz="0.0045971933458583665" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.21648" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04990277020654726" length="0.43296" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.21648" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04990277020654726" length="0.43296" />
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
      <mass value="1.0466363636363638" />
      <origin xyz="0.060191999999999996 0 -0.03432" rpy="0 0 0" />
      <inertia ixx="0.0012282006997333336" iyy="0.0039220830528" izz="0.004328421339733334" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.060191999999999996 0 -0.03432" rpy="0 0 0" />
      <geometry>
        <box size="0.20063999999999999 0.0968 0.06864" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.060191999999999996 0 -0.03432" rpy="0 0 0" />
      <geometry>
        <box size="0.20063999999999999 0.0968 0.06864" />
      </geometry>
    </collision>
  </link>
  <link name="RightToe">
    <inertial>
      <mass value="0.10466363636363638" />
      <origin xyz="0.03344 0 0" rpy="0 0 0" />
      <inertia ixx="8.542533019093335e-05" iyy="4.2711179150933344e-05" izz="0.00012073974762666668" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.03344 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06688 0.0968 0.020592000000000003" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.03344 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06688 0.0968 0.020592000000000003" />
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
      <mass value="7.94" />
      <origin xyz="0 0 -0.18670959999999998" rpy="0 0 0" />
      <inertia ixx="0.13410655467197216" iyy="0.13410655467197216" izz="0.022161190410610956" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.21559999999999999" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0747138797773757" length="0.43119999999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.21559999999999999" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0747138797773757" length="0.43119999999999997" />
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
      <mass value="3.6921" />
      <origin xyz="0 0 -0.18747168" rpy="0 0 0" />
      <inertia ixx="0.059973617378209186" iyy="0.059973617378209186" izz="0.0045971933458583665" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.21648" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04990277020654726" length="0.43296" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.21648" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04990277020654726" length="0.43296" />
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
      <mass value="1.0466363636363638" />
      <origin xyz="0.060191999999999996 0 -0.03432" rpy="0 0 0" />
      <inertia ixx="0.0012282006997333336" iyy="0.0039220830528" izz="0.004328421339733334" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.060191999999999996 0 -0.03432" rpy="0 0 0" />
      <geometry>
        <box size="0.20063999999999999 0.0968 0.06864" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.060191999999999996 0 -0.03432" rpy="0 0 0" />
      <geometry>
        <box size="0.20063999999999999 0.0968 0.06864" />
      </geometry>
    </collision>
  </link>
  <link name="LeftToe">
    <inertial>
      <mass value="0.10466363636363638" />
      <origin xyz="0.03344 0 0" rpy="0 0 0" />
      <inertia ixx="8.542533019093335e-05" iyy="4.2711179150933344e-05" izz="0.00012073974762666668" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.03344 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06688 0.0968 0.020592000000000003" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.03344 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06688 0.0968 0.020592000000000003" />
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
    <origin xyz="0 0 0.10289663999999998" rpy="0 0 0" />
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
    <origin xyz="0 0 0.09934847999999998" rpy="0 0 0" />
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
    <origin xyz="0 0 0.08971775999999998" rpy="0 0 0" />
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
    <origin xyz="0 0 0.08971775999999998" rpy="0 0 0" />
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
    <origin xyz="0 0 0.12519935999999998" rpy="0 0 0" />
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
    <origin xyz="0 0 0.09152000000000009" rpy="0 0 0" />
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
    <origin xyz="0 -0.0264 0.12519935999999998" rpy="0 0 0" />
    <parent link="T8" />
    <child link="RightShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="0.0872665" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jRightShoulder_rotx" type="revolute">
    <origin xyz="0 -0.20152 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.32736 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.25695999999999997 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.09618048 0" rpy="0 0 0" />
    <parent link="RightHand" />
    <child link="RightHandCOM" />
  </joint>
  <joint name="jLeftC7Shoulder_rotx" type="revolute">
    <origin xyz="0 0.0264 0.12519935999999998" rpy="0 0 0" />
    <parent link="T8" />
    <child link="LeftShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.0872665" upper="0.785398" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jLeftShoulder_rotx" type="revolute">
    <origin xyz="0 0.20152 0" rpy="0 0 0" />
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
    <origin xyz="0 0.32736 0" rpy="0 0 0" />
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
    <origin xyz="0 0.25695999999999997 0" rpy="0 0 0" />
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
    <origin xyz="0 0.09618048 0" rpy="0 0 0" />
    <parent link="LeftHand" />
    <child link="LeftHandCOM" />
  </joint>
  <joint name="jRightHip_rotx" type="revolute">
    <origin xyz="0 -0.08404 0" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.43119999999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.43296" rpy="0 0 0" />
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
    <origin xyz="0.160512 0 -0.05834400000000001" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightFootSole" type="fixed">
    <origin xyz="0 0 -0.06864" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFootSole" />
  </joint>
  <joint name="jRightFoot_front_ft" type="fixed">
    <origin xyz="0.11235839999999998 0 -0.08864000000000001" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_front_ft" />
  </joint>
  <joint name="jRightFoot_rear_ft" type="fixed">
    <origin xyz="-0.020064 0 -0.08864000000000001" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_rear_ft" />
  </joint>
  <joint name="jLeftHip_rotx" type="revolute">
    <origin xyz="0 0.08404 0" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.43119999999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.43296" rpy="0 0 0" />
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
    <origin xyz="0.160512 0 -0.05834400000000001" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftFootSole" type="fixed">
    <origin xyz="0 0 -0.06864" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFootSole" />
  </joint>
  <joint name="jLeftFoot_front_ft" type="fixed">
    <origin xyz="0.11235839999999998 0 -0.08864000000000001" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_front_ft" />
  </joint>
  <joint name="jLeftFoot_rear_ft" type="fixed">
    <origin xyz="-0.020064 0 -0.08864000000000001" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_rear_ft" />
  </joint>
  <sensor name="Pelvis_gyro" type="gyroscope">
    <parent link="Pelvis" />
    <origin xyz="-0.0968 0 0.05144831999999999" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Pelvis_accelerometer" type="accelerometer">
    <parent link="Pelvis" />
    <origin xyz="-0.0968 0 0.05144831999999999" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_gyro" type="gyroscope">
    <parent link="T8" />
    <origin xyz="0.0968 0 0.06259967999999999" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_accelerometer" type="accelerometer">
    <parent link="T8" />
    <origin xyz="0.0968 0 0.06259967999999999" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_gyro" type="gyroscope">
    <parent link="Head" />
    <origin xyz="-0.1144 0 0.1144" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_accelerometer" type="accelerometer">
    <parent link="Head" />
    <origin xyz="-0.1144 0 0.1144" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="RightShoulder_gyro" type="gyroscope">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.10076 0.044000000000000004" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightShoulder_accelerometer" type="accelerometer">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.10076 0.044000000000000004" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_gyro" type="gyroscope">
    <parent link="RightUpperArm" />
    <origin xyz="-0.03178298170048731 -0.16368 0.03178298170048731" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_accelerometer" type="accelerometer">
    <parent link="RightUpperArm" />
    <origin xyz="-0.03178298170048731 -0.16368 0.03178298170048731" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_gyro" type="gyroscope">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.19271999999999997 0.037318426401502396" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_accelerometer" type="accelerometer">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.19271999999999997 0.037318426401502396" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_gyro" type="gyroscope">
    <parent link="RightHand" />
    <origin xyz="0 -0.09618048 0.012276220274848803" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_accelerometer" type="accelerometer">
    <parent link="RightHand" />
    <origin xyz="0 -0.09618048 0.012276220274848803" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_gyro" type="gyroscope">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.10076 0.044000000000000004" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_accelerometer" type="accelerometer">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.10076 0.044000000000000004" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_gyro" type="gyroscope">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.03178298170048731 0.16368 0.03178298170048731" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_accelerometer" type="accelerometer">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.03178298170048731 0.16368 0.03178298170048731" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_gyro" type="gyroscope">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.19271999999999997 0.037318426401502396" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_accelerometer" type="accelerometer">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.19271999999999997 0.037318426401502396" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_gyro" type="gyroscope">
    <parent link="LeftHand" />
    <origin xyz="0 0.09618048 0.012276220274848803" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_accelerometer" type="accelerometer">
    <parent link="LeftHand" />
    <origin xyz="0 0.09618048 0.012276220274848803" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperLeg_gyro" type="gyroscope">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.0747138797773757 -0.21559999999999999" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightUpperLeg_accelerometer" type="accelerometer">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.0747138797773757 -0.21559999999999999" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_gyro" type="gyroscope">
    <parent link="RightLowerLeg" />
    <origin xyz="0.04990277020654726 0 -0.173184" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_accelerometer" type="accelerometer">
    <parent link="RightLowerLeg" />
    <origin xyz="0.04990277020654726 0 -0.173184" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightFoot_gyro" type="gyroscope">
    <parent link="RightFoot" />
    <origin xyz="0.060191999999999996 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="RightFoot_accelerometer" type="accelerometer">
    <parent link="RightFoot" />
    <origin xyz="0.060191999999999996 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftUpperLeg_gyro" type="gyroscope">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.0747138797773757 -0.21559999999999999" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftUpperLeg_accelerometer" type="accelerometer">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.0747138797773757 -0.21559999999999999" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_gyro" type="gyroscope">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.04990277020654726 0 -0.173184" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_accelerometer" type="accelerometer">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.04990277020654726 0 -0.173184" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftFoot_gyro" type="gyroscope">
    <parent link="LeftFoot" />
    <origin xyz="0.060191999999999996 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftFoot_accelerometer" type="accelerometer">
    <parent link="LeftFoot" />
    <origin xyz="0.060191999999999996 0 0" rpy="0 0 0" />
  </sensor>
</robot>
