<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T04:31:48.349314+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="network-a.nod.xml"/>
        <edge-files value="network-a.edg.xml"/>
        <connection-files value="network-a.con.xml"/>
        <tllogic-files value="network-a.tll.xml"/>
    </input>

    <output>
        <output-file value="network-a.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-400.00,-400.00,400.00,400.00" origBoundary="-400.00,-400.00,400.00,400.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,10.40 -5.15,7.95 -6.20,6.20 -7.95,5.15 -10.40,4.80"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="20.80" shape="-4.80,10.40 -4.80,-10.40"/>
        <lane id=":C_1_1" index="1" speed="13.89" length="20.80" shape="-1.60,10.40 -1.60,-10.40"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="6.51" length="9.03" shape="10.40,4.80 7.95,5.15 6.20,6.20 5.15,7.95 4.80,10.40"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="13.89" length="20.80" shape="10.40,4.80 -10.40,4.80"/>
        <lane id=":C_4_1" index="1" speed="13.89" length="20.80" shape="10.40,1.60 -10.40,1.60"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="6.51" length="9.03" shape="4.80,-10.40 5.15,-7.95 6.20,-6.20 7.95,-5.15 10.40,-4.80"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="13.89" length="20.80" shape="4.80,-10.40 4.80,10.40"/>
        <lane id=":C_7_1" index="1" speed="13.89" length="20.80" shape="1.60,-10.40 1.60,10.40"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="6.51" length="9.03" shape="-10.40,-4.80 -7.95,-5.15 -6.20,-6.20 -5.15,-7.95 -4.80,-10.40"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" speed="13.89" length="20.80" shape="-10.40,-4.80 10.40,-4.80"/>
        <lane id=":C_10_1" index="1" speed="13.89" length="20.80" shape="-10.40,-1.60 10.40,-1.60"/>
    </edge>

    <edge id="C2E" from="C" to="E" priority="1">
        <lane id="C2E_0" index="0" speed="13.89" length="389.60" shape="10.40,-4.80 400.00,-4.80"/>
        <lane id="C2E_1" index="1" speed="13.89" length="389.60" shape="10.40,-1.60 400.00,-1.60"/>
    </edge>
    <edge id="C2N" from="C" to="N" priority="1">
        <lane id="C2N_0" index="0" speed="13.89" length="389.60" shape="4.80,10.40 4.80,400.00"/>
        <lane id="C2N_1" index="1" speed="13.89" length="389.60" shape="1.60,10.40 1.60,400.00"/>
    </edge>
    <edge id="C2S" from="C" to="S" priority="1">
        <lane id="C2S_0" index="0" speed="13.89" length="389.60" shape="-4.80,-10.40 -4.80,-400.00"/>
        <lane id="C2S_1" index="1" speed="13.89" length="389.60" shape="-1.60,-10.40 -1.60,-400.00"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="1">
        <lane id="C2W_0" index="0" speed="13.89" length="389.60" shape="-10.40,4.80 -400.00,4.80"/>
        <lane id="C2W_1" index="1" speed="13.89" length="389.60" shape="-10.40,1.60 -400.00,1.60"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="1">
        <lane id="E2C_0" index="0" speed="13.89" length="389.60" shape="400.00,4.80 10.40,4.80"/>
        <lane id="E2C_1" index="1" speed="13.89" length="389.60" shape="400.00,1.60 10.40,1.60"/>
    </edge>
    <edge id="N2C" from="N" to="C" priority="1">
        <lane id="N2C_0" index="0" speed="13.89" length="389.60" shape="-4.80,400.00 -4.80,10.40"/>
        <lane id="N2C_1" index="1" speed="13.89" length="389.60" shape="-1.60,400.00 -1.60,10.40"/>
    </edge>
    <edge id="S2C" from="S" to="C" priority="1">
        <lane id="S2C_0" index="0" speed="13.89" length="389.60" shape="4.80,-400.00 4.80,-10.40"/>
        <lane id="S2C_1" index="1" speed="13.89" length="389.60" shape="1.60,-400.00 1.60,-10.40"/>
    </edge>
    <edge id="W2C" from="W" to="C" priority="1">
        <lane id="W2C_0" index="0" speed="13.89" length="389.60" shape="-400.00,-4.80 -10.40,-4.80"/>
        <lane id="W2C_1" index="1" speed="13.89" length="389.60" shape="-400.00,-1.60 -10.40,-1.60"/>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="15" state="rrrGGGrrrGGG"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
        <phase duration="70" state="GGGrrrGGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="0.00" y="0.00" incLanes="N2C_0 N2C_1 E2C_0 E2C_1 S2C_0 S2C_1 W2C_0 W2C_1" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_3_0 :C_4_0 :C_4_1 :C_6_0 :C_7_0 :C_7_1 :C_9_0 :C_10_0 :C_10_1" shape="-6.40,10.40 6.40,10.40 6.84,8.18 7.40,7.40 8.18,6.84 9.18,6.51 10.40,6.40 10.40,-6.40 8.18,-6.84 7.40,-7.40 6.84,-8.18 6.51,-9.18 6.40,-10.40 -6.40,-10.40 -6.84,-8.18 -7.40,-7.40 -8.18,-6.84 -9.18,-6.51 -10.40,-6.40 -10.40,6.40 -8.18,6.84 -7.40,7.40 -6.84,8.18 -6.51,9.18">
        <request index="0"  response="000000000000" foes="000000110000" cont="0"/>
        <request index="1"  response="000000000000" foes="111000110000" cont="0"/>
        <request index="2"  response="000000000000" foes="111000110000" cont="0"/>
        <request index="3"  response="000110000000" foes="000110000000" cont="0"/>
        <request index="4"  response="000110000111" foes="000110000111" cont="0"/>
        <request index="5"  response="000110000111" foes="000110000111" cont="0"/>
        <request index="6"  response="000000000000" foes="110000000000" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111000" cont="0"/>
        <request index="8"  response="000000000000" foes="110000111000" cont="0"/>
        <request index="9"  response="000000000110" foes="000000000110" cont="0"/>
        <request index="10" response="000111000110" foes="000111000110" cont="0"/>
        <request index="11" response="000111000110" foes="000111000110" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="400.00" y="0.00" incLanes="C2E_0 C2E_1" intLanes="" shape="400.00,0.00 400.00,-6.40 400.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="400.00" incLanes="C2N_0 C2N_1" intLanes="" shape="0.00,400.00 6.40,400.00 0.00,400.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-400.00" incLanes="C2S_0 C2S_1" intLanes="" shape="0.00,-400.00 -6.40,-400.00 0.00,-400.00"/>
    <junction id="W" type="dead_end" x="-400.00" y="0.00" incLanes="C2W_0 C2W_1" intLanes="" shape="-400.00,0.00 -400.00,6.40 -400.00,0.00"/>

    <connection from="E2C" to="C2N" fromLane="0" toLane="0" via=":C_3_0" tl="C" linkIndex="3" dir="r" state="o"/>
    <connection from="E2C" to="C2W" fromLane="0" toLane="0" via=":C_4_0" tl="C" linkIndex="4" dir="s" state="o"/>
    <connection from="E2C" to="C2W" fromLane="1" toLane="1" via=":C_4_1" tl="C" linkIndex="5" dir="s" state="o"/>
    <connection from="N2C" to="C2W" fromLane="0" toLane="0" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="O"/>
    <connection from="N2C" to="C2S" fromLane="0" toLane="0" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="O"/>
    <connection from="N2C" to="C2S" fromLane="1" toLane="1" via=":C_1_1" tl="C" linkIndex="2" dir="s" state="O"/>
    <connection from="S2C" to="C2E" fromLane="0" toLane="0" via=":C_6_0" tl="C" linkIndex="6" dir="r" state="O"/>
    <connection from="S2C" to="C2N" fromLane="0" toLane="0" via=":C_7_0" tl="C" linkIndex="7" dir="s" state="O"/>
    <connection from="S2C" to="C2N" fromLane="1" toLane="1" via=":C_7_1" tl="C" linkIndex="8" dir="s" state="O"/>
    <connection from="W2C" to="C2S" fromLane="0" toLane="0" via=":C_9_0" tl="C" linkIndex="9" dir="r" state="o"/>
    <connection from="W2C" to="C2E" fromLane="0" toLane="0" via=":C_10_0" tl="C" linkIndex="10" dir="s" state="o"/>
    <connection from="W2C" to="C2E" fromLane="1" toLane="1" via=":C_10_1" tl="C" linkIndex="11" dir="s" state="o"/>

    <connection from=":C_0" to="C2W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_3" to="C2N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_4" to="C2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_4" to="C2W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_6" to="C2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_7" to="C2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_7" to="C2N" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_9" to="C2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_10" to="C2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_10" to="C2E" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
