<edges>
    <edge id="OJ" from="O" to="J" numLanes="1" speed="13.89"/>
    <edge id="JS" from="J" to="S" numLanes="1" speed="13.89"/>
    <edge id="SD" from="S" to="D" numLanes="1" speed="2.0"/>
    <edge id="JL" from="J" to="L" numLanes="1" speed="13.89"/>
    <edge id="LD" from="L" to="D" numLanes="1" speed="13.89"/>
    <edge id="DZ" from="D" to="Z" numLanes="1" speed="13.89"/>
</edges>
