<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's fixed program for network A: horizontal green 15 s, vertical
     green 70 s (unbalanced on purpose, so the horizontal road accumulates a
     queue), each followed by a 5 s inter-phase of 3 s yellow and 2 s all-red.
     Link indices 0-2 come from the north arm, 3-5 east, 6-8 south, 9-11 west
     (right turn first, then the two straight lanes); netconvert assigns them. -->
<tlLogics xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tllogic_file.xsd">
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="15" state="rrrGGGrrrGGG"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
        <phase duration="70" state="GGGrrrGGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
    </tlLogic>
</tlLogics>
