<nodes>
    <!-- A signalised crossing C whose west approach is 700 m long. -->
    <node id="C" x="0" y="0" type="traffic_light"/>
    <node id="W" x="-700" y="0"/>
    <node id="E" x="300" y="0"/>
    <node id="N" x="0" y="300"/>
    <node id="S" x="0" y="-300"/>
</nodes>
