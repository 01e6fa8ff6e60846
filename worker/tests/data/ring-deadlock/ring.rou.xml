<?xml version="1.0" encoding="UTF-8"?>
<!-- 13 standing cars on each 95.2 m road of the ring, 7.515 m apart (front
     to front: length 5 m, minGap 2.5 m and 1.5 cm), the front one 1 cm before
     the junction, each bound two roads on. With the junctions' 2.58 m
     internal lanes the ring holds 0.28 m of slack per road: every front car
     waits for room on the next road, whose queue fills it. -->
<routes>
    <vehicle id="AB.0" depart="0.00" departPos="95.190" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.0" depart="0.00" departPos="95.190" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.0" depart="0.00" departPos="95.190" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.0" depart="0.00" departPos="95.190" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.1" depart="0.00" departPos="87.675" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.1" depart="0.00" departPos="87.675" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.1" depart="0.00" departPos="87.675" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.1" depart="0.00" departPos="87.675" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.2" depart="0.00" departPos="80.160" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.2" depart="0.00" departPos="80.160" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.2" depart="0.00" departPos="80.160" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.2" depart="0.00" departPos="80.160" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.3" depart="0.00" departPos="72.645" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.3" depart="0.00" departPos="72.645" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.3" depart="0.00" departPos="72.645" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.3" depart="0.00" departPos="72.645" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.4" depart="0.00" departPos="65.130" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.4" depart="0.00" departPos="65.130" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.4" depart="0.00" departPos="65.130" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.4" depart="0.00" departPos="65.130" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.5" depart="0.00" departPos="57.615" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.5" depart="0.00" departPos="57.615" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.5" depart="0.00" departPos="57.615" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.5" depart="0.00" departPos="57.615" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.6" depart="0.00" departPos="50.100" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.6" depart="0.00" departPos="50.100" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.6" depart="0.00" departPos="50.100" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.6" depart="0.00" departPos="50.100" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.7" depart="0.00" departPos="42.585" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.7" depart="0.00" departPos="42.585" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.7" depart="0.00" departPos="42.585" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.7" depart="0.00" departPos="42.585" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.8" depart="0.00" departPos="35.070" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.8" depart="0.00" departPos="35.070" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.8" depart="0.00" departPos="35.070" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.8" depart="0.00" departPos="35.070" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.9" depart="0.00" departPos="27.555" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.9" depart="0.00" departPos="27.555" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.9" depart="0.00" departPos="27.555" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.9" depart="0.00" departPos="27.555" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.10" depart="0.00" departPos="20.040" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.10" depart="0.00" departPos="20.040" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.10" depart="0.00" departPos="20.040" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.10" depart="0.00" departPos="20.040" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.11" depart="0.00" departPos="12.525" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.11" depart="0.00" departPos="12.525" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.11" depart="0.00" departPos="12.525" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.11" depart="0.00" departPos="12.525" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
    <vehicle id="AB.12" depart="0.00" departPos="5.010" departSpeed="0">
        <route edges="AB BC CD"/>
    </vehicle>
    <vehicle id="BC.12" depart="0.00" departPos="5.010" departSpeed="0">
        <route edges="BC CD DA"/>
    </vehicle>
    <vehicle id="CD.12" depart="0.00" departPos="5.010" departSpeed="0">
        <route edges="CD DA AB"/>
    </vehicle>
    <vehicle id="DA.12" depart="0.00" departPos="5.010" departSpeed="0">
        <route edges="DA AB BC"/>
    </vehicle>
</routes>
