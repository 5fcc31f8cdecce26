<!-- 48-DoF human model generated from anthropometrics (exo_estimation.model.anthropometric): height 1.66 m, mass 55.2 kg; Winter 2009 tables -->
<robot name="exoSubject08">
  <material name="color">
    <color rgba="0.1 0.1 0.1 1" />
  </material>
  <link name="Pelvis">
    <inertial>
      <mass value="7.8384" />
      <origin xyz="0 0 0.048525119999999984" rpy="0 0 0" />
      <inertia ixx="0.07181659178122643" iyy="0.027931817733706413" izz="0.08744375571152001" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.048525119999999984" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.31706 0.09705023999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.048525119999999984" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.31706 0.09705023999999997" />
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
      <mass value="4.031819839142092" />
      <origin xyz="0 0 0.046851839999999985" rpy="0 0 0" />
      <inertia ixx="0.026651585601486665" iyy="0.014152742509154216" izz="0.03490417663562467" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.046851839999999985" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.2656 0.09370367999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.046851839999999985" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.2656 0.09370367999999997" />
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
      <mass value="3.6409801608579095" />
      <origin xyz="0 0 0.042310079999999986" rpy="0 0 0" />
      <inertia ixx="0.023576539411134165" iyy="0.012289318863466603" izz="0.03152060849237534" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.042310079999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.2656 0.08462015999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.042310079999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.2656 0.08462015999999997" />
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
      <mass value="3.88240331067137" />
      <origin xyz="0 0 0.042310079999999986" rpy="0 0 0" />
      <inertia ixx="0.025139833402001734" iyy="0.013104189018754951" izz="0.0336106513517336" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.042310079999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.2656 0.08462015999999997" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.042310079999999986" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.2656 0.08462015999999997" />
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
      <mass value="6.095044180524332" />
      <origin xyz="0 0 0.05904287999999998" rpy="0 0 0" />
      <inertia ixx="0.05243042675762774" iyy="0.024018032924276678" izz="0.0622833263834543" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.05904287999999998" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.29879999999999995 0.11808575999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.05904287999999998" rpy="0 0 0" />
      <geometry>
        <box size="0.18259999999999998 0.29879999999999995 0.11808575999999996" />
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
      <mass value="0.3645000000000005" />
      <origin xyz="0 0 0.04316000000000004" rpy="0 0 0" />
      <inertia ixx="0.00038326848165000095" iyy="0.00038326848165000095" izz="0.00031388006250000045" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.04316000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0415" length="0.08632000000000008" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.04316000000000004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0415" length="0.08632000000000008" />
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
      <mass value="4.1067" />
      <origin xyz="0 0 0.1079" rpy="0 0 0" />
      <inertia ixx="0.0191247540588" iyy="0.0191247540588" izz="0.0191247540588" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.1079" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.1079" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 0.1079" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.1079" />
      </geometry>
    </collision>
  </link>
  <link name="RightShoulder">
    <inertial>
      <mass value="0.9728762544021499" />
      <origin xyz="0 -0.13532983999999998 0" rpy="0 0 0" />
      <inertia ixx="0.003347777037234221" iyy="0.0008377680645720514" izz="0.003347777037234221" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.095035 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.0415" length="0.19007" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.095035 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.0415" length="0.19007" />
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
      <mass value="1.5456000000000003" />
      <origin xyz="0 -0.13461936 0" rpy="0 0 0" />
      <inertia ixx="0.012854269436902559" iyy="0.0011508256680451182" izz="0.012854269436902559" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.15438 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03858968319546956" length="0.30876" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.15438 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03858968319546956" length="0.30876" />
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
      <mass value="0.8832000000000001" />
      <origin xyz="0 -0.10421479999999998 0" rpy="0 0 0" />
      <inertia ixx="0.004549800863334059" iyy="0.00045331372154811987" izz="0.004549800863334059" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.12117999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03203943878353173" length="0.24235999999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.12117999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03203943878353173" length="0.24235999999999996" />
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
      <mass value="0.33120000000000005" />
      <origin xyz="0 -0.09071567999999999 0" rpy="0 0 0" />
      <inertia ixx="0.0008972617958063309" iyy="0.0002002978079663308" izz="0.0010772367878400001" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.08964 0" rpy="0 0 0" />
      <geometry>
        <box size="0.083 0.17928 0.01918767717317129" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 -0.08964 0" rpy="0 0 0" />
      <geometry>
        <box size="0.083 0.17928 0.01918767717317129" />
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
      <mass value="0.9728762544021499" />
      <origin xyz="0 0.13532983999999998 0" rpy="0 0 0" />
      <inertia ixx="0.003347777037234221" iyy="0.0008377680645720514" izz="0.003347777037234221" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.095035 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.0415" length="0.19007" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.095035 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.0415" length="0.19007" />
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
      <mass value="1.5456000000000003" />
      <origin xyz="0 0.13461936 0" rpy="0 0 0" />
      <inertia ixx="0.012854269436902559" iyy="0.0011508256680451182" izz="0.012854269436902559" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.15438 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03858968319546956" length="0.30876" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.15438 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03858968319546956" length="0.30876" />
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
      <mass value="0.8832000000000001" />
      <origin xyz="0 0.10421479999999998 0" rpy="0 0 0" />
      <inertia ixx="0.004549800863334059" iyy="0.00045331372154811987" izz="0.004549800863334059" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.12117999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03203943878353173" length="0.24235999999999996" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.12117999999999998 0" rpy="1.5707963267948966 0 0" />
      <geometry>
        <cylinder radius="0.03203943878353173" length="0.24235999999999996" />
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
      <mass value="0.33120000000000005" />
      <origin xyz="0 0.09071567999999999 0" rpy="0 0 0" />
      <inertia ixx="0.0008972617958063309" iyy="0.0002002978079663308" izz="0.0010772367878400001" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.08964 0" rpy="0 0 0" />
      <geometry>
        <box size="0.083 0.17928 0.01918767717317129" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0.08964 0" rpy="0 0 0" />
      <geometry>
        <box size="0.083 0.17928 0.01918767717317129" />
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
      <mass value="5.5200000000000005" />
      <origin xyz="0 0 -0.17610109999999998" rpy="0 0 0" />
      <inertia ixx="0.0817643727130625" iyy="0.0817643727130625" izz="0.011356246626125001" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.20334999999999998" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.06414500846453179" length="0.40669999999999995" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.20334999999999998" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.06414500846453179" length="0.40669999999999995" />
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
      <mass value="2.5668" />
      <origin xyz="0 0 -0.17681987999999998" rpy="0 0 0" />
      <inertia ixx="0.036847401959978106" iyy="0.036847401959978106" izz="0.0023557787490761915" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.20418" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0428436272730126" length="0.40836" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.20418" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0428436272730126" length="0.40836" />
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
      <mass value="0.7276363636363636" />
      <origin xyz="0.056772 0 -0.032369999999999996" rpy="0 0 0" />
      <inertia ixx="0.0007595891562909088" iyy="0.0024256391953090908" izz="0.0026769418990181815" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.056772 0 -0.032369999999999996" rpy="0 0 0" />
      <geometry>
        <box size="0.18924 0.09129999999999999 0.06473999999999999" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.056772 0 -0.032369999999999996" rpy="0 0 0" />
      <geometry>
        <box size="0.18924 0.09129999999999999 0.06473999999999999" />
      </geometry>
    </collision>
  </link>
  <link name="RightToe">
    <inertial>
      <mass value="0.07276363636363638" />
      <origin xyz="0.03154 0 0" rpy="0 0 0" />
      <inertia ixx="5.2831882036618185e-05" iyy="2.6415022025709097e-05" izz="7.467232598909091e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.03154 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06308 0.09129999999999999 0.019422" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.03154 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06308 0.09129999999999999 0.019422" />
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
      <mass value="5.5200000000000005" />
      <origin xyz="0 0 -0.17610109999999998" rpy="0 0 0" />
      <inertia ixx="0.0817643727130625" iyy="0.0817643727130625" izz="0.011356246626125001" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.20334999999999998" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.06414500846453179" length="0.40669999999999995" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.20334999999999998" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.06414500846453179" length="0.40669999999999995" />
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
      <mass value="2.5668" />
      <origin xyz="0 0 -0.17681987999999998" rpy="0 0 0" />
      <inertia ixx="0.036847401959978106" iyy="0.036847401959978106" izz="0.0023557787490761915" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.20418" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0428436272730126" length="0.40836" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0 0 -0.20418" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0428436272730126" length="0.40836" />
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
      <mass value="0.7276363636363636" />
      <origin xyz="0.056772 0 -0.032369999999999996" rpy="0 0 0" />
      <inertia ixx="0.0007595891562909088" iyy="0.0024256391953090908" izz="0.0026769418990181815" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.056772 0 -0.032369999999999996" rpy="0 0 0" />
      <geometry>
        <box size="0.18924 0.09129999999999999 0.06473999999999999" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.056772 0 -0.032369999999999996" rpy="0 0 0" />
      <geometry>
        <box size="0.18924 0.09129999999999999 0.06473999999999999" />
      </geometry>
    </collision>
  </link>
  <link name="LeftToe">
    <inertial>
      <mass value="0.07276363636363638" />
      <origin xyz="0.03154 0 0" rpy="0 0 0" />
      <inertia ixx="5.2831882036618185e-05" iyy="2.6415022025709097e-05" izz="7.467232598909091e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.03154 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06308 0.09129999999999999 0.019422" />
      </geometry>
      <material name="color" />
    </visual>
    <collision>
      <origin xyz="0.03154 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.06308 0.09129999999999999 0.019422" />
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
    <origin xyz="0 0 0.09705023999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.09370367999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.08462015999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.08462015999999997" rpy="0 0 0" />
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
    <origin xyz="0 0 0.11808575999999996" rpy="0 0 0" />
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
    <origin xyz="0 0 0.08632000000000008" rpy="0 0 0" />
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
    <origin xyz="0 -0.0249 0.11808575999999996" rpy="0 0 0" />
    <parent link="T8" />
    <child link="RightShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.785398" upper="0.0872665" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jRightShoulder_rotx" type="revolute">
    <origin xyz="0 -0.19007 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.30876 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.24235999999999996 0" rpy="0 0 0" />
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
    <origin xyz="0 -0.09071567999999999 0" rpy="0 0 0" />
    <parent link="RightHand" />
    <child link="RightHandCOM" />
  </joint>
  <joint name="jLeftC7Shoulder_rotx" type="revolute">
    <origin xyz="0 0.0249 0.11808575999999996" rpy="0 0 0" />
    <parent link="T8" />
    <child link="LeftShoulder" />
    <limit effort="30.0" velocity="1.0" lower="-0.0872665" upper="0.785398" />
    <axis xyz="1.0 0 0" />
  </joint>
  <joint name="jLeftShoulder_rotx" type="revolute">
    <origin xyz="0 0.19007 0" rpy="0 0 0" />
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
    <origin xyz="0 0.30876 0" rpy="0 0 0" />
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
    <origin xyz="0 0.24235999999999996 0" rpy="0 0 0" />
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
    <origin xyz="0 0.09071567999999999 0" rpy="0 0 0" />
    <parent link="LeftHand" />
    <child link="LeftHandCOM" />
  </joint>
  <joint name="jRightHip_rotx" type="revolute">
    <origin xyz="0 -0.079265 0" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.40669999999999995" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.40836" rpy="0 0 0" />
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
    <origin xyz="0.151392 0 -0.055028999999999995" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jRightFootSole" type="fixed">
    <origin xyz="0 0 -0.06473999999999999" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFootSole" />
  </joint>
  <joint name="jRightFoot_front_ft" type="fixed">
    <origin xyz="0.1059744 0 -0.08474" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_front_ft" />
  </joint>
  <joint name="jRightFoot_rear_ft" type="fixed">
    <origin xyz="-0.018924 0 -0.08474" rpy="0 0 0" />
    <parent link="RightFoot" />
    <child link="RightFoot_rear_ft" />
  </joint>
  <joint name="jLeftHip_rotx" type="revolute">
    <origin xyz="0 0.079265 0" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.40669999999999995" rpy="0 0 0" />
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
    <origin xyz="0 0 -0.40836" rpy="0 0 0" />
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
    <origin xyz="0.151392 0 -0.055028999999999995" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftToe" />
    <limit effort="30.0" velocity="1.0" lower="-0.174533" upper="1.5708" />
    <axis xyz="0 1.0 0" />
  </joint>
  <joint name="jLeftFootSole" type="fixed">
    <origin xyz="0 0 -0.06473999999999999" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFootSole" />
  </joint>
  <joint name="jLeftFoot_front_ft" type="fixed">
    <origin xyz="0.1059744 0 -0.08474" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_front_ft" />
  </joint>
  <joint name="jLeftFoot_rear_ft" type="fixed">
    <origin xyz="-0.018924 0 -0.08474" rpy="0 0 0" />
    <parent link="LeftFoot" />
    <child link="LeftFoot_rear_ft" />
  </joint>
  <sensor name="Pelvis_gyro" type="gyroscope">
    <parent link="Pelvis" />
    <origin xyz="-0.09129999999999999 0 0.048525119999999984" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Pelvis_accelerometer" type="accelerometer">
    <parent link="Pelvis" />
    <origin xyz="-0.09129999999999999 0 0.048525119999999984" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_gyro" type="gyroscope">
    <parent link="T8" />
    <origin xyz="0.09129999999999999 0 0.05904287999999998" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="T8_accelerometer" type="accelerometer">
    <parent link="T8" />
    <origin xyz="0.09129999999999999 0 0.05904287999999998" rpy="3.141592653589793 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_gyro" type="gyroscope">
    <parent link="Head" />
    <origin xyz="-0.1079 0 0.1079" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="Head_accelerometer" type="accelerometer">
    <parent link="Head" />
    <origin xyz="-0.1079 0 0.1079" rpy="0 -1.5707963267948966 0" />
  </sensor>
  <sensor name="RightShoulder_gyro" type="gyroscope">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.095035 0.0415" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightShoulder_accelerometer" type="accelerometer">
    <parent link="RightShoulder" />
    <origin xyz="0 -0.095035 0.0415" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_gyro" type="gyroscope">
    <parent link="RightUpperArm" />
    <origin xyz="-0.02728702667135708 -0.15438 0.02728702667135708" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperArm_accelerometer" type="accelerometer">
    <parent link="RightUpperArm" />
    <origin xyz="-0.02728702667135708 -0.15438 0.02728702667135708" rpy="0.7853981633974483 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_gyro" type="gyroscope">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.18177 0.03203943878353173" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightForeArm_accelerometer" type="accelerometer">
    <parent link="RightForeArm" />
    <origin xyz="0 -0.18177 0.03203943878353173" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_gyro" type="gyroscope">
    <parent link="RightHand" />
    <origin xyz="0 -0.09071567999999999 0.009593838586585645" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="RightHand_accelerometer" type="accelerometer">
    <parent link="RightHand" />
    <origin xyz="0 -0.09071567999999999 0.009593838586585645" rpy="0 0 -1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_gyro" type="gyroscope">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.095035 0.0415" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftShoulder_accelerometer" type="accelerometer">
    <parent link="LeftShoulder" />
    <origin xyz="0 0.095035 0.0415" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_gyro" type="gyroscope">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.02728702667135708 0.15438 0.02728702667135708" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftUpperArm_accelerometer" type="accelerometer">
    <parent link="LeftUpperArm" />
    <origin xyz="-0.02728702667135708 0.15438 0.02728702667135708" rpy="-0.7853981633974483 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_gyro" type="gyroscope">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.18177 0.03203943878353173" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftForeArm_accelerometer" type="accelerometer">
    <parent link="LeftForeArm" />
    <origin xyz="0 0.18177 0.03203943878353173" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_gyro" type="gyroscope">
    <parent link="LeftHand" />
    <origin xyz="0 0.09071567999999999 0.009593838586585645" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="LeftHand_accelerometer" type="accelerometer">
    <parent link="LeftHand" />
    <origin xyz="0 0.09071567999999999 0.009593838586585645" rpy="0 0 1.5707963267948966" />
  </sensor>
  <sensor name="RightUpperLeg_gyro" type="gyroscope">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.06414500846453179 -0.20334999999999998" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightUpperLeg_accelerometer" type="accelerometer">
    <parent link="RightUpperLeg" />
    <origin xyz="0 -0.06414500846453179 -0.20334999999999998" rpy="1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_gyro" type="gyroscope">
    <parent link="RightLowerLeg" />
    <origin xyz="0.0428436272730126 0 -0.16334400000000002" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightLowerLeg_accelerometer" type="accelerometer">
    <parent link="RightLowerLeg" />
    <origin xyz="0.0428436272730126 0 -0.16334400000000002" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="RightFoot_gyro" type="gyroscope">
    <parent link="RightFoot" />
    <origin xyz="0.056772 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="RightFoot_accelerometer" type="accelerometer">
    <parent link="RightFoot" />
    <origin xyz="0.056772 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftUpperLeg_gyro" type="gyroscope">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.06414500846453179 -0.20334999999999998" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftUpperLeg_accelerometer" type="accelerometer">
    <parent link="LeftUpperLeg" />
    <origin xyz="0 0.06414500846453179 -0.20334999999999998" rpy="-1.5707963267948966 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_gyro" type="gyroscope">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.0428436272730126 0 -0.16334400000000002" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftLowerLeg_accelerometer" type="accelerometer">
    <parent link="LeftLowerLeg" />
    <origin xyz="0.0428436272730126 0 -0.16334400000000002" rpy="0 1.5707963267948966 0" />
  </sensor>
  <sensor name="LeftFoot_gyro" type="gyroscope">
    <parent link="LeftFoot" />
    <origin xyz="0.056772 0 0" rpy="0 0 0" />
  </sensor>
  <sensor name="LeftFoot_accelerometer" type="accelerometer">
    <parent link="LeftFoot" />
    <origin xyz="0.056772 0 0" rpy="0 0 0" />
  </sensor>
</robot>
