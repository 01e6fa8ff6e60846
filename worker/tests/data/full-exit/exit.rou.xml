<routes>
    <!-- Half an hour: 650 vehicles an hour along the main road into the
         signal's short approach, 200 an hour straight across on the side
         road, which gives way at C. -->
    <flow id="we" from="WC" to="LE" begin="0" end="1800" vehsPerHour="650"/>
    <flow id="ns" from="NC" to="CS" begin="0" end="1800" vehsPerHour="200"/>
</routes>
