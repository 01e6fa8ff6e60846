<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18T03:51:05.580985+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="detour.nod.xml"/>
        <edge-files value="detour.edg.xml"/>
    </input>

    <output>
        <output-file value="detour.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="100.00,0.00" convBoundary="0.00,0.00,550.00,400.00" origBoundary="-100.00,0.00,450.00,400.00" projParameter="!"/>

    <edge id=":D_0" function="internal">
        <lane id=":D_0_0" index="0" speed="7.95" length="8.52" shape="443.95,-1.60 452.47,-1.60"/>
    </edge>
    <edge id=":D_1" function="internal">
        <lane id=":D_1_0" index="0" speed="7.38" length="7.69" shape="446.75,2.93 447.95,0.95 449.31,-0.47 450.82,-1.32 452.47,-1.60"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="13.89" length="8.96" shape="97.23,-1.60 106.19,-1.60"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="7.08" length="7.90" shape="97.23,-1.60 99.04,-1.30 100.58,-0.41 101.87,1.08 102.89,3.16"/>
    </edge>
    <edge id=":L_0" function="internal">
        <lane id=":L_0_0" index="0" speed="4.09" length="4.61" shape="248.92,392.57 249.59,393.87 250.30,394.32 251.05,393.94 251.85,392.72"/>
    </edge>
    <edge id=":S_0" function="internal">
        <lane id=":S_0_0" index="0" speed="7.95" length="0.10" shape="400.00,-1.60 400.00,-1.60"/>
    </edge>

    <edge id="DZ" from="D" to="Z" priority="-1">
        <lane id="DZ_0" index="0" speed="13.89" length="97.53" shape="452.47,-1.60 550.00,-1.60"/>
    </edge>
    <edge id="JL" from="J" to="L" priority="-1">
        <lane id="JL_0" index="0" speed="13.89" length="415.89" shape="102.89,3.16 248.92,392.57"/>
    </edge>
    <edge id="JS" from="J" to="S" priority="-1">
        <lane id="JS_0" index="0" speed="13.89" length="293.81" shape="106.19,-1.60 400.00,-1.60"/>
    </edge>
    <edge id="LD" from="L" to="D" priority="-1">
        <lane id="LD_0" index="0" speed="13.89" length="435.80" shape="251.85,392.72 446.75,2.93"/>
    </edge>
    <edge id="OJ" from="O" to="J" priority="-1">
        <lane id="OJ_0" index="0" speed="13.89" length="97.23" shape="0.00,-1.60 97.23,-1.60"/>
    </edge>
    <edge id="SD" from="S" to="D" priority="-1">
        <lane id="SD_0" index="0" speed="2.00" length="43.95" shape="400.00,-1.60 443.95,-1.60"/>
    </edge>

    <junction id="D" type="priority" x="450.00" y="0.00" incLanes="SD_0 LD_0" intLanes=":D_0_0 :D_1_0" shape="452.47,0.00 452.47,-3.20 443.95,-3.20 443.95,0.00 445.20,0.25 445.53,0.55 445.66,0.98 445.59,1.54 445.32,2.21 448.18,3.64 449.47,1.62 450.16,0.91 450.90,0.40 451.67,0.10">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="J" type="priority" x="100.00" y="0.00" incLanes="OJ_0" intLanes=":J_0_0 :J_1_0" shape="101.39,3.72 104.39,2.60 104.16,1.15 104.35,0.65 104.76,0.29 105.37,0.07 106.19,0.00 106.19,-3.20 97.23,-3.20 97.23,0.00 98.92,0.41 99.66,0.93 100.31,1.65 100.89,2.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="L" type="priority" x="250.00" y="400.00" incLanes="JL_0" intLanes=":L_0_0" shape="253.28,393.44 250.42,392.01 247.42,393.13 248.30,395.05 249.22,396.22 250.18,396.64 251.17,396.32 252.21,395.25">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="O" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="S" type="priority" x="400.00" y="0.00" incLanes="JS_0" intLanes=":S_0_0" shape="400.00,0.00 400.00,-3.20 400.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="Z" type="dead_end" x="550.00" y="0.00" incLanes="DZ_0" intLanes="" shape="550.00,-3.20 550.00,0.00"/>

    <connection from="JL" to="LD" fromLane="0" toLane="0" via=":L_0_0" dir="r" state="M"/>
    <connection from="JS" to="SD" fromLane="0" toLane="0" via=":S_0_0" dir="s" state="M"/>
    <connection from="LD" to="DZ" fromLane="0" toLane="0" via=":D_1_0" dir="l" state="M"/>
    <connection from="OJ" to="JS" fromLane="0" toLane="0" via=":J_0_0" dir="s" state="M"/>
    <connection from="OJ" to="JL" fromLane="0" toLane="0" via=":J_1_0" dir="l" state="M"/>
    <connection from="SD" to="DZ" fromLane="0" toLane="0" via=":D_0_0" dir="s" state="m"/>

    <connection from=":D_0" to="DZ" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_1" to="DZ" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J_0" to="JS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_1" to="JL" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":L_0" to="LD" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S_0" to="SD" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
