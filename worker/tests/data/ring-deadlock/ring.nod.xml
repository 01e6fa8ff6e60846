<?xml version="1.0" encoding="UTF-8"?>
<!-- A one-way ring of four one-lane roads: the hand-built deadlock of
     worker/tests/gridlock.rs. Rebuild ring.net.xml with
     netconvert -c ring.netccfg (see README.md beside this file). -->
<nodes>
    <node id="A" x="0.0" y="0.0" type="priority"/>
    <node id="B" x="95.2" y="0.0" type="priority"/>
    <node id="C" x="95.2" y="95.2" type="priority"/>
    <node id="D" x="0.0" y="95.2" type="priority"/>
</nodes>
