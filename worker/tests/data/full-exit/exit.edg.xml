<edges>
    <!-- The main road W-C-L-E (priority 2) with a short piece C-L before
         the signal L, and a side road N-S (priority 1) crossing it at C;
         one lane each, 13.89 m/s. -->
    <edge id="WC" from="W" to="C" priority="2" numLanes="1" speed="13.89"/>
    <edge id="CL" from="C" to="L" priority="2" numLanes="1" speed="13.89"/>
    <edge id="LE" from="L" to="E" priority="2" numLanes="1" speed="13.89"/>
    <edge id="NC" from="N" to="C" priority="1" numLanes="1" speed="13.89"/>
    <edge id="CS" from="C" to="S" priority="1" numLanes="1" speed="13.89"/>
</edges>
