<?xml version="1.0" encoding="UTF-8"?>
<!-- Straight on both lanes, right turn from the right lane only; no left
     turns and no U-turns (the paper's network A forbids turning left).
     Giving every connection of an edge explicitly stops netconvert from
     guessing others for it. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <!-- southbound, from the north arm -->
    <connection from="N2C" to="C2S" fromLane="0" toLane="0"/>
    <connection from="N2C" to="C2S" fromLane="1" toLane="1"/>
    <connection from="N2C" to="C2W" fromLane="0" toLane="0"/>
    <!-- northbound, from the south arm -->
    <connection from="S2C" to="C2N" fromLane="0" toLane="0"/>
    <connection from="S2C" to="C2N" fromLane="1" toLane="1"/>
    <connection from="S2C" to="C2E" fromLane="0" toLane="0"/>
    <!-- westbound, from the east arm -->
    <connection from="E2C" to="C2W" fromLane="0" toLane="0"/>
    <connection from="E2C" to="C2W" fromLane="1" toLane="1"/>
    <connection from="E2C" to="C2N" fromLane="0" toLane="0"/>
    <!-- eastbound, from the west arm -->
    <connection from="W2C" to="C2E" fromLane="0" toLane="0"/>
    <connection from="W2C" to="C2E" fromLane="1" toLane="1"/>
    <connection from="W2C" to="C2S" fromLane="0" toLane="0"/>
</connections>
