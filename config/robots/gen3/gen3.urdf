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
            <origin xyz="0.001207 -0.000590 0.074050"/>
            <geometry>
                <sphere radius="0.058938"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.001999 0.002052 0.112120"/>
            <geometry>
                <sphere radius="0.061337"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.004136 0.001775 0.040000"/>
            <geometry>
                <sphere radius="0.059469"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.005647 -0.002475 0.039169"/>
            <geometry>
                <sphere radius="0.058852"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.020827 -0.014368 0.134050"/>
            <geometry>
                <sphere radius="0.039297"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.015197 -0.020849 0.136165"/>
            <geometry>
                <sphere radius="0.037665"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.044712 0.002052 0.165511"/>
            <geometry>
                <sphere radius="0.020288"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.038676 0.023098 0.160850"/>
            <geometry>
                <sphere radius="0.020013"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.019357 -0.019305 0.016017"/>
            <geometry>
                <sphere radius="0.035979"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.001524 0.043742 0.163383"/>
            <geometry>
                <sphere radius="0.019736"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.009452 -0.044760 0.170490"/>
            <geometry>
                <sphere radius="0.018969"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.032205 0.032619 0.166164"/>
            <geometry>
                <sphere radius="0.019598"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.041725 -0.013405 0.164890"/>
            <geometry>
                <sphere radius="0.018303"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.034657 -0.028750 0.170850"/>
            <geometry>
                <sphere radius="0.019311"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.019992 0.018454 0.020000"/>
            <geometry>
                <sphere radius="0.038467"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.012677 0.023408 0.016017"/>
            <geometry>
                <sphere radius="0.033110"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.024744 0.032302 0.164050"/>
            <geometry>
                <sphere radius="0.016971"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="0.017360 -0.038865 0.164050"/>
            <geometry>
                <sphere radius="0.015974"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="-0.030164 -0.025819 0.164050"/>
            <geometry>
                <sphere radius="0.015056"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.012677 -0.019305 0.016017"/>
            <geometry>
                <sphere radius="0.035891"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="-0.038354 0.002825 0.148367"/>
            <geometry>
                <sphere radius="0.024915"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="0.012677 0.034086 0.144155"/>
            <geometry>
                <sphere radius="0.029405"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="0.044712 0.002052 0.154833"/>
            <geometry>
                <sphere radius="0.019421"/>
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
            <origin xyz="0.001969 -0.002991 -0.030377"/>
            <geometry>
                <sphere radius="0.036654"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.001113 -0.022428 -0.126136"/>
            <geometry>
                <sphere radius="0.033155"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.008733 -0.021776 -0.115250"/>
            <geometry>
                <sphere radius="0.044271"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.012767 -0.021776 -0.136750"/>
            <geometry>
                <sphere radius="0.044530"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.001415 -0.019712 -0.050198"/>
            <geometry>
                <sphere radius="0.039036"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.008733 -0.000276 -0.029250"/>
            <geometry>
                <sphere radius="0.046483"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.011994 -0.017141 -0.144372"/>
            <geometry>
                <sphere radius="0.038989"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.034261 -0.028732 -0.078051"/>
            <geometry>
                <sphere radius="0.027668"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.013319 0.016287 -0.022475"/>
            <geometry>
                <sphere radius="0.037272"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.036303 -0.030225 -0.072185"/>
            <geometry>
                <sphere radius="0.027120"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.022487 -0.007031 -0.108710"/>
            <geometry>
                <sphere radius="0.029801"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.012767 -0.011026 -0.029250"/>
            <geometry>
                <sphere radius="0.042583"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.044846 0.010592 -0.125231"/>
            <geometry>
                <sphere radius="0.019271"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.012306 0.017157 -0.172549"/>
            <geometry>
                <sphere radius="0.019669"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.000000 0.019350 -0.082525"/>
            <geometry>
                <sphere radius="0.018214"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.043437 0.014446 -0.139963"/>
            <geometry>
                <sphere radius="0.019063"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.031004 0.016373 -0.095961"/>
            <geometry>
                <sphere radius="0.019110"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.023811 0.018300 -0.166388"/>
            <geometry>
                <sphere radius="0.019103"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="-0.008733 -0.011026 -0.029250"/>
            <geometry>
                <sphere radius="0.045438"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.038510 0.017157 -0.103215"/>
            <geometry>
                <sphere radius="0.017577"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="-0.008733 0.021224 -0.018500"/>
            <geometry>
                <sphere radius="0.035772"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="0.010669 -0.024560 -0.113396"/>
            <geometry>
                <sphere radius="0.040449"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="-0.040192 0.019350 -0.150112"/>
            <geometry>
                <sphere radius="0.018082"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="0.029071 0.018675 -0.162687"/>
            <geometry>
                <sphere radius="0.016841"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="0.012832 0.019200 -0.084335"/>
            <geometry>
                <sphere radius="0.018161"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="0.002017 -0.032526 -0.072250"/>
            <geometry>
                <sphere radius="0.024800"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="0.037791 0.012591 -0.122081"/>
            <geometry>
                <sphere radius="0.012663"/>
            </geometry>
        </collision>
        <collision name="sphere_27">
            <origin xyz="0.045017 -0.021776 -0.050750"/>
            <geometry>
                <sphere radius="0.020288"/>
            </geometry>
        </collision>
        <collision name="sphere_28">
            <origin xyz="-0.008733 -0.000276 -0.169000"/>
            <geometry>
                <sphere radius="0.021445"/>
            </geometry>
        </collision>
        <collision name="sphere_29">
            <origin xyz="0.017656 -0.013274 -0.019413"/>
            <geometry>
                <sphere radius="0.032974"/>
            </geometry>
        </collision>
        <collision name="sphere_30">
            <origin xyz="-0.008733 -0.000276 -0.093750"/>
            <geometry>
                <sphere radius="0.021395"/>
            </geometry>
        </collision>
        <collision name="sphere_31">
            <origin xyz="0.045017 -0.000276 -0.018500"/>
            <geometry>
                <sphere radius="0.019851"/>
            </geometry>
        </collision>
        <collision name="sphere_32">
            <origin xyz="0.012767 -0.021776 -0.007750"/>
            <geometry>
                <sphere radius="0.024758"/>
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
            <origin xyz="0.000515 -0.170041 -0.009140"/>
            <geometry>
                <sphere radius="0.057388"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.001718 0.004180 -0.028068"/>
            <geometry>
                <sphere radius="0.043830"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.007343 -0.018498 -0.027375"/>
            <geometry>
                <sphere radius="0.042521"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.003688 -0.097863 -0.029990"/>
            <geometry>
                <sphere radius="0.038100"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.025351 -0.055802 -0.035513"/>
            <geometry>
                <sphere radius="0.028547"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.018757 -0.058564 -0.039719"/>
            <geometry>
                <sphere radius="0.027711"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.022279 -0.005663 -0.022022"/>
            <geometry>
                <sphere radius="0.037641"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.001078 -0.133673 -0.021810"/>
            <geometry>
                <sphere radius="0.046425"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.013065 0.015136 -0.024452"/>
            <geometry>
                <sphere radius="0.041694"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.003301 -0.186552 0.016355"/>
            <geometry>
                <sphere radius="0.040340"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.024216 -0.188898 -0.005605"/>
            <geometry>
                <sphere radius="0.038867"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.043193 -0.215059 0.006181"/>
            <geometry>
                <sphere radius="0.015649"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.034830 -0.216029 -0.036226"/>
            <geometry>
                <sphere radius="0.019482"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.020016 -0.215059 -0.046657"/>
            <geometry>
                <sphere radius="0.019281"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.014744 -0.085128 -0.033446"/>
            <geometry>
                <sphere radius="0.032964"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.024110 -0.221373 0.031570"/>
            <geometry>
                <sphere radius="0.019457"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="0.011047 -0.215592 -0.049998"/>
            <geometry>
                <sphere radius="0.019461"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.043123 -0.223300 -0.018770"/>
            <geometry>
                <sphere radius="0.015488"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="0.016454 -0.219446 0.035392"/>
            <geometry>
                <sphere radius="0.019110"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.044906 -0.215592 -0.007515"/>
            <geometry>
                <sphere radius="0.019514"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="-0.043082 -0.224650 0.008415"/>
            <geometry>
                <sphere radius="0.018425"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="0.013237 0.020612 -0.013065"/>
            <geometry>
                <sphere radius="0.028700"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="0.041110 -0.216029 0.014028"/>
            <geometry>
                <sphere radius="0.018904"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="-0.003688 -0.216338 0.037710"/>
            <geometry>
                <sphere radius="0.012524"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="-0.020613 -0.013238 -0.013065"/>
            <geometry>
                <sphere radius="0.030157"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="-0.031736 -0.223300 -0.038116"/>
            <geometry>
                <sphere radius="0.018815"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="-0.020613 -0.064013 -0.029990"/>
            <geometry>
                <sphere radius="0.025466"/>
            </geometry>
        </collision>
        <collision name="sphere_27">
            <origin xyz="0.005248 -0.019200 -0.030475"/>
            <geometry>
                <sphere radius="0.040927"/>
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
            <origin xyz="0.000180 -0.003204 -0.040357"/>
            <geometry>
                <sphere radius="0.057718"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.000674 -0.021369 -0.216435"/>
            <geometry>
                <sphere radius="0.042708"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.005559 -0.019139 -0.191220"/>
            <geometry>
                <sphere radius="0.039176"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.001202 -0.023327 -0.109479"/>
            <geometry>
                <sphere radius="0.037723"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.024286 -0.030741 -0.165658"/>
            <geometry>
                <sphere radius="0.028271"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.024626 -0.029172 -0.150310"/>
            <geometry>
                <sphere radius="0.029393"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.019360 -0.016772 -0.205789"/>
            <geometry>
                <sphere radius="0.039514"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.017797 -0.016100 -0.216955"/>
            <geometry>
                <sphere radius="0.039904"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.001326 -0.017026 -0.078386"/>
            <geometry>
                <sphere radius="0.043491"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.017793 -0.028801 -0.148875"/>
            <geometry>
                <sphere radius="0.030554"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.006695 -0.011118 -0.234208"/>
            <geometry>
                <sphere radius="0.034753"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.038973 0.015446 -0.188507"/>
            <geometry>
                <sphere radius="0.019131"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.020132 0.019300 -0.170234"/>
            <geometry>
                <sphere radius="0.019363"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.038544 0.018293 -0.235197"/>
            <geometry>
                <sphere radius="0.018664"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.027462 0.016387 -0.246906"/>
            <geometry>
                <sphere radius="0.019374"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.012490 0.019314 -0.022314"/>
            <geometry>
                <sphere radius="0.039087"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="0.012391 0.018293 -0.166236"/>
            <geometry>
                <sphere radius="0.019744"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.044072 0.014480 -0.198370"/>
            <geometry>
                <sphere radius="0.019717"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="0.042941 0.019300 -0.222821"/>
            <geometry>
                <sphere radius="0.019470"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="-0.001795 0.019800 -0.255274"/>
            <geometry>
                <sphere radius="0.019243"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="0.009225 0.005086 -0.031611"/>
            <geometry>
                <sphere radius="0.048545"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="0.025437 -0.025190 -0.105563"/>
            <geometry>
                <sphere radius="0.025050"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="0.017572 -0.036100 -0.179211"/>
            <geometry>
                <sphere radius="0.027598"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="-0.015451 0.017373 -0.252292"/>
            <geometry>
                <sphere radius="0.016676"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="-0.038063 -0.009315 -0.010312"/>
            <geometry>
                <sphere radius="0.024430"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="-0.029154 0.003885 -0.176218"/>
            <geometry>
                <sphere radius="0.019998"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="-0.022188 -0.025190 -0.105563"/>
            <geometry>
                <sphere radius="0.027485"/>
            </geometry>
        </collision>
        <collision name="sphere_27">
            <origin xyz="-0.044272 0.013519 -0.217420"/>
            <geometry>
                <sphere radius="0.016782"/>
            </geometry>
        </collision>
        <collision name="sphere_28">
            <origin xyz="0.025437 -0.009315 -0.200813"/>
            <geometry>
                <sphere radius="0.032421"/>
            </geometry>
        </collision>
        <collision name="sphere_29">
            <origin xyz="0.009562 -0.009315 -0.184938"/>
            <geometry>
                <sphere radius="0.032218"/>
            </geometry>
        </collision>
        <collision name="sphere_30">
            <origin xyz="0.041312 -0.009315 -0.010312"/>
            <geometry>
                <sphere radius="0.020394"/>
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
            <origin xyz="-0.004044 -0.165925 -0.007050"/>
            <geometry>
                <sphere radius="0.044149"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.001643 0.002265 -0.028467"/>
            <geometry>
                <sphere radius="0.042234"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.001581 -0.104996 -0.028900"/>
            <geometry>
                <sphere radius="0.036441"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.004297 -0.012384 -0.030919"/>
            <geometry>
                <sphere radius="0.042302"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.007620 -0.183925 -0.009348"/>
            <geometry>
                <sphere radius="0.041767"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.008921 -0.060452 -0.037263"/>
            <geometry>
                <sphere radius="0.029706"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.013092 0.010630 -0.022475"/>
            <geometry>
                <sphere radius="0.039842"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.015608 -0.012348 -0.023375"/>
            <geometry>
                <sphere radius="0.039834"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.008459 -0.185925 -0.000646"/>
            <geometry>
                <sphere radius="0.039249"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.021962 -0.063222 -0.039492"/>
            <geometry>
                <sphere radius="0.026705"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.004297 -0.145834 -0.014238"/>
            <geometry>
                <sphere radius="0.044612"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.020664 -0.214125 -0.034492"/>
            <geometry>
                <sphere radius="0.019417"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.016351 -0.218818 0.023303"/>
            <geometry>
                <sphere radius="0.019944"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.011911 0.016186 -0.023375"/>
            <geometry>
                <sphere radius="0.038986"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.011243 -0.214655 -0.038340"/>
            <geometry>
                <sphere radius="0.018913"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.033916 -0.216736 -0.007392"/>
            <geometry>
                <sphere radius="0.019989"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.033789 -0.216736 -0.003831"/>
            <geometry>
                <sphere radius="0.019217"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.017368 -0.220500 0.023660"/>
            <geometry>
                <sphere radius="0.018446"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="-0.016768 -0.010652 -0.028467"/>
            <geometry>
                <sphere radius="0.039956"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.022226 -0.059543 -0.039396"/>
            <geometry>
                <sphere radius="0.026932"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="-0.004297 -0.095791 -0.030919"/>
            <geometry>
                <sphere radius="0.031075"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="0.017782 -0.205925 -0.026190"/>
            <geometry>
                <sphere radius="0.019624"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="-0.004297 -0.029066 -0.014238"/>
            <geometry>
                <sphere radius="0.026395"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="0.012384 -0.079109 -0.030919"/>
            <geometry>
                <sphere radius="0.022864"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="-0.004297 0.020978 -0.030919"/>
            <geometry>
                <sphere radius="0.037742"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="0.009128 -0.195925 0.011915"/>
            <geometry>
                <sphere radius="0.029149"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="0.029066 0.004297 -0.014238"/>
            <geometry>
                <sphere radius="0.023908"/>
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
            <origin xyz="-0.000503 -0.024325 -0.103938"/>
            <geometry>
                <sphere radius="0.041911"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.001135 -0.006804 -0.027063"/>
            <geometry>
                <sphere radius="0.043269"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.008344 -0.029289 -0.065050"/>
            <geometry>
                <sphere radius="0.030650"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.009820 -0.029012 -0.064966"/>
            <geometry>
                <sphere radius="0.031349"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.003198 -0.023658 -0.114718"/>
            <geometry>
                <sphere radius="0.034222"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.002539 0.009355 -0.023833"/>
            <geometry>
                <sphere radius="0.040393"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.023802 -0.008081 -0.104969"/>
            <geometry>
                <sphere radius="0.022366"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.013298 -0.009346 -0.087092"/>
            <geometry>
                <sphere radius="0.016408"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.034492 0.012200 -0.109706"/>
            <geometry>
                <sphere radius="0.018169"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.020920 0.009992 -0.077885"/>
            <geometry>
                <sphere radius="0.019732"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.015861 0.012650 -0.135830"/>
            <geometry>
                <sphere radius="0.017977"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.012396 0.006405 -0.137493"/>
            <geometry>
                <sphere radius="0.018377"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.014109 0.007933 -0.073926"/>
            <geometry>
                <sphere radius="0.019743"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.034505 0.007933 -0.111582"/>
            <geometry>
                <sphere radius="0.018702"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.003956 -0.022749 -0.093393"/>
            <geometry>
                <sphere radius="0.036777"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.021269 -0.005436 -0.093393"/>
            <geometry>
                <sphere radius="0.021911"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.022014 -0.005436 -0.093393"/>
            <geometry>
                <sphere radius="0.021824"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.004701 0.011877 -0.015485"/>
            <geometry>
                <sphere radius="0.031957"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="0.021269 -0.005436 -0.119362"/>
            <geometry>
                <sphere radius="0.021887"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.029925 -0.005436 -0.041454"/>
            <geometry>
                <sphere radius="0.020561"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="-0.004701 -0.014092 -0.119362"/>
            <geometry>
                <sphere radius="0.030413"/>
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
            <origin xyz="0.005829 -0.080199 -0.002173"/>
            <geometry>
                <sphere radius="0.041313"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.000371 -0.006561 -0.025944"/>
            <geometry>
                <sphere radius="0.043175"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.007500 -0.080570 0.000039"/>
            <geometry>
                <sphere radius="0.041611"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.007795 -0.044450 -0.028581"/>
            <geometry>
                <sphere radius="0.029558"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.027351 -0.046457 -0.029346"/>
            <geometry>
                <sphere radius="0.019930"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.001647 0.003755 -0.024500"/>
            <geometry>
                <sphere radius="0.041780"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.007788 -0.113683 0.033947"/>
            <geometry>
                <sphere radius="0.019778"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.002596 -0.113683 -0.034883"/>
            <geometry>
                <sphere radius="0.019150"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.025885 -0.117950 0.022915"/>
            <geometry>
                <sphere radius="0.019400"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.033044 -0.117800 0.010696"/>
            <geometry>
                <sphere radius="0.019349"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.031262 -0.108858 -0.013131"/>
            <geometry>
                <sphere radius="0.019518"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.026920 -0.108858 -0.020836"/>
            <geometry>
                <sphere radius="0.019735"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.025289 -0.113425 0.008150"/>
            <geometry>
                <sphere radius="0.012753"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.018050 -0.113425 -0.019782"/>
            <geometry>
                <sphere radius="0.012484"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.001858 -0.093425 0.018156"/>
            <geometry>
                <sphere radius="0.029569"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.011019 -0.008088 -0.019754"/>
            <geometry>
                <sphere radius="0.036482"/>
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
            <origin xyz="-0.010742 0.000490 -0.017067"/>
            <geometry>
                <sphere radius="0.034265"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.010281 -0.002887 -0.017067"/>
            <geometry>
                <sphere radius="0.034583"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.029743 0.002404 -0.055650"/>
            <geometry>
                <sphere radius="0.016414"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.025366 -0.003735 -0.060425"/>
            <geometry>
                <sphere radius="0.019945"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.015420 -0.033069 -0.054425"/>
            <geometry>
                <sphere radius="0.020639"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.026509 0.022161 -0.051733"/>
            <geometry>
                <sphere radius="0.021523"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.016701 0.031877 -0.047679"/>
            <geometry>
                <sphere radius="0.020339"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.019288 -0.029736 -0.050893"/>
            <geometry>
                <sphere radius="0.018283"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.005363 0.002373 -0.059793"/>
            <geometry>
                <sphere radius="0.019732"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.002347 0.022307 -0.023756"/>
            <geometry>
                <sphere radius="0.027489"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.007132 -0.015969 -0.018971"/>
            <geometry>
                <sphere radius="0.030260"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.031055 -0.015969 -0.047679"/>
            <geometry>
                <sphere radius="0.021158"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.002438 0.036661 -0.052464"/>
            <geometry>
                <sphere radius="0.019394"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.035930 -0.006400 -0.033325"/>
            <geometry>
                <sphere radius="0.019869"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.003064 -0.026899 -0.059793"/>
            <geometry>
                <sphere radius="0.019018"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.031055 0.017523 -0.047679"/>
            <geometry>
                <sphere radius="0.021602"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.007222 -0.020754 -0.023756"/>
            <geometry>
                <sphere radius="0.028045"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="-0.026361 0.012738 -0.057248"/>
            <geometry>
                <sphere radius="0.020203"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="0.002347 0.017523 -0.018971"/>
            <geometry>
                <sphere radius="0.032646"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.031055 -0.015969 -0.052464"/>
            <geometry>
                <sphere radius="0.021213"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="-0.021576 -0.030323 -0.052464"/>
            <geometry>
                <sphere radius="0.019349"/>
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
