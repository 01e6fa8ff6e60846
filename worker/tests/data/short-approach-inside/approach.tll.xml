<tlLogics>
    <!-- North and south together, then east alone, then west alone (the
         approach over the short edge PC, last in the program). -->
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="30" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="20" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="20" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
</tlLogics>
