<nodes>
    <node id="C" x="0" y="0" type="priority"/>
    <node id="L" x="45" y="0" type="traffic_light"/>
    <node id="W" x="-300" y="0"/>
    <node id="E" x="345" y="0"/>
    <node id="N" x="0" y="250"/>
    <node id="S" x="0" y="-250"/>
</nodes>
