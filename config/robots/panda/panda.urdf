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
            <origin xyz="-0.009847 0.000116 0.070352"/>
            <geometry>
                <sphere radius="0.088185"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.087903 0.013749 0.039580"/>
            <geometry>
                <sphere radius="0.057017"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.077944 -0.028273 0.039079"/>
            <geometry>
                <sphere radius="0.056494"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.046512 -0.015760 0.020300"/>
            <geometry>
                <sphere radius="0.037725"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.008104 -0.059357 0.021122"/>
            <geometry>
                <sphere radius="0.039176"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.037119 0.032204 0.020038"/>
            <geometry>
                <sphere radius="0.037635"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.005999 0.067569 0.021122"/>
            <geometry>
                <sphere radius="0.039528"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.120231 -0.028563 0.019934"/>
            <geometry>
                <sphere radius="0.035828"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.111056 0.046739 0.018979"/>
            <geometry>
                <sphere radius="0.038260"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.019198 0.003013 0.101169"/>
            <geometry>
                <sphere radius="0.058670"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.062410 0.053466 0.021122"/>
            <geometry>
                <sphere radius="0.039728"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.040825 -0.064101 0.025175"/>
            <geometry>
                <sphere radius="0.038873"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.141121 0.009687 0.008683"/>
            <geometry>
                <sphere radius="0.026061"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.111842 -0.050858 0.015463"/>
            <geometry>
                <sphere radius="0.032875"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.002958 -0.014212 0.092420"/>
            <geometry>
                <sphere radius="0.067389"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.132925 0.039364 0.007019"/>
            <geometry>
                <sphere radius="0.026176"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="0.008104 0.039364 0.119842"/>
            <geometry>
                <sphere radius="0.038394"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="0.050413 -0.045254 0.007019"/>
            <geometry>
                <sphere radius="0.020683"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="-0.034205 0.081672 0.007019"/>
            <geometry>
                <sphere radius="0.021834"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="-0.005999 -0.073459 0.021122"/>
            <geometry>
                <sphere radius="0.035266"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="0.036310 0.053466 0.007019"/>
            <geometry>
                <sphere radius="0.025330"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="0.064516 0.011158 0.007019"/>
            <geometry>
                <sphere radius="0.019644"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="-0.076513 -0.059357 0.021122"/>
            <geometry>
                <sphere radius="0.035805"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="-0.076513 0.067569 0.007019"/>
            <geometry>
                <sphere radius="0.025014"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="-0.137732 -0.028367 0.009999"/>
            <geometry>
                <sphere radius="0.027316"/>
            </geometry>
        </collision>
        <collision name="sphere_25">
            <origin xyz="-0.034205 -0.002945 0.063430"/>
            <geometry>
                <sphere radius="0.080882"/>
            </geometry>
        </collision>
        <collision name="sphere_26">
            <origin xyz="-0.132925 -0.045254 0.007019"/>
            <geometry>
                <sphere radius="0.024453"/>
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
                <sphere radius="0.073524"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.000961 -0.029039 -0.076233"/>
            <geometry>
                <sphere radius="0.072788"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.000331 -0.062507 -0.014452"/>
            <geometry>
                <sphere radius="0.056987"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.000961 -0.029039 -0.014489"/>
            <geometry>
                <sphere radius="0.067204"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.000961 0.001834 -0.137978"/>
            <geometry>
                <sphere radius="0.068013"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.000961 -0.044475 0.000947"/>
            <geometry>
                <sphere radius="0.072442"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.014591 0.004044 -0.153287"/>
            <geometry>
                <sphere radius="0.058585"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.009150 0.011892 -0.151512"/>
            <geometry>
                <sphere radius="0.059388"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.001874 -0.018329 -0.070255"/>
            <geometry>
                <sphere radius="0.072566"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.000961 -0.075347 -0.014489"/>
            <geometry>
                <sphere radius="0.068398"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.016397 0.001834 -0.153414"/>
            <geometry>
                <sphere radius="0.058011"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.000961 -0.044475 -0.045361"/>
            <geometry>
                <sphere radius="0.069166"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="0.011653 0.043394 -0.181421"/>
            <geometry>
                <sphere radius="0.029824"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.014475 -0.090783 0.016383"/>
            <geometry>
                <sphere radius="0.047336"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.045347 -0.013602 -0.184286"/>
            <geometry>
                <sphere radius="0.026172"/>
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
                <sphere radius="0.074343"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.000634 -0.061607 0.030576"/>
            <geometry>
                <sphere radius="0.073859"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="-0.000634 0.000701 0.046153"/>
            <geometry>
                <sphere radius="0.073077"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.000634 -0.014876 0.077307"/>
            <geometry>
                <sphere radius="0.066577"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.000634 -0.139491 -0.000578"/>
            <geometry>
                <sphere radius="0.067358"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.000634 -0.077183 0.030576"/>
            <geometry>
                <sphere radius="0.074191"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.000634 -0.014876 0.030576"/>
            <geometry>
                <sphere radius="0.068621"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.014784 -0.154000 -0.004308"/>
            <geometry>
                <sphere radius="0.058594"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.012178 -0.153732 -0.008867"/>
            <geometry>
                <sphere radius="0.059283"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.010414 -0.175121 -0.033544"/>
            <geometry>
                <sphere radius="0.037841"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.000634 0.016278 0.092884"/>
            <geometry>
                <sphere radius="0.044861"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.016211 -0.155068 -0.000578"/>
            <geometry>
                <sphere radius="0.058555"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.000634 -0.077183 0.014999"/>
            <geometry>
                <sphere radius="0.068170"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.046096 -0.186222 0.014999"/>
            <geometry>
                <sphere radius="0.024766"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.030519 -0.061607 0.092884"/>
            <geometry>
                <sphere radius="0.024958"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.000634 -0.155068 -0.016154"/>
            <geometry>
                <sphere radius="0.058109"/>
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
            <origin xyz="0.063851 0.035369 -0.018859"/>
            <geometry>
                <sphere radius="0.076064"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.023438 0.011154 -0.066960"/>
            <geometry>
                <sphere radius="0.073626"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.083503 0.035180 0.005118"/>
            <geometry>
                <sphere radius="0.068102"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.011613 -0.004111 -0.080998"/>
            <geometry>
                <sphere radius="0.059160"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.023438 0.011154 -0.042934"/>
            <geometry>
                <sphere radius="0.069384"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.083503 0.071219 0.005118"/>
            <geometry>
                <sphere radius="0.055360"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.008137 -0.033502 -0.101270"/>
            <geometry>
                <sphere radius="0.039145"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.017863 0.029713 -0.103378"/>
            <geometry>
                <sphere radius="0.037479"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.028717 -0.018490 -0.098849"/>
            <geometry>
                <sphere radius="0.039074"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.024613 0.011154 -0.090986"/>
            <geometry>
                <sphere radius="0.045426"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.031991 0.008325 -0.073582"/>
            <geometry>
                <sphere radius="0.067155"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.000588 -0.024885 -0.090986"/>
            <geometry>
                <sphere radius="0.047213"/>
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
            <origin xyz="-0.023164 0.023154 0.035143"/>
            <geometry>
                <sphere radius="0.075790"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="-0.071350 0.071340 0.011050"/>
            <geometry>
                <sphere radius="0.059019"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.000930 -0.000940 0.047190"/>
            <geometry>
                <sphere radius="0.066773"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.059304 0.059294 0.011050"/>
            <geometry>
                <sphere radius="0.070863"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.091364 0.084122 -0.008609"/>
            <geometry>
                <sphere radius="0.059762"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.061429 0.092203 -0.016903"/>
            <geometry>
                <sphere radius="0.048950"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.000930 -0.000940 0.035143"/>
            <geometry>
                <sphere radius="0.067088"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="-0.104018 0.103977 0.027266"/>
            <geometry>
                <sphere radius="0.038617"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.107490 0.095433 -0.000997"/>
            <geometry>
                <sphere radius="0.048221"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.083397 0.095433 -0.025090"/>
            <geometry>
                <sphere radius="0.048147"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.047257 0.047247 0.023097"/>
            <geometry>
                <sphere radius="0.073796"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.071350 0.059294 0.011050"/>
            <geometry>
                <sphere radius="0.065233"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.059304 0.083387 0.023097"/>
            <geometry>
                <sphere radius="0.059763"/>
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
            <origin xyz="-0.001361 0.014341 -0.181673"/>
            <geometry>
                <sphere radius="0.069940"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.002573 0.028081 -0.099583"/>
            <geometry>
                <sphere radius="0.067463"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.000513 0.047348 -0.006949"/>
            <geometry>
                <sphere radius="0.063307"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.000270 0.064110 -0.075219"/>
            <geometry>
                <sphere radius="0.068495"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.005529 0.014155 -0.215066"/>
            <geometry>
                <sphere radius="0.066781"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.000624 0.084692 -0.005807"/>
            <geometry>
                <sphere radius="0.063276"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.000661 0.045118 -0.158873"/>
            <geometry>
                <sphere radius="0.066231"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.010521 -0.008084 -0.221393"/>
            <geometry>
                <sphere radius="0.059211"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="-0.000723 0.036720 -0.054713"/>
            <geometry>
                <sphere radius="0.064460"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="-0.010333 -0.008842 -0.222684"/>
            <geometry>
                <sphere radius="0.059327"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="-0.002853 0.022558 -0.117992"/>
            <geometry>
                <sphere radius="0.065562"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="0.034062 0.014155 -0.234861"/>
            <geometry>
                <sphere radius="0.039455"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.005529 0.073541 -0.116090"/>
            <geometry>
                <sphere radius="0.048463"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="-0.005529 0.053745 0.002680"/>
            <geometry>
                <sphere radius="0.062291"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.014267 -0.025435 -0.234861"/>
            <geometry>
                <sphere radius="0.045071"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="-0.025324 0.014155 -0.234861"/>
            <geometry>
                <sphere radius="0.044875"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="0.014267 0.073541 -0.195271"/>
            <geometry>
                <sphere radius="0.028046"/>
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
            <origin xyz="0.088367 -0.010302 0.001427"/>
            <geometry>
                <sphere radius="0.055637"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.080048 0.034793 0.004601"/>
            <geometry>
                <sphere radius="0.056082"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.014032 -0.000519 0.028977"/>
            <geometry>
                <sphere radius="0.044689"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="-0.023062 0.001153 0.023385"/>
            <geometry>
                <sphere radius="0.038513"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.010900 -0.033267 -0.004800"/>
            <geometry>
                <sphere radius="0.028076"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.002768 0.033274 -0.004816"/>
            <geometry>
                <sphere radius="0.027732"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="-0.029064 -0.010234 -0.006200"/>
            <geometry>
                <sphere radius="0.028177"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.009595 0.022701 0.025196"/>
            <geometry>
                <sphere radius="0.036878"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.089758 -0.011200 -0.001716"/>
            <geometry>
                <sphere radius="0.058487"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.014032 -0.011783 0.028977"/>
            <geometry>
                <sphere radius="0.042523"/>
            </geometry>
        </collision>
        <collision name="sphere_10">
            <origin xyz="0.012963 0.002514 -0.006200"/>
            <geometry>
                <sphere radius="0.028558"/>
            </geometry>
        </collision>
        <collision name="sphere_11">
            <origin xyz="-0.026644 0.022478 -0.004800"/>
            <geometry>
                <sphere radius="0.028063"/>
            </geometry>
        </collision>
        <collision name="sphere_12">
            <origin xyz="-0.016417 -0.033240 0.013800"/>
            <geometry>
                <sphere radius="0.028155"/>
            </geometry>
        </collision>
        <collision name="sphere_13">
            <origin xyz="0.050121 -0.039115 -0.007843"/>
            <geometry>
                <sphere radius="0.026213"/>
            </geometry>
        </collision>
        <collision name="sphere_14">
            <origin xyz="0.046330 0.044107 0.002594"/>
            <geometry>
                <sphere radius="0.034645"/>
            </geometry>
        </collision>
        <collision name="sphere_15">
            <origin xyz="0.090630 -0.031200 0.020245"/>
            <geometry>
                <sphere radius="0.039006"/>
            </geometry>
        </collision>
        <collision name="sphere_16">
            <origin xyz="0.045254 -0.018106 0.023383"/>
            <geometry>
                <sphere radius="0.039319"/>
            </geometry>
        </collision>
        <collision name="sphere_17">
            <origin xyz="0.082122 -0.041200 -0.029555"/>
            <geometry>
                <sphere radius="0.029244"/>
            </geometry>
        </collision>
        <collision name="sphere_18">
            <origin xyz="-0.008496 -0.023048 -0.004816"/>
            <geometry>
                <sphere radius="0.028470"/>
            </geometry>
        </collision>
        <collision name="sphere_19">
            <origin xyz="0.059090 0.022010 0.017712"/>
            <geometry>
                <sphere radius="0.041334"/>
            </geometry>
        </collision>
        <collision name="sphere_20">
            <origin xyz="0.111327 -0.031200 -0.000242"/>
            <geometry>
                <sphere radius="0.036290"/>
            </geometry>
        </collision>
        <collision name="sphere_21">
            <origin xyz="0.092883 0.067068 -0.027345"/>
            <geometry>
                <sphere radius="0.023808"/>
            </geometry>
        </collision>
        <collision name="sphere_22">
            <origin xyz="0.059090 -0.011783 -0.004816"/>
            <geometry>
                <sphere radius="0.031679"/>
            </geometry>
        </collision>
        <collision name="sphere_23">
            <origin xyz="0.002768 0.033274 0.017712"/>
            <geometry>
                <sphere radius="0.032999"/>
            </geometry>
        </collision>
        <collision name="sphere_24">
            <origin xyz="0.115412 -0.034312 -0.016081"/>
            <geometry>
                <sphere radius="0.027143"/>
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
            <origin xyz="-0.008802 -0.005709 0.079493"/>
            <geometry>
                <sphere radius="0.046796"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.022553 0.022558 0.079409"/>
            <geometry>
                <sphere radius="0.046226"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.053313 0.044340 0.082871"/>
            <geometry>
                <sphere radius="0.030988"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.006885 -0.008778 0.079409"/>
            <geometry>
                <sphere radius="0.047068"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="0.038220 0.069560 0.087243"/>
            <geometry>
                <sphere radius="0.028873"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="-0.008783 0.014724 0.079409"/>
            <geometry>
                <sphere radius="0.046344"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.046054 0.014724 0.079409"/>
            <geometry>
                <sphere radius="0.034983"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.006885 -0.016611 0.079409"/>
            <geometry>
                <sphere radius="0.044084"/>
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
            <origin xyz="-0.000019 0.032892 0.023036"/>
            <geometry>
                <sphere radius="0.046350"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.000304 -0.072050 0.031567"/>
            <geometry>
                <sphere radius="0.037820"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.000304 -0.020946 0.006015"/>
            <geometry>
                <sphere radius="0.045532"/>
            </geometry>
        </collision>
        <collision name="sphere_3">
            <origin xyz="0.000304 0.068486 0.031567"/>
            <geometry>
                <sphere radius="0.042196"/>
            </geometry>
        </collision>
        <collision name="sphere_4">
            <origin xyz="-0.000593 -0.019508 0.045958"/>
            <geometry>
                <sphere radius="0.039652"/>
            </geometry>
        </collision>
        <collision name="sphere_5">
            <origin xyz="0.000304 -0.072050 0.006015"/>
            <geometry>
                <sphere radius="0.039003"/>
            </geometry>
        </collision>
        <collision name="sphere_6">
            <origin xyz="0.000304 0.068486 0.018791"/>
            <geometry>
                <sphere radius="0.042084"/>
            </geometry>
        </collision>
        <collision name="sphere_7">
            <origin xyz="0.000304 0.030158 0.057119"/>
            <geometry>
                <sphere radius="0.028493"/>
            </geometry>
        </collision>
        <collision name="sphere_8">
            <origin xyz="0.000304 -0.072050 0.044343"/>
            <geometry>
                <sphere radius="0.036957"/>
            </geometry>
        </collision>
        <collision name="sphere_9">
            <origin xyz="0.000304 0.094038 0.057119"/>
            <geometry>
                <sphere radius="0.021921"/>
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
            <origin xyz="0.000048 0.011337 0.027205"/>
            <geometry>
                <sphere radius="0.029660"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.004628 0.018333 0.008525"/>
            <geometry>
                <sphere radius="0.024608"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.007986 0.011618 0.048813"/>
            <geometry>
                <sphere radius="0.020489"/>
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
            <origin xyz="-0.000048 -0.011337 0.027205"/>
            <geometry>
                <sphere radius="0.028631"/>
            </geometry>
        </collision>
        <collision name="sphere_1">
            <origin xyz="0.004613 -0.011295 0.011882"/>
            <geometry>
                <sphere radius="0.025541"/>
            </geometry>
        </collision>
        <collision name="sphere_2">
            <origin xyz="0.007971 -0.001223 0.048813"/>
            <geometry>
                <sphere radius="0.018507"/>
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
