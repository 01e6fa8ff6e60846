<nodes>
    <node id="O" x="-100" y="0" type="priority"/>
    <node id="J" x="0" y="0" type="priority"/>
    <node id="S" x="300" y="0" type="priority"/>
    <node id="L" x="150" y="400" type="priority"/>
    <node id="D" x="350" y="0" type="priority"/>
    <node id="Z" x="450" y="0" type="priority"/>
</nodes>
