<!-- Collision spheres by armada spherize (tolerance 20.0 mm) from gen3_meshes.urdf; change that file and run it again rather than editing these spheres. -->
<!-- Kinova Gen3 7-DoF (no vision module), Kinova's URDF (BSD-3-Clause, ../LICENSE.kortex) with its mesh
     paths made package-relative and the robot named gen3 (was GEN3-7DOF-NOVISION_FOR_URDF_ARM_V12): the input of armada spherize for ../gen3.urdf. -->
<robot name="gen3" version="1.0">
    <link name="base_link">
        <inertial>
            <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/>
            <mass value="1.697"/>
            <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079"/>
        </inertial>
        <visual>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://armada/config/robots/gen3/meshes/base_link.STL"/>
            </geometry>
            <material name="">
                <color rgba="0.75294 0.75294 0.75294 1"/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="0.000090 -0.001696 0.080000"/>
            <geometry>
                <sphere radius="0.061453"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.000090 -0.001696 0.040000"/>
            <geometry>
                <sphere radius="0.056078"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.001999 0.002052 0.112120"/>
            <geometry>
                <sphere radius="0.060354"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.019357 0.002052 0.026695"/>
            <geometry>
                <sphere radius="0.045656"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.015105 -0.019123 0.134050"/>
            <geometry>
                <sphere radius="0.038519"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.002002 0.005771 0.038800"/>
            <geometry>
                <sphere radius="0.058661"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.016726 -0.041445 0.160850"/>
            <geometry>
                <sphere radius="0.019774"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.042849 -0.012900 0.160850"/>
            <geometry>
                <sphere radius="0.018441"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.032888 0.014312 0.144050"/>
            <geometry>
                <sphere radius="0.026310"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.006074 0.043277 0.164050"/>
            <geometry>
                <sphere radius="0.018943"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.019357 -0.019305 0.016017"/>
            <geometry>
                <sphere radius="0.036013"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.038688 0.024667 0.160036"/>
            <geometry>
                <sphere radius="0.018362"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.040504 -0.016503 0.162903"/>
            <geometry>
                <sphere radius="0.017958"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.020044 -0.038952 0.170850"/>
            <geometry>
                <sphere radius="0.017739"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.004423 -0.003891 0.038800"/>
            <geometry>
                <sphere radius="0.057579"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.016696 0.037241 0.164050"/>
            <geometry>
                <sphere radius="0.016260"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.038244 0.024296 0.170730"/>
            <geometry>
                <sphere radius="0.011606"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.019357 0.023408 0.016017"/>
            <geometry>
                <sphere radius="0.032740"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="0.029817 -0.031269 0.164050"/>
            <geometry>
                <sphere radius="0.017534"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.044712 0.002052 0.165511"/>
            <geometry>
                <sphere radius="0.017171"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="-0.040890 0.009905 0.164050"/>
            <geometry>
                <sphere radius="0.015869"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="-0.023534 0.035629 0.164050"/>
            <geometry>
                <sphere radius="0.016384"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="-0.010030 -0.039163 0.164050"/>
            <geometry>
                <sphere radius="0.015439"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="0.044712 0.002052 0.016017"/>
            <geometry>
                <sphere radius="0.021132"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="0.012677 -0.019305 0.016017"/>
            <geometry>
                <sphere radius="0.035925"/>
            </geometry>
        </collision>
    </link>
    <link name="shoulder_link">
        <inertial>
            <origin xyz="-2.3E-05 -0.010364 -0.07336" rpy="0 0 0"/>
            <mass value="1.377"/>
            <inertia ixx="0.00457" ixy="1E-06" ixz="2E-06" iyy="0.004831" iyz="0.000448" izz="0.001409"/>
        </inertial>
        <visual>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://armada/config/robots/gen3/meshes/shoulder_link.STL"/>
            </geometry>
            <material name="">
                <color rgba="0.75294 0.75294 0.75294 1"/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="0.002017 -0.021776 -0.115250"/>
            <geometry>
                <sphere radius="0.041180"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.002017 -0.021776 -0.136750"/>
            <geometry>
                <sphere radius="0.044432"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.003355 -0.019760 -0.049599"/>
            <geometry>
                <sphere radius="0.039510"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.012767 -0.000276 -0.029250"/>
            <geometry>
                <sphere radius="0.046065"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.018798 -0.017000 -0.125943"/>
            <geometry>
                <sphere radius="0.039757"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.008733 -0.000276 -0.029250"/>
            <geometry>
                <sphere radius="0.046517"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.036089 -0.029880 -0.079642"/>
            <geometry>
                <sphere radius="0.025749"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.036021 -0.029186 -0.075785"/>
            <geometry>
                <sphere radius="0.026883"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.019497 -0.016912 -0.123413"/>
            <geometry>
                <sphere radius="0.039428"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.003559 0.019724 -0.023949"/>
            <geometry>
                <sphere radius="0.034144"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.019323 0.010592 -0.168870"/>
            <geometry>
                <sphere radius="0.019627"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.031425 0.012519 -0.160401"/>
            <geometry>
                <sphere radius="0.019626"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.024289 0.016373 -0.090675"/>
            <geometry>
                <sphere radius="0.019210"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.015659 0.012519 -0.086273"/>
            <geometry>
                <sphere radius="0.018866"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.041576 0.009800 -0.146612"/>
            <geometry>
                <sphere radius="0.019479"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.045843 0.019200 -0.126747"/>
            <geometry>
                <sphere radius="0.018455"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="0.002017 -0.011026 -0.029250"/>
            <geometry>
                <sphere radius="0.046214"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="0.008515 0.014446 -0.172481"/>
            <geometry>
                <sphere radius="0.019619"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="-0.042830 0.019200 -0.111950"/>
            <geometry>
                <sphere radius="0.019117"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.033843 0.013071 -0.097220"/>
            <geometry>
                <sphere radius="0.018135"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="0.019178 -0.023082 -0.058479"/>
            <geometry>
                <sphere radius="0.029909"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="-0.005324 0.001000 -0.086828"/>
            <geometry>
                <sphere radius="0.020755"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="-0.015551 -0.012607 -0.029912"/>
            <geometry>
                <sphere radius="0.039258"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="-0.009327 -0.027499 -0.105675"/>
            <geometry>
                <sphere radius="0.037624"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="-0.008733 -0.011026 -0.147500"/>
            <geometry>
                <sphere radius="0.032055"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="0.041978 0.019050 -0.144751"/>
            <geometry>
                <sphere radius="0.017871"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="0.023517 -0.043276 -0.083000"/>
            <geometry>
                <sphere radius="0.020066"/>
            </geometry>
        </collision>
        <collision name="sphere_27">
            <origin xyz="0.023517 0.031974 -0.007750"/>
            <geometry>
                <sphere radius="0.016963"/>
            </geometry>
        </collision>
        <collision name="sphere_28">
            <origin xyz="-0.008733 -0.021776 -0.115250"/>
            <geometry>
                <sphere radius="0.043038"/>
            </geometry>
        </collision>
        <collision name="sphere_29">
            <origin xyz="-0.008733 0.021224 -0.018500"/>
            <geometry>
                <sphere radius="0.035806"/>
            </geometry>
        </collision>
        <collision name="sphere_30">
            <origin xyz="-0.019483 -0.011026 -0.040000"/>
            <geometry>
                <sphere radius="0.034978"/>
            </geometry>
        </collision>
        <collision name="sphere_31">
            <origin xyz="-0.044099 0.002500 -0.126183"/>
            <geometry>
                <sphere radius="0.019094"/>
            </geometry>
        </collision>
    </link>
    <joint name="joint_1" type="continuous">
        <origin xyz="0 0 0.15643" rpy="3.1416 2.7629E-18 -4.9305E-36"/>
        <parent link="base_link"/>
        <child link="shoulder_link"/>
        <axis xyz="0 0 1"/>
        <limit effort="39" velocity="1.3963"/>
    </joint>
    <link name="half_arm_1_link">
        <inertial>
            <origin xyz="-4.4E-05 -0.09958 -0.013278" rpy="0 0 0"/>
            <mass value="1.163"/>
            <inertia ixx="0.011088" ixy="5E-06" ixz="0" iyy="0.001072" iyz="-0.000691" izz="0.011255"/>
        </inertial>
        <visual>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://armada/config/robots/gen3/meshes/half_arm_1_link.STL"/>
            </geometry>
            <material name="">
                <color rgba="0.75294 0.75294 0.75294 1"/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.002206 -0.170623 -0.009008"/>
            <geometry>
                <sphere radius="0.056715"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.000621 0.002942 -0.027670"/>
            <geometry>
                <sphere radius="0.043933"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.008613 -0.018045 -0.026460"/>
            <geometry>
                <sphere radius="0.042922"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.001202 -0.102087 -0.029110"/>
            <geometry>
                <sphere radius="0.039569"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.016356 -0.059284 -0.037800"/>
            <geometry>
                <sphere radius="0.030562"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.018301 -0.007764 -0.025375"/>
            <geometry>
                <sphere radius="0.042884"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.022348 -0.061999 -0.034657"/>
            <geometry>
                <sphere radius="0.029870"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.006996 0.018800 -0.026460"/>
            <geometry>
                <sphere radius="0.042636"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.001821 -0.128557 -0.024972"/>
            <geometry>
                <sphere radius="0.042661"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.014903 -0.187900 0.011353"/>
            <geometry>
                <sphere radius="0.038991"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.032026 -0.200177 -0.020111"/>
            <geometry>
                <sphere radius="0.024513"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.020613 -0.199413 0.020785"/>
            <geometry>
                <sphere radius="0.028148"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.007663 -0.213665 -0.050563"/>
            <geometry>
                <sphere radius="0.017965"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.044670 -0.215059 -0.011651"/>
            <geometry>
                <sphere radius="0.019388"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.028673 -0.213665 -0.040887"/>
            <geometry>
                <sphere radius="0.019501"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.005635 -0.224350 0.039010"/>
            <geometry>
                <sphere radius="0.019776"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="0.042727 -0.224050 0.008293"/>
            <geometry>
                <sphere radius="0.014539"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.038081 -0.218071 0.019153"/>
            <geometry>
                <sphere radius="0.018570"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="0.037856 -0.224800 -0.031110"/>
            <geometry>
                <sphere radius="0.014421"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="-0.020613 0.003687 -0.013065"/>
            <geometry>
                <sphere radius="0.030561"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="0.030162 -0.097863 -0.029990"/>
            <geometry>
                <sphere radius="0.021767"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="0.030162 0.020612 -0.013065"/>
            <geometry>
                <sphere radius="0.025679"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="0.030727 -0.216029 0.027802"/>
            <geometry>
                <sphere radius="0.015177"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="-0.012319 -0.222157 -0.050615"/>
            <geometry>
                <sphere radius="0.018339"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="-0.014562 -0.223300 0.036041"/>
            <geometry>
                <sphere radius="0.016272"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="0.020864 -0.216029 -0.047209"/>
            <geometry>
                <sphere radius="0.016578"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="0.045910 -0.216029 -0.007457"/>
            <geometry>
                <sphere radius="0.016111"/>
            </geometry>
        </collision>
        <collision name="sphere_27">
            <origin xyz="-0.020613 -0.114788 -0.029990"/>
            <geometry>
                <sphere radius="0.031226"/>
            </geometry>
        </collision>
        <collision name="sphere_28">
            <origin xyz="-0.043270 -0.224425 -0.019257"/>
            <geometry>
                <sphere radius="0.017016"/>
            </geometry>
        </collision>
        <collision name="sphere_29">
            <origin xyz="-0.020613 -0.182488 0.003860"/>
            <geometry>
                <sphere radius="0.036882"/>
            </geometry>
        </collision>
    </link>
    <joint name="joint_2" type="revolute">
        <origin xyz="0 0.005375 -0.12838" rpy="1.5708 2.1343E-17 -1.1102E-16"/>
        <parent link="shoulder_link"/>
        <child link="half_arm_1_link"/>
        <axis xyz="0 0 1"/>
        <limit lower="-2.24" upper="2.24" effort="39" velocity="1.3963"/>
    </joint>
    <link name="half_arm_2_link">
        <inertial>
            <origin xyz="-4.4E-05 -0.006641 -0.117892" rpy="0 0 0"/>
            <mass value="1.163"/>
            <inertia ixx="0.010932" ixy="0" ixz="-7E-06" iyy="0.011127" iyz="0.000606" izz="0.001043"/>
        </inertial>
        <visual>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://armada/config/robots/gen3/meshes/half_arm_2_link.STL"/>
            </geometry>
            <material name="">
                <color rgba="0.75294 0.75294 0.75294 1"/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="0.000926 -0.003299 -0.040364"/>
            <geometry>
                <sphere radius="0.057950"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.002010 -0.021321 -0.216069"/>
            <geometry>
                <sphere radius="0.044189"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.009831 -0.018077 -0.192890"/>
            <geometry>
                <sphere radius="0.039227"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.000365 -0.022369 -0.105657"/>
            <geometry>
                <sphere radius="0.039733"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.021018 -0.031619 -0.162057"/>
            <geometry>
                <sphere radius="0.029804"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.021765 -0.028099 -0.148352"/>
            <geometry>
                <sphere radius="0.029972"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.017283 -0.016069 -0.200503"/>
            <geometry>
                <sphere radius="0.039987"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.015691 -0.016904 -0.222329"/>
            <geometry>
                <sphere radius="0.038459"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.000386 -0.013858 -0.071898"/>
            <geometry>
                <sphere radius="0.045440"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.030394 0.011592 -0.243433"/>
            <geometry>
                <sphere radius="0.019101"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.018481 -0.030110 -0.129945"/>
            <geometry>
                <sphere radius="0.029858"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.006627 0.013519 -0.254570"/>
            <geometry>
                <sphere radius="0.017970"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.044249 0.016387 -0.199088"/>
            <geometry>
                <sphere radius="0.019303"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.013890 0.017373 -0.167866"/>
            <geometry>
                <sphere radius="0.019666"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.011344 0.020233 -0.022475"/>
            <geometry>
                <sphere radius="0.039508"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.044073 0.011592 -0.218230"/>
            <geometry>
                <sphere radius="0.017823"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="0.019995 0.016387 -0.169120"/>
            <geometry>
                <sphere radius="0.018593"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="0.039919 0.014480 -0.232578"/>
            <geometry>
                <sphere radius="0.018596"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="-0.040137 0.015446 -0.190723"/>
            <geometry>
                <sphere radius="0.019579"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.009562 0.006560 -0.026187"/>
            <geometry>
                <sphere radius="0.043801"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="-0.003567 0.010059 -0.256216"/>
            <geometry>
                <sphere radius="0.018664"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="-0.018558 -0.007443 -0.018429"/>
            <geometry>
                <sphere radius="0.035396"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="0.019394 -0.028931 -0.163149"/>
            <geometry>
                <sphere radius="0.028306"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="0.032607 0.011592 -0.240935"/>
            <geometry>
                <sphere radius="0.018078"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="0.025437 -0.025190 -0.105563"/>
            <geometry>
                <sphere radius="0.024042"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="0.025720 0.013519 -0.173848"/>
            <geometry>
                <sphere radius="0.019239"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="-0.022188 -0.009315 -0.232563"/>
            <geometry>
                <sphere radius="0.026546"/>
            </geometry>
        </collision>
        <collision name="sphere_27">
            <origin xyz="0.041312 0.006560 -0.010312"/>
            <geometry>
                <sphere radius="0.021435"/>
            </geometry>
        </collision>
        <collision name="sphere_28">
            <origin xyz="0.041312 -0.009315 -0.216688"/>
            <geometry>
                <sphere radius="0.020322"/>
            </geometry>
        </collision>
        <collision name="sphere_29">
            <origin xyz="-0.006313 -0.009315 -0.073813"/>
            <geometry>
                <sphere radius="0.043944"/>
            </geometry>
        </collision>
        <collision name="sphere_30">
            <origin xyz="0.009562 -0.009315 -0.184938"/>
            <geometry>
                <sphere radius="0.030709"/>
            </geometry>
        </collision>
    </link>
    <joint name="joint_3" type="continuous">
        <origin xyz="0 -0.21038 -0.006375" rpy="-1.5708 1.2326E-32 -2.9122E-16"/>
        <parent link="half_arm_1_link"/>
        <child link="half_arm_2_link"/>
        <axis xyz="0 0 1"/>
        <limit effort="39" velocity="1.3963"/>
    </joint>
    <link name="forearm_link">
        <inertial>
            <origin xyz="-1.8E-05 -0.075478 -0.015006" rpy="0 0 0"/>
            <mass value="0.93"/>
            <inertia ixx="0.008147" ixy="-1E-06" ixz="0" iyy="0.000631" iyz="-0.0005" izz="0.008316"/>
        </inertial>
        <visual>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://armada/config/robots/gen3/meshes/forearm_link.STL"/>
            </geometry>
            <material name="">
                <color rgba="0.75294 0.75294 0.75294 1"/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="0.004073 -0.176626 -0.010960"/>
            <geometry>
                <sphere radius="0.041646"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.000678 -0.003236 -0.028467"/>
            <geometry>
                <sphere radius="0.033322"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.000983 -0.117787 -0.023756"/>
            <geometry>
                <sphere radius="0.036460"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.003006 0.005725 -0.027610"/>
            <geometry>
                <sphere radius="0.042411"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.008449 -0.059148 -0.040270"/>
            <geometry>
                <sphere radius="0.026465"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.007401 -0.185925 0.000668"/>
            <geometry>
                <sphere radius="0.039667"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.018476 -0.060667 -0.038864"/>
            <geometry>
                <sphere radius="0.028483"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.019817 -0.001387 -0.024452"/>
            <geometry>
                <sphere radius="0.039764"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.015074 -0.013110 -0.027375"/>
            <geometry>
                <sphere radius="0.039651"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.004297 -0.145834 -0.014238"/>
            <geometry>
                <sphere radius="0.041170"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.003690 -0.093361 -0.028837"/>
            <geometry>
                <sphere radius="0.030609"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.029991 -0.214125 0.011493"/>
            <geometry>
                <sphere radius="0.019504"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.017249 -0.214655 -0.035568"/>
            <geometry>
                <sphere radius="0.019870"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.028506 -0.218818 -0.024694"/>
            <geometry>
                <sphere radius="0.018052"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.006921 -0.018694 -0.027375"/>
            <geometry>
                <sphere radius="0.038192"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.000255 -0.218818 0.027509"/>
            <geometry>
                <sphere radius="0.019725"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.034761 -0.214125 -0.003495"/>
            <geometry>
                <sphere radius="0.019268"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.003807 0.020695 -0.022375"/>
            <geometry>
                <sphere radius="0.038820"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="0.008647 -0.205925 -0.033647"/>
            <geometry>
                <sphere radius="0.019919"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="-0.004297 -0.095791 -0.030919"/>
            <geometry>
                <sphere radius="0.031354"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="0.027814 0.009916 -0.012375"/>
            <geometry>
                <sphere radius="0.029879"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="-0.025291 -0.206700 0.014046"/>
            <geometry>
                <sphere radius="0.019211"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="0.018200 -0.062494 -0.037855"/>
            <geometry>
                <sphere radius="0.028249"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="0.022146 -0.201775 0.005217"/>
            <geometry>
                <sphere radius="0.023668"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="-0.021216 -0.205925 -0.022460"/>
            <geometry>
                <sphere radius="0.019341"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="0.030331 -0.205925 -0.001314"/>
            <geometry>
                <sphere radius="0.018251"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="-0.020978 -0.012384 -0.030919"/>
            <geometry>
                <sphere radius="0.034595"/>
            </geometry>
        </collision>
        <collision name="sphere_27">
            <origin xyz="0.012384 -0.029066 -0.014238"/>
            <geometry>
                <sphere radius="0.023785"/>
            </geometry>
        </collision>
    </link>
    <joint name="joint_4" type="revolute">
        <origin xyz="0 0.006375 -0.21038" rpy="1.5708 -6.6954E-17 -1.6653E-16"/>
        <parent link="half_arm_2_link"/>
        <child link="forearm_link"/>
        <axis xyz="0 0 1"/>
        <limit lower="-2.57" upper="2.57" effort="39" velocity="1.3963"/>
    </joint>
    <link name="spherical_wrist_1_link">
        <inertial>
            <origin xyz="1E-06 -0.009432 -0.063883" rpy="0 0 0"/>
            <mass value="0.678"/>
            <inertia ixx="0.001596" ixy="0" ixz="0" iyy="0.001607" iyz="0.000256" izz="0.000399"/>
        </inertial>
        <visual>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://armada/config/robots/gen3/meshes/spherical_wrist_1_link.STL"/>
            </geometry>
            <material name="">
                <color rgba="0.75294 0.75294 0.75294 1"/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.000673 -0.024325 -0.101895"/>
            <geometry>
                <sphere radius="0.041914"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.002022 -0.000337 -0.024500"/>
            <geometry>
                <sphere radius="0.041665"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.008434 -0.027628 -0.059703"/>
            <geometry>
                <sphere radius="0.030843"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.001707 -0.023658 -0.115125"/>
            <geometry>
                <sphere radius="0.040838"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.014803 -0.027225 -0.062902"/>
            <geometry>
                <sphere radius="0.029378"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.032907 0.004323 -0.114021"/>
            <geometry>
                <sphere radius="0.019415"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.033265 0.010568 -0.099794"/>
            <geometry>
                <sphere radius="0.019879"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.022287 0.010568 -0.080453"/>
            <geometry>
                <sphere radius="0.019968"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.011121 0.007933 -0.072919"/>
            <geometry>
                <sphere radius="0.019806"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.009023 0.009992 -0.139584"/>
            <geometry>
                <sphere radius="0.019931"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.024654 0.012650 -0.129264"/>
            <geometry>
                <sphere radius="0.019924"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.004701 0.003221 -0.024141"/>
            <geometry>
                <sphere radius="0.041290"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.010262 -0.022325 -0.099221"/>
            <geometry>
                <sphere radius="0.037950"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.029925 -0.005436 -0.093393"/>
            <geometry>
                <sphere radius="0.018544"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.033153 0.012650 -0.113234"/>
            <geometry>
                <sphere radius="0.019755"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.004701 -0.014092 -0.119362"/>
            <geometry>
                <sphere radius="0.030483"/>
            </geometry>
        </collision>
    </link>
    <joint name="joint_5" type="continuous">
        <origin xyz="0 -0.20843 -0.006375" rpy="-1.5708 2.2204E-16 -6.373E-17"/>
        <parent link="forearm_link"/>
        <child link="spherical_wrist_1_link"/>
        <axis xyz="0 0 1"/>
        <limit effort="9" velocity="1.2218"/>
    </joint>
    <link name="spherical_wrist_2_link">
        <inertial>
            <origin xyz="1E-06 -0.045483 -0.00965" rpy="0 0 0"/>
            <mass value="0.678"/>
            <inertia ixx="0.001641" ixy="0" ixz="0" iyy="0.00041" iyz="-0.000278" izz="0.001641"/>
        </inertial>
        <visual>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://armada/config/robots/gen3/meshes/spherical_wrist_2_link.STL"/>
            </geometry>
            <material name="">
                <color rgba="0.75294 0.75294 0.75294 1"/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.000503 -0.081425 0.001812"/>
            <geometry>
                <sphere radius="0.041930"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.000000 -0.004086 -0.024500"/>
            <geometry>
                <sphere radius="0.041802"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.005449 -0.047285 -0.027321"/>
            <geometry>
                <sphere radius="0.030983"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.020611 -0.046457 -0.029346"/>
            <geometry>
                <sphere radius="0.025166"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.005308 -0.083425 -0.008917"/>
            <geometry>
                <sphere radius="0.039593"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.032938 -0.112675 -0.008340"/>
            <geometry>
                <sphere radius="0.019828"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.025055 -0.109567 0.023956"/>
            <geometry>
                <sphere radius="0.018944"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.017975 -0.112675 0.028433"/>
            <geometry>
                <sphere radius="0.019233"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.012720 -0.113683 -0.032572"/>
            <geometry>
                <sphere radius="0.017366"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.032100 -0.110767 -0.010735"/>
            <geometry>
                <sphere radius="0.019260"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.000677 0.008172 -0.022500"/>
            <geometry>
                <sphere radius="0.039791"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.027351 -0.017680 -0.029346"/>
            <geometry>
                <sphere radius="0.021632"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.003541 -0.103425 0.030303"/>
            <geometry>
                <sphere radius="0.018241"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.011159 -0.106950 -0.032065"/>
            <geometry>
                <sphere radius="0.019219"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.020611 -0.094419 0.009023"/>
            <geometry>
                <sphere radius="0.028037"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.020220 -0.093425 0.003199"/>
            <geometry>
                <sphere radius="0.029951"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.001427 -0.008088 -0.029346"/>
            <geometry>
                <sphere radius="0.038951"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.001427 -0.084827 -0.010161"/>
            <geometry>
                <sphere radius="0.037721"/>
            </geometry>
        </collision>
    </link>
    <joint name="joint_6" type="revolute">
        <origin xyz="0 0.00017505 -0.10593" rpy="1.5708 9.2076E-28 -8.2157E-15"/>
        <parent link="spherical_wrist_1_link"/>
        <child link="spherical_wrist_2_link"/>
        <axis xyz="0 0 1"/>
        <limit lower="-2.09" upper="2.09" effort="9" velocity="1.2218"/>
    </joint>
    <link name="bracelet_link">
        <inertial>
            <origin xyz="-9.3E-05 0.000132 -0.022905" rpy="0 0 0"/>
            <mass value="0.364"/>
            <inertia ixx="0.000214" ixy="0" ixz="1E-06" iyy="0.000223" iyz="-2E-06" izz="0.00024"/>
        </inertial>
        <visual>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <geometry>
                <mesh filename="package://armada/config/robots/gen3/meshes/bracelet_no_vision_link.STL"/>
            </geometry>
            <material name="">
                <color rgba="0.75294 0.75294 0.75294 1"/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="0.008323 -0.006892 -0.017067"/>
            <geometry>
                <sphere radius="0.032672"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.008491 0.006598 -0.014933"/>
            <geometry>
                <sphere radius="0.027056"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.027496 -0.000147 -0.056061"/>
            <geometry>
                <sphere radius="0.019662"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.024719 -0.014134 -0.053900"/>
            <geometry>
                <sphere radius="0.020754"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.023313 0.017371 -0.053681"/>
            <geometry>
                <sphere radius="0.019742"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.014606 -0.032277 -0.055037"/>
            <geometry>
                <sphere radius="0.019915"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.016701 0.031877 -0.047679"/>
            <geometry>
                <sphere radius="0.020373"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.006182 0.001700 -0.059810"/>
            <geometry>
                <sphere radius="0.019950"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.010220 -0.033895 -0.046749"/>
            <geometry>
                <sphere radius="0.018100"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.002438 0.017523 -0.018971"/>
            <geometry>
                <sphere radius="0.032775"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.016791 -0.001616 -0.018971"/>
            <geometry>
                <sphere radius="0.032804"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.004846 0.036639 -0.054425"/>
            <geometry>
                <sphere radius="0.019652"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.031055 0.017523 -0.047679"/>
            <geometry>
                <sphere radius="0.021656"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.031474 -0.014635 -0.045862"/>
            <geometry>
                <sphere radius="0.020326"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.028286 0.004643 -0.058793"/>
            <geometry>
                <sphere radius="0.019952"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.013223 -0.023563 -0.060668"/>
            <geometry>
                <sphere radius="0.020004"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.005026 -0.020030 -0.023467"/>
            <geometry>
                <sphere radius="0.028391"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="0.021485 0.007954 -0.018971"/>
            <geometry>
                <sphere radius="0.025636"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="-0.031145 0.017523 -0.047679"/>
            <geometry>
                <sphere radius="0.021390"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.026270 -0.025539 -0.047679"/>
            <geometry>
                <sphere radius="0.020115"/>
            </geometry>
        </collision>
    </link>
    <joint name="joint_7" type="continuous">
        <origin xyz="0 -0.10593 -0.00017505" rpy="-1.5708 -5.5511E-17 9.6396E-17"/>
        <parent link="spherical_wrist_2_link"/>
        <child link="bracelet_link"/>
        <axis xyz="0 0 1"/>
        <limit effort="9" velocity="1.2218"/>
    </joint>
    <link name="end_effector_link">
        <inertial>
            <origin xyz="0 0 0" rpy="0 0 0"/>
            <mass value="0"/>
            <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
        </inertial>
    </link>
    <joint name="end_effector" type="fixed">
        <origin xyz="0 0 -0.0615250000000001" rpy="3.14159265358979 1.09937075168372E-32 0"/>
        <parent link="bracelet_link"/>
        <child link="end_effector_link"/>
        <axis xyz="0 0 0"/>
    </joint>
</robot>
