<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="AB" from="A" to="B" numLanes="1" speed="13.89"/>
    <edge id="BC" from="B" to="C" numLanes="1" speed="13.89"/>
    <edge id="CD" from="C" to="D" numLanes="1" speed="13.89"/>
    <edge id="DA" from="D" to="A" numLanes="1" speed="13.89"/>
</edges>
