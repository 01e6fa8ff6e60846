<?xml version="1.0" encoding="UTF-8"?>
<!-- greenwave network A: one signalised junction C with four 400 m arms. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="C" x="0.0" y="0.0" type="traffic_light" tl="C"/>
    <node id="N" x="0.0" y="400.0" type="priority"/>
    <node id="S" x="0.0" y="-400.0" type="priority"/>
    <node id="E" x="400.0" y="0.0" type="priority"/>
    <node id="W" x="-400.0" y="0.0" type="priority"/>
</nodes>
