<tlLogics>
    <!-- The signal L: 20 s green, 3 s yellow, 37 s red for the main road. -->
    <tlLogic id="L" type="static" programID="0" offset="0">
        <phase duration="20" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="37" state="r"/>
    </tlLogic>
</tlLogics>
