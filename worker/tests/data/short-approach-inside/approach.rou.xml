<routes>
    <!-- Half an hour of traffic straight across: 300 vehicles an hour on
         three approaches, 40 on the west one (over the short edge PC), whose
         cars mostly come alone. -->
    <flow id="we" from="WP" to="CE" begin="0" end="1800" vehsPerHour="40"/>
    <flow id="ew" from="EC" to="CW" begin="0" end="1800" vehsPerHour="300"/>
    <flow id="ns" from="NC" to="CS" begin="0" end="1800" vehsPerHour="300"/>
    <flow id="sn" from="SC" to="CN" begin="0" end="1800" vehsPerHour="300"/>
</routes>
