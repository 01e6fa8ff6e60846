<routes>
    <!-- Half an hour: 300 vehicles an hour each way on the main road (one in
         ten turning off), 150 an hour each way on the side road, which has
         to give way (straight across, left and right). -->
    <flow id="we" from="WC" to="CE" begin="0" end="1800" vehsPerHour="270"/>
    <flow id="wn" from="WC" to="CN" begin="0" end="1800" vehsPerHour="30"/>
    <flow id="ws" from="WC" to="CS" begin="0" end="1800" vehsPerHour="30"/>
    <flow id="ew" from="EC" to="CW" begin="0" end="1800" vehsPerHour="270"/>
    <flow id="es" from="EC" to="CS" begin="0" end="1800" vehsPerHour="30"/>
    <flow id="en" from="EC" to="CN" begin="0" end="1800" vehsPerHour="30"/>
    <flow id="ns" from="NC" to="CS" begin="0" end="1800" vehsPerHour="90"/>
    <flow id="ne" from="NC" to="CE" begin="0" end="1800" vehsPerHour="30"/>
    <flow id="nw" from="NC" to="CW" begin="0" end="1800" vehsPerHour="30"/>
    <flow id="sn" from="SC" to="CN" begin="0" end="1800" vehsPerHour="90"/>
    <flow id="sw" from="SC" to="CW" begin="0" end="1800" vehsPerHour="30"/>
    <flow id="se" from="SC" to="CE" begin="0" end="1800" vehsPerHour="30"/>
</routes>
