<!-- 48-DoF human model generated from anthropometrics (exo_estimation.model.anthropometric): height 1.8 m, mass 75.4 kg; Winter 2009 tables -->
<robot name="exoSubject03">
  <material name="color">
    <color rgba="0.1 0.1 0.1 1" />
  </material>
  <link name="Pelvis">
    <inertial>
      <mass value="10.7068" />
      <origin xyz="0 0 0.05261759999999999" rpy="0 0 0" />
      <inertia ixx="0.11534157916229144" iyy="0.044860106646291455" izz="0.140439703716" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.05261759999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.3438 0.10523519999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.05261759999999999" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.3438 0.10523519999999997" />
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
      <mass value="5.507232171581771" />
      <origin xyz="0 0 0.050803199999999986" rpy="0 0 0" />
      <inertia ixx="0.042803980169636026" iyy="0.022730118904220466" izz="0.056058116274530854" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.050803199999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.28800000000000003 0.10160639999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.050803199999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.28800000000000003 0.10160639999999997" />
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
      <mass value="4.973367828418231" />
      <origin xyz="0 0 0.045878399999999986" rpy="0 0 0" />
      <inertia ixx="0.037865279031148384" iyy="0.019737353296563925" izz="0.050623911125469184" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.045878399999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.28800000000000003 0.09175679999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.045878399999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.28800000000000003 0.09175679999999997" />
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
      <mass value="5.303137855518503" />
      <origin xyz="0 0 0.045878399999999986" rpy="0 0 0" />
      <inertia ixx="0.04037601914188589" iyy="0.02104608165852094" izz="0.053980640231322846" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.045878399999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.28800000000000003 0.09175679999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.045878399999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.28800000000000003 0.09175679999999997" />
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
      <mass value="8.325477014701715" />
      <origin xyz="0 0 0.06402239999999998" rpy="0 0 0" />
      <inertia ixx="0.08420628253704596" iyy="0.03857434301946586" izz="0.1000306063316411" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.06402239999999998" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.324 0.12804479999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.06402239999999998" rpy="0 0 0" />
      <geometry>
        <box size="0.198 0.324 0.12804479999999996" />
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
      <mass value="0.4978858695652179" />
      <origin xyz="0 0 0.04680000000000004" rpy="0 0 0" />
      <inertia ixx="0.0006155512371195665" iyy="0.0006155512371195665" izz="0.0005041094429347832" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.04680000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.045000000000000005" length="0.09360000000000009" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.04680000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.045000000000000005" length="0.09360000000000009" />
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
      <mass value="5.609514130434783" />
      <origin xyz="0 0 0.117" rpy="0 0 0" />
      <inertia ixx="0.0307154555726087" iyy="0.0307154555726087" izz="0.0307154555726087" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.117" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.117" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.117" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.117" />
      </geometry>
    </collision>
  </link>
  <link name="RightShoulder">
    <inertial>
      <mass value="1.3288925648898933" />
      <origin xyz="0 -0.1467432 0" rpy="0 0 0" />
      <inertia ixx="0.005376722573164395" iyy="0.0013455037219510173" izz="0.005376722573164395" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.10305 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.045000000000000005" length="0.2061" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.10305 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.045000000000000005" length="0.2061" />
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
      <mass value="2.1112" />
      <origin xyz="0 -0.14597279999999999 0" rpy="0 0 0" />
      <inertia ixx="0.020710651678449193" iyy="0.0019802027488983877" izz="0.020710651678449193" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.1674 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04331169087228917" length="0.3348" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.1674 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04331169087228917" length="0.3348" />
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
      <mass value="1.2064000000000001" />
      <origin xyz="0 -0.113004 0" rpy="0 0 0" />
      <inertia ixx="0.007333221982760929" iyy="0.0007800078695218609" izz="0.007333221982760929" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.1314 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.0359599290122411" length="0.2628" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.1314 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.0359599290122411" length="0.2628" />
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
      <mass value="0.4524" />
      <origin xyz="0 -0.09836639999999999 0" rpy="0 0 0" />
      <inertia ixx="0.0014434666548044882" iyy="0.00032410238280448824" izz="0.001730104272" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.0972 0" rpy="0 0 0" />
      <geometry>
        <box size="0.09000000000000001 0.1944 0.022290809327846363" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.0972 0" rpy="0 0 0" />
      <geometry>
        <box size="0.09000000000000001 0.1944 0.022290809327846363" />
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
      <mass value="1.3288925648898933" />
      <origin xyz="0 0.1467432 0" rpy="0 0 0" />
      <inertia ixx="0.005376722573164395" iyy="0.0013455037219510173" izz="0.005376722573164395" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.10305 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.045000000000000005" length="0.2061" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.10305 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.045000000000000005" length="0.2061" />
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
      <mass value="2.1112" />
      <origin xyz="0 0.14597279999999999 0" rpy="0 0 0" />
      <inertia ixx="0.020710651678449193" iyy="0.0019802027488983877" izz="0.020710651678449193" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.1674 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04331169087228917" length="0.3348" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.1674 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.04331169087228917" length="0.3348" />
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
      <mass value="1.2064000000000001" />
      <origin xyz="0 0.113004 0" rpy="0 0 0" />
      <inertia ixx="0.007333221982760929" iyy="0.0007800078695218609" izz="0.007333221982760929" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.1314 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.0359599290122411" length="0.2628" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.1314 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.0359599290122411" length="0.2628" />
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
      <mass value="0.4524" />
      <origin xyz="0 0.09836639999999999 0" rpy="0 0 0" />
      <inertia ixx="0.0014434666548044882" iyy="0.00032410238280448824" izz="0.001730104272" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.0972 0" rpy="0 0 0" />
      <geometry>
        <box size="0.09000000000000001 0.1944 0.022290809327846363" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.0972 0" rpy="0 0 0" />
      <geometry>
        <box size="0.09000000000000001 0.1944 0.022290809327846363" />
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
      <mass value="7.540000000000001" />
      <origin xyz="0 0 -0.190953" rpy="0 0 0" />
      <inertia ixx="0.13196912841181643" iyy="0.13196912841181643" izz="0.019540466823632863" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2205" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07199408099681776" length="0.441" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.2205" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07199408099681776" length="0.441" />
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
      <mass value="3.5061000000000004" />
      <origin xyz="0 0 -0.1917324" rpy="0 0 0" />
      <inertia ixx="0.059314060580289936" iyy="0.059314060580289936" izz="0.004053541456579843" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2214" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04808616673261912" length="0.4428" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.2214" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04808616673261912" length="0.4428" />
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
      <mass value="0.9939090909090911" />
      <origin xyz="0.061560000000000004 0 -0.0351" rpy="0 0 0" />
      <inertia ixx="0.0012199438963636368" iyy="0.0038957161336363646" izz="0.0042993227372727285" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.061560000000000004 0 -0.0351" rpy="0 0 0" />
      <geometry>
        <box size="0.2052 0.099 0.0702" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.061560000000000004 0 -0.0351" rpy="0 0 0" />
      <geometry>
        <box size="0.2052 0.099 0.0702" />
      </geometry>
    </collision>
  </link>
  <link name="RightToe">
    <inertial>
      <mass value="0.0993909090909091" />
      <origin xyz="0.0342 0 0" rpy="0 0 0" />
      <inertia ixx="8.485104281727274e-05" iyy="4.2424045453636364e-05" izz="0.00011992805263636365" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.0342 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0684 0.099 0.02106" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.0342 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0684 0.099 0.02106" />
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
      <mass value="7.540000000000001" />
      <origin xyz="0 0 -0.190953" rpy="0 0 0" />
      <inertia ixx="0.13196912841181643" iyy="0.13196912841181643" izz="0.019540466823632863" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2205" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07199408099681776" length="0.441" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.2205" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.07199408099681776" length="0.441" />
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
      <mass value="3.5061000000000004" />
      <origin xyz="0 0 -0.1917324" rpy="0 0 0" />
      <inertia ixx="0.059314060580289936" iyy="0.059314060580289936" izz="0.004053541456579843" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2214" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04808616673261912" length="0.4428" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.2214" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04808616673261912" length="0.4428" />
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
      <mass value="0.9939090909090911" />
      <origin xyz="0.061560000000000004 0 -0.0351" rpy="0 0 0" />
      <inertia ixx="0.0012199438963636368" iyy="0.0038957161336363646" izz="0.0042993227372727285" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.061560000000000004 0 -0.0351" rpy="0 0 0" />
      <geometry>
        <box size="0.2052 0.099 0.0702" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.061560000000000004 0 -0.0351" rpy="0 0 0" />
      <geometry>
        <box size="0.2052 0.099 0.0702" />
      </geometry>
    </collision>
  </link>
  <link name="LeftToe">
    <inertial>
      <mass value="0.0993909090909091" />
      <origin xyz="0.0342 0 0" rpy="0 0 0" />
      <inertia ixx="8.485104281727274e-05" iyy="4.2424045453636364e-05" izz="0.00011992805263636365" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.0342 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0684 0.099 0.02106" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.0342 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0684 0.099 0.02106" />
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
    <origin xyz="0 0 0.10523519999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.10160639999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.09175679999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.09175679999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.12804479999999996" rpy="0 0 0" />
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
    <origin xyz="0 0 0.09360000000000009" rpy="0 0 0" />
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
    <origin xyz="0 -0.027 0.12804479999999996" rpy="0 0 0" />
    <parent link="T8" />
    <child link="RightShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="0.0872665" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jRightShoulder_rotx" type="revolute">
    <origin xyz="0 -0.2061 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.3348 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.2628 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.09836639999999999 0" rpy="0 0 0" />
    <parent link="RightHand" />
    <child link="RightHandCOM" />
  </joint>
  <joint name="jLeftC7Shoulder_rotx" type="revolute">
    <origin xyz="0 0.027 0.12804479999999996" rpy="0 0 0" />
    <parent link="T8" />
    <child link="LeftShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.0872665" upper="0.785398" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jLeftShoulder_rotx" type="revolute">
    <origin xyz="0 0.2061 0" rpy="0 0 0" />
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
    <origin xyz="0 0.3348 0" rpy="0 0 0" />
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
    <origin xyz="0 0.2628 0" rpy="0 0 0" />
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
    <origin xyz="0 0.09836639999999999 0" rpy="0 0 0" />
    <parent link="LeftHand" />
    <child link="LeftHandCOM" />
  </joint>
  <joint name="jRightHip_rotx" type="revolute">
    <origin xyz="0 -0.08595 0" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.441" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.4428" rpy="0 0 0" />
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
    <origin xyz="0.16416 0 -0.05967" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightFootSole" type="fixed">
    <origin xyz="0 0 -0.0702" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFootSole" />
  </joint>
  <joint name="jRightFoot_front_ft" type="fixed">
    <origin xyz="0.11491199999999999 0 -0.0902" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_front_ft" />
  </joint>
  <joint name="jRightFoot_rear_ft" type="fixed">
    <origin xyz="-0.02052 0 -0.0902" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_rear_ft" />
  </joint>
  <joint name="jLeftHip_rotx" type="revolute">
    <origin xyz="0 0.08595 0" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.441" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.4428" rpy="0 0 0" />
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
    <origin xyz="0.16416 0 -0.05967" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftFootSole" type="fixed">
    <origin xyz="0 0 -0.0702" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFootSole" />
  </joint>
  <joint name="jLeftFoot_front_ft" type="fixed">
    <origin xyz="0.11491199999999999 0 -0.0902" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_front_ft" />
  </joint>
  <joint name="jLeftFoot_rear_ft" type="fixed">
    <origin xyz="-0.02052 0 -0.0902" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_rear_ft" />
  </joint>
  <sensor name="Pelvis_gyro" type="gyroscope">
    <parent link="Pelvis" />
    <origin xyz="-0.099 0 0.05261759999999999" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Pelvis_accelerometer" type="accelerometer">
    <parent link="Pelvis" />
    <origin xyz="-0.099 0 0.05261759999999999" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_gyro" type="gyroscope">
    <parent link="T8" />
    <origin xyz="0.099 0 0.06402239999999998" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_accelerometer" type="accelerometer">
    <parent link="T8" />
    <origin xyz="0.099 0 0.06402239999999998" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_gyro" type="gyroscope">
    <parent link="Head" />
    <origin xyz="-0.117 0 0.117" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_accelerometer" type="accelerometer">
    <parent link="Head" />
    <origin xyz="-0.117 0 0.117" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="RightShoulder_gyro" type="gyroscope">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.10305 0.045000000000000005" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightShoulder_accelerometer" type="accelerometer">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.10305 0.045000000000000005" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_gyro" type="gyroscope">
    <parent link="RightUpperArm" />
    <origin xyz="-0.030625990320451164 -0.1674 0.030625990320451164" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_accelerometer" type="accelerometer">
    <parent link="RightUpperArm" />
    <origin xyz="-0.030625990320451164 -0.1674 0.030625990320451164" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_gyro" type="gyroscope">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.1971 0.0359599290122411" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_accelerometer" type="accelerometer">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.1971 0.0359599290122411" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_gyro" type="gyroscope">
    <parent link="RightHand" />
    <origin xyz="0 -0.09836639999999999 0.011145404663923181" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_accelerometer" type="accelerometer">
    <parent link="RightHand" />
    <origin xyz="0 -0.09836639999999999 0.011145404663923181" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_gyro" type="gyroscope">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.10305 0.045000000000000005" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_accelerometer" type="accelerometer">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.10305 0.045000000000000005" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_gyro" type="gyroscope">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.030625990320451164 0.1674 0.030625990320451164" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_accelerometer" type="accelerometer">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.030625990320451164 0.1674 0.030625990320451164" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_gyro" type="gyroscope">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.1971 0.0359599290122411" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_accelerometer" type="accelerometer">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.1971 0.0359599290122411" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_gyro" type="gyroscope">
    <parent link="LeftHand" />
    <origin xyz="0 0.09836639999999999 0.011145404663923181" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_accelerometer" type="accelerometer">
    <parent link="LeftHand" />
    <origin xyz="0 0.09836639999999999 0.011145404663923181" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperLeg_gyro" type="gyroscope">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.07199408099681776 -0.2205" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightUpperLeg_accelerometer" type="accelerometer">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.07199408099681776 -0.2205" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_gyro" type="gyroscope">
    <parent link="RightLowerLeg" />
    <origin xyz="0.04808616673261912 0 -0.17712000000000003" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_accelerometer" type="accelerometer">
    <parent link="RightLowerLeg" />
    <origin xyz="0.04808616673261912 0 -0.17712000000000003" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightFoot_gyro" type="gyroscope">
    <parent link="RightFoot" />
    <origin xyz="0.061560000000000004 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="RightFoot_accelerometer" type="accelerometer">
    <parent link="RightFoot" />
    <origin xyz="0.061560000000000004 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftUpperLeg_gyro" type="gyroscope">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.07199408099681776 -0.2205" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftUpperLeg_accelerometer" type="accelerometer">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.07199408099681776 -0.2205" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_gyro" type="gyroscope">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.04808616673261912 0 -0.17712000000000003" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_accelerometer" type="accelerometer">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.04808616673261912 0 -0.17712000000000003" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftFoot_gyro" type="gyroscope">
    <parent link="LeftFoot" />
    <origin xyz="0.061560000000000004 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftFoot_accelerometer" type="accelerometer">
    <parent link="LeftFoot" />
    <origin xyz="0.061560000000000004 0 0" rpy="0 0 0" />
  </sensor>
</robot>
