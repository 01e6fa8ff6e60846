<routes>
    <!-- 1200 trips an hour from OJ to DZ. On the empty network the way over
         the slow edge SD (2 m/s) is the fastest; it takes about 750 cars an
         hour, so a queue grows on JS and the trips that depart later take
         the detour JL, LD. -->
    <flow id="trips" from="OJ" to="DZ" begin="0" end="1800" vehsPerHour="1200"/>
</routes>
