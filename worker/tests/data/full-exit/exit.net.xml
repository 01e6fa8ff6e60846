<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T16:41:30.596901+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="exit.nod.xml"/>
        <edge-files value="exit.edg.xml"/>
        <tllogic-files value="exit.tll.xml"/>
    </input>

    <output>
        <output-file value="exit.net.xml"/>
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

    <location netOffset="300.00,250.00" convBoundary="0.00,0.00,645.00,500.00" origBoundary="-300.00,-250.00,345.00,250.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="13.89" length="11.20" shape="298.40,254.00 298.40,242.80"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="6.51" length="9.03" shape="298.40,254.00 298.75,251.55 299.80,249.80 301.55,248.75 304.00,248.40"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="6.51" length="9.03" shape="292.80,248.40 295.25,248.05 297.00,247.00 298.05,245.25 298.40,242.80"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="13.89" length="11.20" shape="292.80,248.40 304.00,248.40"/>
    </edge>
    <edge id=":L_0" function="internal">
        <lane id=":L_0_0" index="0" speed="13.89" length="0.10" shape="345.00,248.40 345.00,248.40"/>
    </edge>

    <edge id="CL" from="C" to="L" priority="2">
        <lane id="CL_0" index="0" speed="13.89" length="41.00" shape="304.00,248.40 345.00,248.40"/>
    </edge>
    <edge id="CS" from="C" to="S" priority="1">
        <lane id="CS_0" index="0" speed="13.89" length="242.80" shape="298.40,242.80 298.40,0.00"/>
    </edge>
    <edge id="LE" from="L" to="E" priority="2">
        <lane id="LE_0" index="0" speed="13.89" length="300.00" shape="345.00,248.40 645.00,248.40"/>
    </edge>
    <edge id="NC" from="N" to="C" priority="1">
        <lane id="NC_0" index="0" speed="13.89" length="246.00" shape="298.40,500.00 298.40,254.00"/>
    </edge>
    <edge id="WC" from="W" to="C" priority="2">
        <lane id="WC_0" index="0" speed="13.89" length="292.80" shape="0.00,248.40 292.80,248.40"/>
    </edge>

    <tlLogic id="L" type="static" programID="0" offset="0">
        <phase duration="20" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="37" state="r"/>
    </tlLogic>

    <junction id="C" type="priority" x="300.00" y="250.00" incLanes="NC_0 WC_0" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0" shape="296.80,254.00 300.00,254.00 300.44,251.78 301.00,251.00 301.78,250.44 302.78,250.11 304.00,250.00 304.00,246.80 301.78,246.36 301.00,245.80 300.44,245.02 300.11,244.02 300.00,242.80 296.80,242.80 296.36,245.02 295.80,245.80 295.02,246.36 294.02,246.69 292.80,246.80 292.80,250.00 295.02,250.44 295.80,251.00 296.36,251.78 296.69,252.78">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="645.00" y="250.00" incLanes="LE_0" intLanes="" shape="645.00,246.80 645.00,250.00"/>
    <junction id="L" type="traffic_light" x="345.00" y="250.00" incLanes="CL_0" intLanes=":L_0_0" shape="345.00,250.00 345.00,246.80 345.00,250.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="300.00" y="500.00" incLanes="" intLanes="" shape="300.00,500.00 296.80,500.00"/>
    <junction id="S" type="dead_end" x="300.00" y="0.00" incLanes="CS_0" intLanes="" shape="296.80,0.00 300.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="250.00" incLanes="" intLanes="" shape="0.00,250.00 0.00,246.80"/>

    <connection from="CL" to="LE" fromLane="0" toLane="0" via=":L_0_0" tl="L" linkIndex="0" dir="s" state="O"/>
    <connection from="NC" to="CS" fromLane="0" toLane="0" via=":C_0_0" dir="s" state="m"/>
    <connection from="NC" to="CL" fromLane="0" toLane="0" via=":C_1_0" dir="l" state="m"/>
    <connection from="WC" to="CS" fromLane="0" toLane="0" via=":C_2_0" dir="r" state="M"/>
    <connection from="WC" to="CL" fromLane="0" toLane="0" via=":C_3_0" dir="s" state="M"/>

    <connection from=":C_0" to="CS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="CL" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_2" to="CS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_3" to="CL" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":L_0" to="LE" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
