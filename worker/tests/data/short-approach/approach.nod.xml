<nodes>
    <!-- A signalised crossing C; the west approach reaches it over a short
         edge PC after a priority node P, as imported city networks often
         do (a lane-number change, a former junction). -->
    <node id="C" x="0" y="0" type="traffic_light"/>
    <node id="P" x="-6" y="0" type="priority"/>
    <node id="W" x="-300" y="0"/>
    <node id="E" x="300" y="0"/>
    <node id="N" x="0" y="300"/>
    <node id="S" x="0" y="-300"/>
</nodes>
