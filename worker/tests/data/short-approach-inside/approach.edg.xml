<edges>
    <!-- One lane each way at 13.89 m/s; the west approach is WP (285 m),
         the junction P (7.6 m) and then PC, whose lane is 0.2 m long. -->
    <edge id="WP" from="W" to="P" numLanes="1" speed="13.89"/>
    <edge id="PC" from="P" to="C" numLanes="1" speed="13.89"/>
    <edge id="CW" from="C" to="W" numLanes="1" speed="13.89"/>
    <edge id="EC" from="E" to="C" numLanes="1" speed="13.89"/>
    <edge id="CE" from="C" to="E" numLanes="1" speed="13.89"/>
    <edge id="NC" from="N" to="C" numLanes="1" speed="13.89"/>
    <edge id="CN" from="C" to="N" numLanes="1" speed="13.89"/>
    <edge id="SC" from="S" to="C" numLanes="1" speed="13.89"/>
    <edge id="CS" from="C" to="S" numLanes="1" speed="13.89"/>
</edges>
