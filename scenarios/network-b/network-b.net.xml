<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T04:35:22.887002+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="network-b.nod.xml"/>
        <edge-files value="network-b.edg.xml"/>
        <connection-files value="network-b.con.xml"/>
        <tllogic-files value="network-b.tll.xml"/>
    </input>

    <output>
        <output-file value="network-b.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-300.00,-300.00,900.00,600.00" origBoundary="-300.00,-300.00,900.00,600.00" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,10.40 -5.15,7.95 -6.20,6.20 -7.95,5.15 -10.40,4.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="20.80" shape="-4.80,10.40 -4.80,-10.40"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="20.80" shape="-1.60,10.40 -1.60,-10.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="5.01" shape="-1.60,10.40 -0.89,5.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.26" length="14.34" shape="-0.89,5.44 -0.85,5.15 1.40,1.40 5.15,-0.85 10.40,-1.60"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="10.40,4.80 7.95,5.15 6.20,6.20 5.15,7.95 4.80,10.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="20.80" shape="10.40,4.80 -10.40,4.80"/>
        <lane id=":A1_5_1" index="1" speed="13.89" length="20.80" shape="10.40,1.60 -10.40,1.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.26" length="5.01" shape="10.40,1.60 5.44,0.89"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.26" length="14.34" shape="5.44,0.89 5.15,0.85 1.40,-1.40 -0.85,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="4.80,-10.40 5.15,-7.95 6.20,-6.20 7.95,-5.15 10.40,-4.80"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="20.80" shape="4.80,-10.40 4.80,10.40"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="20.80" shape="1.60,-10.40 1.60,10.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="5.01" shape="1.60,-10.40 0.89,-5.44"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="9.26" length="14.34" shape="0.89,-5.44 0.85,-5.15 -1.40,-1.40 -5.15,0.85 -10.40,1.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="-10.40,-4.80 -7.95,-5.15 -6.20,-6.20 -5.15,-7.95 -4.80,-10.40"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="20.80" shape="-10.40,-4.80 10.40,-4.80"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="20.80" shape="-10.40,-1.60 10.40,-1.60"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.26" length="5.01" shape="-10.40,-1.60 -5.44,-0.89"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="9.26" length="14.34" shape="-5.44,-0.89 -5.15,-0.85 -1.40,1.40 0.85,5.15 1.60,10.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="-4.80,310.40 -5.15,307.95 -6.20,306.20 -7.95,305.15 -10.40,304.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="20.80" shape="-4.80,310.40 -4.80,289.60"/>
        <lane id=":A2_1_1" index="1" speed="13.89" length="20.80" shape="-1.60,310.40 -1.60,289.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="9.26" length="5.01" shape="-1.60,310.40 -0.89,305.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="9.26" length="14.34" shape="-0.89,305.44 -0.85,305.15 1.40,301.40 5.15,299.15 10.40,298.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="10.40,304.80 7.95,305.15 6.20,306.20 5.15,307.95 4.80,310.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="20.80" shape="10.40,304.80 -10.40,304.80"/>
        <lane id=":A2_5_1" index="1" speed="13.89" length="20.80" shape="10.40,301.60 -10.40,301.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="9.26" length="5.01" shape="10.40,301.60 5.44,300.89"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="9.26" length="14.34" shape="5.44,300.89 5.15,300.85 1.40,298.60 -0.85,294.85 -1.60,289.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="6.51" length="9.03" shape="4.80,289.60 5.15,292.05 6.20,293.80 7.95,294.85 10.40,295.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="20.80" shape="4.80,289.60 4.80,310.40"/>
        <lane id=":A2_9_1" index="1" speed="13.89" length="20.80" shape="1.60,289.60 1.60,310.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="9.26" length="5.01" shape="1.60,289.60 0.89,294.56"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="9.26" length="14.34" shape="0.89,294.56 0.85,294.85 -1.40,298.60 -5.15,300.85 -10.40,301.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="6.51" length="9.03" shape="-10.40,295.20 -7.95,294.85 -6.20,293.80 -5.15,292.05 -4.80,289.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="13.89" length="20.80" shape="-10.40,295.20 10.40,295.20"/>
        <lane id=":A2_13_1" index="1" speed="13.89" length="20.80" shape="-10.40,298.40 10.40,298.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="9.26" length="5.01" shape="-10.40,298.40 -5.44,299.11"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" speed="9.26" length="14.34" shape="-5.44,299.11 -5.15,299.15 -1.40,301.40 0.85,305.15 1.60,310.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="295.20,10.40 294.85,7.95 293.80,6.20 292.05,5.15 289.60,4.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="295.20,10.40 295.20,-10.40"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="298.40,10.40 298.40,-10.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="298.40,10.40 299.11,5.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" shape="299.11,5.44 299.15,5.15 301.40,1.40 305.15,-0.85 310.40,-1.60"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="310.40,4.80 307.95,5.15 306.20,6.20 305.15,7.95 304.80,10.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" shape="310.40,4.80 289.60,4.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" shape="310.40,1.60 289.60,1.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="5.01" shape="310.40,1.60 305.44,0.89"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" shape="305.44,0.89 305.15,0.85 301.40,-1.40 299.15,-5.15 298.40,-10.40"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="304.80,-10.40 305.15,-7.95 306.20,-6.20 307.95,-5.15 310.40,-4.80"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" shape="304.80,-10.40 304.80,10.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" shape="301.60,-10.40 301.60,10.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" shape="301.60,-10.40 300.89,-5.44"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="14.34" shape="300.89,-5.44 300.85,-5.15 298.60,-1.40 294.85,0.85 289.60,1.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="289.60,-4.80 292.05,-5.15 293.80,-6.20 294.85,-7.95 295.20,-10.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" shape="289.60,-4.80 310.40,-4.80"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" shape="289.60,-1.60 310.40,-1.60"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="5.01" shape="289.60,-1.60 294.56,-0.89"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.26" length="14.34" shape="294.56,-0.89 294.85,-0.85 298.60,1.40 300.85,5.15 301.60,10.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="295.20,310.40 294.85,307.95 293.80,306.20 292.05,305.15 289.60,304.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="295.20,310.40 295.20,289.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="298.40,310.40 298.40,289.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="298.40,310.40 299.11,305.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" shape="299.11,305.44 299.15,305.15 301.40,301.40 305.15,299.15 310.40,298.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" shape="310.40,304.80 307.95,305.15 306.20,306.20 305.15,307.95 304.80,310.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" shape="310.40,304.80 289.60,304.80"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" shape="310.40,301.60 289.60,301.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="5.01" shape="310.40,301.60 305.44,300.89"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" shape="305.44,300.89 305.15,300.85 301.40,298.60 299.15,294.85 298.40,289.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" shape="304.80,289.60 305.15,292.05 306.20,293.80 307.95,294.85 310.40,295.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" shape="304.80,289.60 304.80,310.40"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" shape="301.60,289.60 301.60,310.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" shape="301.60,289.60 300.89,294.56"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="14.34" shape="300.89,294.56 300.85,294.85 298.60,298.60 294.85,300.85 289.60,301.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" shape="289.60,295.20 292.05,294.85 293.80,293.80 294.85,292.05 295.20,289.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" shape="289.60,295.20 310.40,295.20"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" shape="289.60,298.40 310.40,298.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="5.01" shape="289.60,298.40 294.56,299.11"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="9.26" length="14.34" shape="294.56,299.11 294.85,299.15 298.60,301.40 300.85,305.15 301.60,310.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="595.20,10.40 594.85,7.95 593.80,6.20 592.05,5.15 589.60,4.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="595.20,10.40 595.20,-10.40"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="598.40,10.40 598.40,-10.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" shape="598.40,10.40 599.11,5.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.26" length="14.34" shape="599.11,5.44 599.15,5.15 601.40,1.40 605.15,-0.85 610.40,-1.60"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" shape="610.40,4.80 607.95,5.15 606.20,6.20 605.15,7.95 604.80,10.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="20.80" shape="610.40,4.80 589.60,4.80"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="20.80" shape="610.40,1.60 589.60,1.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="5.01" shape="610.40,1.60 605.44,0.89"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.26" length="14.34" shape="605.44,0.89 605.15,0.85 601.40,-1.40 599.15,-5.15 598.40,-10.40"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" shape="604.80,-10.40 605.15,-7.95 606.20,-6.20 607.95,-5.15 610.40,-4.80"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="20.80" shape="604.80,-10.40 604.80,10.40"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="20.80" shape="601.60,-10.40 601.60,10.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.26" length="5.01" shape="601.60,-10.40 600.89,-5.44"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="14.34" shape="600.89,-5.44 600.85,-5.15 598.60,-1.40 594.85,0.85 589.60,1.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" shape="589.60,-4.80 592.05,-5.15 593.80,-6.20 594.85,-7.95 595.20,-10.40"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="20.80" shape="589.60,-4.80 610.40,-4.80"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="20.80" shape="589.60,-1.60 610.40,-1.60"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.26" length="5.01" shape="589.60,-1.60 594.56,-0.89"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="9.26" length="14.34" shape="594.56,-0.89 594.85,-0.85 598.60,1.40 600.85,5.15 601.60,10.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="595.20,310.40 594.85,307.95 593.80,306.20 592.05,305.15 589.60,304.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="595.20,310.40 595.20,289.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="598.40,310.40 598.40,289.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" shape="598.40,310.40 599.11,305.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.26" length="14.34" shape="599.11,305.44 599.15,305.15 601.40,301.40 605.15,299.15 610.40,298.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" shape="610.40,304.80 607.95,305.15 606.20,306.20 605.15,307.95 604.80,310.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="20.80" shape="610.40,304.80 589.60,304.80"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="20.80" shape="610.40,301.60 589.60,301.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="5.01" shape="610.40,301.60 605.44,300.89"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.26" length="14.34" shape="605.44,300.89 605.15,300.85 601.40,298.60 599.15,294.85 598.40,289.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" shape="604.80,289.60 605.15,292.05 606.20,293.80 607.95,294.85 610.40,295.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="20.80" shape="604.80,289.60 604.80,310.40"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="20.80" shape="601.60,289.60 601.60,310.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.26" length="5.01" shape="601.60,289.60 600.89,294.56"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="14.34" shape="600.89,294.56 600.85,294.85 598.60,298.60 594.85,300.85 589.60,301.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" shape="589.60,295.20 592.05,294.85 593.80,293.80 594.85,292.05 595.20,289.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="20.80" shape="589.60,295.20 610.40,295.20"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="20.80" shape="589.60,298.40 610.40,298.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.26" length="5.01" shape="589.60,298.40 594.56,299.11"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="9.26" length="14.34" shape="594.56,299.11 594.85,299.15 598.60,301.40 600.85,305.15 601.60,310.40"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="1">
        <lane id="A0A1_0" index="0" speed="13.89" length="289.60" shape="4.80,-300.00 4.80,-10.40"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="289.60" shape="1.60,-300.00 1.60,-10.40"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="1">
        <lane id="A1A0_0" index="0" speed="13.89" length="289.60" shape="-4.80,-10.40 -4.80,-300.00"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="289.60" shape="-1.60,-10.40 -1.60,-300.00"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="1">
        <lane id="A1A2_0" index="0" speed="13.89" length="279.20" shape="4.80,10.40 4.80,289.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="279.20" shape="1.60,10.40 1.60,289.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="1">
        <lane id="A1B1_0" index="0" speed="13.89" length="279.20" shape="10.40,-4.80 289.60,-4.80"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="279.20" shape="10.40,-1.60 289.60,-1.60"/>
    </edge>
    <edge id="A1L1" from="A1" to="L1" priority="1">
        <lane id="A1L1_0" index="0" speed="13.89" length="289.60" shape="-10.40,4.80 -300.00,4.80"/>
        <lane id="A1L1_1" index="1" speed="13.89" length="289.60" shape="-10.40,1.60 -300.00,1.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="1">
        <lane id="A2A1_0" index="0" speed="13.89" length="279.20" shape="-4.80,289.60 -4.80,10.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="279.20" shape="-1.60,289.60 -1.60,10.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="1">
        <lane id="A2A3_0" index="0" speed="13.89" length="289.60" shape="4.80,310.40 4.80,600.00"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="289.60" shape="1.60,310.40 1.60,600.00"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="1">
        <lane id="A2B2_0" index="0" speed="13.89" length="279.20" shape="10.40,295.20 289.60,295.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="279.20" shape="10.40,298.40 289.60,298.40"/>
    </edge>
    <edge id="A2L2" from="A2" to="L2" priority="1">
        <lane id="A2L2_0" index="0" speed="13.89" length="289.60" shape="-10.40,304.80 -300.00,304.80"/>
        <lane id="A2L2_1" index="1" speed="13.89" length="289.60" shape="-10.40,301.60 -300.00,301.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="1">
        <lane id="A3A2_0" index="0" speed="13.89" length="289.60" shape="-4.80,600.00 -4.80,310.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="289.60" shape="-1.60,600.00 -1.60,310.40"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="1">
        <lane id="B0B1_0" index="0" speed="13.89" length="289.60" shape="304.80,-300.00 304.80,-10.40"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="289.60" shape="301.60,-300.00 301.60,-10.40"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="1">
        <lane id="B1A1_0" index="0" speed="13.89" length="279.20" shape="289.60,4.80 10.40,4.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="279.20" shape="289.60,1.60 10.40,1.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="1">
        <lane id="B1B0_0" index="0" speed="13.89" length="289.60" shape="295.20,-10.40 295.20,-300.00"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="289.60" shape="298.40,-10.40 298.40,-300.00"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="1">
        <lane id="B1B2_0" index="0" speed="13.89" length="279.20" shape="304.80,10.40 304.80,289.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="279.20" shape="301.60,10.40 301.60,289.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="1">
        <lane id="B1C1_0" index="0" speed="13.89" length="279.20" shape="310.40,-4.80 589.60,-4.80"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="279.20" shape="310.40,-1.60 589.60,-1.60"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="1">
        <lane id="B2A2_0" index="0" speed="13.89" length="279.20" shape="289.60,304.80 10.40,304.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="279.20" shape="289.60,301.60 10.40,301.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="1">
        <lane id="B2B1_0" index="0" speed="13.89" length="279.20" shape="295.20,289.60 295.20,10.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="279.20" shape="298.40,289.60 298.40,10.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="1">
        <lane id="B2B3_0" index="0" speed="13.89" length="289.60" shape="304.80,310.40 304.80,600.00"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="289.60" shape="301.60,310.40 301.60,600.00"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="1">
        <lane id="B2C2_0" index="0" speed="13.89" length="279.20" shape="310.40,295.20 589.60,295.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="279.20" shape="310.40,298.40 589.60,298.40"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="1">
        <lane id="B3B2_0" index="0" speed="13.89" length="289.60" shape="295.20,600.00 295.20,310.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="289.60" shape="298.40,600.00 298.40,310.40"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="1">
        <lane id="C0C1_0" index="0" speed="13.89" length="289.60" shape="604.80,-300.00 604.80,-10.40"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="289.60" shape="601.60,-300.00 601.60,-10.40"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="1">
        <lane id="C1B1_0" index="0" speed="13.89" length="279.20" shape="589.60,4.80 310.40,4.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="279.20" shape="589.60,1.60 310.40,1.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="1">
        <lane id="C1C0_0" index="0" speed="13.89" length="289.60" shape="595.20,-10.40 595.20,-300.00"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="289.60" shape="598.40,-10.40 598.40,-300.00"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="1">
        <lane id="C1C2_0" index="0" speed="13.89" length="279.20" shape="604.80,10.40 604.80,289.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="279.20" shape="601.60,10.40 601.60,289.60"/>
    </edge>
    <edge id="C1R1" from="C1" to="R1" priority="1">
        <lane id="C1R1_0" index="0" speed="13.89" length="289.60" shape="610.40,-4.80 900.00,-4.80"/>
        <lane id="C1R1_1" index="1" speed="13.89" length="289.60" shape="610.40,-1.60 900.00,-1.60"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="1">
        <lane id="C2B2_0" index="0" speed="13.89" length="279.20" shape="589.60,304.80 310.40,304.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="279.20" shape="589.60,301.60 310.40,301.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="1">
        <lane id="C2C1_0" index="0" speed="13.89" length="279.20" shape="595.20,289.60 595.20,10.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="279.20" shape="598.40,289.60 598.40,10.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="1">
        <lane id="C2C3_0" index="0" speed="13.89" length="289.60" shape="604.80,310.40 604.80,600.00"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="289.60" shape="601.60,310.40 601.60,600.00"/>
    </edge>
    <edge id="C2R2" from="C2" to="R2" priority="1">
        <lane id="C2R2_0" index="0" speed="13.89" length="289.60" shape="610.40,295.20 900.00,295.20"/>
        <lane id="C2R2_1" index="1" speed="13.89" length="289.60" shape="610.40,298.40 900.00,298.40"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="1">
        <lane id="C3C2_0" index="0" speed="13.89" length="289.60" shape="595.20,600.00 595.20,310.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="289.60" shape="598.40,600.00 598.40,310.40"/>
    </edge>
    <edge id="L1A1" from="L1" to="A1" priority="1">
        <lane id="L1A1_0" index="0" speed="13.89" length="289.60" shape="-300.00,-4.80 -10.40,-4.80"/>
        <lane id="L1A1_1" index="1" speed="13.89" length="289.60" shape="-300.00,-1.60 -10.40,-1.60"/>
    </edge>
    <edge id="L2A2" from="L2" to="A2" priority="1">
        <lane id="L2A2_0" index="0" speed="13.89" length="289.60" shape="-300.00,295.20 -10.40,295.20"/>
        <lane id="L2A2_1" index="1" speed="13.89" length="289.60" shape="-300.00,298.40 -10.40,298.40"/>
    </edge>
    <edge id="R1C1" from="R1" to="C1" priority="1">
        <lane id="R1C1_0" index="0" speed="13.89" length="289.60" shape="900.00,4.80 610.40,4.80"/>
        <lane id="R1C1_1" index="1" speed="13.89" length="289.60" shape="900.00,1.60 610.40,1.60"/>
    </edge>
    <edge id="R2C2" from="R2" to="C2" priority="1">
        <lane id="R2C2_0" index="0" speed="13.89" length="289.60" shape="900.00,304.80 610.40,304.80"/>
        <lane id="R2C2_1" index="1" speed="13.89" length="289.60" shape="900.00,301.60 610.40,301.60"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="6"  state="GrrGrrrrGrrGrrrr" name="NS_left"/>
        <phase duration="3"  state="yrryrrrryrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="8"  state="GGGGrrrrrrrrrrrr" name="N_all"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="8"  state="GGGgrrrrGGGgrrrr" name="NS_through"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="23" state="rrrrGrrGrrrrGrrG" name="EW_left"/>
        <phase duration="3"  state="rrrryrryrrrryrry"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="19" state="rrrrGGGgrrrrGGGg" name="EW_through"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="9"  state="GrrGrrrrGrrGrrrr" name="NS_left"/>
        <phase duration="3"  state="yrryrrrryrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="8"  state="GGGGrrrrrrrrrrrr" name="N_all"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="10" state="GGGgrrrrGGGgrrrr" name="NS_through"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="13" state="rrrrGrrGrrrrGrrG" name="EW_left"/>
        <phase duration="3"  state="rrrryrryrrrryrry"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="23" state="rrrrGGGgrrrrGGGg" name="EW_through"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="8"  state="GrrGrrrrGrrGrrrr" name="NS_left"/>
        <phase duration="3"  state="yrryrrrryrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="8"  state="GGGGrrrrrrrrrrrr" name="N_all"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="7"  state="GGGgrrrrGGGgrrrr" name="NS_through"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="10" state="rrrrGrrGrrrrGrrG" name="EW_left"/>
        <phase duration="3"  state="rrrryrryrrrryrry"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="24" state="rrrrGGGGrrrrrrrr" name="E_all"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="17" state="rrrrGGGgrrrrGGGg" name="EW_through"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="6"  state="GrrGrrrrGrrGrrrr" name="NS_left"/>
        <phase duration="3"  state="yrryrrrryrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="8"  state="GGGgrrrrGGGgrrrr" name="NS_through"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="7"  state="rrrrGrrGrrrrGrrG" name="EW_left"/>
        <phase duration="3"  state="rrrryrryrrrryrry"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="22" state="rrrrGGGgrrrrGGGg" name="EW_through"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="19" state="GrrGrrrrGrrGrrrr" name="NS_left"/>
        <phase duration="3"  state="yrryrrrryrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="7"  state="GGGGrrrrrrrrrrrr" name="N_all"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="10" state="GGGgrrrrGGGgrrrr" name="NS_through"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="6"  state="rrrrGrrGrrrrGrrG" name="EW_left"/>
        <phase duration="3"  state="rrrryrryrrrryrry"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="21" state="rrrrGGGgrrrrGGGg" name="EW_through"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="11" state="GrrGrrrrGrrGrrrr" name="NS_left"/>
        <phase duration="3"  state="yrryrrrryrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="11" state="GGGGrrrrrrrrrrrr" name="N_all"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="12" state="GGGgrrrrGGGgrrrr" name="NS_through"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="12" state="rrrrGrrGrrrrGrrG" name="EW_left"/>
        <phase duration="3"  state="rrrryrryrrrryrry"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="19" state="rrrrGGGgrrrrGGGg" name="EW_through"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="A0" type="dead_end" x="0.00" y="-300.00" incLanes="A1A0_0 A1A0_1" intLanes="" shape="0.00,-300.00 -6.40,-300.00 0.00,-300.00"/>
    <junction id="A1" type="traffic_light" x="0.00" y="0.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 L1A1_0 L1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_17_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_19_0" shape="-6.40,10.40 6.40,10.40 6.84,8.18 7.40,7.40 8.18,6.84 9.18,6.51 10.40,6.40 10.40,-6.40 8.18,-6.84 7.40,-7.40 6.84,-8.18 6.51,-9.18 6.40,-10.40 -6.40,-10.40 -6.84,-8.18 -7.40,-7.40 -8.18,-6.84 -9.18,-6.51 -10.40,-6.40 -10.40,6.40 -8.18,6.84 -7.40,7.40 -6.84,8.18 -6.51,9.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A2" type="traffic_light" x="0.00" y="300.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 L2A2_0 L2A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_16_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_17_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_18_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_19_0" shape="-6.40,310.40 6.40,310.40 6.84,308.18 7.40,307.40 8.18,306.84 9.18,306.51 10.40,306.40 10.40,293.60 8.18,293.16 7.40,292.60 6.84,291.82 6.51,290.82 6.40,289.60 -6.40,289.60 -6.84,291.82 -7.40,292.60 -8.18,293.16 -9.18,293.49 -10.40,293.60 -10.40,306.40 -8.18,306.84 -7.40,307.40 -6.84,308.18 -6.51,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A3" type="dead_end" x="0.00" y="600.00" incLanes="A2A3_0 A2A3_1" intLanes="" shape="0.00,600.00 6.40,600.00 0.00,600.00"/>
    <junction id="B0" type="dead_end" x="300.00" y="-300.00" incLanes="B1B0_0 B1B0_1" intLanes="" shape="300.00,-300.00 293.60,-300.00 300.00,-300.00"/>
    <junction id="B1" type="traffic_light" x="300.00" y="0.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="293.60,10.40 306.40,10.40 306.84,8.18 307.40,7.40 308.18,6.84 309.18,6.51 310.40,6.40 310.40,-6.40 308.18,-6.84 307.40,-7.40 306.84,-8.18 306.51,-9.18 306.40,-10.40 293.60,-10.40 293.16,-8.18 292.60,-7.40 291.82,-6.84 290.82,-6.51 289.60,-6.40 289.60,6.40 291.82,6.84 292.60,7.40 293.16,8.18 293.49,9.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="300.00" y="300.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="293.60,310.40 306.40,310.40 306.84,308.18 307.40,307.40 308.18,306.84 309.18,306.51 310.40,306.40 310.40,293.60 308.18,293.16 307.40,292.60 306.84,291.82 306.51,290.82 306.40,289.60 293.60,289.60 293.16,291.82 292.60,292.60 291.82,293.16 290.82,293.49 289.60,293.60 289.60,306.40 291.82,306.84 292.60,307.40 293.16,308.18 293.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B3" type="dead_end" x="300.00" y="600.00" incLanes="B2B3_0 B2B3_1" intLanes="" shape="300.00,600.00 306.40,600.00 300.00,600.00"/>
    <junction id="C0" type="dead_end" x="600.00" y="-300.00" incLanes="C1C0_0 C1C0_1" intLanes="" shape="600.00,-300.00 593.60,-300.00 600.00,-300.00"/>
    <junction id="C1" type="traffic_light" x="600.00" y="0.00" incLanes="C2C1_0 C2C1_1 R1C1_0 R1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="593.60,10.40 606.40,10.40 606.84,8.18 607.40,7.40 608.18,6.84 609.18,6.51 610.40,6.40 610.40,-6.40 608.18,-6.84 607.40,-7.40 606.84,-8.18 606.51,-9.18 606.40,-10.40 593.60,-10.40 593.16,-8.18 592.60,-7.40 591.82,-6.84 590.82,-6.51 589.60,-6.40 589.60,6.40 591.82,6.84 592.60,7.40 593.16,8.18 593.49,9.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="600.00" y="300.00" incLanes="C3C2_0 C3C2_1 R2C2_0 R2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="593.60,310.40 606.40,310.40 606.84,308.18 607.40,307.40 608.18,306.84 609.18,306.51 610.40,306.40 610.40,293.60 608.18,293.16 607.40,292.60 606.84,291.82 606.51,290.82 606.40,289.60 593.60,289.60 593.16,291.82 592.60,292.60 591.82,293.16 590.82,293.49 589.60,293.60 589.60,306.40 591.82,306.84 592.60,307.40 593.16,308.18 593.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C3" type="dead_end" x="600.00" y="600.00" incLanes="C2C3_0 C2C3_1" intLanes="" shape="600.00,600.00 606.40,600.00 600.00,600.00"/>
    <junction id="L1" type="dead_end" x="-300.00" y="0.00" incLanes="A1L1_0 A1L1_1" intLanes="" shape="-300.00,0.00 -300.00,6.40 -300.00,0.00"/>
    <junction id="L2" type="dead_end" x="-300.00" y="300.00" incLanes="A2L2_0 A2L2_1" intLanes="" shape="-300.00,300.00 -300.00,306.40 -300.00,300.00"/>
    <junction id="R1" type="dead_end" x="900.00" y="0.00" incLanes="C1R1_0 C1R1_1" intLanes="" shape="900.00,0.00 900.00,-6.40 900.00,0.00"/>
    <junction id="R2" type="dead_end" x="900.00" y="300.00" incLanes="C2R2_0 C2R2_1" intLanes="" shape="900.00,300.00 900.00,293.60 900.00,300.00"/>

    <junction id=":A1_16_0" type="internal" x="-0.89" y="5.44" incLanes=":A1_3_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="5.44" y="0.89" incLanes=":A1_7_0 L1A1_0 L1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1"/>
    <junction id=":A1_18_0" type="internal" x="0.89" y="-5.44" incLanes=":A1_11_0 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_19_0" type="internal" x="-5.44" y="-0.89" incLanes=":A1_15_0 B1A1_0 B1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0"/>
    <junction id=":A2_16_0" type="internal" x="-0.89" y="305.44" incLanes=":A2_3_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_17_0" type="internal" x="5.44" y="300.89" incLanes=":A2_7_0 L2A2_0 L2A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_9_0 :A2_9_1 :A2_11_0 :A2_12_0 :A2_13_0 :A2_13_1"/>
    <junction id=":A2_18_0" type="internal" x="0.89" y="294.56" incLanes=":A2_11_0 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_19_0" type="internal" x="-5.44" y="299.11" incLanes=":A2_15_0 B2A2_0 B2A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_9_0 :A2_9_1 :A2_11_0"/>
    <junction id=":B1_16_0" type="internal" x="299.11" y="5.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="305.44" y="0.89" incLanes=":B1_7_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="300.89" y="-5.44" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="294.56" y="-0.89" incLanes=":B1_15_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="299.11" y="305.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="305.44" y="300.89" incLanes=":B2_7_0 A2B2_0 A2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="300.89" y="294.56" incLanes=":B2_11_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="294.56" y="299.11" incLanes=":B2_15_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":C1_16_0" type="internal" x="599.11" y="5.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="605.44" y="0.89" incLanes=":C1_7_0 B1C1_0 B1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="600.89" y="-5.44" incLanes=":C1_11_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="594.56" y="-0.89" incLanes=":C1_15_0 R1C1_0 R1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="599.11" y="305.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="605.44" y="300.89" incLanes=":C2_7_0 B2C2_0 B2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="600.89" y="294.56" incLanes=":C2_11_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="594.56" y="299.11" incLanes=":C2_15_0 R2C2_0 R2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="A0A1" to="A1L1" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="O"/>
    <connection from="A1A2" to="A2L2" fromLane="1" toLane="1" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1L1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2L2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1L1" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1L1" fromLane="1" toLane="1" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1R1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1R1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2L2" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="B2A2" to="A2L2" fromLane="1" toLane="1" via=":A2_5_1" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2R2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2R2" fromLane="1" toLane="1" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="C0C1" to="C1R1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C2" to="C2R2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1R1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2R2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="L1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="L1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="L1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="L1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="L2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_12_0" tl="A2" linkIndex="12" dir="r" state="o"/>
    <connection from="L2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_13_0" tl="A2" linkIndex="13" dir="s" state="o"/>
    <connection from="L2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_13_1" tl="A2" linkIndex="14" dir="s" state="o"/>
    <connection from="L2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="R1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="R1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="R1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="R1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="R2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="R2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="R2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="R2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>

    <connection from=":A1_0" to="A1L1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1L1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1L1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1L1" fromLane="0" toLane="1" via=":A1_18_0" dir="l" state="m"/>
    <connection from=":A1_18" to="A1L1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_0" to="A2L2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="1" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2L2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2L2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2L2" fromLane="0" toLane="1" via=":A2_18_0" dir="l" state="m"/>
    <connection from=":A2_18" to="A2L2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_15" to="A2A3" fromLane="0" toLane="1" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1R1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1R1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1R1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1R1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1R1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2R2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2R2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2R2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2R2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2R2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
