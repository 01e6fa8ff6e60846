<nodes>
    <!-- A signalised crossing C; the west approach reaches it over a short
         edge PC after a priority node P whose shape is 7.6 m long, as
         netgenerate's turning lanes and imported city networks leave them:
         a car that stops a metre before C's stop line stands inside P. -->
    <node id="C" x="0" y="0" type="traffic_light"/>
    <node id="P" x="-11" y="0" type="priority" shape="-15.0,-3.2 -15.0,3.2 -7.4,3.2 -7.4,-3.2"/>
    <node id="W" x="-300" y="0"/>
    <node id="E" x="300" y="0"/>
    <node id="N" x="0" y="300"/>
    <node id="S" x="0" y="-300"/>
</nodes>
