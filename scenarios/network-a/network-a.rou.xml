<?xml version="1.0" encoding="UTF-8"?>
<!-- Constant demand of network A: 150 vehicles per hour for every
     origin-destination pair that the junction allows (straight on and right
     turn from each of the four arms: 8 pairs, 1200 vehicles in the hour).
     Vehicles use SUMO's default passenger car (Krauss, sigma 0.5). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <route id="N_S" edges="N2C C2S"/>
    <route id="N_W" edges="N2C C2W"/>
    <route id="S_N" edges="S2C C2N"/>
    <route id="S_E" edges="S2C C2E"/>
    <route id="E_W" edges="E2C C2W"/>
    <route id="E_N" edges="E2C C2N"/>
    <route id="W_E" edges="W2C C2E"/>
    <route id="W_S" edges="W2C C2S"/>

    <flow id="N_S" route="N_S" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
    <flow id="N_W" route="N_W" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
    <flow id="S_N" route="S_N" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
    <flow id="S_E" route="S_E" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
    <flow id="E_W" route="E_W" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
    <flow id="E_N" route="E_N" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
    <flow id="W_E" route="W_E" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
    <flow id="W_S" route="W_S" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
</routes>
