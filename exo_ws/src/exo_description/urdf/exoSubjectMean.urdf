<!-- 48-DoF human model generated from anthropometrics (exo_estimation.model.anthropometric): height 1.793 m, mass 72.7 kg; Winter 2009 tables -->
<robot name="exoSubjectMean">
  <material name="color">
    <color rgba="0.1 0.1 0.1 1" />
  </material>
  <link name="Pelvis">
    <inertial>
      <mass value="10.3234" />
      <origin xyz="0 0 0.052412975999999986" rpy="0 0 0" />
      <inertia ixx="0.11034801545313223" iyy="0.04291794665364268" izz="0.1343595493354662" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.052412975999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.342463 0.10482595199999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.052412975999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.342463 0.10482595199999997" />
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
      <mass value="5.310023592493299" />
      <origin xyz="0 0 0.050605631999999984" rpy="0 0 0" />
      <inertia ixx="0.04095083749953336" iyy="0.021746047958691936" izz="0.05363115301405346" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.050605631999999984" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.28687999999999997 0.10121126399999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.050605631999999984" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.28687999999999997 0.10121126399999997" />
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
      <mass value="4.795276407506703" />
      <origin xyz="0 0 0.045699983999999985" rpy="0 0 0" />
      <inertia ixx="0.03622595100581346" iyy="0.018882850246992378" izz="0.048432214711670724" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.045699983999999985" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.28687999999999997 0.09139996799999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.045699983999999985" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.28687999999999997 0.09139996799999997" />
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
      <mass value="5.113237693583487" />
      <origin xyz="0 0 0.045699983999999985" rpy="0 0 0" />
      <inertia ixx="0.038627991887780475" iyy="0.020134918916053898" izz="0.05164361859511792" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.045699983999999985" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.28687999999999997 0.09139996799999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.045699983999999985" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.28687999999999997 0.09139996799999997" />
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
      <mass value="8.027349853697807" />
      <origin xyz="0 0 0.06377342399999998" rpy="0 0 0" />
      <inertia ixx="0.08056068101490492" iyy="0.036904316990642096" izz="0.09569991128471408" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.06377342399999998" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.32273999999999997 0.12754684799999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.06377342399999998" rpy="0 0 0" />
      <geometry>
        <box size="0.19723 0.32273999999999997 0.12754684799999996" />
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
      <mass value="0.4800570652173919" />
      <origin xyz="0 0 0.04661800000000004" rpy="0 0 0" />
      <inertia ixx="0.0005889017466137765" iyy="0.0005889017466137765" izz="0.0004822846800178335" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.04661800000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.044825000000000004" length="0.09323600000000008" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.04661800000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.044825000000000004" length="0.09323600000000008" />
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
      <mass value="5.408642934782608" />
      <origin xyz="0 0 0.116545" rpy="0 0 0" />
      <inertia ixx="0.02938566985811055" iyy="0.02938566985811055" izz="0.02938566985811055" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.116545" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.116545" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.116545" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.116545" />
      </geometry>
    </collision>
  </link>
  <link name="RightShoulder">
    <inertial>
      <mass value="1.2813062263593533" />
      <origin xyz="0 -0.146172532 0" rpy="0 0 0" />
      <inertia ixx="0.005143944359873305" iyy="0.0012872518876578566" izz="0.005143944359873305" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.10264925 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044825000000000004" length="0.2052985" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.10264925 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044825000000000004" length="0.2052985" />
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
      <mass value="2.0356" />
      <origin xyz="0 -0.145405128 0" rpy="0 0 0" />
      <inertia ixx="0.019790830117309612" iyy="0.001848110798328834" izz="0.019790830117309612" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.16674899999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.042612084447256275" length="0.33349799999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.16674899999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.042612084447256275" length="0.33349799999999996" />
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
      <mass value="1.1632" />
      <origin xyz="0 -0.11256453999999998 0" rpy="0 0 0" />
      <inertia ixx="0.007006608674548669" iyy="0.0007279764495058737" izz="0.007006608674548669" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.13088899999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.035379074354433535" length="0.26177799999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.13088899999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.035379074354433535" length="0.26177799999999996" />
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
      <mass value="0.43620000000000003" />
      <origin xyz="0 -0.09798386399999999 0" rpy="0 0 0" />
      <inertia ixx="0.0013801072288257407" iyy="0.00030920437764714087" izz="0.0016552016569285999" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.09682199999999999 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08965000000000001 0.19364399999999998 0.02166074217659072" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.09682199999999999 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08965000000000001 0.19364399999999998 0.02166074217659072" />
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
      <mass value="1.2813062263593533" />
      <origin xyz="0 0.146172532 0" rpy="0 0 0" />
      <inertia ixx="0.005143944359873305" iyy="0.0012872518876578566" izz="0.005143944359873305" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.10264925 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044825000000000004" length="0.2052985" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.10264925 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.044825000000000004" length="0.2052985" />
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
      <mass value="2.0356" />
      <origin xyz="0 0.145405128 0" rpy="0 0 0" />
      <inertia ixx="0.019790830117309612" iyy="0.001848110798328834" izz="0.019790830117309612" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.16674899999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.042612084447256275" length="0.33349799999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.16674899999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.042612084447256275" length="0.33349799999999996" />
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
      <mass value="1.1632" />
      <origin xyz="0 0.11256453999999998 0" rpy="0 0 0" />
      <inertia ixx="0.007006608674548669" iyy="0.0007279764495058737" izz="0.007006608674548669" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.13088899999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.035379074354433535" length="0.26177799999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.13088899999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.035379074354433535" length="0.26177799999999996" />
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
      <mass value="0.43620000000000003" />
      <origin xyz="0 0.09798386399999999 0" rpy="0 0 0" />
      <inertia ixx="0.0013801072288257407" iyy="0.00030920437764714087" izz="0.0016552016569285999" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.09682199999999999 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08965000000000001 0.19364399999999998 0.02166074217659072" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.09682199999999999 0" rpy="0 0 0" />
      <geometry>
        <box size="0.08965000000000001 0.19364399999999998 0.02166074217659072" />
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
      <mass value="7.2700000000000005" />
      <origin xyz="0 0 -0.190210405" rpy="0 0 0" />
      <inertia ixx="0.126026950245046" iyy="0.126026950245046" izz="0.01823699505580039" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2196425" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07083117277007067" length="0.439285" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.2196425" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07083117277007067" length="0.439285" />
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
      <mass value="3.3805499999999995" />
      <origin xyz="0 0 -0.190986774" rpy="0 0 0" />
      <inertia ixx="0.05669868352083571" iyy="0.05669868352083571" izz="0.0037831448024937624" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.22053899999999999" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04730943900567491" length="0.44107799999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.22053899999999999" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04730943900567491" length="0.44107799999999997" />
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
      <mass value="0.9583181818181818" />
      <origin xyz="0.061320599999999996 0 -0.0349635" rpy="0 0 0" />
      <inertia ixx="0.0011671280114734165" iyy="0.0037270561686228746" izz="0.004113189149101541" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.061320599999999996 0 -0.0349635" rpy="0 0 0" />
      <geometry>
        <box size="0.20440199999999997 0.098615 0.069927" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.061320599999999996 0 -0.0349635" rpy="0 0 0" />
      <geometry>
        <box size="0.20440199999999997 0.098615 0.069927" />
      </geometry>
    </collision>
  </link>
  <link name="RightToe">
    <inertial>
      <mass value="0.0958318181818182" />
      <origin xyz="0.034067 0 0" rpy="0 0 0" />
      <inertia ixx="8.117752723708054e-05" iyy="4.0587351563093046e-05" izz="0.00011473592352122085" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.034067 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.068134 0.098615 0.0209781" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.034067 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.068134 0.098615 0.0209781" />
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
      <mass value="7.2700000000000005" />
      <origin xyz="0 0 -0.190210405" rpy="0 0 0" />
      <inertia ixx="0.126026950245046" iyy="0.126026950245046" izz="0.01823699505580039" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2196425" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07083117277007067" length="0.439285" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.2196425" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07083117277007067" length="0.439285" />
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
      <mass value="3.3805499999999995" />
      <origin xyz="0 0 -0.190986774" rpy="0 0 0" />
      <inertia ixx="0.05669868352083571" iyy="0.05669868352083571" izz="0.0037831448024937624" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.22053899999999999" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04730943900567491" length="0.44107799999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.22053899999999999" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04730943900567491" length="0.44107799999999997" />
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
      <mass value="0.9583181818181818" />
      <origin xyz="0.061320599999999996 0 -0.0349635" rpy="0 0 0" />
      <inertia ixx="0.0011671280114734165" iyy="0.0037270561686228746" izz="0.004113189149101541" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.061320599999999996 0 -0.0349635" rpy="0 0 0" />
      <geometry>
        <box size="0.20440199999999997 0.098615 0.069927" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.061320599999999996 0 -0.0349635" rpy="0 0 0" />
      <geometry>
        <box size="0.20440199999999997 0.098615 0.069927" />
      </geometry>
    </collision>
  </link>
  <link name="LeftToe">
    <inertial>
      <mass value="0.0958318181818182" />
      <origin xyz="0.034067 0 0" rpy="0 0 0" />
      <inertia ixx="8.117752723708054e-05" iyy="4.0587351563093046e-05" izz="0.00011473592352122085" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.034067 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.068134 0.098615 0.0209781" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.034067 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.068134 0.098615 0.0209781" />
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
    <origin xyz="0 0 0.10482595199999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.10121126399999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.09139996799999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.09139996799999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.12754684799999996" rpy="0 0 0" />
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
    <origin xyz="0 0 0.09323600000000008" rpy="0 0 0" />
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
    <origin xyz="0 -0.026895 0.12754684799999996" rpy="0 0 0" />
    <parent link="T8" />
    <child link="RightShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="0.0872665" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jRightShoulder_rotx" type="revolute">
    <origin xyz="0 -0.2052985 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.33349799999999996 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.26177799999999996 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.09798386399999999 0" rpy="0 0 0" />
    <parent link="RightHand" />
    <child link="RightHandCOM" />
  </joint>
  <joint name="jLeftC7Shoulder_rotx" type="revolute">
    <origin xyz="0 0.026895 0.12754684799999996" rpy="0 0 0" />
    <parent link="T8" />
    <child link="LeftShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.0872665" upper="0.785398" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jLeftShoulder_rotx" type="revolute">
    <origin xyz="0 0.2052985 0" rpy="0 0 0" />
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
    <origin xyz="0 0.33349799999999996 0" rpy="0 0 0" />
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
    <origin xyz="0 0.26177799999999996 0" rpy="0 0 0" />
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
    <origin xyz="0 0.09798386399999999 0" rpy="0 0 0" />
    <parent link="LeftHand" />
    <child link="LeftHandCOM" />
  </joint>
  <joint name="jRightHip_rotx" type="revolute">
    <origin xyz="0 -0.08561575 0" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.439285" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.44107799999999997" rpy="0 0 0" />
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
    <origin xyz="0.1635216 0 -0.05943795" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightFootSole" type="fixed">
    <origin xyz="0 0 -0.069927" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFootSole" />
  </joint>
  <joint name="jRightFoot_front_ft" type="fixed">
    <origin xyz="0.11446511999999999 0 -0.089927" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_front_ft" />
  </joint>
  <joint name="jRightFoot_rear_ft" type="fixed">
    <origin xyz="-0.0204402 0 -0.089927" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_rear_ft" />
  </joint>
  <joint name="jLeftHip_rotx" type="revolute">
    <origin xyz="0 0.08561575 0" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.439285" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.44107799999999997" rpy="0 0 0" />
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
    <origin xyz="0.1635216 0 -0.05943795" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftFootSole" type="fixed">
    <origin xyz="0 0 -0.069927" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFootSole" />
  </joint>
  <joint name="jLeftFoot_front_ft" type="fixed">
    <origin xyz="0.11446511999999999 0 -0.089927" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_front_ft" />
  </joint>
  <joint name="jLeftFoot_rear_ft" type="fixed">
    <origin xyz="-0.0204402 0 -0.089927" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_rear_ft" />
  </joint>
  <sensor name="Pelvis_gyro" type="gyroscope">
    <parent link="Pelvis" />
    <origin xyz="-0.098615 0 0.052412975999999986" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Pelvis_accelerometer" type="accelerometer">
    <parent link="Pelvis" />
    <origin xyz="-0.098615 0 0.052412975999999986" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_gyro" type="gyroscope">
    <parent link="T8" />
    <origin xyz="0.098615 0 0.06377342399999998" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_accelerometer" type="accelerometer">
    <parent link="T8" />
    <origin xyz="0.098615 0 0.06377342399999998" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_gyro" type="gyroscope">
    <parent link="Head" />
    <origin xyz="-0.116545 0 0.116545" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_accelerometer" type="accelerometer">
    <parent link="Head" />
    <origin xyz="-0.116545 0 0.116545" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="RightShoulder_gyro" type="gyroscope">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.10264925 0.044825000000000004" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightShoulder_accelerometer" type="accelerometer">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.10264925 0.044825000000000004" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_gyro" type="gyroscope">
    <parent link="RightUpperArm" />
    <origin xyz="-0.030131293873148727 -0.16674899999999998 0.030131293873148727" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_accelerometer" type="accelerometer">
    <parent link="RightUpperArm" />
    <origin xyz="-0.030131293873148727 -0.16674899999999998 0.030131293873148727" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_gyro" type="gyroscope">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.19633349999999997 0.035379074354433535" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_accelerometer" type="accelerometer">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.19633349999999997 0.035379074354433535" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_gyro" type="gyroscope">
    <parent link="RightHand" />
    <origin xyz="0 -0.09798386399999999 0.01083037108829536" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_accelerometer" type="accelerometer">
    <parent link="RightHand" />
    <origin xyz="0 -0.09798386399999999 0.01083037108829536" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_gyro" type="gyroscope">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.10264925 0.044825000000000004" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_accelerometer" type="accelerometer">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.10264925 0.044825000000000004" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_gyro" type="gyroscope">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.030131293873148727 0.16674899999999998 0.030131293873148727" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_accelerometer" type="accelerometer">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.030131293873148727 0.16674899999999998 0.030131293873148727" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_gyro" type="gyroscope">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.19633349999999997 0.035379074354433535" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_accelerometer" type="accelerometer">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.19633349999999997 0.035379074354433535" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_gyro" type="gyroscope">
    <parent link="LeftHand" />
    <origin xyz="0 0.09798386399999999 0.01083037108829536" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_accelerometer" type="accelerometer">
    <parent link="LeftHand" />
    <origin xyz="0 0.09798386399999999 0.01083037108829536" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperLeg_gyro" type="gyroscope">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.07083117277007067 -0.2196425" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightUpperLeg_accelerometer" type="accelerometer">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.07083117277007067 -0.2196425" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_gyro" type="gyroscope">
    <parent link="RightLowerLeg" />
    <origin xyz="0.04730943900567491 0 -0.1764312" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_accelerometer" type="accelerometer">
    <parent link="RightLowerLeg" />
    <origin xyz="0.04730943900567491 0 -0.1764312" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightFoot_gyro" type="gyroscope">
    <parent link="RightFoot" />
    <origin xyz="0.061320599999999996 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="RightFoot_accelerometer" type="accelerometer">
    <parent link="RightFoot" />
    <origin xyz="0.061320599999999996 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftUpperLeg_gyro" type="gyroscope">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.07083117277007067 -0.2196425" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftUpperLeg_accelerometer" type="accelerometer">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.07083117277007067 -0.2196425" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_gyro" type="gyroscope">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.04730943900567491 0 -0.1764312" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_accelerometer" type="accelerometer">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.04730943900567491 0 -0.1764312" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftFoot_gyro" type="gyroscope">
    <parent link="LeftFoot" />
    <origin xyz="0.061320599999999996 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftFoot_accelerometer" type="accelerometer">
    <parent link="LeftFoot" />
    <origin xyz="0.061320599999999996 0 0" rpy="0 0 0" />
  </sensor>
</robot>
