<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 10:10:52 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="hill.nod.xml"/>
        <edge-files value="hill.edg.xml"/>
    </input>

    <output>
        <output-file value="hill.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.00,0.00" origBoundary="0.00,0.00,2000.00,0.00" projParameter="!"/>

    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="22.22" length="0.10" shape="1000.00,1.60,50.00 1000.00,1.60,50.00"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="22.22" length="0.10" shape="1000.00,-1.60,50.00 1000.00,-1.60,50.00"/>
    </edge>

    <edge id="AB" from="A" to="B" priority="-1">
        <lane id="AB_0" index="0" speed="22.22" length="1001.25" shape="0.00,-1.60 1000.00,-1.60,50.00"/>
    </edge>
    <edge id="BA" from="B" to="A" priority="-1">
        <lane id="BA_0" index="0" speed="22.22" length="1001.25" shape="1000.00,1.60,50.00 0.00,1.60"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="-1">
        <lane id="BC_0" index="0" speed="22.22" length="1001.25" shape="1000.00,-1.60,50.00 2000.00,-1.60"/>
    </edge>
    <edge id="CB" from="C" to="B" priority="-1">
        <lane id="CB_0" index="0" speed="22.22" length="1001.25" shape="2000.00,1.60 1000.00,1.60,50.00"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="BA_0" intLanes="" shape="0.00,0.00 0.00,3.20 0.00,0.00"/>
    <junction id="B" type="priority" x="1000.00" y="0.00" z="50.00" incLanes="CB_0 AB_0" intLanes=":B_0_0 :B_1_0" shape="1000.00,3.20,50.00 1000.00,-3.20,50.00 1000.00,3.20,50.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C" type="dead_end" x="2000.00" y="0.00" incLanes="BC_0" intLanes="" shape="2000.00,0.00 2000.00,-3.20 2000.00,0.00"/>

    <connection from="AB" to="BC" fromLane="0" toLane="0" via=":B_1_0" dir="s" state="M"/>
    <connection from="CB" to="BA" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>

    <connection from=":B_0" to="BA" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_1" to="BC" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
