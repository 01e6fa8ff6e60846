<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 22:51:00.537514 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="stl.net.xml"/>
    <output-trip-file value="trips.xml"/>
    <route-file value="stl.rou.xml"/>
    <prefix value="t"/>
    <fringe-factor value="20"/>
    <seed value="7"/>
    <end value="900.0"/>
    <period value="1.5"/>
</configuration>
-->

<!-- generated on 2026-12-17T22:51:00.497164+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="stl.net.xml"/>
        <route-files value="trips.xml"/>
    </input>

    <output>
        <output-file value="stl.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="t0" depart="0.00">
        <route edges="left0A0 left0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t1" depart="1.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t2" depart="3.00">
        <route edges="left1A1 left1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t3" depart="4.50">
        <route edges="B0B1 B0B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t4" depart="6.00">
        <route edges="A1B1 A1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t5" depart="7.50">
        <route edges="B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t7" depart="10.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t8" depart="12.00">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t9" depart="13.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t10" depart="15.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t11" depart="16.50">
        <route edges="top0A1 top0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t12" depart="18.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t13" depart="19.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t14" depart="21.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t15" depart="22.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t16" depart="24.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t17" depart="25.50">
        <route edges="B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t18" depart="27.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t20" depart="30.00">
        <route edges="left1A1 left1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t21" depart="31.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t22" depart="33.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t23" depart="34.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t24" depart="36.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t25" depart="37.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t26" depart="39.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t27" depart="40.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0A0 B0A0.126.00"/>
    </vehicle>
    <vehicle id="t29" depart="43.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t30" depart="45.00">
        <route edges="top0A1 top0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t31" depart="46.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t32" depart="48.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t33" depart="49.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t34" depart="51.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t36" depart="54.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0 top0A1 top0A1.126.00"/>
    </vehicle>
    <vehicle id="t37" depart="55.50">
        <route edges="top0A1 top0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t38" depart="57.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t39" depart="58.50">
        <route edges="A1A0 A1A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t40" depart="60.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t41" depart="61.50">
        <route edges="B0B1 B0B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t42" depart="63.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1A0 A1A0.126.00"/>
    </vehicle>
    <vehicle id="t43" depart="64.50">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t44" depart="66.00">
        <route edges="B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t45" depart="67.50">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t46" depart="69.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t47" depart="70.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t48" depart="72.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t49" depart="73.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t50" depart="75.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t51" depart="76.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00"/>
    </vehicle>
    <vehicle id="t52" depart="78.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t53" depart="79.50">
        <route edges="A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t54" depart="81.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t55" depart="82.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t56" depart="84.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t57" depart="85.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t58" depart="87.00">
        <route edges="top1B1 top1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t59" depart="88.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t60" depart="90.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t61" depart="91.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t63" depart="94.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t64" depart="96.00">
        <route edges="left0A0 left0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t65" depart="97.50">
        <route edges="A0A1 A0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t66" depart="99.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t67" depart="100.50">
        <route edges="A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t68" depart="102.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t69" depart="103.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t70" depart="105.00">
        <route edges="left0A0 left0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t71" depart="106.50">
        <route edges="top0A1 top0A1.126.00"/>
    </vehicle>
    <vehicle id="t72" depart="108.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00"/>
    </vehicle>
    <vehicle id="t74" depart="111.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t75" depart="112.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t76" depart="114.00">
        <route edges="A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t77" depart="115.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t79" depart="118.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0right0 right0B0 right0B0.126.00"/>
    </vehicle>
    <vehicle id="t80" depart="120.00">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t81" depart="121.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t82" depart="123.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t83" depart="124.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t84" depart="126.00">
        <route edges="left0A0 left0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t85" depart="127.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1right1 right1B1 right1B1.126.00"/>
    </vehicle>
    <vehicle id="t86" depart="129.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t87" depart="130.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t88" depart="132.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t89" depart="133.50">
        <route edges="left0A0 left0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t91" depart="136.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t92" depart="138.00">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t93" depart="139.50">
        <route edges="top1B1 top1B1.126.00 B1right1 right1B1 right1B1.126.00"/>
    </vehicle>
    <vehicle id="t94" depart="141.00">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t95" depart="142.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t97" depart="145.50">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t98" depart="147.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0A0"/>
    </vehicle>
    <vehicle id="t101" depart="151.50">
        <route edges="top1B1 top1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t102" depart="153.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t103" depart="154.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t104" depart="156.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t105" depart="157.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t106" depart="159.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t107" depart="160.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t108" depart="162.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t109" depart="163.50">
        <route edges="top1B1 top1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t110" depart="165.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t111" depart="166.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t112" depart="168.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t113" depart="169.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0"/>
    </vehicle>
    <vehicle id="t114" depart="171.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t115" depart="172.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t116" depart="174.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t117" depart="175.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t118" depart="177.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t119" depart="178.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t120" depart="180.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t121" depart="181.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t122" depart="183.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t123" depart="184.50">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t124" depart="186.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t125" depart="187.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t126" depart="189.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0B0 A0B0.126.00"/>
    </vehicle>
    <vehicle id="t127" depart="190.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t128" depart="192.00">
        <route edges="A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t129" depart="193.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t130" depart="195.00">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t131" depart="196.50">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t132" depart="198.00">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t133" depart="199.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t134" depart="201.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t135" depart="202.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t136" depart="204.00">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t137" depart="205.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t138" depart="207.00">
        <route edges="right0B0 right0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t139" depart="208.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t140" depart="210.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t141" depart="211.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t142" depart="213.00">
        <route edges="right1B1 right1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t143" depart="214.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1B1 A1B1.126.00"/>
    </vehicle>
    <vehicle id="t144" depart="216.00">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t145" depart="217.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t146" depart="219.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t149" depart="223.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t150" depart="225.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t151" depart="226.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t153" depart="229.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t154" depart="231.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0A0 B0A0.126.00"/>
    </vehicle>
    <vehicle id="t155" depart="232.50">
        <route edges="top1B1 top1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t156" depart="234.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t157" depart="235.50">
        <route edges="left1A1 left1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t159" depart="238.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0B0 A0B0.126.00"/>
    </vehicle>
    <vehicle id="t160" depart="240.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t162" depart="243.00">
        <route edges="right0B0 right0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t164" depart="246.00">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0 left0A0 left0A0.126.00"/>
    </vehicle>
    <vehicle id="t165" depart="247.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t167" depart="250.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t168" depart="252.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t169" depart="253.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00"/>
    </vehicle>
    <vehicle id="t170" depart="255.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t171" depart="256.50">
        <route edges="right0B0 right0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t172" depart="258.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t173" depart="259.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t175" depart="262.50">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t177" depart="265.50">
        <route edges="B1A1 B1A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t178" depart="267.00">
        <route edges="left1A1 left1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t179" depart="268.50">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t180" depart="270.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t181" depart="271.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t182" depart="273.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t185" depart="277.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t186" depart="279.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t187" depart="280.50">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00"/>
    </vehicle>
    <vehicle id="t188" depart="282.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0B0"/>
    </vehicle>
    <vehicle id="t189" depart="283.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t190" depart="285.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t191" depart="286.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t192" depart="288.00">
        <route edges="top0A1 top0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t193" depart="289.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t194" depart="291.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t195" depart="292.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0right0 right0B0 right0B0.126.00"/>
    </vehicle>
    <vehicle id="t196" depart="294.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t197" depart="295.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t198" depart="297.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t199" depart="298.50">
        <route edges="B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t201" depart="301.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t203" depart="304.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t204" depart="306.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1A0"/>
    </vehicle>
    <vehicle id="t205" depart="307.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t206" depart="309.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t207" depart="310.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0 bottom0A0 bottom0A0.126.00"/>
    </vehicle>
    <vehicle id="t208" depart="312.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t209" depart="313.50">
        <route edges="bottom1B0 bottom1B0.126.00"/>
    </vehicle>
    <vehicle id="t210" depart="315.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t211" depart="316.50">
        <route edges="A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t212" depart="318.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t214" depart="321.00">
        <route edges="A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t215" depart="322.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t217" depart="325.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t218" depart="327.00">
        <route edges="right0B0 right0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t219" depart="328.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t220" depart="330.00">
        <route edges="right1B1 right1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t221" depart="331.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t222" depart="333.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t223" depart="334.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t224" depart="336.00">
        <route edges="B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t225" depart="337.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t226" depart="339.00">
        <route edges="right1B1 right1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t227" depart="340.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t228" depart="342.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t229" depart="343.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t230" depart="345.00">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t231" depart="346.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t232" depart="348.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t233" depart="349.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t234" depart="351.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t235" depart="352.50">
        <route edges="right0B0 right0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t236" depart="354.00">
        <route edges="right0B0 right0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t237" depart="355.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0A1"/>
    </vehicle>
    <vehicle id="t238" depart="357.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t239" depart="358.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t240" depart="360.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t241" depart="361.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1B1"/>
    </vehicle>
    <vehicle id="t243" depart="364.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t244" depart="366.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1left1 left1A1 left1A1.126.00"/>
    </vehicle>
    <vehicle id="t245" depart="367.50">
        <route edges="left1A1 left1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t246" depart="369.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t248" depart="372.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t249" depart="373.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1"/>
    </vehicle>
    <vehicle id="t250" depart="375.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t251" depart="376.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0B0"/>
    </vehicle>
    <vehicle id="t253" depart="379.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t254" depart="381.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t255" depart="382.50">
        <route edges="left1A1 left1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t256" depart="384.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t257" depart="385.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t258" depart="387.00">
        <route edges="top1B1 top1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t260" depart="390.00">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0 left0A0 left0A0.126.00"/>
    </vehicle>
    <vehicle id="t261" depart="391.50">
        <route edges="left1A1 left1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t262" depart="393.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t263" depart="394.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t264" depart="396.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t265" depart="397.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t266" depart="399.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t267" depart="400.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t268" depart="402.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t269" depart="403.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t270" depart="405.00">
        <route edges="A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0B1"/>
    </vehicle>
    <vehicle id="t271" depart="406.50">
        <route edges="left1A1 left1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t272" depart="408.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t273" depart="409.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t274" depart="411.00">
        <route edges="A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t275" depart="412.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t276" depart="414.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t277" depart="415.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t278" depart="417.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t280" depart="420.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t281" depart="421.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t282" depart="423.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t283" depart="424.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t284" depart="426.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t285" depart="427.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t286" depart="429.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t288" depart="432.00">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t289" depart="433.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t290" depart="435.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t291" depart="436.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t292" depart="438.00">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t293" depart="439.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t294" depart="441.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t295" depart="442.50">
        <route edges="left1A1 left1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t296" depart="444.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1B0 B1B0.126.00"/>
    </vehicle>
    <vehicle id="t297" depart="445.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1B1 A1B1.126.00"/>
    </vehicle>
    <vehicle id="t299" depart="448.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t300" depart="450.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t301" depart="451.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t302" depart="453.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t303" depart="454.50">
        <route edges="top1B1 top1B1.126.00"/>
    </vehicle>
    <vehicle id="t304" depart="456.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t305" depart="457.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t306" depart="459.00">
        <route edges="left0A0 left0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t307" depart="460.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00"/>
    </vehicle>
    <vehicle id="t308" depart="462.00">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t309" depart="463.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t310" depart="465.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t311" depart="466.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t313" depart="469.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t314" depart="471.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t315" depart="472.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t316" depart="474.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00"/>
    </vehicle>
    <vehicle id="t317" depart="475.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t318" depart="477.00">
        <route edges="top1B1 top1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t319" depart="478.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t321" depart="481.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t322" depart="483.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1"/>
    </vehicle>
    <vehicle id="t323" depart="484.50">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t324" depart="486.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t325" depart="487.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00"/>
    </vehicle>
    <vehicle id="t326" depart="489.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t327" depart="490.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t328" depart="492.00">
        <route edges="top1B1 top1B1.126.00 B1A1"/>
    </vehicle>
    <vehicle id="t329" depart="493.50">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t330" depart="495.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t332" depart="498.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t333" depart="499.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t334" depart="501.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1"/>
    </vehicle>
    <vehicle id="t335" depart="502.50">
        <route edges="right0B0 right0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t336" depart="504.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t337" depart="505.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t338" depart="507.00">
        <route edges="left0A0 left0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t339" depart="508.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00"/>
    </vehicle>
    <vehicle id="t340" depart="510.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t341" depart="511.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t343" depart="514.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00"/>
    </vehicle>
    <vehicle id="t344" depart="516.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t345" depart="517.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t346" depart="519.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t347" depart="520.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00"/>
    </vehicle>
    <vehicle id="t348" depart="522.00">
        <route edges="right1B1 right1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t349" depart="523.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t350" depart="525.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t351" depart="526.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t352" depart="528.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00"/>
    </vehicle>
    <vehicle id="t353" depart="529.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t354" depart="531.00">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t355" depart="532.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t356" depart="534.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t357" depart="535.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t358" depart="537.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t359" depart="538.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t360" depart="540.00">
        <route edges="right1B1 right1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t361" depart="541.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t362" depart="543.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1 left1A1 left1A1.126.00"/>
    </vehicle>
    <vehicle id="t363" depart="544.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t365" depart="547.50">
        <route edges="top1B1 top1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t366" depart="549.00">
        <route edges="right1B1 right1B1.126.00 B1top1 top1B1 top1B1.126.00"/>
    </vehicle>
    <vehicle id="t367" depart="550.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t368" depart="552.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t369" depart="553.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t370" depart="555.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t371" depart="556.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t372" depart="558.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1"/>
    </vehicle>
    <vehicle id="t373" depart="559.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t374" depart="561.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t375" depart="562.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t376" depart="564.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t377" depart="565.50">
        <route edges="top0A1 top0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t379" depart="568.50">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t380" depart="570.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t381" depart="571.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t382" depart="573.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t384" depart="576.00">
        <route edges="A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t385" depart="577.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1B1 A1B1.126.00"/>
    </vehicle>
    <vehicle id="t386" depart="579.00">
        <route edges="right1B1 right1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t387" depart="580.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t388" depart="582.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t389" depart="583.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t390" depart="585.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t391" depart="586.50">
        <route edges="A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t392" depart="588.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t393" depart="589.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t394" depart="591.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t395" depart="592.50">
        <route edges="top1B1 top1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t396" depart="594.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1"/>
    </vehicle>
    <vehicle id="t397" depart="595.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0B1"/>
    </vehicle>
    <vehicle id="t398" depart="597.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t399" depart="598.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00"/>
    </vehicle>
    <vehicle id="t400" depart="600.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t401" depart="601.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t402" depart="603.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t403" depart="604.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t405" depart="607.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t406" depart="609.00">
        <route edges="A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t407" depart="610.50">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0right0 right0B0 right0B0.126.00"/>
    </vehicle>
    <vehicle id="t409" depart="613.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t410" depart="615.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00"/>
    </vehicle>
    <vehicle id="t411" depart="616.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t412" depart="618.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t413" depart="619.50">
        <route edges="right0B0 right0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t414" depart="621.00">
        <route edges="right1B1 right1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t415" depart="622.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t416" depart="624.00">
        <route edges="top0A1 top0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t417" depart="625.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t418" depart="627.00">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t419" depart="628.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00"/>
    </vehicle>
    <vehicle id="t420" depart="630.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t421" depart="631.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t422" depart="633.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1top0 top0A1 top0A1.126.00"/>
    </vehicle>
    <vehicle id="t423" depart="634.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t424" depart="636.00">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t425" depart="637.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t426" depart="639.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t427" depart="640.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t429" depart="643.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t430" depart="645.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t431" depart="646.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t432" depart="648.00">
        <route edges="top0A1 top0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t433" depart="649.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t434" depart="651.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t435" depart="652.50">
        <route edges="right0B0 right0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t436" depart="654.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t437" depart="655.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t438" depart="657.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t439" depart="658.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t440" depart="660.00">
        <route edges="A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t441" depart="661.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t443" depart="664.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t445" depart="667.50">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t446" depart="669.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t447" depart="670.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t448" depart="672.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t449" depart="673.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t451" depart="676.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t452" depart="678.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1top1 top1B1 top1B1.126.00"/>
    </vehicle>
    <vehicle id="t453" depart="679.50">
        <route edges="left0A0 left0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t454" depart="681.00">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t456" depart="684.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t457" depart="685.50">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t458" depart="687.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t459" depart="688.50">
        <route edges="A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t460" depart="690.00">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t461" depart="691.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t462" depart="693.00">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t463" depart="694.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t464" depart="696.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t465" depart="697.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0B1"/>
    </vehicle>
    <vehicle id="t466" depart="699.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1 bottom1B0 bottom1B0.126.00"/>
    </vehicle>
    <vehicle id="t468" depart="702.00">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1left1 left1A1 left1A1.126.00"/>
    </vehicle>
    <vehicle id="t469" depart="703.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t470" depart="705.00">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t471" depart="706.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t472" depart="708.00">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t473" depart="709.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t474" depart="711.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t475" depart="712.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t476" depart="714.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t477" depart="715.50">
        <route edges="left1A1 left1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t478" depart="717.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1A0 A1A0.126.00"/>
    </vehicle>
    <vehicle id="t479" depart="718.50">
        <route edges="right1B1 right1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t481" depart="721.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t482" depart="723.00">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t483" depart="724.50">
        <route edges="right0B0 right0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t484" depart="726.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t485" depart="727.50">
        <route edges="left0A0 left0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t487" depart="730.50">
        <route edges="left1A1 left1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t488" depart="732.00">
        <route edges="A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t489" depart="733.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t490" depart="735.00">
        <route edges="right1B1 right1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t491" depart="736.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t492" depart="738.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t493" depart="739.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t494" depart="741.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t495" depart="742.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t496" depart="744.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t497" depart="745.50">
        <route edges="right1B1 right1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t498" depart="747.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t499" depart="748.50">
        <route edges="left1A1 left1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t500" depart="750.00">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t501" depart="751.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1top1 top1B1 top1B1.126.00"/>
    </vehicle>
    <vehicle id="t502" depart="753.00">
        <route edges="right1B1 right1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t503" depart="754.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0right0 right0B0 right0B0.126.00"/>
    </vehicle>
    <vehicle id="t504" depart="756.00">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0bottom0 bottom0A0 bottom0A0.126.00"/>
    </vehicle>
    <vehicle id="t505" depart="757.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t506" depart="759.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t507" depart="760.50">
        <route edges="B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t508" depart="762.00">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t509" depart="763.50">
        <route edges="top1B1 top1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t510" depart="765.00">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t511" depart="766.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t512" depart="768.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t513" depart="769.50">
        <route edges="left1A1 left1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t514" depart="771.00">
        <route edges="A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t515" depart="772.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t516" depart="774.00">
        <route edges="right1B1 right1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t517" depart="775.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t518" depart="777.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t519" depart="778.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t520" depart="780.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t521" depart="781.50">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t522" depart="783.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1top0 top0A1 top0A1.126.00"/>
    </vehicle>
    <vehicle id="t523" depart="784.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t524" depart="786.00">
        <route edges="top0A1 top0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t525" depart="787.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t526" depart="789.00">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t527" depart="790.50">
        <route edges="left1A1 left1A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t528" depart="792.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t529" depart="793.50">
        <route edges="top0A1 top0A1.126.00 A1B1"/>
    </vehicle>
    <vehicle id="t530" depart="795.00">
        <route edges="right0B0 right0B0.126.00 B0B1 B0B1.126.00 B1right1 right1B1 right1B1.126.00"/>
    </vehicle>
    <vehicle id="t531" depart="796.50">
        <route edges="right0B0 right0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t533" depart="799.50">
        <route edges="A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t534" depart="801.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t535" depart="802.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t536" depart="804.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t538" depart="807.00">
        <route edges="A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t539" depart="808.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t540" depart="810.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t541" depart="811.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t542" depart="813.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t543" depart="814.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t544" depart="816.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t545" depart="817.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t546" depart="819.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t547" depart="820.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t548" depart="822.00">
        <route edges="A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t549" depart="823.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t550" depart="825.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t551" depart="826.50">
        <route edges="top1B1 top1B1.126.00 B1B0"/>
    </vehicle>
    <vehicle id="t552" depart="828.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t553" depart="829.50">
        <route edges="B0A0 B0A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t554" depart="831.00">
        <route edges="left0A0 left0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t555" depart="832.50">
        <route edges="B0B1 B0B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t556" depart="834.00">
        <route edges="A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t557" depart="835.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t559" depart="838.50">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t560" depart="840.00">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t561" depart="841.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t562" depart="843.00">
        <route edges="B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t563" depart="844.50">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t565" depart="847.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t566" depart="849.00">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t567" depart="850.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t568" depart="852.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t569" depart="853.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t570" depart="855.00">
        <route edges="right1B1 right1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t571" depart="856.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t572" depart="858.00">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1top0"/>
    </vehicle>
    <vehicle id="t573" depart="859.50">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1B0 B1B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t574" depart="861.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t575" depart="862.50">
        <route edges="top1B1 top1B1.126.00 B1B0 B1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t576" depart="864.00">
        <route edges="top0A1 top0A1.126.00 A1A0 A1A0.126.00 A0B0"/>
    </vehicle>
    <vehicle id="t577" depart="865.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0A0 B0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t578" depart="867.00">
        <route edges="right1B1 right1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t579" depart="868.50">
        <route edges="right1B1 right1B1.126.00 B1A1 B1A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t580" depart="870.00">
        <route edges="top0A1 top0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t581" depart="871.50">
        <route edges="bottom1B0 bottom1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t582" depart="873.00">
        <route edges="right0B0 right0B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t583" depart="874.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0right0 right0B0 right0B0.126.00"/>
    </vehicle>
    <vehicle id="t584" depart="876.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t585" depart="877.50">
        <route edges="right1B1 right1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t586" depart="879.00">
        <route edges="left1A1 left1A1.126.00 A1B1 A1B1.126.00 B1A1 B1A1.126.00"/>
    </vehicle>
    <vehicle id="t587" depart="880.50">
        <route edges="right0B0 right0B0.126.00 B0A0 B0A0.126.00 A0A1 A0A1.126.00 A1left1"/>
    </vehicle>
    <vehicle id="t588" depart="882.00">
        <route edges="bottom1B0 bottom1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t589" depart="883.50">
        <route edges="B1B0 B1B0.126.00 B0B1 B0B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t590" depart="885.00">
        <route edges="bottom0A0 bottom0A0.126.00 A0bottom0"/>
    </vehicle>
    <vehicle id="t591" depart="886.50">
        <route edges="bottom0A0 bottom0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t592" depart="888.00">
        <route edges="left0A0 left0A0.126.00 A0left0"/>
    </vehicle>
    <vehicle id="t594" depart="891.00">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00 B0right0"/>
    </vehicle>
    <vehicle id="t595" depart="892.50">
        <route edges="right1B1 right1B1.126.00 B1B0 B1B0.126.00"/>
    </vehicle>
    <vehicle id="t596" depart="894.00">
        <route edges="B1A1 B1A1.126.00 A1A0 A1A0.126.00 A0B0 A0B0.126.00 B0bottom1"/>
    </vehicle>
    <vehicle id="t597" depart="895.50">
        <route edges="left0A0 left0A0.126.00 A0A1 A0A1.126.00 A1B1 A1B1.126.00 B1right1"/>
    </vehicle>
    <vehicle id="t598" depart="897.00">
        <route edges="top0A1 top0A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
    <vehicle id="t599" depart="898.50">
        <route edges="B1A1 B1A1.126.00 A1B1 A1B1.126.00 B1top1"/>
    </vehicle>
</routes>
