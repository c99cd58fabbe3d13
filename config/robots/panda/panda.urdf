<?xml version="1.0" encoding="utf-8"?>
<!-- Collision spheres by armada spherize (tolerance 20.0 mm) from panda_meshes.urdf; change that file and run it again rather than editing these spheres. -->
<!-- The Panda of ../../panda_vamp/panda_vamp.urdf with its collision meshes (the visual ones)
     as collision geometry: the input of armada spherize for ../panda.urdf. -->
<robot name="panda" xmlns:xacro="http://www.ros.org/wiki/xacro">
    <link name="panda_link0">
        <inertial>
            <origin rpy="0 0 0" xyz="0 0 0.05"/>
            <mass value="2.9"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/link0.obj"/>
            </geometry>
            <material name="panda_white">
                <color rgba="1. 1. 1. 1."/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.010312 0.001344 0.070399"/>
            <geometry>
                <sphere radius="0.088450"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.087843 0.014116 0.039565"/>
            <geometry>
                <sphere radius="0.057610"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.075578 -0.030383 0.038367"/>
            <geometry>
                <sphere radius="0.054792"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.045272 -0.017106 0.020854"/>
            <geometry>
                <sphere radius="0.038589"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.000912 -0.069563 0.020622"/>
            <geometry>
                <sphere radius="0.036648"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.037022 0.031915 0.022176"/>
            <geometry>
                <sphere radius="0.038447"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.005999 0.067569 0.021122"/>
            <geometry>
                <sphere radius="0.039562"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.119881 -0.030115 0.019899"/>
            <geometry>
                <sphere radius="0.036015"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.108958 0.047305 0.020119"/>
            <geometry>
                <sphere radius="0.037691"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.018494 0.006066 0.101182"/>
            <geometry>
                <sphere radius="0.058655"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.052881 0.058336 0.019994"/>
            <geometry>
                <sphere radius="0.038436"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.140187 0.014358 0.009997"/>
            <geometry>
                <sphere radius="0.029456"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.005597 -0.021058 0.104355"/>
            <geometry>
                <sphere radius="0.055404"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.048307 -0.059357 0.021122"/>
            <geometry>
                <sphere radius="0.039467"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.113264 -0.047037 0.017200"/>
            <geometry>
                <sphere radius="0.036756"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.022207 -0.045254 0.021122"/>
            <geometry>
                <sphere radius="0.038403"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="-0.132925 0.053466 0.007019"/>
            <geometry>
                <sphere radius="0.024592"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="0.064516 0.011158 0.007019"/>
            <geometry>
                <sphere radius="0.019671"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="0.036310 0.053466 0.007019"/>
            <geometry>
                <sphere radius="0.025364"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.008104 0.053466 0.133945"/>
            <geometry>
                <sphere radius="0.022287"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="-0.034205 -0.002945 0.063430"/>
            <geometry>
                <sphere radius="0.081548"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="-0.076513 0.067569 0.007019"/>
            <geometry>
                <sphere radius="0.023892"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="-0.137501 -0.029419 0.009999"/>
            <geometry>
                <sphere radius="0.029462"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="-0.076513 -0.059357 0.021122"/>
            <geometry>
                <sphere radius="0.036422"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="0.050413 -0.017048 0.133945"/>
            <geometry>
                <sphere radius="0.020139"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="-0.020102 0.081672 0.007019"/>
            <geometry>
                <sphere radius="0.023404"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="-0.020102 -0.059357 0.021122"/>
            <geometry>
                <sphere radius="0.039418"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_link1">
        <inertial>
            <origin rpy="0 0 0" xyz="0 -0.04 -0.05"/>
            <mass value="2.7"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/link1.obj"/>
            </geometry>
            <material name="panda_white"/>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.000961 -0.013602 -0.137978"/>
            <geometry>
                <sphere radius="0.073558"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.000961 -0.059911 -0.045361"/>
            <geometry>
                <sphere radius="0.067375"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.001331 -0.022338 -0.060556"/>
            <geometry>
                <sphere radius="0.073082"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.000190 -0.045926 -0.003308"/>
            <geometry>
                <sphere radius="0.074326"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.000961 0.001834 -0.137978"/>
            <geometry>
                <sphere radius="0.072653"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.000961 -0.059911 0.000947"/>
            <geometry>
                <sphere radius="0.070993"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.000961 -0.029039 -0.091670"/>
            <geometry>
                <sphere radius="0.073671"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.014061 0.005100 -0.154263"/>
            <geometry>
                <sphere radius="0.057397"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.011235 0.010034 -0.151314"/>
            <geometry>
                <sphere radius="0.059190"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.008374 0.033997 -0.175175"/>
            <geometry>
                <sphere radius="0.036409"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.000961 -0.029039 -0.014489"/>
            <geometry>
                <sphere radius="0.066278"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.016397 0.001834 -0.153414"/>
            <geometry>
                <sphere radius="0.058045"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.045347 -0.013602 -0.184286"/>
            <geometry>
                <sphere radius="0.026206"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.000961 -0.029039 0.016383"/>
            <geometry>
                <sphere radius="0.057761"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.000961 0.048142 -0.184286"/>
            <geometry>
                <sphere radius="0.026190"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_link2">
        <inertial>
            <origin rpy="0 0 0" xyz="0 -0.04 0.06"/>
            <mass value="2.73"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/link2.obj"/>
            </geometry>
            <material name="panda_white"/>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.000634 -0.139491 0.014999"/>
            <geometry>
                <sphere radius="0.074142"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.000634 -0.061607 0.030576"/>
            <geometry>
                <sphere radius="0.073741"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.000199 -0.005642 0.065527"/>
            <geometry>
                <sphere radius="0.068144"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.000634 0.000701 0.030576"/>
            <geometry>
                <sphere radius="0.064364"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.000634 -0.108337 0.014999"/>
            <geometry>
                <sphere radius="0.073238"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.000634 -0.061607 0.061730"/>
            <geometry>
                <sphere radius="0.062418"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.000634 -0.155068 -0.016154"/>
            <geometry>
                <sphere radius="0.058581"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.000634 -0.014876 0.030576"/>
            <geometry>
                <sphere radius="0.068714"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.030519 -0.170645 -0.000578"/>
            <geometry>
                <sphere radius="0.043062"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.033526 -0.177082 -0.009678"/>
            <geometry>
                <sphere radius="0.036309"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.030519 -0.170645 -0.031731"/>
            <geometry>
                <sphere radius="0.030211"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.016211 -0.155068 0.014999"/>
            <geometry>
                <sphere radius="0.054645"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.016211 -0.155068 -0.016154"/>
            <geometry>
                <sphere radius="0.051922"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_link3">
        <inertial>
            <origin rpy="0 0 0" xyz="0.01 0.01 -0.05"/>
            <mass value="2.04"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/link3.obj"/>
            </geometry>
            <material name="panda_red">
                <color rgba="1. 1. 1. 1."/>
            </material>
        </visual>
        <collision name="sphere_0">
            <origin xyz="0.042158 0.024841 -0.041000"/>
            <geometry>
                <sphere radius="0.077490"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.074938 0.033209 -0.006707"/>
            <geometry>
                <sphere radius="0.070451"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.011425 0.011154 -0.066960"/>
            <geometry>
                <sphere radius="0.069137"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.083503 0.059206 0.005118"/>
            <geometry>
                <sphere radius="0.066957"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.003075 -0.012077 -0.081750"/>
            <geometry>
                <sphere radius="0.058866"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.023438 -0.012872 -0.090986"/>
            <geometry>
                <sphere radius="0.048923"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.025525 0.023098 -0.101830"/>
            <geometry>
                <sphere radius="0.038864"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.083503 0.035180 0.005118"/>
            <geometry>
                <sphere radius="0.067157"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.027740 -0.019732 -0.100281"/>
            <geometry>
                <sphere radius="0.039596"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.015872 0.021578 -0.081000"/>
            <geometry>
                <sphere radius="0.059782"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.011425 -0.036898 -0.102999"/>
            <geometry>
                <sphere radius="0.034992"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.024613 0.011154 -0.090986"/>
            <geometry>
                <sphere radius="0.045602"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_link4">
        <inertial>
            <origin rpy="0 0 0" xyz="-0.03 0.03 0.02"/>
            <mass value="2.08"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/link4.obj"/>
            </geometry>
            <material name="panda_white"/>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.041610 0.044000 0.023442"/>
            <geometry>
                <sphere radius="0.077352"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.011117 0.011107 0.035143"/>
            <geometry>
                <sphere radius="0.072783"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.071350 0.071340 0.011050"/>
            <geometry>
                <sphere radius="0.064709"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.089737 0.084521 -0.010353"/>
            <geometry>
                <sphere radius="0.056835"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.000930 -0.000940 0.047190"/>
            <geometry>
                <sphere radius="0.068159"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.062205 0.094770 -0.017393"/>
            <geometry>
                <sphere radius="0.048869"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.102659 0.103978 0.025923"/>
            <geometry>
                <sphere radius="0.039741"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.071350 0.059294 0.011050"/>
            <geometry>
                <sphere radius="0.065695"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.000930 -0.000940 0.035143"/>
            <geometry>
                <sphere radius="0.066059"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.125852 0.113998 -0.008835"/>
            <geometry>
                <sphere radius="0.029648"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.095444 0.107480 -0.037137"/>
            <geometry>
                <sphere radius="0.034636"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.059531 0.078619 0.017768"/>
            <geometry>
                <sphere radius="0.065339"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.107490 0.107480 0.023097"/>
            <geometry>
                <sphere radius="0.034282"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_link5">
        <inertial>
            <origin rpy="0 0 0" xyz="0 0.04 -0.12"/>
            <mass value="3"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/link5.obj"/>
            </geometry>
            <material name="panda_white"/>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.000774 0.011943 -0.166353"/>
            <geometry>
                <sphere radius="0.065512"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.002163 0.030684 -0.086769"/>
            <geometry>
                <sphere radius="0.066288"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.005529 0.014155 -0.215066"/>
            <geometry>
                <sphere radius="0.066814"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.000388 0.047326 -0.006963"/>
            <geometry>
                <sphere radius="0.063423"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.001111 0.059746 -0.091870"/>
            <geometry>
                <sphere radius="0.066896"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.000579 0.084124 -0.007810"/>
            <geometry>
                <sphere radius="0.062938"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.011639 -0.007179 -0.221174"/>
            <geometry>
                <sphere radius="0.058545"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.000315 0.044748 -0.161753"/>
            <geometry>
                <sphere radius="0.065588"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.004341 0.040095 -0.046076"/>
            <geometry>
                <sphere radius="0.065194"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.005529 0.073541 -0.036910"/>
            <geometry>
                <sphere radius="0.062221"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.010316 -0.008664 -0.223190"/>
            <geometry>
                <sphere radius="0.059115"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.005529 0.014155 -0.135886"/>
            <geometry>
                <sphere radius="0.061455"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.034062 0.014155 -0.234861"/>
            <geometry>
                <sphere radius="0.039489"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.005529 0.053745 0.002680"/>
            <geometry>
                <sphere radius="0.062324"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.014267 -0.025435 -0.234861"/>
            <geometry>
                <sphere radius="0.045506"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.025324 0.014155 -0.234861"/>
            <geometry>
                <sphere radius="0.044909"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_link6">
        <inertial>
            <origin rpy="0 0 0" xyz="0.04 0 0"/>
            <mass value="1.3"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/link6.obj"/>
            </geometry>
            <material name="panda_white"/>
        </visual>
        <collision name="sphere_0">
            <origin xyz="0.087113 -0.010722 0.002100"/>
            <geometry>
                <sphere radius="0.057515"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.077637 0.034678 0.000501"/>
            <geometry>
                <sphere radius="0.055343"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.014032 -0.000519 0.028977"/>
            <geometry>
                <sphere radius="0.034063"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.021893 0.000562 0.024634"/>
            <geometry>
                <sphere radius="0.039135"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.013054 -0.029176 -0.004800"/>
            <geometry>
                <sphere radius="0.028121"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.002720 0.037372 -0.004984"/>
            <geometry>
                <sphere radius="0.028456"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.023578 -0.015136 -0.005610"/>
            <geometry>
                <sphere radius="0.027880"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.095401 -0.020869 -0.003907"/>
            <geometry>
                <sphere radius="0.047482"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.006046 0.024598 0.023271"/>
            <geometry>
                <sphere radius="0.037941"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.014032 -0.011783 0.028977"/>
            <geometry>
                <sphere radius="0.043735"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.027999 0.016546 -0.004800"/>
            <geometry>
                <sphere radius="0.028162"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.069769 -0.041200 -0.024151"/>
            <geometry>
                <sphere radius="0.029113"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.018882 0.002022 -0.004800"/>
            <geometry>
                <sphere radius="0.027395"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.095836 -0.030975 0.018777"/>
            <geometry>
                <sphere radius="0.039069"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="-0.019761 -0.034312 -0.004816"/>
            <geometry>
                <sphere radius="0.027688"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.036561 0.010745 0.028977"/>
            <geometry>
                <sphere radius="0.042620"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="0.059249 -0.030707 0.014878"/>
            <geometry>
                <sphere radius="0.036030"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="0.059090 0.044539 0.006448"/>
            <geometry>
                <sphere radius="0.044479"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="0.002768 -0.011783 0.028977"/>
            <geometry>
                <sphere radius="0.042884"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.059090 -0.023048 -0.004816"/>
            <geometry>
                <sphere radius="0.033257"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="0.104148 -0.045577 -0.027345"/>
            <geometry>
                <sphere radius="0.025095"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="-0.031025 0.010745 -0.004816"/>
            <geometry>
                <sphere radius="0.026808"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="-0.008496 0.033274 0.017712"/>
            <geometry>
                <sphere radius="0.029263"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="0.126677 -0.045577 0.006448"/>
            <geometry>
                <sphere radius="0.019314"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="0.115412 0.044539 0.006448"/>
            <geometry>
                <sphere radius="0.032457"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_link7">
        <inertial>
            <origin rpy="0 0 0" xyz="0 0 0.08"/>
            <mass value=".2"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/link7.obj"/>
            </geometry>
            <material name="panda_white"/>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.007559 -0.007175 0.079487"/>
            <geometry>
                <sphere radius="0.047010"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.023198 0.025335 0.078469"/>
            <geometry>
                <sphere radius="0.046086"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.046831 0.038730 0.083605"/>
            <geometry>
                <sphere radius="0.036042"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.017799 -0.016222 0.074893"/>
            <geometry>
                <sphere radius="0.039185"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.008783 0.006890 0.079409"/>
            <geometry>
                <sphere radius="0.047057"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.038220 0.069560 0.087243"/>
            <geometry>
                <sphere radius="0.025969"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.014719 -0.016611 0.071575"/>
            <geometry>
                <sphere radius="0.039271"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_link8">
        <inertial>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <mass value="0.0"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
    </link>
    <link name="panda_hand">
        <inertial>
            <origin rpy="0 0 0" xyz="0 0 0.04"/>
            <mass value=".81"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/hand.obj"/>
            </geometry>
            <material name="panda_white"/>
        </visual>
        <collision name="sphere_0">
            <origin xyz="0.001226 -0.065754 0.044878"/>
            <geometry>
                <sphere radius="0.038513"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.000108 0.051762 0.025946"/>
            <geometry>
                <sphere radius="0.044694"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.000304 -0.008170 0.006015"/>
            <geometry>
                <sphere radius="0.044375"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.000218 -0.002218 0.045956"/>
            <geometry>
                <sphere radius="0.036204"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.000304 -0.072050 0.006015"/>
            <geometry>
                <sphere radius="0.039144"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.002870 0.074220 0.034278"/>
            <geometry>
                <sphere radius="0.039549"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.000088 0.028027 0.025958"/>
            <geometry>
                <sphere radius="0.045188"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.002503 0.064157 0.010560"/>
            <geometry>
                <sphere radius="0.039988"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.000304 -0.020946 0.031567"/>
            <geometry>
                <sphere radius="0.042527"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.000304 -0.020946 0.006015"/>
            <geometry>
                <sphere radius="0.044994"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.000304 -0.072050 0.044343"/>
            <geometry>
                <sphere radius="0.037115"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.000304 0.094038 0.057119"/>
            <geometry>
                <sphere radius="0.022355"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.000304 0.055710 0.018791"/>
            <geometry>
                <sphere radius="0.043721"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_leftfinger">
        <contact>
            <friction_anchor/>
            <stiffness value="30000.0"/>
            <damping value="1000.0"/>
            <spinning_friction value="0.1"/>
            <lateral_friction value="1.0"/>
        </contact>
        <inertial>
            <origin rpy="0 0 0" xyz="0 0.01 0.02"/>
            <mass value="0.1"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/finger.obj"/>
            </geometry>
            <material name="panda_white"/>
        </visual>
        <collision name="sphere_0">
            <origin xyz="0.000062 0.011802 0.026045"/>
            <geometry>
                <sphere radius="0.028633"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.007986 0.008261 0.048813"/>
            <geometry>
                <sphere radius="0.019983"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.004628 0.018333 0.008525"/>
            <geometry>
                <sphere radius="0.024642"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_rightfinger">
        <contact>
            <friction_anchor/>
            <stiffness value="30000.0"/>
            <damping value="1000.0"/>
            <spinning_friction value="0.1"/>
            <lateral_friction value="1.0"/>
        </contact>
        <inertial>
            <origin rpy="0 0 0" xyz="0 -0.01 0.02"/>
            <mass value="0.1"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
        <visual>
            <origin rpy="0 0 3.14159265359" xyz="0 0 0"/>
            <geometry>
                <mesh filename="package://armada/config/robots/panda/meshes/collision/finger.obj"/>
            </geometry>
            <material name="panda_white"/>
        </visual>
        <collision name="sphere_0">
            <origin xyz="-0.000062 -0.011802 0.026045"/>
            <geometry>
                <sphere radius="0.029746"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.007971 -0.001223 0.048813"/>
            <geometry>
                <sphere radius="0.019932"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.004613 -0.011295 0.011882"/>
            <geometry>
                <sphere radius="0.025575"/>
            </geometry>
        </collision>
    </link>
    <link name="panda_grasptarget">
        <inertial>
            <origin rpy="0 0 0" xyz="0 0 0"/>
            <mass value="0.0"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
        </inertial>
    </link>
    <joint name="panda_joint1" type="revolute">
        <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
        <origin rpy="0 0 0" xyz="0 0 0.333"/>
        <parent link="panda_link0"/>
        <child link="panda_link1"/>
        <axis xyz="0 0 1"/>
        <limit effort="87" lower="-2.9671" upper="2.9671" velocity="2.3925"/>
    </joint>
    <joint name="panda_joint2" type="revolute">
        <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-1.7628" soft_upper_limit="1.7628"/>
        <origin rpy="-1.57079632679 0 0" xyz="0 0 0"/>
        <parent link="panda_link1"/>
        <child link="panda_link2"/>
        <axis xyz="0 0 1"/>
        <limit effort="87" lower="-1.8326" upper="1.8326" velocity="2.3925"/>
    </joint>
    <joint name="panda_joint3" type="revolute">
        <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
        <origin rpy="1.57079632679 0 0" xyz="0 -0.316 0"/>
        <parent link="panda_link2"/>
        <child link="panda_link3"/>
        <axis xyz="0 0 1"/>
        <limit effort="87" lower="-2.9671" upper="2.9671" velocity="2.3925"/>
    </joint>
    <joint name="panda_joint4" type="revolute">
        <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-3.0718" soft_upper_limit="-0.0698"/>
        <origin rpy="1.57079632679 0 0" xyz="0.0825 0 0"/>
        <parent link="panda_link3"/>
        <child link="panda_link4"/>
        <axis xyz="0 0 1"/>
        <limit effort="87" lower="-3.1416" upper="0.0873" velocity="2.3925"/>
    </joint>
    <joint name="panda_joint5" type="revolute">
        <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
        <origin rpy="-1.57079632679 0 0" xyz="-0.0825 0.384 0"/>
        <parent link="panda_link4"/>
        <child link="panda_link5"/>
        <axis xyz="0 0 1"/>
        <limit effort="12" lower="-2.9671" upper="2.9671" velocity="2.8710"/>
    </joint>
    <joint name="panda_joint6" type="revolute">
        <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-0.0175" soft_upper_limit="3.7525"/>
        <origin rpy="1.57079632679 0 0" xyz="0 0 0"/>
        <parent link="panda_link5"/>
        <child link="panda_link6"/>
        <axis xyz="0 0 1"/>
        <limit effort="12" lower="-0.0873" upper="3.8223" velocity="2.8710"/>
    </joint>
    <joint name="panda_joint7" type="revolute">
        <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
        <origin rpy="1.57079632679 0 0" xyz="0.088 0 0"/>
        <parent link="panda_link6"/>
        <child link="panda_link7"/>
        <axis xyz="0 0 1"/>
        <limit effort="12" lower="-2.9671" upper="2.9671" velocity="2.8710"/>
    </joint>
    <joint name="panda_joint8" type="fixed">
        <origin rpy="0 0 0" xyz="0 0 0.107"/>
        <parent link="panda_link7"/>
        <child link="panda_link8"/>
        <axis xyz="0 0 0"/>
    </joint>
    <joint name="panda_hand_joint" type="fixed">
        <parent link="panda_link8"/>
        <child link="panda_hand"/>
        <origin rpy="0 0 -0.785398163397" xyz="0 0 0"/>
    </joint>
    <joint name="panda_finger_joint1" type="fixed">
        <parent link="panda_hand"/>
        <child link="panda_leftfinger"/>
        <origin rpy="0 0 0" xyz="0 0.065 0.0584"/>
        <axis xyz="0 1 0"/>
    </joint>
    <joint name="panda_finger_joint2" type="fixed">
        <parent link="panda_hand"/>
        <child link="panda_rightfinger"/>
        <origin rpy="0 0 0" xyz="0 -0.065 0.0584"/>
        <axis xyz="0 -1 0"/>
        <mimic joint="panda_finger_joint1"/>
    </joint>
    <joint name="panda_grasptarget_hand" type="fixed">
        <parent link="panda_hand"/>
        <child link="panda_grasptarget"/>
        <origin rpy="0 0 0" xyz="0 0 0.105"/>
    </joint>
</robot>
