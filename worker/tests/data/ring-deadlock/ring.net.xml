<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T21:56:24.355073+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring.nod.xml"/>
        <edge-files value="ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,95.20,95.20" origBoundary="0.00,0.00,95.20,95.20" projParameter="!"/>

    <edge id=":A_0" function="internal">
        <lane id=":A_0_0" index="0" speed="3.90" length="2.58" shape="-1.60,0.00 -1.50,-0.70 -1.20,-1.20 -0.70,-1.50 0.00,-1.60"/>
    </edge>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="3.90" length="2.58" shape="95.20,-1.60 95.90,-1.50 96.40,-1.20 96.70,-0.70 96.80,0.00"/>
    </edge>
    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="3.90" length="2.58" shape="96.80,95.20 96.70,95.90 96.40,96.40 95.90,96.70 95.20,96.80"/>
    </edge>
    <edge id=":D_0" function="internal">
        <lane id=":D_0_0" index="0" speed="3.90" length="2.58" shape="0.00,96.80 -0.70,96.70 -1.20,96.40 -1.50,95.90 -1.60,95.20"/>
    </edge>

    <edge id="AB" from="A" to="B" priority="-1">
        <lane id="AB_0" index="0" speed="13.89" length="95.20" shape="0.00,-1.60 95.20,-1.60"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="-1">
        <lane id="BC_0" index="0" speed="13.89" length="95.20" shape="96.80,0.00 96.80,95.20"/>
    </edge>
    <edge id="CD" from="C" to="D" priority="-1">
        <lane id="CD_0" index="0" speed="13.89" length="95.20" shape="95.20,96.80 0.00,96.80"/>
    </edge>
    <edge id="DA" from="D" to="A" priority="-1">
        <lane id="DA_0" index="0" speed="13.89" length="95.20" shape="-1.60,95.20 -1.60,0.00"/>
    </edge>

    <junction id="A" type="priority" x="0.00" y="0.00" incLanes="DA_0" intLanes=":A_0_0" shape="-3.20,0.00 0.00,0.00 0.00,-3.20 -1.78,-2.84 -2.40,-2.40 -2.84,-1.78 -3.11,-0.98">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="B" type="priority" x="95.20" y="0.00" incLanes="AB_0" intLanes=":B_0_0" shape="95.20,0.00 98.40,0.00 98.04,-1.78 97.60,-2.40 96.98,-2.84 96.18,-3.11 95.20,-3.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="C" type="priority" x="95.20" y="95.20" incLanes="BC_0" intLanes=":C_0_0" shape="98.40,95.20 95.20,95.20 95.20,98.40 96.98,98.04 97.60,97.60 98.04,96.98 98.31,96.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="D" type="priority" x="0.00" y="95.20" incLanes="CD_0" intLanes=":D_0_0" shape="0.00,98.40 0.00,95.20 -3.20,95.20 -2.84,96.98 -2.40,97.60 -1.78,98.04 -0.98,98.31">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="AB" to="BC" fromLane="0" toLane="0" via=":B_0_0" dir="l" state="M"/>
    <connection from="BC" to="CD" fromLane="0" toLane="0" via=":C_0_0" dir="l" state="M"/>
    <connection from="CD" to="DA" fromLane="0" toLane="0" via=":D_0_0" dir="l" state="M"/>
    <connection from="DA" to="AB" fromLane="0" toLane="0" via=":A_0_0" dir="l" state="M"/>

    <connection from=":A_0" to="AB" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B_0" to="BC" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_0" to="CD" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D_0" to="DA" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
