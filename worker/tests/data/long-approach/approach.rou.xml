<routes>
    <!-- Half an hour of traffic straight across: 700 vehicles an hour from
         the west, more than its 20 s of a 79 s cycle pass, so its queue
         grows far past the detector; 250 an hour on each other approach. -->
    <flow id="we" from="WC" to="CE" begin="0" end="1800" vehsPerHour="700"/>
    <flow id="ew" from="EC" to="CW" begin="0" end="1800" vehsPerHour="250"/>
    <flow id="ns" from="NC" to="CS" begin="0" end="1800" vehsPerHour="250"/>
    <flow id="sn" from="SC" to="CN" begin="0" end="1800" vehsPerHour="250"/>
</routes>
