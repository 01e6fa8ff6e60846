<?xml version="1.0" encoding="UTF-8"?>
<!-- The 8 induction loops of network A: on every road (one per direction of
     travel) one loop 20 m before the stop line and one 20 m after the
     junction, on the right lane, which carries both the straight-on and the
     right-turning traffic. Lanes are 389.6 m long. -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <inductionLoop id="N2C_before" lane="N2C_0" pos="369.6" period="120" file="NUL"/>
    <inductionLoop id="S2C_before" lane="S2C_0" pos="369.6" period="120" file="NUL"/>
    <inductionLoop id="E2C_before" lane="E2C_0" pos="369.6" period="120" file="NUL"/>
    <inductionLoop id="W2C_before" lane="W2C_0" pos="369.6" period="120" file="NUL"/>
    <inductionLoop id="C2S_after" lane="C2S_0" pos="20" period="120" file="NUL"/>
    <inductionLoop id="C2N_after" lane="C2N_0" pos="20" period="120" file="NUL"/>
    <inductionLoop id="C2W_after" lane="C2W_0" pos="20" period="120" file="NUL"/>
    <inductionLoop id="C2E_after" lane="C2E_0" pos="20" period="120" file="NUL"/>
</additional>
