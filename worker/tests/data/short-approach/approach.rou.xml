<routes>
    <!-- Half an hour of traffic straight across: 250 vehicles an hour on
         each approach, the west one (over the short edge PC) included. -->
    <flow id="we" from="WP" to="CE" begin="0" end="1800" vehsPerHour="250"/>
    <flow id="ew" from="EC" to="CW" begin="0" end="1800" vehsPerHour="250"/>
    <flow id="ns" from="NC" to="CS" begin="0" end="1800" vehsPerHour="250"/>
    <flow id="sn" from="SC" to="CN" begin="0" end="1800" vehsPerHour="250"/>
</routes>
