<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T22:50:53.952054+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.length value="150"/>
        <grid.x-number value="2"/>
        <grid.y-number value="2"/>
        <grid.attach-length value="150"/>
    </grid_network>

    <output>
        <output-file value="stl.net.xml"/>
    </output>

    <processing>
        <turn-lanes value="1"/>
        <turn-lanes.length value="24"/>
    </processing>

    <building_defaults>
        <default.lanenumber value="3"/>
        <default.junctions.type value="traffic_light"/>
    </building_defaults>

    <tls_building>
        <tls.cycle.time value="60"/>
    </tls_building>

    <random_number>
        <seed value="1"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,450.00,450.00" origBoundary="0.00,0.00,450.00,450.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="140.40,165.20 140.05,162.75 139.00,161.00 137.25,159.95 134.80,159.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="30.40" shape="140.40,165.20 140.40,134.80"/>
        <lane id=":A0_1_1" index="1" speed="13.89" length="30.40" shape="143.60,165.20 143.60,134.80"/>
        <lane id=":A0_1_2" index="2" speed="13.89" length="30.40" shape="146.80,165.20 146.80,134.80"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="10.88" length="6.03" shape="150.00,165.20 150.71,159.22"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="3.65" length="1.44" shape="150.00,165.20 150.80,164.00"/>
    </edge>
    <edge id=":A0_24" function="internal">
        <lane id=":A0_24_0" index="0" speed="10.88" length="21.12" shape="150.71,159.22 150.95,157.15 153.80,151.40 158.55,147.95 165.20,146.80"/>
    </edge>
    <edge id=":A0_25" function="internal">
        <lane id=":A0_25_0" index="0" speed="3.65" length="3.23" shape="150.80,164.00 151.60,163.60 152.40,164.00 153.20,165.20"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="6.51" length="9.03" shape="165.20,159.60 162.75,159.95 161.00,161.00 159.95,162.75 159.60,165.20"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="13.89" length="30.40" shape="165.20,159.60 134.80,159.60"/>
        <lane id=":A0_7_1" index="1" speed="13.89" length="30.40" shape="165.20,156.40 134.80,156.40"/>
        <lane id=":A0_7_2" index="2" speed="13.89" length="30.40" shape="165.20,153.20 134.80,153.20"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="10.88" length="6.03" shape="165.20,150.00 159.22,149.29"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="3.65" length="1.44" shape="165.20,150.00 164.00,149.20"/>
    </edge>
    <edge id=":A0_26" function="internal">
        <lane id=":A0_26_0" index="0" speed="10.88" length="21.12" shape="159.22,149.29 157.15,149.05 151.40,146.20 147.95,141.45 146.80,134.80"/>
    </edge>
    <edge id=":A0_27" function="internal">
        <lane id=":A0_27_0" index="0" speed="3.65" length="3.23" shape="164.00,149.20 163.60,148.40 164.00,147.60 165.20,146.80"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="6.51" length="9.03" shape="159.60,134.80 159.95,137.25 161.00,139.00 162.75,140.05 165.20,140.40"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="13.89" length="30.40" shape="159.60,134.80 159.60,165.20"/>
        <lane id=":A0_13_1" index="1" speed="13.89" length="30.40" shape="156.40,134.80 156.40,165.20"/>
        <lane id=":A0_13_2" index="2" speed="13.89" length="30.40" shape="153.20,134.80 153.20,165.20"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="10.88" length="6.03" shape="150.00,134.80 149.29,140.78"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" speed="3.65" length="1.44" shape="150.00,134.80 149.20,136.00"/>
    </edge>
    <edge id=":A0_28" function="internal">
        <lane id=":A0_28_0" index="0" speed="10.88" length="21.12" shape="149.29,140.78 149.05,142.85 146.20,148.60 141.45,152.05 134.80,153.20"/>
    </edge>
    <edge id=":A0_29" function="internal">
        <lane id=":A0_29_0" index="0" speed="3.65" length="3.23" shape="149.20,136.00 148.40,136.40 147.60,136.00 146.80,134.80"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="6.51" length="9.03" shape="134.80,140.40 137.25,140.05 139.00,139.00 140.05,137.25 140.40,134.80"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="13.89" length="30.40" shape="134.80,140.40 165.20,140.40"/>
        <lane id=":A0_19_1" index="1" speed="13.89" length="30.40" shape="134.80,143.60 165.20,143.60"/>
        <lane id=":A0_19_2" index="2" speed="13.89" length="30.40" shape="134.80,146.80 165.20,146.80"/>
    </edge>
    <edge id=":A0_22" function="internal">
        <lane id=":A0_22_0" index="0" speed="10.88" length="6.03" shape="134.80,150.00 140.78,150.71"/>
    </edge>
    <edge id=":A0_23" function="internal">
        <lane id=":A0_23_0" index="0" speed="3.65" length="1.44" shape="134.80,150.00 136.00,150.80"/>
    </edge>
    <edge id=":A0_30" function="internal">
        <lane id=":A0_30_0" index="0" speed="10.88" length="21.12" shape="140.78,150.71 142.85,150.95 148.60,153.80 152.05,158.55 153.20,165.20"/>
    </edge>
    <edge id=":A0_31" function="internal">
        <lane id=":A0_31_0" index="0" speed="3.65" length="3.23" shape="136.00,150.80 136.40,151.60 136.00,152.40 134.80,153.20"/>
    </edge>
    <edge id=":A0A1.126.00_0" function="internal">
        <lane id=":A0A1.126.00_0_0" index="0" speed="13.89" length="8.20" shape="159.60,272.00 159.60,280.00"/>
        <lane id=":A0A1.126.00_0_1" index="1" speed="13.89" length="8.20" shape="156.40,272.00 156.40,280.00"/>
        <lane id=":A0A1.126.00_0_2" index="2" speed="13.89" length="8.20" shape="153.20,272.00 153.20,280.00"/>
        <lane id=":A0A1.126.00_0_3" index="3" speed="13.89" length="8.20" shape="153.20,272.00 152.70,274.46 151.60,276.00 150.50,277.54 150.00,280.00"/>
    </edge>
    <edge id=":A0B0.126.00_0" function="internal">
        <lane id=":A0B0.126.00_0_0" index="0" speed="13.89" length="8.20" shape="272.00,140.40 280.00,140.40"/>
        <lane id=":A0B0.126.00_0_1" index="1" speed="13.89" length="8.20" shape="272.00,143.60 280.00,143.60"/>
        <lane id=":A0B0.126.00_0_2" index="2" speed="13.89" length="8.20" shape="272.00,146.80 280.00,146.80"/>
        <lane id=":A0B0.126.00_0_3" index="3" speed="13.89" length="8.20" shape="272.00,146.80 274.46,147.30 276.00,148.40 277.54,149.50 280.00,150.00"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="140.40,315.20 140.05,312.75 139.00,311.00 137.25,309.95 134.80,309.60"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="30.40" shape="140.40,315.20 140.40,284.80"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="30.40" shape="143.60,315.20 143.60,284.80"/>
        <lane id=":A1_1_2" index="2" speed="13.89" length="30.40" shape="146.80,315.20 146.80,284.80"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="10.88" length="6.03" shape="150.00,315.20 150.71,309.22"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="3.65" length="1.44" shape="150.00,315.20 150.80,314.00"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="10.88" length="21.12" shape="150.71,309.22 150.95,307.15 153.80,301.40 158.55,297.95 165.20,296.80"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="3.65" length="3.23" shape="150.80,314.00 151.60,313.60 152.40,314.00 153.20,315.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="165.20,309.60 162.75,309.95 161.00,311.00 159.95,312.75 159.60,315.20"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="30.40" shape="165.20,309.60 134.80,309.60"/>
        <lane id=":A1_7_1" index="1" speed="13.89" length="30.40" shape="165.20,306.40 134.80,306.40"/>
        <lane id=":A1_7_2" index="2" speed="13.89" length="30.40" shape="165.20,303.20 134.80,303.20"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="10.88" length="6.03" shape="165.20,300.00 159.22,299.29"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="3.65" length="1.44" shape="165.20,300.00 164.00,299.20"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" speed="10.88" length="21.12" shape="159.22,299.29 157.15,299.05 151.40,296.20 147.95,291.45 146.80,284.80"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="3.65" length="3.23" shape="164.00,299.20 163.60,298.40 164.00,297.60 165.20,296.80"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="159.60,284.80 159.95,287.25 161.00,289.00 162.75,290.05 165.20,290.40"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="30.40" shape="159.60,284.80 159.60,315.20"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="30.40" shape="156.40,284.80 156.40,315.20"/>
        <lane id=":A1_13_2" index="2" speed="13.89" length="30.40" shape="153.20,284.80 153.20,315.20"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="10.88" length="6.03" shape="150.00,284.80 149.29,290.78"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="3.65" length="1.44" shape="150.00,284.80 149.20,286.00"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" speed="10.88" length="21.12" shape="149.29,290.78 149.05,292.85 146.20,298.60 141.45,302.05 134.80,303.20"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" speed="3.65" length="3.23" shape="149.20,286.00 148.40,286.40 147.60,286.00 146.80,284.80"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="6.51" length="9.03" shape="134.80,290.40 137.25,290.05 139.00,289.00 140.05,287.25 140.40,284.80"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="13.89" length="30.40" shape="134.80,290.40 165.20,290.40"/>
        <lane id=":A1_19_1" index="1" speed="13.89" length="30.40" shape="134.80,293.60 165.20,293.60"/>
        <lane id=":A1_19_2" index="2" speed="13.89" length="30.40" shape="134.80,296.80 165.20,296.80"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="10.88" length="6.03" shape="134.80,300.00 140.78,300.71"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="3.65" length="1.44" shape="134.80,300.00 136.00,300.80"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" speed="10.88" length="21.12" shape="140.78,300.71 142.85,300.95 148.60,303.80 152.05,308.55 153.20,315.20"/>
    </edge>
    <edge id=":A1_31" function="internal">
        <lane id=":A1_31_0" index="0" speed="3.65" length="3.23" shape="136.00,300.80 136.40,301.60 136.00,302.40 134.80,303.20"/>
    </edge>
    <edge id=":A1A0.126.00_0" function="internal">
        <lane id=":A1A0.126.00_0_0" index="0" speed="13.89" length="8.20" shape="140.40,178.00 140.40,170.00"/>
        <lane id=":A1A0.126.00_0_1" index="1" speed="13.89" length="8.20" shape="143.60,178.00 143.60,170.00"/>
        <lane id=":A1A0.126.00_0_2" index="2" speed="13.89" length="8.20" shape="146.80,178.00 146.80,170.00"/>
        <lane id=":A1A0.126.00_0_3" index="3" speed="13.89" length="8.20" shape="146.80,178.00 147.30,175.54 148.40,174.00 149.50,172.46 150.00,170.00"/>
    </edge>
    <edge id=":A1B1.126.00_0" function="internal">
        <lane id=":A1B1.126.00_0_0" index="0" speed="13.89" length="8.20" shape="272.00,290.40 280.00,290.40"/>
        <lane id=":A1B1.126.00_0_1" index="1" speed="13.89" length="8.20" shape="272.00,293.60 280.00,293.60"/>
        <lane id=":A1B1.126.00_0_2" index="2" speed="13.89" length="8.20" shape="272.00,296.80 280.00,296.80"/>
        <lane id=":A1B1.126.00_0_3" index="3" speed="13.89" length="8.20" shape="272.00,296.80 274.46,297.30 276.00,298.40 277.54,299.50 280.00,300.00"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="290.40,165.20 290.05,162.75 289.00,161.00 287.25,159.95 284.80,159.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="30.40" shape="290.40,165.20 290.40,134.80"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="30.40" shape="293.60,165.20 293.60,134.80"/>
        <lane id=":B0_1_2" index="2" speed="13.89" length="30.40" shape="296.80,165.20 296.80,134.80"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="10.88" length="6.03" shape="300.00,165.20 300.71,159.22"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="3.65" length="1.44" shape="300.00,165.20 300.80,164.00"/>
    </edge>
    <edge id=":B0_24" function="internal">
        <lane id=":B0_24_0" index="0" speed="10.88" length="21.12" shape="300.71,159.22 300.95,157.15 303.80,151.40 308.55,147.95 315.20,146.80"/>
    </edge>
    <edge id=":B0_25" function="internal">
        <lane id=":B0_25_0" index="0" speed="3.65" length="3.23" shape="300.80,164.00 301.60,163.60 302.40,164.00 303.20,165.20"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="6.51" length="9.03" shape="315.20,159.60 312.75,159.95 311.00,161.00 309.95,162.75 309.60,165.20"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="13.89" length="30.40" shape="315.20,159.60 284.80,159.60"/>
        <lane id=":B0_7_1" index="1" speed="13.89" length="30.40" shape="315.20,156.40 284.80,156.40"/>
        <lane id=":B0_7_2" index="2" speed="13.89" length="30.40" shape="315.20,153.20 284.80,153.20"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="10.88" length="6.03" shape="315.20,150.00 309.22,149.29"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="3.65" length="1.44" shape="315.20,150.00 314.00,149.20"/>
    </edge>
    <edge id=":B0_26" function="internal">
        <lane id=":B0_26_0" index="0" speed="10.88" length="21.12" shape="309.22,149.29 307.15,149.05 301.40,146.20 297.95,141.45 296.80,134.80"/>
    </edge>
    <edge id=":B0_27" function="internal">
        <lane id=":B0_27_0" index="0" speed="3.65" length="3.23" shape="314.00,149.20 313.60,148.40 314.00,147.60 315.20,146.80"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="6.51" length="9.03" shape="309.60,134.80 309.95,137.25 311.00,139.00 312.75,140.05 315.20,140.40"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="13.89" length="30.40" shape="309.60,134.80 309.60,165.20"/>
        <lane id=":B0_13_1" index="1" speed="13.89" length="30.40" shape="306.40,134.80 306.40,165.20"/>
        <lane id=":B0_13_2" index="2" speed="13.89" length="30.40" shape="303.20,134.80 303.20,165.20"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="10.88" length="6.03" shape="300.00,134.80 299.29,140.78"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="3.65" length="1.44" shape="300.00,134.80 299.20,136.00"/>
    </edge>
    <edge id=":B0_28" function="internal">
        <lane id=":B0_28_0" index="0" speed="10.88" length="21.12" shape="299.29,140.78 299.05,142.85 296.20,148.60 291.45,152.05 284.80,153.20"/>
    </edge>
    <edge id=":B0_29" function="internal">
        <lane id=":B0_29_0" index="0" speed="3.65" length="3.23" shape="299.20,136.00 298.40,136.40 297.60,136.00 296.80,134.80"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="6.51" length="9.03" shape="284.80,140.40 287.25,140.05 289.00,139.00 290.05,137.25 290.40,134.80"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" speed="13.89" length="30.40" shape="284.80,140.40 315.20,140.40"/>
        <lane id=":B0_19_1" index="1" speed="13.89" length="30.40" shape="284.80,143.60 315.20,143.60"/>
        <lane id=":B0_19_2" index="2" speed="13.89" length="30.40" shape="284.80,146.80 315.20,146.80"/>
    </edge>
    <edge id=":B0_22" function="internal">
        <lane id=":B0_22_0" index="0" speed="10.88" length="6.03" shape="284.80,150.00 290.78,150.71"/>
    </edge>
    <edge id=":B0_23" function="internal">
        <lane id=":B0_23_0" index="0" speed="3.65" length="1.44" shape="284.80,150.00 286.00,150.80"/>
    </edge>
    <edge id=":B0_30" function="internal">
        <lane id=":B0_30_0" index="0" speed="10.88" length="21.12" shape="290.78,150.71 292.85,150.95 298.60,153.80 302.05,158.55 303.20,165.20"/>
    </edge>
    <edge id=":B0_31" function="internal">
        <lane id=":B0_31_0" index="0" speed="3.65" length="3.23" shape="286.00,150.80 286.40,151.60 286.00,152.40 284.80,153.20"/>
    </edge>
    <edge id=":B0A0.126.00_0" function="internal">
        <lane id=":B0A0.126.00_0_0" index="0" speed="13.89" length="8.20" shape="178.00,159.60 170.00,159.60"/>
        <lane id=":B0A0.126.00_0_1" index="1" speed="13.89" length="8.20" shape="178.00,156.40 170.00,156.40"/>
        <lane id=":B0A0.126.00_0_2" index="2" speed="13.89" length="8.20" shape="178.00,153.20 170.00,153.20"/>
        <lane id=":B0A0.126.00_0_3" index="3" speed="13.89" length="8.20" shape="178.00,153.20 175.54,152.70 174.00,151.60 172.46,150.50 170.00,150.00"/>
    </edge>
    <edge id=":B0B1.126.00_0" function="internal">
        <lane id=":B0B1.126.00_0_0" index="0" speed="13.89" length="8.20" shape="309.60,272.00 309.60,280.00"/>
        <lane id=":B0B1.126.00_0_1" index="1" speed="13.89" length="8.20" shape="306.40,272.00 306.40,280.00"/>
        <lane id=":B0B1.126.00_0_2" index="2" speed="13.89" length="8.20" shape="303.20,272.00 303.20,280.00"/>
        <lane id=":B0B1.126.00_0_3" index="3" speed="13.89" length="8.20" shape="303.20,272.00 302.70,274.46 301.60,276.00 300.50,277.54 300.00,280.00"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="290.40,315.20 290.05,312.75 289.00,311.00 287.25,309.95 284.80,309.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="30.40" shape="290.40,315.20 290.40,284.80"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="30.40" shape="293.60,315.20 293.60,284.80"/>
        <lane id=":B1_1_2" index="2" speed="13.89" length="30.40" shape="296.80,315.20 296.80,284.80"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="10.88" length="6.03" shape="300.00,315.20 300.71,309.22"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="3.65" length="1.44" shape="300.00,315.20 300.80,314.00"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" speed="10.88" length="21.12" shape="300.71,309.22 300.95,307.15 303.80,301.40 308.55,297.95 315.20,296.80"/>
    </edge>
    <edge id=":B1_25" function="internal">
        <lane id=":B1_25_0" index="0" speed="3.65" length="3.23" shape="300.80,314.00 301.60,313.60 302.40,314.00 303.20,315.20"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.51" length="9.03" shape="315.20,309.60 312.75,309.95 311.00,311.00 309.95,312.75 309.60,315.20"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="30.40" shape="315.20,309.60 284.80,309.60"/>
        <lane id=":B1_7_1" index="1" speed="13.89" length="30.40" shape="315.20,306.40 284.80,306.40"/>
        <lane id=":B1_7_2" index="2" speed="13.89" length="30.40" shape="315.20,303.20 284.80,303.20"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="10.88" length="6.03" shape="315.20,300.00 309.22,299.29"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="3.65" length="1.44" shape="315.20,300.00 314.00,299.20"/>
    </edge>
    <edge id=":B1_26" function="internal">
        <lane id=":B1_26_0" index="0" speed="10.88" length="21.12" shape="309.22,299.29 307.15,299.05 301.40,296.20 297.95,291.45 296.80,284.80"/>
    </edge>
    <edge id=":B1_27" function="internal">
        <lane id=":B1_27_0" index="0" speed="3.65" length="3.23" shape="314.00,299.20 313.60,298.40 314.00,297.60 315.20,296.80"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="309.60,284.80 309.95,287.25 311.00,289.00 312.75,290.05 315.20,290.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="30.40" shape="309.60,284.80 309.60,315.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="30.40" shape="306.40,284.80 306.40,315.20"/>
        <lane id=":B1_13_2" index="2" speed="13.89" length="30.40" shape="303.20,284.80 303.20,315.20"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="10.88" length="6.03" shape="300.00,284.80 299.29,290.78"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="3.65" length="1.44" shape="300.00,284.80 299.20,286.00"/>
    </edge>
    <edge id=":B1_28" function="internal">
        <lane id=":B1_28_0" index="0" speed="10.88" length="21.12" shape="299.29,290.78 299.05,292.85 296.20,298.60 291.45,302.05 284.80,303.20"/>
    </edge>
    <edge id=":B1_29" function="internal">
        <lane id=":B1_29_0" index="0" speed="3.65" length="3.23" shape="299.20,286.00 298.40,286.40 297.60,286.00 296.80,284.80"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="6.51" length="9.03" shape="284.80,290.40 287.25,290.05 289.00,289.00 290.05,287.25 290.40,284.80"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="13.89" length="30.40" shape="284.80,290.40 315.20,290.40"/>
        <lane id=":B1_19_1" index="1" speed="13.89" length="30.40" shape="284.80,293.60 315.20,293.60"/>
        <lane id=":B1_19_2" index="2" speed="13.89" length="30.40" shape="284.80,296.80 315.20,296.80"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="10.88" length="6.03" shape="284.80,300.00 290.78,300.71"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="3.65" length="1.44" shape="284.80,300.00 286.00,300.80"/>
    </edge>
    <edge id=":B1_30" function="internal">
        <lane id=":B1_30_0" index="0" speed="10.88" length="21.12" shape="290.78,300.71 292.85,300.95 298.60,303.80 302.05,308.55 303.20,315.20"/>
    </edge>
    <edge id=":B1_31" function="internal">
        <lane id=":B1_31_0" index="0" speed="3.65" length="3.23" shape="286.00,300.80 286.40,301.60 286.00,302.40 284.80,303.20"/>
    </edge>
    <edge id=":B1A1.126.00_0" function="internal">
        <lane id=":B1A1.126.00_0_0" index="0" speed="13.89" length="8.20" shape="178.00,309.60 170.00,309.60"/>
        <lane id=":B1A1.126.00_0_1" index="1" speed="13.89" length="8.20" shape="178.00,306.40 170.00,306.40"/>
        <lane id=":B1A1.126.00_0_2" index="2" speed="13.89" length="8.20" shape="178.00,303.20 170.00,303.20"/>
        <lane id=":B1A1.126.00_0_3" index="3" speed="13.89" length="8.20" shape="178.00,303.20 175.54,302.70 174.00,301.60 172.46,300.50 170.00,300.00"/>
    </edge>
    <edge id=":B1B0.126.00_0" function="internal">
        <lane id=":B1B0.126.00_0_0" index="0" speed="13.89" length="8.20" shape="290.40,178.00 290.40,170.00"/>
        <lane id=":B1B0.126.00_0_1" index="1" speed="13.89" length="8.20" shape="293.60,178.00 293.60,170.00"/>
        <lane id=":B1B0.126.00_0_2" index="2" speed="13.89" length="8.20" shape="296.80,178.00 296.80,170.00"/>
        <lane id=":B1B0.126.00_0_3" index="3" speed="13.89" length="8.20" shape="296.80,178.00 297.30,175.54 298.40,174.00 299.50,172.46 300.00,170.00"/>
    </edge>
    <edge id=":bottom0_0" function="internal">
        <lane id=":bottom0_0_0" index="0" speed="4.72" length="9.35" shape="146.80,0.00 148.40,-2.40 150.00,-3.20 151.60,-2.40 153.20,0.00"/>
    </edge>
    <edge id=":bottom0A0.126.00_0" function="internal">
        <lane id=":bottom0A0.126.00_0_0" index="0" speed="13.89" length="8.20" shape="159.60,122.00 159.60,130.00"/>
        <lane id=":bottom0A0.126.00_0_1" index="1" speed="13.89" length="8.20" shape="156.40,122.00 156.40,130.00"/>
        <lane id=":bottom0A0.126.00_0_2" index="2" speed="13.89" length="8.20" shape="153.20,122.00 153.20,130.00"/>
        <lane id=":bottom0A0.126.00_0_3" index="3" speed="13.89" length="8.20" shape="153.20,122.00 152.70,124.46 151.60,126.00 150.50,127.54 150.00,130.00"/>
    </edge>
    <edge id=":bottom1_0" function="internal">
        <lane id=":bottom1_0_0" index="0" speed="4.72" length="9.35" shape="296.80,0.00 298.40,-2.40 300.00,-3.20 301.60,-2.40 303.20,0.00"/>
    </edge>
    <edge id=":bottom1B0.126.00_0" function="internal">
        <lane id=":bottom1B0.126.00_0_0" index="0" speed="13.89" length="8.20" shape="309.60,122.00 309.60,130.00"/>
        <lane id=":bottom1B0.126.00_0_1" index="1" speed="13.89" length="8.20" shape="306.40,122.00 306.40,130.00"/>
        <lane id=":bottom1B0.126.00_0_2" index="2" speed="13.89" length="8.20" shape="303.20,122.00 303.20,130.00"/>
        <lane id=":bottom1B0.126.00_0_3" index="3" speed="13.89" length="8.20" shape="303.20,122.00 302.70,124.46 301.60,126.00 300.50,127.54 300.00,130.00"/>
    </edge>
    <edge id=":left0_0" function="internal">
        <lane id=":left0_0_0" index="0" speed="4.72" length="9.35" shape="0.00,153.20 -2.40,151.60 -3.20,150.00 -2.40,148.40 0.00,146.80"/>
    </edge>
    <edge id=":left0A0.126.00_0" function="internal">
        <lane id=":left0A0.126.00_0_0" index="0" speed="13.89" length="8.20" shape="122.00,140.40 130.00,140.40"/>
        <lane id=":left0A0.126.00_0_1" index="1" speed="13.89" length="8.20" shape="122.00,143.60 130.00,143.60"/>
        <lane id=":left0A0.126.00_0_2" index="2" speed="13.89" length="8.20" shape="122.00,146.80 130.00,146.80"/>
        <lane id=":left0A0.126.00_0_3" index="3" speed="13.89" length="8.20" shape="122.00,146.80 124.46,147.30 126.00,148.40 127.54,149.50 130.00,150.00"/>
    </edge>
    <edge id=":left1_0" function="internal">
        <lane id=":left1_0_0" index="0" speed="4.72" length="9.35" shape="0.00,303.20 -2.40,301.60 -3.20,300.00 -2.40,298.40 0.00,296.80"/>
    </edge>
    <edge id=":left1A1.126.00_0" function="internal">
        <lane id=":left1A1.126.00_0_0" index="0" speed="13.89" length="8.20" shape="122.00,290.40 130.00,290.40"/>
        <lane id=":left1A1.126.00_0_1" index="1" speed="13.89" length="8.20" shape="122.00,293.60 130.00,293.60"/>
        <lane id=":left1A1.126.00_0_2" index="2" speed="13.89" length="8.20" shape="122.00,296.80 130.00,296.80"/>
        <lane id=":left1A1.126.00_0_3" index="3" speed="13.89" length="8.20" shape="122.00,296.80 124.46,297.30 126.00,298.40 127.54,299.50 130.00,300.00"/>
    </edge>
    <edge id=":right0_0" function="internal">
        <lane id=":right0_0_0" index="0" speed="4.72" length="9.35" shape="450.00,146.80 452.40,148.40 453.20,150.00 452.40,151.60 450.00,153.20"/>
    </edge>
    <edge id=":right0B0.126.00_0" function="internal">
        <lane id=":right0B0.126.00_0_0" index="0" speed="13.89" length="8.20" shape="328.00,159.60 320.00,159.60"/>
        <lane id=":right0B0.126.00_0_1" index="1" speed="13.89" length="8.20" shape="328.00,156.40 320.00,156.40"/>
        <lane id=":right0B0.126.00_0_2" index="2" speed="13.89" length="8.20" shape="328.00,153.20 320.00,153.20"/>
        <lane id=":right0B0.126.00_0_3" index="3" speed="13.89" length="8.20" shape="328.00,153.20 325.54,152.70 324.00,151.60 322.46,150.50 320.00,150.00"/>
    </edge>
    <edge id=":right1_0" function="internal">
        <lane id=":right1_0_0" index="0" speed="4.72" length="9.35" shape="450.00,296.80 452.40,298.40 453.20,300.00 452.40,301.60 450.00,303.20"/>
    </edge>
    <edge id=":right1B1.126.00_0" function="internal">
        <lane id=":right1B1.126.00_0_0" index="0" speed="13.89" length="8.20" shape="328.00,309.60 320.00,309.60"/>
        <lane id=":right1B1.126.00_0_1" index="1" speed="13.89" length="8.20" shape="328.00,306.40 320.00,306.40"/>
        <lane id=":right1B1.126.00_0_2" index="2" speed="13.89" length="8.20" shape="328.00,303.20 320.00,303.20"/>
        <lane id=":right1B1.126.00_0_3" index="3" speed="13.89" length="8.20" shape="328.00,303.20 325.54,302.70 324.00,301.60 322.46,300.50 320.00,300.00"/>
    </edge>
    <edge id=":top0_0" function="internal">
        <lane id=":top0_0_0" index="0" speed="4.72" length="9.35" shape="153.20,450.00 151.60,452.40 150.00,453.20 148.40,452.40 146.80,450.00"/>
    </edge>
    <edge id=":top0A1.126.00_0" function="internal">
        <lane id=":top0A1.126.00_0_0" index="0" speed="13.89" length="8.20" shape="140.40,328.00 140.40,320.00"/>
        <lane id=":top0A1.126.00_0_1" index="1" speed="13.89" length="8.20" shape="143.60,328.00 143.60,320.00"/>
        <lane id=":top0A1.126.00_0_2" index="2" speed="13.89" length="8.20" shape="146.80,328.00 146.80,320.00"/>
        <lane id=":top0A1.126.00_0_3" index="3" speed="13.89" length="8.20" shape="146.80,328.00 147.30,325.54 148.40,324.00 149.50,322.46 150.00,320.00"/>
    </edge>
    <edge id=":top1_0" function="internal">
        <lane id=":top1_0_0" index="0" speed="4.72" length="9.35" shape="303.20,450.00 301.60,452.40 300.00,453.20 298.40,452.40 296.80,450.00"/>
    </edge>
    <edge id=":top1B1.126.00_0" function="internal">
        <lane id=":top1B1.126.00_0_0" index="0" speed="13.89" length="8.20" shape="290.40,328.00 290.40,320.00"/>
        <lane id=":top1B1.126.00_0_1" index="1" speed="13.89" length="8.20" shape="293.60,328.00 293.60,320.00"/>
        <lane id=":top1B1.126.00_0_2" index="2" speed="13.89" length="8.20" shape="296.80,328.00 296.80,320.00"/>
        <lane id=":top1B1.126.00_0_3" index="3" speed="13.89" length="8.20" shape="296.80,328.00 297.30,325.54 298.40,324.00 299.50,322.46 300.00,320.00"/>
    </edge>

    <edge id="A0A1" from="A0" to="A0A1.126.00" priority="-1" shape="151.60,150.00 151.60,276.00">
        <lane id="A0A1_0" index="0" speed="13.89" length="106.80" shape="159.60,165.20 159.60,272.00"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="106.80" shape="156.40,165.20 156.40,272.00"/>
        <lane id="A0A1_2" index="2" speed="13.89" length="106.80" shape="153.20,165.20 153.20,272.00"/>
    </edge>
    <edge id="A0A1.126.00" from="A0A1.126.00" to="A1" priority="-1" shape="148.40,276.00 148.40,300.00">
        <lane id="A0A1.126.00_0" index="0" speed="13.89" length="4.80" shape="159.60,280.00 159.60,284.80"/>
        <lane id="A0A1.126.00_1" index="1" speed="13.89" length="4.80" shape="156.40,280.00 156.40,284.80"/>
        <lane id="A0A1.126.00_2" index="2" speed="13.89" length="4.80" shape="153.20,280.00 153.20,284.80"/>
        <lane id="A0A1.126.00_3" index="3" speed="13.89" length="4.80" shape="150.00,280.00 150.00,284.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="A0B0.126.00" priority="-1" shape="150.00,148.40 276.00,148.40">
        <lane id="A0B0_0" index="0" speed="13.89" length="106.80" shape="165.20,140.40 272.00,140.40"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="106.80" shape="165.20,143.60 272.00,143.60"/>
        <lane id="A0B0_2" index="2" speed="13.89" length="106.80" shape="165.20,146.80 272.00,146.80"/>
    </edge>
    <edge id="A0B0.126.00" from="A0B0.126.00" to="B0" priority="-1" shape="276.00,151.60 300.00,151.60">
        <lane id="A0B0.126.00_0" index="0" speed="13.89" length="4.80" shape="280.00,140.40 284.80,140.40"/>
        <lane id="A0B0.126.00_1" index="1" speed="13.89" length="4.80" shape="280.00,143.60 284.80,143.60"/>
        <lane id="A0B0.126.00_2" index="2" speed="13.89" length="4.80" shape="280.00,146.80 284.80,146.80"/>
        <lane id="A0B0.126.00_3" index="3" speed="13.89" length="4.80" shape="280.00,150.00 284.80,150.00"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1" shape="148.40,150.00 148.40,0.00">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="134.80" shape="140.40,134.80 140.40,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="134.80" shape="143.60,134.80 143.60,0.00"/>
        <lane id="A0bottom0_2" index="2" speed="13.89" length="134.80" shape="146.80,134.80 146.80,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1" shape="150.00,151.60 0.00,151.60">
        <lane id="A0left0_0" index="0" speed="13.89" length="134.80" shape="134.80,159.60 0.00,159.60"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="134.80" shape="134.80,156.40 0.00,156.40"/>
        <lane id="A0left0_2" index="2" speed="13.89" length="134.80" shape="134.80,153.20 0.00,153.20"/>
    </edge>
    <edge id="A1A0" from="A1" to="A1A0.126.00" priority="-1" shape="148.40,300.00 148.40,174.00">
        <lane id="A1A0_0" index="0" speed="13.89" length="106.80" shape="140.40,284.80 140.40,178.00"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="106.80" shape="143.60,284.80 143.60,178.00"/>
        <lane id="A1A0_2" index="2" speed="13.89" length="106.80" shape="146.80,284.80 146.80,178.00"/>
    </edge>
    <edge id="A1A0.126.00" from="A1A0.126.00" to="A0" priority="-1" shape="151.60,174.00 151.60,150.00">
        <lane id="A1A0.126.00_0" index="0" speed="13.89" length="4.80" shape="140.40,170.00 140.40,165.20"/>
        <lane id="A1A0.126.00_1" index="1" speed="13.89" length="4.80" shape="143.60,170.00 143.60,165.20"/>
        <lane id="A1A0.126.00_2" index="2" speed="13.89" length="4.80" shape="146.80,170.00 146.80,165.20"/>
        <lane id="A1A0.126.00_3" index="3" speed="13.89" length="4.80" shape="150.00,170.00 150.00,165.20"/>
    </edge>
    <edge id="A1B1" from="A1" to="A1B1.126.00" priority="-1" shape="150.00,298.40 276.00,298.40">
        <lane id="A1B1_0" index="0" speed="13.89" length="106.80" shape="165.20,290.40 272.00,290.40"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="106.80" shape="165.20,293.60 272.00,293.60"/>
        <lane id="A1B1_2" index="2" speed="13.89" length="106.80" shape="165.20,296.80 272.00,296.80"/>
    </edge>
    <edge id="A1B1.126.00" from="A1B1.126.00" to="B1" priority="-1" shape="276.00,301.60 300.00,301.60">
        <lane id="A1B1.126.00_0" index="0" speed="13.89" length="4.80" shape="280.00,290.40 284.80,290.40"/>
        <lane id="A1B1.126.00_1" index="1" speed="13.89" length="4.80" shape="280.00,293.60 284.80,293.60"/>
        <lane id="A1B1.126.00_2" index="2" speed="13.89" length="4.80" shape="280.00,296.80 284.80,296.80"/>
        <lane id="A1B1.126.00_3" index="3" speed="13.89" length="4.80" shape="280.00,300.00 284.80,300.00"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1" shape="150.00,301.60 0.00,301.60">
        <lane id="A1left1_0" index="0" speed="13.89" length="134.80" shape="134.80,309.60 0.00,309.60"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="134.80" shape="134.80,306.40 0.00,306.40"/>
        <lane id="A1left1_2" index="2" speed="13.89" length="134.80" shape="134.80,303.20 0.00,303.20"/>
    </edge>
    <edge id="A1top0" from="A1" to="top0" priority="-1" shape="151.60,300.00 151.60,450.00">
        <lane id="A1top0_0" index="0" speed="13.89" length="134.80" shape="159.60,315.20 159.60,450.00"/>
        <lane id="A1top0_1" index="1" speed="13.89" length="134.80" shape="156.40,315.20 156.40,450.00"/>
        <lane id="A1top0_2" index="2" speed="13.89" length="134.80" shape="153.20,315.20 153.20,450.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="B0A0.126.00" priority="-1" shape="300.00,151.60 174.00,151.60">
        <lane id="B0A0_0" index="0" speed="13.89" length="106.80" shape="284.80,159.60 178.00,159.60"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="106.80" shape="284.80,156.40 178.00,156.40"/>
        <lane id="B0A0_2" index="2" speed="13.89" length="106.80" shape="284.80,153.20 178.00,153.20"/>
    </edge>
    <edge id="B0A0.126.00" from="B0A0.126.00" to="A0" priority="-1" shape="174.00,148.40 150.00,148.40">
        <lane id="B0A0.126.00_0" index="0" speed="13.89" length="4.80" shape="170.00,159.60 165.20,159.60"/>
        <lane id="B0A0.126.00_1" index="1" speed="13.89" length="4.80" shape="170.00,156.40 165.20,156.40"/>
        <lane id="B0A0.126.00_2" index="2" speed="13.89" length="4.80" shape="170.00,153.20 165.20,153.20"/>
        <lane id="B0A0.126.00_3" index="3" speed="13.89" length="4.80" shape="170.00,150.00 165.20,150.00"/>
    </edge>
    <edge id="B0B1" from="B0" to="B0B1.126.00" priority="-1" shape="301.60,150.00 301.60,276.00">
        <lane id="B0B1_0" index="0" speed="13.89" length="106.80" shape="309.60,165.20 309.60,272.00"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="106.80" shape="306.40,165.20 306.40,272.00"/>
        <lane id="B0B1_2" index="2" speed="13.89" length="106.80" shape="303.20,165.20 303.20,272.00"/>
    </edge>
    <edge id="B0B1.126.00" from="B0B1.126.00" to="B1" priority="-1" shape="298.40,276.00 298.40,300.00">
        <lane id="B0B1.126.00_0" index="0" speed="13.89" length="4.80" shape="309.60,280.00 309.60,284.80"/>
        <lane id="B0B1.126.00_1" index="1" speed="13.89" length="4.80" shape="306.40,280.00 306.40,284.80"/>
        <lane id="B0B1.126.00_2" index="2" speed="13.89" length="4.80" shape="303.20,280.00 303.20,284.80"/>
        <lane id="B0B1.126.00_3" index="3" speed="13.89" length="4.80" shape="300.00,280.00 300.00,284.80"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1" shape="298.40,150.00 298.40,0.00">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="134.80" shape="290.40,134.80 290.40,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="134.80" shape="293.60,134.80 293.60,0.00"/>
        <lane id="B0bottom1_2" index="2" speed="13.89" length="134.80" shape="296.80,134.80 296.80,0.00"/>
    </edge>
    <edge id="B0right0" from="B0" to="right0" priority="-1" shape="300.00,148.40 450.00,148.40">
        <lane id="B0right0_0" index="0" speed="13.89" length="134.80" shape="315.20,140.40 450.00,140.40"/>
        <lane id="B0right0_1" index="1" speed="13.89" length="134.80" shape="315.20,143.60 450.00,143.60"/>
        <lane id="B0right0_2" index="2" speed="13.89" length="134.80" shape="315.20,146.80 450.00,146.80"/>
    </edge>
    <edge id="B1A1" from="B1" to="B1A1.126.00" priority="-1" shape="300.00,301.60 174.00,301.60">
        <lane id="B1A1_0" index="0" speed="13.89" length="106.80" shape="284.80,309.60 178.00,309.60"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="106.80" shape="284.80,306.40 178.00,306.40"/>
        <lane id="B1A1_2" index="2" speed="13.89" length="106.80" shape="284.80,303.20 178.00,303.20"/>
    </edge>
    <edge id="B1A1.126.00" from="B1A1.126.00" to="A1" priority="-1" shape="174.00,298.40 150.00,298.40">
        <lane id="B1A1.126.00_0" index="0" speed="13.89" length="4.80" shape="170.00,309.60 165.20,309.60"/>
        <lane id="B1A1.126.00_1" index="1" speed="13.89" length="4.80" shape="170.00,306.40 165.20,306.40"/>
        <lane id="B1A1.126.00_2" index="2" speed="13.89" length="4.80" shape="170.00,303.20 165.20,303.20"/>
        <lane id="B1A1.126.00_3" index="3" speed="13.89" length="4.80" shape="170.00,300.00 165.20,300.00"/>
    </edge>
    <edge id="B1B0" from="B1" to="B1B0.126.00" priority="-1" shape="298.40,300.00 298.40,174.00">
        <lane id="B1B0_0" index="0" speed="13.89" length="106.80" shape="290.40,284.80 290.40,178.00"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="106.80" shape="293.60,284.80 293.60,178.00"/>
        <lane id="B1B0_2" index="2" speed="13.89" length="106.80" shape="296.80,284.80 296.80,178.00"/>
    </edge>
    <edge id="B1B0.126.00" from="B1B0.126.00" to="B0" priority="-1" shape="301.60,174.00 301.60,150.00">
        <lane id="B1B0.126.00_0" index="0" speed="13.89" length="4.80" shape="290.40,170.00 290.40,165.20"/>
        <lane id="B1B0.126.00_1" index="1" speed="13.89" length="4.80" shape="293.60,170.00 293.60,165.20"/>
        <lane id="B1B0.126.00_2" index="2" speed="13.89" length="4.80" shape="296.80,170.00 296.80,165.20"/>
        <lane id="B1B0.126.00_3" index="3" speed="13.89" length="4.80" shape="300.00,170.00 300.00,165.20"/>
    </edge>
    <edge id="B1right1" from="B1" to="right1" priority="-1" shape="300.00,298.40 450.00,298.40">
        <lane id="B1right1_0" index="0" speed="13.89" length="134.80" shape="315.20,290.40 450.00,290.40"/>
        <lane id="B1right1_1" index="1" speed="13.89" length="134.80" shape="315.20,293.60 450.00,293.60"/>
        <lane id="B1right1_2" index="2" speed="13.89" length="134.80" shape="315.20,296.80 450.00,296.80"/>
    </edge>
    <edge id="B1top1" from="B1" to="top1" priority="-1" shape="301.60,300.00 301.60,450.00">
        <lane id="B1top1_0" index="0" speed="13.89" length="134.80" shape="309.60,315.20 309.60,450.00"/>
        <lane id="B1top1_1" index="1" speed="13.89" length="134.80" shape="306.40,315.20 306.40,450.00"/>
        <lane id="B1top1_2" index="2" speed="13.89" length="134.80" shape="303.20,315.20 303.20,450.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="bottom0A0.126.00" priority="-1" shape="151.60,0.00 151.60,126.00">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="122.00" shape="159.60,0.00 159.60,122.00"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="122.00" shape="156.40,0.00 156.40,122.00"/>
        <lane id="bottom0A0_2" index="2" speed="13.89" length="122.00" shape="153.20,0.00 153.20,122.00"/>
    </edge>
    <edge id="bottom0A0.126.00" from="bottom0A0.126.00" to="A0" priority="-1" shape="148.40,126.00 148.40,150.00">
        <lane id="bottom0A0.126.00_0" index="0" speed="13.89" length="4.80" shape="159.60,130.00 159.60,134.80"/>
        <lane id="bottom0A0.126.00_1" index="1" speed="13.89" length="4.80" shape="156.40,130.00 156.40,134.80"/>
        <lane id="bottom0A0.126.00_2" index="2" speed="13.89" length="4.80" shape="153.20,130.00 153.20,134.80"/>
        <lane id="bottom0A0.126.00_3" index="3" speed="13.89" length="4.80" shape="150.00,130.00 150.00,134.80"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="bottom1B0.126.00" priority="-1" shape="301.60,0.00 301.60,126.00">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="122.00" shape="309.60,0.00 309.60,122.00"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="122.00" shape="306.40,0.00 306.40,122.00"/>
        <lane id="bottom1B0_2" index="2" speed="13.89" length="122.00" shape="303.20,0.00 303.20,122.00"/>
    </edge>
    <edge id="bottom1B0.126.00" from="bottom1B0.126.00" to="B0" priority="-1" shape="298.40,126.00 298.40,150.00">
        <lane id="bottom1B0.126.00_0" index="0" speed="13.89" length="4.80" shape="309.60,130.00 309.60,134.80"/>
        <lane id="bottom1B0.126.00_1" index="1" speed="13.89" length="4.80" shape="306.40,130.00 306.40,134.80"/>
        <lane id="bottom1B0.126.00_2" index="2" speed="13.89" length="4.80" shape="303.20,130.00 303.20,134.80"/>
        <lane id="bottom1B0.126.00_3" index="3" speed="13.89" length="4.80" shape="300.00,130.00 300.00,134.80"/>
    </edge>
    <edge id="left0A0" from="left0" to="left0A0.126.00" priority="-1" shape="0.00,148.40 126.00,148.40">
        <lane id="left0A0_0" index="0" speed="13.89" length="122.00" shape="0.00,140.40 122.00,140.40"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="122.00" shape="0.00,143.60 122.00,143.60"/>
        <lane id="left0A0_2" index="2" speed="13.89" length="122.00" shape="0.00,146.80 122.00,146.80"/>
    </edge>
    <edge id="left0A0.126.00" from="left0A0.126.00" to="A0" priority="-1" shape="126.00,151.60 150.00,151.60">
        <lane id="left0A0.126.00_0" index="0" speed="13.89" length="4.80" shape="130.00,140.40 134.80,140.40"/>
        <lane id="left0A0.126.00_1" index="1" speed="13.89" length="4.80" shape="130.00,143.60 134.80,143.60"/>
        <lane id="left0A0.126.00_2" index="2" speed="13.89" length="4.80" shape="130.00,146.80 134.80,146.80"/>
        <lane id="left0A0.126.00_3" index="3" speed="13.89" length="4.80" shape="130.00,150.00 134.80,150.00"/>
    </edge>
    <edge id="left1A1" from="left1" to="left1A1.126.00" priority="-1" shape="0.00,298.40 126.00,298.40">
        <lane id="left1A1_0" index="0" speed="13.89" length="122.00" shape="0.00,290.40 122.00,290.40"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="122.00" shape="0.00,293.60 122.00,293.60"/>
        <lane id="left1A1_2" index="2" speed="13.89" length="122.00" shape="0.00,296.80 122.00,296.80"/>
    </edge>
    <edge id="left1A1.126.00" from="left1A1.126.00" to="A1" priority="-1" shape="126.00,301.60 150.00,301.60">
        <lane id="left1A1.126.00_0" index="0" speed="13.89" length="4.80" shape="130.00,290.40 134.80,290.40"/>
        <lane id="left1A1.126.00_1" index="1" speed="13.89" length="4.80" shape="130.00,293.60 134.80,293.60"/>
        <lane id="left1A1.126.00_2" index="2" speed="13.89" length="4.80" shape="130.00,296.80 134.80,296.80"/>
        <lane id="left1A1.126.00_3" index="3" speed="13.89" length="4.80" shape="130.00,300.00 134.80,300.00"/>
    </edge>
    <edge id="right0B0" from="right0" to="right0B0.126.00" priority="-1" shape="450.00,151.60 324.00,151.60">
        <lane id="right0B0_0" index="0" speed="13.89" length="122.00" shape="450.00,159.60 328.00,159.60"/>
        <lane id="right0B0_1" index="1" speed="13.89" length="122.00" shape="450.00,156.40 328.00,156.40"/>
        <lane id="right0B0_2" index="2" speed="13.89" length="122.00" shape="450.00,153.20 328.00,153.20"/>
    </edge>
    <edge id="right0B0.126.00" from="right0B0.126.00" to="B0" priority="-1" shape="324.00,148.40 300.00,148.40">
        <lane id="right0B0.126.00_0" index="0" speed="13.89" length="4.80" shape="320.00,159.60 315.20,159.60"/>
        <lane id="right0B0.126.00_1" index="1" speed="13.89" length="4.80" shape="320.00,156.40 315.20,156.40"/>
        <lane id="right0B0.126.00_2" index="2" speed="13.89" length="4.80" shape="320.00,153.20 315.20,153.20"/>
        <lane id="right0B0.126.00_3" index="3" speed="13.89" length="4.80" shape="320.00,150.00 315.20,150.00"/>
    </edge>
    <edge id="right1B1" from="right1" to="right1B1.126.00" priority="-1" shape="450.00,301.60 324.00,301.60">
        <lane id="right1B1_0" index="0" speed="13.89" length="122.00" shape="450.00,309.60 328.00,309.60"/>
        <lane id="right1B1_1" index="1" speed="13.89" length="122.00" shape="450.00,306.40 328.00,306.40"/>
        <lane id="right1B1_2" index="2" speed="13.89" length="122.00" shape="450.00,303.20 328.00,303.20"/>
    </edge>
    <edge id="right1B1.126.00" from="right1B1.126.00" to="B1" priority="-1" shape="324.00,298.40 300.00,298.40">
        <lane id="right1B1.126.00_0" index="0" speed="13.89" length="4.80" shape="320.00,309.60 315.20,309.60"/>
        <lane id="right1B1.126.00_1" index="1" speed="13.89" length="4.80" shape="320.00,306.40 315.20,306.40"/>
        <lane id="right1B1.126.00_2" index="2" speed="13.89" length="4.80" shape="320.00,303.20 315.20,303.20"/>
        <lane id="right1B1.126.00_3" index="3" speed="13.89" length="4.80" shape="320.00,300.00 315.20,300.00"/>
    </edge>
    <edge id="top0A1" from="top0" to="top0A1.126.00" priority="-1" shape="148.40,450.00 148.40,324.00">
        <lane id="top0A1_0" index="0" speed="13.89" length="122.00" shape="140.40,450.00 140.40,328.00"/>
        <lane id="top0A1_1" index="1" speed="13.89" length="122.00" shape="143.60,450.00 143.60,328.00"/>
        <lane id="top0A1_2" index="2" speed="13.89" length="122.00" shape="146.80,450.00 146.80,328.00"/>
    </edge>
    <edge id="top0A1.126.00" from="top0A1.126.00" to="A1" priority="-1" shape="151.60,324.00 151.60,300.00">
        <lane id="top0A1.126.00_0" index="0" speed="13.89" length="4.80" shape="140.40,320.00 140.40,315.20"/>
        <lane id="top0A1.126.00_1" index="1" speed="13.89" length="4.80" shape="143.60,320.00 143.60,315.20"/>
        <lane id="top0A1.126.00_2" index="2" speed="13.89" length="4.80" shape="146.80,320.00 146.80,315.20"/>
        <lane id="top0A1.126.00_3" index="3" speed="13.89" length="4.80" shape="150.00,320.00 150.00,315.20"/>
    </edge>
    <edge id="top1B1" from="top1" to="top1B1.126.00" priority="-1" shape="298.40,450.00 298.40,324.00">
        <lane id="top1B1_0" index="0" speed="13.89" length="122.00" shape="290.40,450.00 290.40,328.00"/>
        <lane id="top1B1_1" index="1" speed="13.89" length="122.00" shape="293.60,450.00 293.60,328.00"/>
        <lane id="top1B1_2" index="2" speed="13.89" length="122.00" shape="296.80,450.00 296.80,328.00"/>
    </edge>
    <edge id="top1B1.126.00" from="top1B1.126.00" to="B1" priority="-1" shape="301.60,324.00 301.60,300.00">
        <lane id="top1B1.126.00_0" index="0" speed="13.89" length="4.80" shape="290.40,320.00 290.40,315.20"/>
        <lane id="top1B1.126.00_1" index="1" speed="13.89" length="4.80" shape="293.60,320.00 293.60,315.20"/>
        <lane id="top1B1.126.00_2" index="2" speed="13.89" length="4.80" shape="296.80,320.00 296.80,315.20"/>
        <lane id="top1B1.126.00_3" index="3" speed="13.89" length="4.80" shape="300.00,320.00 300.00,315.20"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="18" state="GGGGggrrrrrrGGGGggrrrrrr"/>
        <phase duration="3"  state="yyyyggrrrrrryyyyggrrrrrr"/>
        <phase duration="6"  state="rrrrGGrrrrrrrrrrGGrrrrrr"/>
        <phase duration="3"  state="rrrryyrrrrrrrrrryyrrrrrr"/>
        <phase duration="18" state="rrrrrrGGGGggrrrrrrGGGGgg"/>
        <phase duration="3"  state="rrrrrryyyyggrrrrrryyyygg"/>
        <phase duration="6"  state="rrrrrrrrrrGGrrrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrrrryyrrrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="18" state="GGGGggrrrrrrGGGGggrrrrrr"/>
        <phase duration="3"  state="yyyyggrrrrrryyyyggrrrrrr"/>
        <phase duration="6"  state="rrrrGGrrrrrrrrrrGGrrrrrr"/>
        <phase duration="3"  state="rrrryyrrrrrrrrrryyrrrrrr"/>
        <phase duration="18" state="rrrrrrGGGGggrrrrrrGGGGgg"/>
        <phase duration="3"  state="rrrrrryyyyggrrrrrryyyygg"/>
        <phase duration="6"  state="rrrrrrrrrrGGrrrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrrrryyrrrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="18" state="GGGGggrrrrrrGGGGggrrrrrr"/>
        <phase duration="3"  state="yyyyggrrrrrryyyyggrrrrrr"/>
        <phase duration="6"  state="rrrrGGrrrrrrrrrrGGrrrrrr"/>
        <phase duration="3"  state="rrrryyrrrrrrrrrryyrrrrrr"/>
        <phase duration="18" state="rrrrrrGGGGggrrrrrrGGGGgg"/>
        <phase duration="3"  state="rrrrrryyyyggrrrrrryyyygg"/>
        <phase duration="6"  state="rrrrrrrrrrGGrrrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrrrryyrrrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="18" state="GGGGggrrrrrrGGGGggrrrrrr"/>
        <phase duration="3"  state="yyyyggrrrrrryyyyggrrrrrr"/>
        <phase duration="6"  state="rrrrGGrrrrrrrrrrGGrrrrrr"/>
        <phase duration="3"  state="rrrryyrrrrrrrrrryyrrrrrr"/>
        <phase duration="18" state="rrrrrrGGGGggrrrrrrGGGGgg"/>
        <phase duration="3"  state="rrrrrryyyyggrrrrrryyyygg"/>
        <phase duration="6"  state="rrrrrrrrrrGGrrrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrrrryyrrrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="bottom0" type="static" programID="0" offset="0">
        <phase duration="52" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="bottom1" type="static" programID="0" offset="0">
        <phase duration="52" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="left0" type="static" programID="0" offset="0">
        <phase duration="52" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="left1" type="static" programID="0" offset="0">
        <phase duration="52" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="right0" type="static" programID="0" offset="0">
        <phase duration="52" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="right1" type="static" programID="0" offset="0">
        <phase duration="52" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="top0" type="static" programID="0" offset="0">
        <phase duration="52" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="top1" type="static" programID="0" offset="0">
        <phase duration="52" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="150.00" y="150.00" incLanes="A1A0.126.00_0 A1A0.126.00_1 A1A0.126.00_2 A1A0.126.00_3 B0A0.126.00_0 B0A0.126.00_1 B0A0.126.00_2 B0A0.126.00_3 bottom0A0.126.00_0 bottom0A0.126.00_1 bottom0A0.126.00_2 bottom0A0.126.00_3 left0A0.126.00_0 left0A0.126.00_1 left0A0.126.00_2 left0A0.126.00_3" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_1_2 :A0_24_0 :A0_25_0 :A0_6_0 :A0_7_0 :A0_7_1 :A0_7_2 :A0_26_0 :A0_27_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_13_2 :A0_28_0 :A0_29_0 :A0_18_0 :A0_19_0 :A0_19_1 :A0_19_2 :A0_30_0 :A0_31_0" shape="138.80,165.20 161.20,165.20 161.64,162.98 162.20,162.20 162.98,161.64 163.98,161.31 165.20,161.20 165.20,138.80 162.98,138.36 162.20,137.80 161.64,137.02 161.31,136.02 161.20,134.80 138.80,134.80 138.36,137.02 137.80,137.80 137.02,138.36 136.02,138.69 134.80,138.80 134.80,161.20 137.02,161.64 137.80,162.20 138.36,162.98 138.69,163.98">
        <request index="0"  response="000000000000000000000000" foes="000000000000001110000000" cont="0"/>
        <request index="1"  response="010000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="2"  response="010000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="3"  response="010000000000010000000000" foes="011111110000011110000000" cont="0"/>
        <request index="4"  response="010000001110010000000000" foes="011110001110111110000000" cont="1"/>
        <request index="5"  response="010000001110000000000000" foes="010000001110000000000000" cont="1"/>
        <request index="6"  response="000000001110000000000000" foes="000000001110000000000000" cont="0"/>
        <request index="7"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="8"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="9"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="10" response="001110011110000000011110" foes="001110111110000000011110" cont="1"/>
        <request index="11" response="001110000000000000010000" foes="001110000000000000010000" cont="1"/>
        <request index="12" response="000000000000000000000000" foes="001110000000000000000000" cont="0"/>
        <request index="13" response="000000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="14" response="000000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="15" response="010000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="16" response="010000000000010000001110" foes="111110000000011110001110" cont="1"/>
        <request index="17" response="000000000000010000001110" foes="000000000000010000001110" cont="1"/>
        <request index="18" response="000000000000000000001110" foes="000000000000000000001110" cont="0"/>
        <request index="19" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="20" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="21" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="22" response="000000011110001110011110" foes="000000011110001110111110" cont="1"/>
        <request index="23" response="000000010000001110000000" foes="000000010000001110000000" cont="1"/>
    </junction>
    <junction id="A0A1.126.00" type="priority" x="150.00" y="276.00" incLanes="A0A1_0 A0A1_1 A0A1_2" intLanes=":A0A1.126.00_0_0 :A0A1.126.00_0_1 :A0A1.126.00_0_2 :A0A1.126.00_0_3" shape="148.40,280.00 161.20,280.00 161.20,272.00 151.60,272.00 150.77,275.03 149.23,276.97 148.64,278.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A0B0.126.00" type="priority" x="276.00" y="150.00" incLanes="A0B0_0 A0B0_1 A0B0_2" intLanes=":A0B0.126.00_0_0 :A0B0.126.00_0_1 :A0B0.126.00_0_2 :A0B0.126.00_0_3" shape="280.00,151.60 280.00,138.80 272.00,138.80 272.00,148.40 275.03,149.23 276.97,150.77 278.21,151.36">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="150.00" y="300.00" incLanes="top0A1.126.00_0 top0A1.126.00_1 top0A1.126.00_2 top0A1.126.00_3 B1A1.126.00_0 B1A1.126.00_1 B1A1.126.00_2 B1A1.126.00_3 A0A1.126.00_0 A0A1.126.00_1 A0A1.126.00_2 A0A1.126.00_3 left1A1.126.00_0 left1A1.126.00_1 left1A1.126.00_2 left1A1.126.00_3" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_1_2 :A1_24_0 :A1_25_0 :A1_6_0 :A1_7_0 :A1_7_1 :A1_7_2 :A1_26_0 :A1_27_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_13_2 :A1_28_0 :A1_29_0 :A1_18_0 :A1_19_0 :A1_19_1 :A1_19_2 :A1_30_0 :A1_31_0" shape="138.80,315.20 161.20,315.20 161.64,312.98 162.20,312.20 162.98,311.64 163.98,311.31 165.20,311.20 165.20,288.80 162.98,288.36 162.20,287.80 161.64,287.02 161.31,286.02 161.20,284.80 138.80,284.80 138.36,287.02 137.80,287.80 137.02,288.36 136.02,288.69 134.80,288.80 134.80,311.20 137.02,311.64 137.80,312.20 138.36,312.98 138.69,313.98">
        <request index="0"  response="000000000000000000000000" foes="000000000000001110000000" cont="0"/>
        <request index="1"  response="010000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="2"  response="010000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="3"  response="010000000000010000000000" foes="011111110000011110000000" cont="0"/>
        <request index="4"  response="010000001110010000000000" foes="011110001110111110000000" cont="1"/>
        <request index="5"  response="010000001110000000000000" foes="010000001110000000000000" cont="1"/>
        <request index="6"  response="000000001110000000000000" foes="000000001110000000000000" cont="0"/>
        <request index="7"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="8"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="9"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="10" response="001110011110000000011110" foes="001110111110000000011110" cont="1"/>
        <request index="11" response="001110000000000000010000" foes="001110000000000000010000" cont="1"/>
        <request index="12" response="000000000000000000000000" foes="001110000000000000000000" cont="0"/>
        <request index="13" response="000000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="14" response="000000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="15" response="010000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="16" response="010000000000010000001110" foes="111110000000011110001110" cont="1"/>
        <request index="17" response="000000000000010000001110" foes="000000000000010000001110" cont="1"/>
        <request index="18" response="000000000000000000001110" foes="000000000000000000001110" cont="0"/>
        <request index="19" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="20" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="21" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="22" response="000000011110001110011110" foes="000000011110001110111110" cont="1"/>
        <request index="23" response="000000010000001110000000" foes="000000010000001110000000" cont="1"/>
    </junction>
    <junction id="A1A0.126.00" type="priority" x="150.00" y="174.00" incLanes="A1A0_0 A1A0_1 A1A0_2" intLanes=":A1A0.126.00_0_0 :A1A0.126.00_0_1 :A1A0.126.00_0_2 :A1A0.126.00_0_3" shape="138.80,178.00 148.40,178.00 149.23,174.97 150.77,173.03 151.36,171.79 151.60,170.00 138.80,170.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1B1.126.00" type="priority" x="276.00" y="300.00" incLanes="A1B1_0 A1B1_1 A1B1_2" intLanes=":A1B1.126.00_0_0 :A1B1.126.00_0_1 :A1B1.126.00_0_2 :A1B1.126.00_0_3" shape="280.00,301.60 280.00,288.80 272.00,288.80 272.00,298.40 275.03,299.23 276.97,300.77 278.21,301.36">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="300.00" y="150.00" incLanes="B1B0.126.00_0 B1B0.126.00_1 B1B0.126.00_2 B1B0.126.00_3 right0B0.126.00_0 right0B0.126.00_1 right0B0.126.00_2 right0B0.126.00_3 bottom1B0.126.00_0 bottom1B0.126.00_1 bottom1B0.126.00_2 bottom1B0.126.00_3 A0B0.126.00_0 A0B0.126.00_1 A0B0.126.00_2 A0B0.126.00_3" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_1_2 :B0_24_0 :B0_25_0 :B0_6_0 :B0_7_0 :B0_7_1 :B0_7_2 :B0_26_0 :B0_27_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_13_2 :B0_28_0 :B0_29_0 :B0_18_0 :B0_19_0 :B0_19_1 :B0_19_2 :B0_30_0 :B0_31_0" shape="288.80,165.20 311.20,165.20 311.64,162.98 312.20,162.20 312.98,161.64 313.98,161.31 315.20,161.20 315.20,138.80 312.98,138.36 312.20,137.80 311.64,137.02 311.31,136.02 311.20,134.80 288.80,134.80 288.36,137.02 287.80,137.80 287.02,138.36 286.02,138.69 284.80,138.80 284.80,161.20 287.02,161.64 287.80,162.20 288.36,162.98 288.69,163.98">
        <request index="0"  response="000000000000000000000000" foes="000000000000001110000000" cont="0"/>
        <request index="1"  response="010000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="2"  response="010000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="3"  response="010000000000010000000000" foes="011111110000011110000000" cont="0"/>
        <request index="4"  response="010000001110010000000000" foes="011110001110111110000000" cont="1"/>
        <request index="5"  response="010000001110000000000000" foes="010000001110000000000000" cont="1"/>
        <request index="6"  response="000000001110000000000000" foes="000000001110000000000000" cont="0"/>
        <request index="7"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="8"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="9"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="10" response="001110011110000000011110" foes="001110111110000000011110" cont="1"/>
        <request index="11" response="001110000000000000010000" foes="001110000000000000010000" cont="1"/>
        <request index="12" response="000000000000000000000000" foes="001110000000000000000000" cont="0"/>
        <request index="13" response="000000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="14" response="000000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="15" response="010000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="16" response="010000000000010000001110" foes="111110000000011110001110" cont="1"/>
        <request index="17" response="000000000000010000001110" foes="000000000000010000001110" cont="1"/>
        <request index="18" response="000000000000000000001110" foes="000000000000000000001110" cont="0"/>
        <request index="19" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="20" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="21" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="22" response="000000011110001110011110" foes="000000011110001110111110" cont="1"/>
        <request index="23" response="000000010000001110000000" foes="000000010000001110000000" cont="1"/>
    </junction>
    <junction id="B0A0.126.00" type="priority" x="174.00" y="150.00" incLanes="B0A0_0 B0A0_1 B0A0_2" intLanes=":B0A0.126.00_0_0 :B0A0.126.00_0_1 :B0A0.126.00_0_2 :B0A0.126.00_0_3" shape="178.00,161.20 178.00,151.60 174.97,150.77 173.03,149.23 171.79,148.64 170.00,148.40 170.00,161.20">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0B1.126.00" type="priority" x="300.00" y="276.00" incLanes="B0B1_0 B0B1_1 B0B1_2" intLanes=":B0B1.126.00_0_0 :B0B1.126.00_0_1 :B0B1.126.00_0_2 :B0B1.126.00_0_3" shape="298.40,280.00 311.20,280.00 311.20,272.00 301.60,272.00 300.77,275.03 299.23,276.97 298.64,278.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="300.00" y="300.00" incLanes="top1B1.126.00_0 top1B1.126.00_1 top1B1.126.00_2 top1B1.126.00_3 right1B1.126.00_0 right1B1.126.00_1 right1B1.126.00_2 right1B1.126.00_3 B0B1.126.00_0 B0B1.126.00_1 B0B1.126.00_2 B0B1.126.00_3 A1B1.126.00_0 A1B1.126.00_1 A1B1.126.00_2 A1B1.126.00_3" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_1_2 :B1_24_0 :B1_25_0 :B1_6_0 :B1_7_0 :B1_7_1 :B1_7_2 :B1_26_0 :B1_27_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_13_2 :B1_28_0 :B1_29_0 :B1_18_0 :B1_19_0 :B1_19_1 :B1_19_2 :B1_30_0 :B1_31_0" shape="288.80,315.20 311.20,315.20 311.64,312.98 312.20,312.20 312.98,311.64 313.98,311.31 315.20,311.20 315.20,288.80 312.98,288.36 312.20,287.80 311.64,287.02 311.31,286.02 311.20,284.80 288.80,284.80 288.36,287.02 287.80,287.80 287.02,288.36 286.02,288.69 284.80,288.80 284.80,311.20 287.02,311.64 287.80,312.20 288.36,312.98 288.69,313.98">
        <request index="0"  response="000000000000000000000000" foes="000000000000001110000000" cont="0"/>
        <request index="1"  response="010000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="2"  response="010000000000000000000000" foes="011111110000011110000000" cont="0"/>
        <request index="3"  response="010000000000010000000000" foes="011111110000011110000000" cont="0"/>
        <request index="4"  response="010000001110010000000000" foes="011110001110111110000000" cont="1"/>
        <request index="5"  response="010000001110000000000000" foes="010000001110000000000000" cont="1"/>
        <request index="6"  response="000000001110000000000000" foes="000000001110000000000000" cont="0"/>
        <request index="7"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="8"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="9"  response="000000011110000000011111" foes="110000011110000000011111" cont="0"/>
        <request index="10" response="001110011110000000011110" foes="001110111110000000011110" cont="1"/>
        <request index="11" response="001110000000000000010000" foes="001110000000000000010000" cont="1"/>
        <request index="12" response="000000000000000000000000" foes="001110000000000000000000" cont="0"/>
        <request index="13" response="000000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="14" response="000000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="15" response="010000000000010000000000" foes="011110000000011111110000" cont="0"/>
        <request index="16" response="010000000000010000001110" foes="111110000000011110001110" cont="1"/>
        <request index="17" response="000000000000010000001110" foes="000000000000010000001110" cont="1"/>
        <request index="18" response="000000000000000000001110" foes="000000000000000000001110" cont="0"/>
        <request index="19" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="20" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="21" response="000000011111000000011110" foes="000000011111110000011110" cont="0"/>
        <request index="22" response="000000011110001110011110" foes="000000011110001110111110" cont="1"/>
        <request index="23" response="000000010000001110000000" foes="000000010000001110000000" cont="1"/>
    </junction>
    <junction id="B1A1.126.00" type="priority" x="174.00" y="300.00" incLanes="B1A1_0 B1A1_1 B1A1_2" intLanes=":B1A1.126.00_0_0 :B1A1.126.00_0_1 :B1A1.126.00_0_2 :B1A1.126.00_0_3" shape="178.00,311.20 178.00,301.60 174.97,300.77 173.03,299.23 171.79,298.64 170.00,298.40 170.00,311.20">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B1B0.126.00" type="priority" x="300.00" y="174.00" incLanes="B1B0_0 B1B0_1 B1B0_2" intLanes=":B1B0.126.00_0_0 :B1B0.126.00_0_1 :B1B0.126.00_0_2 :B1B0.126.00_0_3" shape="288.80,178.00 298.40,178.00 299.23,174.97 300.77,173.03 301.36,171.79 301.60,170.00 288.80,170.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="bottom0" type="traffic_light" x="150.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1 A0bottom0_2" intLanes=":bottom0_0_0" shape="151.60,0.00 138.80,0.00 148.40,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom0A0.126.00" type="priority" x="150.00" y="126.00" incLanes="bottom0A0_0 bottom0A0_1 bottom0A0_2" intLanes=":bottom0A0.126.00_0_0 :bottom0A0.126.00_0_1 :bottom0A0.126.00_0_2 :bottom0A0.126.00_0_3" shape="148.40,130.00 161.20,130.00 161.20,122.00 151.60,122.00 150.77,125.03 149.23,126.97 148.64,128.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="bottom1" type="traffic_light" x="300.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1 B0bottom1_2" intLanes=":bottom1_0_0" shape="301.60,0.00 288.80,0.00 298.40,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom1B0.126.00" type="priority" x="300.00" y="126.00" incLanes="bottom1B0_0 bottom1B0_1 bottom1B0_2" intLanes=":bottom1B0.126.00_0_0 :bottom1B0.126.00_0_1 :bottom1B0.126.00_0_2 :bottom1B0.126.00_0_3" shape="298.40,130.00 311.20,130.00 311.20,122.00 301.60,122.00 300.77,125.03 299.23,126.97 298.64,128.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="left0" type="traffic_light" x="0.00" y="150.00" incLanes="A0left0_0 A0left0_1 A0left0_2" intLanes=":left0_0_0" shape="0.00,148.40 0.00,161.20 0.00,151.60" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left0A0.126.00" type="priority" x="126.00" y="150.00" incLanes="left0A0_0 left0A0_1 left0A0_2" intLanes=":left0A0.126.00_0_0 :left0A0.126.00_0_1 :left0A0.126.00_0_2 :left0A0.126.00_0_3" shape="130.00,151.60 130.00,138.80 122.00,138.80 122.00,148.40 125.03,149.23 126.97,150.77 128.21,151.36">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="left1" type="traffic_light" x="0.00" y="300.00" incLanes="A1left1_0 A1left1_1 A1left1_2" intLanes=":left1_0_0" shape="0.00,298.40 0.00,311.20 0.00,301.60" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left1A1.126.00" type="priority" x="126.00" y="300.00" incLanes="left1A1_0 left1A1_1 left1A1_2" intLanes=":left1A1.126.00_0_0 :left1A1.126.00_0_1 :left1A1.126.00_0_2 :left1A1.126.00_0_3" shape="130.00,301.60 130.00,288.80 122.00,288.80 122.00,298.40 125.03,299.23 126.97,300.77 128.21,301.36">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="right0" type="traffic_light" x="450.00" y="150.00" incLanes="B0right0_0 B0right0_1 B0right0_2" intLanes=":right0_0_0" shape="450.00,151.60 450.00,138.80 450.00,148.40" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right0B0.126.00" type="priority" x="324.00" y="150.00" incLanes="right0B0_0 right0B0_1 right0B0_2" intLanes=":right0B0.126.00_0_0 :right0B0.126.00_0_1 :right0B0.126.00_0_2 :right0B0.126.00_0_3" shape="328.00,161.20 328.00,151.60 324.97,150.77 323.03,149.23 321.79,148.64 320.00,148.40 320.00,161.20">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="right1" type="traffic_light" x="450.00" y="300.00" incLanes="B1right1_0 B1right1_1 B1right1_2" intLanes=":right1_0_0" shape="450.00,301.60 450.00,288.80 450.00,298.40" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right1B1.126.00" type="priority" x="324.00" y="300.00" incLanes="right1B1_0 right1B1_1 right1B1_2" intLanes=":right1B1.126.00_0_0 :right1B1.126.00_0_1 :right1B1.126.00_0_2 :right1B1.126.00_0_3" shape="328.00,311.20 328.00,301.60 324.97,300.77 323.03,299.23 321.79,298.64 320.00,298.40 320.00,311.20">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="top0" type="traffic_light" x="150.00" y="450.00" incLanes="A1top0_0 A1top0_1 A1top0_2" intLanes=":top0_0_0" shape="148.40,450.00 161.20,450.00 151.60,450.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top0A1.126.00" type="priority" x="150.00" y="324.00" incLanes="top0A1_0 top0A1_1 top0A1_2" intLanes=":top0A1.126.00_0_0 :top0A1.126.00_0_1 :top0A1.126.00_0_2 :top0A1.126.00_0_3" shape="138.80,328.00 148.40,328.00 149.23,324.97 150.77,323.03 151.36,321.79 151.60,320.00 138.80,320.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="top1" type="traffic_light" x="300.00" y="450.00" incLanes="B1top1_0 B1top1_1 B1top1_2" intLanes=":top1_0_0" shape="298.40,450.00 311.20,450.00 301.60,450.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top1B1.126.00" type="priority" x="300.00" y="324.00" incLanes="top1B1_0 top1B1_1 top1B1_2" intLanes=":top1B1.126.00_0_0 :top1B1.126.00_0_1 :top1B1.126.00_0_2 :top1B1.126.00_0_3" shape="288.80,328.00 298.40,328.00 299.23,324.97 300.77,323.03 301.36,321.79 301.60,320.00 288.80,320.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A0_24_0" type="internal" x="150.71" y="159.22" incLanes=":A0_4_0 bottom0A0.126.00_0 bottom0A0.126.00_1 bottom0A0.126.00_2" intLanes=":A0_7_0 :A0_7_1 :A0_7_2 :A0_10_0 :A0_11_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_13_2 :A0_19_0 :A0_19_1 :A0_19_2 :A0_22_0"/>
    <junction id=":A0_25_0" type="internal" x="150.80" y="164.00" incLanes=":A0_5_0 B0A0.126.00_0 bottom0A0.126.00_0 bottom0A0.126.00_1 bottom0A0.126.00_2 left0A0.126.00_3" intLanes=":A0_6_0 :A0_13_0 :A0_13_1 :A0_13_2 :A0_22_0"/>
    <junction id=":A0_26_0" type="internal" x="159.22" y="149.29" incLanes=":A0_10_0 left0A0.126.00_0 left0A0.126.00_1 left0A0.126.00_2" intLanes=":A0_1_0 :A0_1_1 :A0_1_2 :A0_4_0 :A0_13_0 :A0_13_1 :A0_13_2 :A0_16_0 :A0_17_0 :A0_18_0 :A0_19_0 :A0_19_1 :A0_19_2"/>
    <junction id=":A0_27_0" type="internal" x="164.00" y="149.20" incLanes=":A0_11_0 A1A0.126.00_3 bottom0A0.126.00_0 left0A0.126.00_0 left0A0.126.00_1 left0A0.126.00_2" intLanes=":A0_4_0 :A0_12_0 :A0_19_0 :A0_19_1 :A0_19_2"/>
    <junction id=":A0_28_0" type="internal" x="149.29" y="140.78" incLanes=":A0_16_0 A1A0.126.00_0 A1A0.126.00_1 A1A0.126.00_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_1_2 :A0_7_0 :A0_7_1 :A0_7_2 :A0_10_0 :A0_19_0 :A0_19_1 :A0_19_2 :A0_22_0 :A0_23_0"/>
    <junction id=":A0_29_0" type="internal" x="149.20" y="136.00" incLanes=":A0_17_0 A1A0.126.00_0 A1A0.126.00_1 A1A0.126.00_2 B0A0.126.00_3 left0A0.126.00_0" intLanes=":A0_1_0 :A0_1_1 :A0_1_2 :A0_10_0 :A0_18_0"/>
    <junction id=":A0_30_0" type="internal" x="140.78" y="150.71" incLanes=":A0_22_0 B0A0.126.00_0 B0A0.126.00_1 B0A0.126.00_2" intLanes=":A0_1_0 :A0_1_1 :A0_1_2 :A0_4_0 :A0_5_0 :A0_6_0 :A0_7_0 :A0_7_1 :A0_7_2 :A0_13_0 :A0_13_1 :A0_13_2 :A0_16_0"/>
    <junction id=":A0_31_0" type="internal" x="136.00" y="150.80" incLanes=":A0_23_0 A1A0.126.00_0 B0A0.126.00_0 B0A0.126.00_1 B0A0.126.00_2 bottom0A0.126.00_3" intLanes=":A0_0_0 :A0_7_0 :A0_7_1 :A0_7_2 :A0_16_0"/>
    <junction id=":A1_24_0" type="internal" x="150.71" y="309.22" incLanes=":A1_4_0 A0A1.126.00_0 A0A1.126.00_1 A0A1.126.00_2" intLanes=":A1_7_0 :A1_7_1 :A1_7_2 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_13_2 :A1_19_0 :A1_19_1 :A1_19_2 :A1_22_0"/>
    <junction id=":A1_25_0" type="internal" x="150.80" y="314.00" incLanes=":A1_5_0 A0A1.126.00_0 A0A1.126.00_1 A0A1.126.00_2 B1A1.126.00_0 left1A1.126.00_3" intLanes=":A1_6_0 :A1_13_0 :A1_13_1 :A1_13_2 :A1_22_0"/>
    <junction id=":A1_26_0" type="internal" x="159.22" y="299.29" incLanes=":A1_10_0 left1A1.126.00_0 left1A1.126.00_1 left1A1.126.00_2" intLanes=":A1_1_0 :A1_1_1 :A1_1_2 :A1_4_0 :A1_13_0 :A1_13_1 :A1_13_2 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_19_1 :A1_19_2"/>
    <junction id=":A1_27_0" type="internal" x="164.00" y="299.20" incLanes=":A1_11_0 A0A1.126.00_0 left1A1.126.00_0 left1A1.126.00_1 left1A1.126.00_2 top0A1.126.00_3" intLanes=":A1_4_0 :A1_12_0 :A1_19_0 :A1_19_1 :A1_19_2"/>
    <junction id=":A1_28_0" type="internal" x="149.29" y="290.78" incLanes=":A1_16_0 top0A1.126.00_0 top0A1.126.00_1 top0A1.126.00_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_1_2 :A1_7_0 :A1_7_1 :A1_7_2 :A1_10_0 :A1_19_0 :A1_19_1 :A1_19_2 :A1_22_0 :A1_23_0"/>
    <junction id=":A1_29_0" type="internal" x="149.20" y="286.00" incLanes=":A1_17_0 B1A1.126.00_3 left1A1.126.00_0 top0A1.126.00_0 top0A1.126.00_1 top0A1.126.00_2" intLanes=":A1_1_0 :A1_1_1 :A1_1_2 :A1_10_0 :A1_18_0"/>
    <junction id=":A1_30_0" type="internal" x="140.78" y="300.71" incLanes=":A1_22_0 B1A1.126.00_0 B1A1.126.00_1 B1A1.126.00_2" intLanes=":A1_1_0 :A1_1_1 :A1_1_2 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_7_1 :A1_7_2 :A1_13_0 :A1_13_1 :A1_13_2 :A1_16_0"/>
    <junction id=":A1_31_0" type="internal" x="136.00" y="300.80" incLanes=":A1_23_0 A0A1.126.00_3 B1A1.126.00_0 B1A1.126.00_1 B1A1.126.00_2 top0A1.126.00_0" intLanes=":A1_0_0 :A1_7_0 :A1_7_1 :A1_7_2 :A1_16_0"/>
    <junction id=":B0_24_0" type="internal" x="300.71" y="159.22" incLanes=":B0_4_0 bottom1B0.126.00_0 bottom1B0.126.00_1 bottom1B0.126.00_2" intLanes=":B0_7_0 :B0_7_1 :B0_7_2 :B0_10_0 :B0_11_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_13_2 :B0_19_0 :B0_19_1 :B0_19_2 :B0_22_0"/>
    <junction id=":B0_25_0" type="internal" x="300.80" y="164.00" incLanes=":B0_5_0 A0B0.126.00_3 bottom1B0.126.00_0 bottom1B0.126.00_1 bottom1B0.126.00_2 right0B0.126.00_0" intLanes=":B0_6_0 :B0_13_0 :B0_13_1 :B0_13_2 :B0_22_0"/>
    <junction id=":B0_26_0" type="internal" x="309.22" y="149.29" incLanes=":B0_10_0 A0B0.126.00_0 A0B0.126.00_1 A0B0.126.00_2" intLanes=":B0_1_0 :B0_1_1 :B0_1_2 :B0_4_0 :B0_13_0 :B0_13_1 :B0_13_2 :B0_16_0 :B0_17_0 :B0_18_0 :B0_19_0 :B0_19_1 :B0_19_2"/>
    <junction id=":B0_27_0" type="internal" x="314.00" y="149.20" incLanes=":B0_11_0 A0B0.126.00_0 A0B0.126.00_1 A0B0.126.00_2 B1B0.126.00_3 bottom1B0.126.00_0" intLanes=":B0_4_0 :B0_12_0 :B0_19_0 :B0_19_1 :B0_19_2"/>
    <junction id=":B0_28_0" type="internal" x="299.29" y="140.78" incLanes=":B0_16_0 B1B0.126.00_0 B1B0.126.00_1 B1B0.126.00_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_1_2 :B0_7_0 :B0_7_1 :B0_7_2 :B0_10_0 :B0_19_0 :B0_19_1 :B0_19_2 :B0_22_0 :B0_23_0"/>
    <junction id=":B0_29_0" type="internal" x="299.20" y="136.00" incLanes=":B0_17_0 A0B0.126.00_0 B1B0.126.00_0 B1B0.126.00_1 B1B0.126.00_2 right0B0.126.00_3" intLanes=":B0_1_0 :B0_1_1 :B0_1_2 :B0_10_0 :B0_18_0"/>
    <junction id=":B0_30_0" type="internal" x="290.78" y="150.71" incLanes=":B0_22_0 right0B0.126.00_0 right0B0.126.00_1 right0B0.126.00_2" intLanes=":B0_1_0 :B0_1_1 :B0_1_2 :B0_4_0 :B0_5_0 :B0_6_0 :B0_7_0 :B0_7_1 :B0_7_2 :B0_13_0 :B0_13_1 :B0_13_2 :B0_16_0"/>
    <junction id=":B0_31_0" type="internal" x="286.00" y="150.80" incLanes=":B0_23_0 B1B0.126.00_0 bottom1B0.126.00_3 right0B0.126.00_0 right0B0.126.00_1 right0B0.126.00_2" intLanes=":B0_0_0 :B0_7_0 :B0_7_1 :B0_7_2 :B0_16_0"/>
    <junction id=":B1_24_0" type="internal" x="300.71" y="309.22" incLanes=":B1_4_0 B0B1.126.00_0 B0B1.126.00_1 B0B1.126.00_2" intLanes=":B1_7_0 :B1_7_1 :B1_7_2 :B1_10_0 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_13_2 :B1_19_0 :B1_19_1 :B1_19_2 :B1_22_0"/>
    <junction id=":B1_25_0" type="internal" x="300.80" y="314.00" incLanes=":B1_5_0 A1B1.126.00_3 B0B1.126.00_0 B0B1.126.00_1 B0B1.126.00_2 right1B1.126.00_0" intLanes=":B1_6_0 :B1_13_0 :B1_13_1 :B1_13_2 :B1_22_0"/>
    <junction id=":B1_26_0" type="internal" x="309.22" y="299.29" incLanes=":B1_10_0 A1B1.126.00_0 A1B1.126.00_1 A1B1.126.00_2" intLanes=":B1_1_0 :B1_1_1 :B1_1_2 :B1_4_0 :B1_13_0 :B1_13_1 :B1_13_2 :B1_16_0 :B1_17_0 :B1_18_0 :B1_19_0 :B1_19_1 :B1_19_2"/>
    <junction id=":B1_27_0" type="internal" x="314.00" y="299.20" incLanes=":B1_11_0 A1B1.126.00_0 A1B1.126.00_1 A1B1.126.00_2 B0B1.126.00_0 top1B1.126.00_3" intLanes=":B1_4_0 :B1_12_0 :B1_19_0 :B1_19_1 :B1_19_2"/>
    <junction id=":B1_28_0" type="internal" x="299.29" y="290.78" incLanes=":B1_16_0 top1B1.126.00_0 top1B1.126.00_1 top1B1.126.00_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_1_2 :B1_7_0 :B1_7_1 :B1_7_2 :B1_10_0 :B1_19_0 :B1_19_1 :B1_19_2 :B1_22_0 :B1_23_0"/>
    <junction id=":B1_29_0" type="internal" x="299.20" y="286.00" incLanes=":B1_17_0 A1B1.126.00_0 right1B1.126.00_3 top1B1.126.00_0 top1B1.126.00_1 top1B1.126.00_2" intLanes=":B1_1_0 :B1_1_1 :B1_1_2 :B1_10_0 :B1_18_0"/>
    <junction id=":B1_30_0" type="internal" x="290.78" y="300.71" incLanes=":B1_22_0 right1B1.126.00_0 right1B1.126.00_1 right1B1.126.00_2" intLanes=":B1_1_0 :B1_1_1 :B1_1_2 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_7_1 :B1_7_2 :B1_13_0 :B1_13_1 :B1_13_2 :B1_16_0"/>
    <junction id=":B1_31_0" type="internal" x="286.00" y="300.80" incLanes=":B1_23_0 B0B1.126.00_3 right1B1.126.00_0 right1B1.126.00_1 right1B1.126.00_2 top1B1.126.00_0" intLanes=":B1_0_0 :B1_7_0 :B1_7_1 :B1_7_2 :B1_16_0"/>

    <connection from="A0A1" to="A0A1.126.00" fromLane="0" toLane="0" via=":A0A1.126.00_0_0" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.126.00" fromLane="1" toLane="1" via=":A0A1.126.00_0_1" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.126.00" fromLane="2" toLane="2" via=":A0A1.126.00_0_2" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.126.00" fromLane="2" toLane="3" via=":A0A1.126.00_0_3" dir="s" state="M"/>
    <connection from="A0A1.126.00" to="A1B1" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="O"/>
    <connection from="A0A1.126.00" to="A1top0" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="O"/>
    <connection from="A0A1.126.00" to="A1top0" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="O"/>
    <connection from="A0A1.126.00" to="A1top0" fromLane="2" toLane="2" via=":A1_13_2" tl="A1" linkIndex="15" dir="s" state="O"/>
    <connection from="A0A1.126.00" to="A1left1" fromLane="3" toLane="2" via=":A1_16_0" tl="A1" linkIndex="16" dir="l" state="o"/>
    <connection from="A0A1.126.00" to="A1A0" fromLane="3" toLane="2" via=":A1_17_0" tl="A1" linkIndex="17" dir="t" state="o"/>
    <connection from="A0B0" to="A0B0.126.00" fromLane="0" toLane="0" via=":A0B0.126.00_0_0" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.126.00" fromLane="1" toLane="1" via=":A0B0.126.00_0_1" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.126.00" fromLane="2" toLane="2" via=":A0B0.126.00_0_2" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.126.00" fromLane="2" toLane="3" via=":A0B0.126.00_0_3" dir="s" state="M"/>
    <connection from="A0B0.126.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_18_0" tl="B0" linkIndex="18" dir="r" state="o"/>
    <connection from="A0B0.126.00" to="B0right0" fromLane="0" toLane="0" via=":B0_19_0" tl="B0" linkIndex="19" dir="s" state="o"/>
    <connection from="A0B0.126.00" to="B0right0" fromLane="1" toLane="1" via=":B0_19_1" tl="B0" linkIndex="20" dir="s" state="o"/>
    <connection from="A0B0.126.00" to="B0right0" fromLane="2" toLane="2" via=":B0_19_2" tl="B0" linkIndex="21" dir="s" state="o"/>
    <connection from="A0B0.126.00" to="B0B1" fromLane="3" toLane="2" via=":B0_22_0" tl="B0" linkIndex="22" dir="l" state="o"/>
    <connection from="A0B0.126.00" to="B0A0" fromLane="3" toLane="2" via=":B0_23_0" tl="B0" linkIndex="23" dir="t" state="o"/>
    <connection from="A0bottom0" to="bottom0A0" fromLane="2" toLane="2" via=":bottom0_0_0" tl="bottom0" linkIndex="0" dir="t" state="O"/>
    <connection from="A0left0" to="left0A0" fromLane="2" toLane="2" via=":left0_0_0" tl="left0" linkIndex="0" dir="t" state="O"/>
    <connection from="A1A0" to="A1A0.126.00" fromLane="0" toLane="0" via=":A1A0.126.00_0_0" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.126.00" fromLane="1" toLane="1" via=":A1A0.126.00_0_1" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.126.00" fromLane="2" toLane="2" via=":A1A0.126.00_0_2" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.126.00" fromLane="2" toLane="3" via=":A1A0.126.00_0_3" dir="s" state="M"/>
    <connection from="A1A0.126.00" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0.126.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0.126.00" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="O"/>
    <connection from="A1A0.126.00" to="A0bottom0" fromLane="2" toLane="2" via=":A0_1_2" tl="A0" linkIndex="3" dir="s" state="O"/>
    <connection from="A1A0.126.00" to="A0B0" fromLane="3" toLane="2" via=":A0_4_0" tl="A0" linkIndex="4" dir="l" state="o"/>
    <connection from="A1A0.126.00" to="A0A1" fromLane="3" toLane="2" via=":A0_5_0" tl="A0" linkIndex="5" dir="t" state="o"/>
    <connection from="A1B1" to="A1B1.126.00" fromLane="0" toLane="0" via=":A1B1.126.00_0_0" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.126.00" fromLane="1" toLane="1" via=":A1B1.126.00_0_1" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.126.00" fromLane="2" toLane="2" via=":A1B1.126.00_0_2" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.126.00" fromLane="2" toLane="3" via=":A1B1.126.00_0_3" dir="s" state="M"/>
    <connection from="A1B1.126.00" to="B1B0" fromLane="0" toLane="0" via=":B1_18_0" tl="B1" linkIndex="18" dir="r" state="o"/>
    <connection from="A1B1.126.00" to="B1right1" fromLane="0" toLane="0" via=":B1_19_0" tl="B1" linkIndex="19" dir="s" state="o"/>
    <connection from="A1B1.126.00" to="B1right1" fromLane="1" toLane="1" via=":B1_19_1" tl="B1" linkIndex="20" dir="s" state="o"/>
    <connection from="A1B1.126.00" to="B1right1" fromLane="2" toLane="2" via=":B1_19_2" tl="B1" linkIndex="21" dir="s" state="o"/>
    <connection from="A1B1.126.00" to="B1top1" fromLane="3" toLane="2" via=":B1_22_0" tl="B1" linkIndex="22" dir="l" state="o"/>
    <connection from="A1B1.126.00" to="B1A1" fromLane="3" toLane="2" via=":B1_23_0" tl="B1" linkIndex="23" dir="t" state="o"/>
    <connection from="A1left1" to="left1A1" fromLane="2" toLane="2" via=":left1_0_0" tl="left1" linkIndex="0" dir="t" state="O"/>
    <connection from="A1top0" to="top0A1" fromLane="2" toLane="2" via=":top0_0_0" tl="top0" linkIndex="0" dir="t" state="O"/>
    <connection from="B0A0" to="B0A0.126.00" fromLane="0" toLane="0" via=":B0A0.126.00_0_0" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.126.00" fromLane="1" toLane="1" via=":B0A0.126.00_0_1" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.126.00" fromLane="2" toLane="2" via=":B0A0.126.00_0_2" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.126.00" fromLane="2" toLane="3" via=":B0A0.126.00_0_3" dir="s" state="M"/>
    <connection from="B0A0.126.00" to="A0A1" fromLane="0" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="r" state="o"/>
    <connection from="B0A0.126.00" to="A0left0" fromLane="0" toLane="0" via=":A0_7_0" tl="A0" linkIndex="7" dir="s" state="o"/>
    <connection from="B0A0.126.00" to="A0left0" fromLane="1" toLane="1" via=":A0_7_1" tl="A0" linkIndex="8" dir="s" state="o"/>
    <connection from="B0A0.126.00" to="A0left0" fromLane="2" toLane="2" via=":A0_7_2" tl="A0" linkIndex="9" dir="s" state="o"/>
    <connection from="B0A0.126.00" to="A0bottom0" fromLane="3" toLane="2" via=":A0_10_0" tl="A0" linkIndex="10" dir="l" state="o"/>
    <connection from="B0A0.126.00" to="A0B0" fromLane="3" toLane="2" via=":A0_11_0" tl="A0" linkIndex="11" dir="t" state="o"/>
    <connection from="B0B1" to="B0B1.126.00" fromLane="0" toLane="0" via=":B0B1.126.00_0_0" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.126.00" fromLane="1" toLane="1" via=":B0B1.126.00_0_1" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.126.00" fromLane="2" toLane="2" via=":B0B1.126.00_0_2" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.126.00" fromLane="2" toLane="3" via=":B0B1.126.00_0_3" dir="s" state="M"/>
    <connection from="B0B1.126.00" to="B1right1" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="O"/>
    <connection from="B0B1.126.00" to="B1top1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="O"/>
    <connection from="B0B1.126.00" to="B1top1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="O"/>
    <connection from="B0B1.126.00" to="B1top1" fromLane="2" toLane="2" via=":B1_13_2" tl="B1" linkIndex="15" dir="s" state="O"/>
    <connection from="B0B1.126.00" to="B1A1" fromLane="3" toLane="2" via=":B1_16_0" tl="B1" linkIndex="16" dir="l" state="o"/>
    <connection from="B0B1.126.00" to="B1B0" fromLane="3" toLane="2" via=":B1_17_0" tl="B1" linkIndex="17" dir="t" state="o"/>
    <connection from="B0bottom1" to="bottom1B0" fromLane="2" toLane="2" via=":bottom1_0_0" tl="bottom1" linkIndex="0" dir="t" state="O"/>
    <connection from="B0right0" to="right0B0" fromLane="2" toLane="2" via=":right0_0_0" tl="right0" linkIndex="0" dir="t" state="O"/>
    <connection from="B1A1" to="B1A1.126.00" fromLane="0" toLane="0" via=":B1A1.126.00_0_0" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.126.00" fromLane="1" toLane="1" via=":B1A1.126.00_0_1" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.126.00" fromLane="2" toLane="2" via=":B1A1.126.00_0_2" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.126.00" fromLane="2" toLane="3" via=":B1A1.126.00_0_3" dir="s" state="M"/>
    <connection from="B1A1.126.00" to="A1top0" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="o"/>
    <connection from="B1A1.126.00" to="A1left1" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="B1A1.126.00" to="A1left1" fromLane="1" toLane="1" via=":A1_7_1" tl="A1" linkIndex="8" dir="s" state="o"/>
    <connection from="B1A1.126.00" to="A1left1" fromLane="2" toLane="2" via=":A1_7_2" tl="A1" linkIndex="9" dir="s" state="o"/>
    <connection from="B1A1.126.00" to="A1A0" fromLane="3" toLane="2" via=":A1_10_0" tl="A1" linkIndex="10" dir="l" state="o"/>
    <connection from="B1A1.126.00" to="A1B1" fromLane="3" toLane="2" via=":A1_11_0" tl="A1" linkIndex="11" dir="t" state="o"/>
    <connection from="B1B0" to="B1B0.126.00" fromLane="0" toLane="0" via=":B1B0.126.00_0_0" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.126.00" fromLane="1" toLane="1" via=":B1B0.126.00_0_1" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.126.00" fromLane="2" toLane="2" via=":B1B0.126.00_0_2" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.126.00" fromLane="2" toLane="3" via=":B1B0.126.00_0_3" dir="s" state="M"/>
    <connection from="B1B0.126.00" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0.126.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0.126.00" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="O"/>
    <connection from="B1B0.126.00" to="B0bottom1" fromLane="2" toLane="2" via=":B0_1_2" tl="B0" linkIndex="3" dir="s" state="O"/>
    <connection from="B1B0.126.00" to="B0right0" fromLane="3" toLane="2" via=":B0_4_0" tl="B0" linkIndex="4" dir="l" state="o"/>
    <connection from="B1B0.126.00" to="B0B1" fromLane="3" toLane="2" via=":B0_5_0" tl="B0" linkIndex="5" dir="t" state="o"/>
    <connection from="B1right1" to="right1B1" fromLane="2" toLane="2" via=":right1_0_0" tl="right1" linkIndex="0" dir="t" state="O"/>
    <connection from="B1top1" to="top1B1" fromLane="2" toLane="2" via=":top1_0_0" tl="top1" linkIndex="0" dir="t" state="O"/>
    <connection from="bottom0A0" to="bottom0A0.126.00" fromLane="0" toLane="0" via=":bottom0A0.126.00_0_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.126.00" fromLane="1" toLane="1" via=":bottom0A0.126.00_0_1" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.126.00" fromLane="2" toLane="2" via=":bottom0A0.126.00_0_2" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.126.00" fromLane="2" toLane="3" via=":bottom0A0.126.00_0_3" dir="s" state="M"/>
    <connection from="bottom0A0.126.00" to="A0B0" fromLane="0" toLane="0" via=":A0_12_0" tl="A0" linkIndex="12" dir="r" state="O"/>
    <connection from="bottom0A0.126.00" to="A0A1" fromLane="0" toLane="0" via=":A0_13_0" tl="A0" linkIndex="13" dir="s" state="O"/>
    <connection from="bottom0A0.126.00" to="A0A1" fromLane="1" toLane="1" via=":A0_13_1" tl="A0" linkIndex="14" dir="s" state="O"/>
    <connection from="bottom0A0.126.00" to="A0A1" fromLane="2" toLane="2" via=":A0_13_2" tl="A0" linkIndex="15" dir="s" state="O"/>
    <connection from="bottom0A0.126.00" to="A0left0" fromLane="3" toLane="2" via=":A0_16_0" tl="A0" linkIndex="16" dir="l" state="o"/>
    <connection from="bottom0A0.126.00" to="A0bottom0" fromLane="3" toLane="2" via=":A0_17_0" tl="A0" linkIndex="17" dir="t" state="o"/>
    <connection from="bottom1B0" to="bottom1B0.126.00" fromLane="0" toLane="0" via=":bottom1B0.126.00_0_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.126.00" fromLane="1" toLane="1" via=":bottom1B0.126.00_0_1" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.126.00" fromLane="2" toLane="2" via=":bottom1B0.126.00_0_2" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.126.00" fromLane="2" toLane="3" via=":bottom1B0.126.00_0_3" dir="s" state="M"/>
    <connection from="bottom1B0.126.00" to="B0right0" fromLane="0" toLane="0" via=":B0_12_0" tl="B0" linkIndex="12" dir="r" state="O"/>
    <connection from="bottom1B0.126.00" to="B0B1" fromLane="0" toLane="0" via=":B0_13_0" tl="B0" linkIndex="13" dir="s" state="O"/>
    <connection from="bottom1B0.126.00" to="B0B1" fromLane="1" toLane="1" via=":B0_13_1" tl="B0" linkIndex="14" dir="s" state="O"/>
    <connection from="bottom1B0.126.00" to="B0B1" fromLane="2" toLane="2" via=":B0_13_2" tl="B0" linkIndex="15" dir="s" state="O"/>
    <connection from="bottom1B0.126.00" to="B0A0" fromLane="3" toLane="2" via=":B0_16_0" tl="B0" linkIndex="16" dir="l" state="o"/>
    <connection from="bottom1B0.126.00" to="B0bottom1" fromLane="3" toLane="2" via=":B0_17_0" tl="B0" linkIndex="17" dir="t" state="o"/>
    <connection from="left0A0" to="left0A0.126.00" fromLane="0" toLane="0" via=":left0A0.126.00_0_0" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.126.00" fromLane="1" toLane="1" via=":left0A0.126.00_0_1" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.126.00" fromLane="2" toLane="2" via=":left0A0.126.00_0_2" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.126.00" fromLane="2" toLane="3" via=":left0A0.126.00_0_3" dir="s" state="M"/>
    <connection from="left0A0.126.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_18_0" tl="A0" linkIndex="18" dir="r" state="o"/>
    <connection from="left0A0.126.00" to="A0B0" fromLane="0" toLane="0" via=":A0_19_0" tl="A0" linkIndex="19" dir="s" state="o"/>
    <connection from="left0A0.126.00" to="A0B0" fromLane="1" toLane="1" via=":A0_19_1" tl="A0" linkIndex="20" dir="s" state="o"/>
    <connection from="left0A0.126.00" to="A0B0" fromLane="2" toLane="2" via=":A0_19_2" tl="A0" linkIndex="21" dir="s" state="o"/>
    <connection from="left0A0.126.00" to="A0A1" fromLane="3" toLane="2" via=":A0_22_0" tl="A0" linkIndex="22" dir="l" state="o"/>
    <connection from="left0A0.126.00" to="A0left0" fromLane="3" toLane="2" via=":A0_23_0" tl="A0" linkIndex="23" dir="t" state="o"/>
    <connection from="left1A1" to="left1A1.126.00" fromLane="0" toLane="0" via=":left1A1.126.00_0_0" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.126.00" fromLane="1" toLane="1" via=":left1A1.126.00_0_1" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.126.00" fromLane="2" toLane="2" via=":left1A1.126.00_0_2" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.126.00" fromLane="2" toLane="3" via=":left1A1.126.00_0_3" dir="s" state="M"/>
    <connection from="left1A1.126.00" to="A1A0" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="r" state="o"/>
    <connection from="left1A1.126.00" to="A1B1" fromLane="0" toLane="0" via=":A1_19_0" tl="A1" linkIndex="19" dir="s" state="o"/>
    <connection from="left1A1.126.00" to="A1B1" fromLane="1" toLane="1" via=":A1_19_1" tl="A1" linkIndex="20" dir="s" state="o"/>
    <connection from="left1A1.126.00" to="A1B1" fromLane="2" toLane="2" via=":A1_19_2" tl="A1" linkIndex="21" dir="s" state="o"/>
    <connection from="left1A1.126.00" to="A1top0" fromLane="3" toLane="2" via=":A1_22_0" tl="A1" linkIndex="22" dir="l" state="o"/>
    <connection from="left1A1.126.00" to="A1left1" fromLane="3" toLane="2" via=":A1_23_0" tl="A1" linkIndex="23" dir="t" state="o"/>
    <connection from="right0B0" to="right0B0.126.00" fromLane="0" toLane="0" via=":right0B0.126.00_0_0" dir="s" state="M"/>
    <connection from="right0B0" to="right0B0.126.00" fromLane="1" toLane="1" via=":right0B0.126.00_0_1" dir="s" state="M"/>
    <connection from="right0B0" to="right0B0.126.00" fromLane="2" toLane="2" via=":right0B0.126.00_0_2" dir="s" state="M"/>
    <connection from="right0B0" to="right0B0.126.00" fromLane="2" toLane="3" via=":right0B0.126.00_0_3" dir="s" state="M"/>
    <connection from="right0B0.126.00" to="B0B1" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="r" state="o"/>
    <connection from="right0B0.126.00" to="B0A0" fromLane="0" toLane="0" via=":B0_7_0" tl="B0" linkIndex="7" dir="s" state="o"/>
    <connection from="right0B0.126.00" to="B0A0" fromLane="1" toLane="1" via=":B0_7_1" tl="B0" linkIndex="8" dir="s" state="o"/>
    <connection from="right0B0.126.00" to="B0A0" fromLane="2" toLane="2" via=":B0_7_2" tl="B0" linkIndex="9" dir="s" state="o"/>
    <connection from="right0B0.126.00" to="B0bottom1" fromLane="3" toLane="2" via=":B0_10_0" tl="B0" linkIndex="10" dir="l" state="o"/>
    <connection from="right0B0.126.00" to="B0right0" fromLane="3" toLane="2" via=":B0_11_0" tl="B0" linkIndex="11" dir="t" state="o"/>
    <connection from="right1B1" to="right1B1.126.00" fromLane="0" toLane="0" via=":right1B1.126.00_0_0" dir="s" state="M"/>
    <connection from="right1B1" to="right1B1.126.00" fromLane="1" toLane="1" via=":right1B1.126.00_0_1" dir="s" state="M"/>
    <connection from="right1B1" to="right1B1.126.00" fromLane="2" toLane="2" via=":right1B1.126.00_0_2" dir="s" state="M"/>
    <connection from="right1B1" to="right1B1.126.00" fromLane="2" toLane="3" via=":right1B1.126.00_0_3" dir="s" state="M"/>
    <connection from="right1B1.126.00" to="B1top1" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="o"/>
    <connection from="right1B1.126.00" to="B1A1" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="right1B1.126.00" to="B1A1" fromLane="1" toLane="1" via=":B1_7_1" tl="B1" linkIndex="8" dir="s" state="o"/>
    <connection from="right1B1.126.00" to="B1A1" fromLane="2" toLane="2" via=":B1_7_2" tl="B1" linkIndex="9" dir="s" state="o"/>
    <connection from="right1B1.126.00" to="B1B0" fromLane="3" toLane="2" via=":B1_10_0" tl="B1" linkIndex="10" dir="l" state="o"/>
    <connection from="right1B1.126.00" to="B1right1" fromLane="3" toLane="2" via=":B1_11_0" tl="B1" linkIndex="11" dir="t" state="o"/>
    <connection from="top0A1" to="top0A1.126.00" fromLane="0" toLane="0" via=":top0A1.126.00_0_0" dir="s" state="M"/>
    <connection from="top0A1" to="top0A1.126.00" fromLane="1" toLane="1" via=":top0A1.126.00_0_1" dir="s" state="M"/>
    <connection from="top0A1" to="top0A1.126.00" fromLane="2" toLane="2" via=":top0A1.126.00_0_2" dir="s" state="M"/>
    <connection from="top0A1" to="top0A1.126.00" fromLane="2" toLane="3" via=":top0A1.126.00_0_3" dir="s" state="M"/>
    <connection from="top0A1.126.00" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A1.126.00" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A1.126.00" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="top0A1.126.00" to="A1A0" fromLane="2" toLane="2" via=":A1_1_2" tl="A1" linkIndex="3" dir="s" state="O"/>
    <connection from="top0A1.126.00" to="A1B1" fromLane="3" toLane="2" via=":A1_4_0" tl="A1" linkIndex="4" dir="l" state="o"/>
    <connection from="top0A1.126.00" to="A1top0" fromLane="3" toLane="2" via=":A1_5_0" tl="A1" linkIndex="5" dir="t" state="o"/>
    <connection from="top1B1" to="top1B1.126.00" fromLane="0" toLane="0" via=":top1B1.126.00_0_0" dir="s" state="M"/>
    <connection from="top1B1" to="top1B1.126.00" fromLane="1" toLane="1" via=":top1B1.126.00_0_1" dir="s" state="M"/>
    <connection from="top1B1" to="top1B1.126.00" fromLane="2" toLane="2" via=":top1B1.126.00_0_2" dir="s" state="M"/>
    <connection from="top1B1" to="top1B1.126.00" fromLane="2" toLane="3" via=":top1B1.126.00_0_3" dir="s" state="M"/>
    <connection from="top1B1.126.00" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B1.126.00" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B1.126.00" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="top1B1.126.00" to="B1B0" fromLane="2" toLane="2" via=":B1_1_2" tl="B1" linkIndex="3" dir="s" state="O"/>
    <connection from="top1B1.126.00" to="B1right1" fromLane="3" toLane="2" via=":B1_4_0" tl="B1" linkIndex="4" dir="l" state="o"/>
    <connection from="top1B1.126.00" to="B1top1" fromLane="3" toLane="2" via=":B1_5_0" tl="B1" linkIndex="5" dir="t" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_4" to="A0B0" fromLane="0" toLane="2" via=":A0_24_0" dir="l" state="m"/>
    <connection from=":A0_24" to="A0B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_5" to="A0A1" fromLane="0" toLane="2" via=":A0_25_0" dir="t" state="m"/>
    <connection from=":A0_25" to="A0A1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A0_6" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_7" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_7" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_7" to="A0left0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_10" to="A0bottom0" fromLane="0" toLane="2" via=":A0_26_0" dir="l" state="m"/>
    <connection from=":A0_26" to="A0bottom0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_11" to="A0B0" fromLane="0" toLane="2" via=":A0_27_0" dir="t" state="m"/>
    <connection from=":A0_27" to="A0B0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A0_12" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_13" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_13" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_13" to="A0A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_16" to="A0left0" fromLane="0" toLane="2" via=":A0_28_0" dir="l" state="m"/>
    <connection from=":A0_28" to="A0left0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_17" to="A0bottom0" fromLane="0" toLane="2" via=":A0_29_0" dir="t" state="m"/>
    <connection from=":A0_29" to="A0bottom0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A0_18" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_19" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_19" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_19" to="A0B0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_22" to="A0A1" fromLane="0" toLane="2" via=":A0_30_0" dir="l" state="m"/>
    <connection from=":A0_30" to="A0A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_23" to="A0left0" fromLane="0" toLane="2" via=":A0_31_0" dir="t" state="m"/>
    <connection from=":A0_31" to="A0left0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A0A1.126.00_0" to="A0A1.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0A1.126.00_0" to="A0A1.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0A1.126.00_0" to="A0A1.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0A1.126.00_0" to="A0A1.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":A0B0.126.00_0" to="A0B0.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0B0.126.00_0" to="A0B0.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0B0.126.00_0" to="A0B0.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0B0.126.00_0" to="A0B0.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="2" via=":A1_24_0" dir="l" state="m"/>
    <connection from=":A1_24" to="A1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_5" to="A1top0" fromLane="0" toLane="2" via=":A1_25_0" dir="t" state="m"/>
    <connection from=":A1_25" to="A1top0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A1_6" to="A1top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1left1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_10" to="A1A0" fromLane="0" toLane="2" via=":A1_26_0" dir="l" state="m"/>
    <connection from=":A1_26" to="A1A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_11" to="A1B1" fromLane="0" toLane="2" via=":A1_27_0" dir="t" state="m"/>
    <connection from=":A1_27" to="A1B1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_13" to="A1top0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_16" to="A1left1" fromLane="0" toLane="2" via=":A1_28_0" dir="l" state="m"/>
    <connection from=":A1_28" to="A1left1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_17" to="A1A0" fromLane="0" toLane="2" via=":A1_29_0" dir="t" state="m"/>
    <connection from=":A1_29" to="A1A0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A1_18" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_19" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_22" to="A1top0" fromLane="0" toLane="2" via=":A1_30_0" dir="l" state="m"/>
    <connection from=":A1_30" to="A1top0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_23" to="A1left1" fromLane="0" toLane="2" via=":A1_31_0" dir="t" state="m"/>
    <connection from=":A1_31" to="A1left1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":A1A0.126.00_0" to="A1A0.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A0.126.00_0" to="A1A0.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1A0.126.00_0" to="A1A0.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1A0.126.00_0" to="A1A0.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":A1B1.126.00_0" to="A1B1.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B1.126.00_0" to="A1B1.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B1.126.00_0" to="A1B1.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1B1.126.00_0" to="A1B1.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_4" to="B0right0" fromLane="0" toLane="2" via=":B0_24_0" dir="l" state="m"/>
    <connection from=":B0_24" to="B0right0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="2" via=":B0_25_0" dir="t" state="m"/>
    <connection from=":B0_25" to="B0B1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_7" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_7" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0A0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_10" to="B0bottom1" fromLane="0" toLane="2" via=":B0_26_0" dir="l" state="m"/>
    <connection from=":B0_26" to="B0bottom1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_11" to="B0right0" fromLane="0" toLane="2" via=":B0_27_0" dir="t" state="m"/>
    <connection from=":B0_27" to="B0right0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B0_12" to="B0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_13" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_13" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_13" to="B0B1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_16" to="B0A0" fromLane="0" toLane="2" via=":B0_28_0" dir="l" state="m"/>
    <connection from=":B0_28" to="B0A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_17" to="B0bottom1" fromLane="0" toLane="2" via=":B0_29_0" dir="t" state="m"/>
    <connection from=":B0_29" to="B0bottom1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B0_18" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_19" to="B0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_19" to="B0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_19" to="B0right0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_22" to="B0B1" fromLane="0" toLane="2" via=":B0_30_0" dir="l" state="m"/>
    <connection from=":B0_30" to="B0B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_23" to="B0A0" fromLane="0" toLane="2" via=":B0_31_0" dir="t" state="m"/>
    <connection from=":B0_31" to="B0A0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B0A0.126.00_0" to="B0A0.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0A0.126.00_0" to="B0A0.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0A0.126.00_0" to="B0A0.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0A0.126.00_0" to="B0A0.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":B0B1.126.00_0" to="B0B1.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0B1.126.00_0" to="B0B1.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0B1.126.00_0" to="B0B1.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0B1.126.00_0" to="B0B1.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_4" to="B1right1" fromLane="0" toLane="2" via=":B1_24_0" dir="l" state="m"/>
    <connection from=":B1_24" to="B1right1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_5" to="B1top1" fromLane="0" toLane="2" via=":B1_25_0" dir="t" state="m"/>
    <connection from=":B1_25" to="B1top1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B1_6" to="B1top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_10" to="B1B0" fromLane="0" toLane="2" via=":B1_26_0" dir="l" state="m"/>
    <connection from=":B1_26" to="B1B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_11" to="B1right1" fromLane="0" toLane="2" via=":B1_27_0" dir="t" state="m"/>
    <connection from=":B1_27" to="B1right1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B1_12" to="B1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1top1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="2" via=":B1_28_0" dir="l" state="m"/>
    <connection from=":B1_28" to="B1A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="2" via=":B1_29_0" dir="t" state="m"/>
    <connection from=":B1_29" to="B1B0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B1_18" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_19" to="B1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_19" to="B1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_19" to="B1right1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_22" to="B1top1" fromLane="0" toLane="2" via=":B1_30_0" dir="l" state="m"/>
    <connection from=":B1_30" to="B1top1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_23" to="B1A1" fromLane="0" toLane="2" via=":B1_31_0" dir="t" state="m"/>
    <connection from=":B1_31" to="B1A1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":B1A1.126.00_0" to="B1A1.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1A1.126.00_0" to="B1A1.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1A1.126.00_0" to="B1A1.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1A1.126.00_0" to="B1A1.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":B1B0.126.00_0" to="B1B0.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B0.126.00_0" to="B1B0.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B0.126.00_0" to="B1B0.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B0.126.00_0" to="B1B0.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":bottom0_0" to="bottom0A0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":bottom0A0.126.00_0" to="bottom0A0.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom0A0.126.00_0" to="bottom0A0.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom0A0.126.00_0" to="bottom0A0.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom0A0.126.00_0" to="bottom0A0.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":bottom1_0" to="bottom1B0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":bottom1B0.126.00_0" to="bottom1B0.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom1B0.126.00_0" to="bottom1B0.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom1B0.126.00_0" to="bottom1B0.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom1B0.126.00_0" to="bottom1B0.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":left0_0" to="left0A0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":left0A0.126.00_0" to="left0A0.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left0A0.126.00_0" to="left0A0.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left0A0.126.00_0" to="left0A0.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left0A0.126.00_0" to="left0A0.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":left1_0" to="left1A1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":left1A1.126.00_0" to="left1A1.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left1A1.126.00_0" to="left1A1.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left1A1.126.00_0" to="left1A1.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left1A1.126.00_0" to="left1A1.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":right0_0" to="right0B0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":right0B0.126.00_0" to="right0B0.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right0B0.126.00_0" to="right0B0.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right0B0.126.00_0" to="right0B0.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right0B0.126.00_0" to="right0B0.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":right1_0" to="right1B1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":right1B1.126.00_0" to="right1B1.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right1B1.126.00_0" to="right1B1.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right1B1.126.00_0" to="right1B1.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right1B1.126.00_0" to="right1B1.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":top0_0" to="top0A1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":top0A1.126.00_0" to="top0A1.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top0A1.126.00_0" to="top0A1.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top0A1.126.00_0" to="top0A1.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top0A1.126.00_0" to="top0A1.126.00" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":top1_0" to="top1B1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":top1B1.126.00_0" to="top1B1.126.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top1B1.126.00_0" to="top1B1.126.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top1B1.126.00_0" to="top1B1.126.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top1B1.126.00_0" to="top1B1.126.00" fromLane="3" toLane="3" dir="s" state="M"/>

</net>
