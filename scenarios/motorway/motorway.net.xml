<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,120.00" convBoundary="0.00,0.00,6000.00,120.00" origBoundary="0.00,-120.00,6000.00,0.00" projParameter="!"/>

    <type id="motorway" priority="5" numLanes="3" speed="36.11"/>
    <type id="ramp" priority="2" numLanes="1" speed="22.22"/>

    <edge id=":M1_0" function="internal">
        <lane id=":M1_0_0" index="0" speed="29.16" length="3.37" shape="958.55,108.41,10.00 959.52,108.63,10.00 960.20,108.75,10.00 960.88,108.79,10.00 961.88,108.80,10.00"/>
    </edge>
    <edge id=":M1_1" function="internal">
        <lane id=":M1_1_0" index="0" speed="36.11" length="3.38" shape="958.50,112.00,10.00 961.88,112.00,10.00"/>
        <lane id=":M1_1_1" index="1" speed="36.11" length="3.38" shape="958.50,115.20,10.00 961.88,115.20,10.00"/>
        <lane id=":M1_1_2" index="2" speed="36.11" length="3.38" shape="958.50,118.40,10.00 961.88,118.40,10.00"/>
    </edge>
    <edge id=":M2_0" function="internal">
        <lane id=":M2_0_0" index="0" speed="29.16" length="3.37" shape="2038.12,108.80,30.00 2039.12,108.79,30.00 2039.80,108.75,30.00 2040.48,108.63,30.00 2041.45,108.41,30.00"/>
    </edge>
    <edge id=":M2_1" function="internal">
        <lane id=":M2_1_0" index="0" speed="36.11" length="3.38" shape="2038.12,112.00,30.00 2041.50,112.00,30.00"/>
        <lane id=":M2_1_1" index="1" speed="36.11" length="3.38" shape="2038.12,115.20,30.00 2041.50,115.20,30.00"/>
        <lane id=":M2_1_2" index="2" speed="36.11" length="3.38" shape="2038.12,118.40,30.00 2041.50,118.40,30.00"/>
    </edge>
    <edge id=":M3_0" function="internal">
        <lane id=":M3_0_0" index="0" speed="29.16" length="3.37" shape="2958.55,108.41,40.00 2959.52,108.63,40.00 2960.20,108.75,40.00 2960.88,108.79,40.00 2961.88,108.80,40.00"/>
    </edge>
    <edge id=":M3_1" function="internal">
        <lane id=":M3_1_0" index="0" speed="36.11" length="3.38" shape="2958.50,112.00,40.00 2961.88,112.00,40.00"/>
        <lane id=":M3_1_1" index="1" speed="36.11" length="3.38" shape="2958.50,115.20,40.00 2961.88,115.20,40.00"/>
        <lane id=":M3_1_2" index="2" speed="36.11" length="3.38" shape="2958.50,118.40,40.00 2961.88,118.40,40.00"/>
    </edge>
    <edge id=":M4_0" function="internal">
        <lane id=":M4_0_0" index="0" speed="29.16" length="3.37" shape="4038.12,108.80,30.00 4039.12,108.79,30.00 4039.80,108.75,30.00 4040.48,108.63,30.00 4041.45,108.41,30.00"/>
    </edge>
    <edge id=":M4_1" function="internal">
        <lane id=":M4_1_0" index="0" speed="36.11" length="3.38" shape="4038.12,112.00,30.00 4041.50,112.00,30.00"/>
        <lane id=":M4_1_1" index="1" speed="36.11" length="3.38" shape="4038.12,115.20,30.00 4041.50,115.20,30.00"/>
        <lane id=":M4_1_2" index="2" speed="36.11" length="3.38" shape="4038.12,118.40,30.00 4041.50,118.40,30.00"/>
    </edge>
    <edge id=":M5_0" function="internal">
        <lane id=":M5_0_0" index="0" speed="36.11" length="0.10" shape="5000.00,112.00,10.00 5000.00,112.00,10.00"/>
        <lane id=":M5_0_1" index="1" speed="36.11" length="0.10" shape="5000.00,115.20,10.00 5000.00,115.20,10.00"/>
        <lane id=":M5_0_2" index="2" speed="36.11" length="0.10" shape="5000.00,118.40,10.00 5000.00,118.40,10.00"/>
    </edge>

    <edge id="M0M1" from="M0" to="M1" priority="5" type="motorway">
        <lane id="M0M1_0" index="0" speed="36.11" length="958.55" shape="0.00,112.00 958.50,112.00,10.00"/>
        <lane id="M0M1_1" index="1" speed="36.11" length="958.55" shape="0.00,115.20 958.50,115.20,10.00"/>
        <lane id="M0M1_2" index="2" speed="36.11" length="958.55" shape="0.00,118.40 958.50,118.40,10.00"/>
    </edge>
    <edge id="M1M2" from="M1" to="M2" priority="5" type="motorway">
        <lane id="M1M2_0" index="0" speed="36.11" length="1076.43" acceleration="1" shape="961.88,108.80,10.00 2038.12,108.80,30.00"/>
        <lane id="M1M2_1" index="1" speed="36.11" length="1076.43" shape="961.88,112.00,10.00 2038.12,112.00,30.00"/>
        <lane id="M1M2_2" index="2" speed="36.11" length="1076.43" shape="961.88,115.20,10.00 2038.12,115.20,30.00"/>
        <lane id="M1M2_3" index="3" speed="36.11" length="1076.43" shape="961.88,118.40,10.00 2038.12,118.40,30.00"/>
    </edge>
    <edge id="M2M3" from="M2" to="M3" priority="5" type="motorway">
        <lane id="M2M3_0" index="0" speed="36.11" length="917.05" shape="2041.50,112.00,30.00 2958.50,112.00,40.00"/>
        <lane id="M2M3_1" index="1" speed="36.11" length="917.05" shape="2041.50,115.20,30.00 2958.50,115.20,40.00"/>
        <lane id="M2M3_2" index="2" speed="36.11" length="917.05" shape="2041.50,118.40,30.00 2958.50,118.40,40.00"/>
    </edge>
    <edge id="M2OFF2" from="M2" to="OFF2" priority="2" type="ramp">
        <lane id="M2OFF2_0" index="0" speed="22.22" length="471.18" shape="2041.45,108.41,30.00 2499.63,-1.56,30.00"/>
    </edge>
    <edge id="M3M4" from="M3" to="M4" priority="5" type="motorway">
        <lane id="M3M4_0" index="0" speed="36.11" length="1076.29" acceleration="1" shape="2961.88,108.80,40.00 4038.12,108.80,30.00"/>
        <lane id="M3M4_1" index="1" speed="36.11" length="1076.29" shape="2961.88,112.00,40.00 4038.12,112.00,30.00"/>
        <lane id="M3M4_2" index="2" speed="36.11" length="1076.29" shape="2961.88,115.20,40.00 4038.12,115.20,30.00"/>
        <lane id="M3M4_3" index="3" speed="36.11" length="1076.29" shape="2961.88,118.40,40.00 4038.12,118.40,30.00"/>
    </edge>
    <edge id="M4M5" from="M4" to="M5" priority="5" type="motorway">
        <lane id="M4M5_0" index="0" speed="36.11" length="958.71" shape="4041.50,112.00,30.00 5000.00,112.00,10.00"/>
        <lane id="M4M5_1" index="1" speed="36.11" length="958.71" shape="4041.50,115.20,30.00 5000.00,115.20,10.00"/>
        <lane id="M4M5_2" index="2" speed="36.11" length="958.71" shape="4041.50,118.40,30.00 5000.00,118.40,10.00"/>
    </edge>
    <edge id="M4OFF4" from="M4" to="OFF4" priority="2" type="ramp">
        <lane id="M4OFF4_0" index="0" speed="22.22" length="471.18" shape="4041.45,108.41,30.00 4499.63,-1.56,30.00"/>
    </edge>
    <edge id="M5M6" from="M5" to="M6" priority="5" type="motorway">
        <lane id="M5M6_0" index="0" speed="36.11" length="1000.05" shape="5000.00,112.00,10.00 6000.00,112.00"/>
        <lane id="M5M6_1" index="1" speed="36.11" length="1000.05" shape="5000.00,115.20,10.00 6000.00,115.20"/>
        <lane id="M5M6_2" index="2" speed="36.11" length="1000.05" shape="5000.00,118.40,10.00 6000.00,118.40"/>
    </edge>
    <edge id="ON1M1" from="ON1" to="M1" priority="2" type="ramp">
        <lane id="ON1M1_0" index="0" speed="22.22" length="471.18" shape="500.37,-1.56,10.00 958.55,108.41,10.00"/>
    </edge>
    <edge id="ON3M3" from="ON3" to="M3" priority="2" type="ramp">
        <lane id="ON3M3_0" index="0" speed="22.22" length="471.18" shape="2500.37,-1.56,40.00 2958.55,108.41,40.00"/>
    </edge>

    <junction id="M0" type="dead_end" x="0.00" y="120.00" incLanes="" intLanes="" shape="0.00,120.00 0.00,110.40"/>
    <junction id="M1" type="priority" x="1000.00" y="120.00" z="10.00" incLanes="ON1M1_0 M0M1_0 M0M1_1 M0M1_2" intLanes=":M1_0_0 :M1_1_0 :M1_1_1 :M1_1_2" shape="961.88,120.00,10.00 961.88,107.20,10.00 960.77,107.19,10.00 960.38,107.16,10.00 960.00,107.10,10.00 959.54,107.00,10.00 958.92,106.85,10.00 958.17,109.96,10.00 958.50,110.40,10.00 958.50,120.00,10.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="M2" type="priority" x="2000.00" y="120.00" z="30.00" incLanes="M1M2_0 M1M2_1 M1M2_2 M1M2_3" intLanes=":M2_0_0 :M2_1_0 :M2_1_1 :M2_1_2" shape="2041.50,120.00,30.00 2041.50,110.40,30.00 2041.83,109.96,30.00 2041.08,106.85,30.00 2040.00,107.10,30.00 2039.62,107.16,30.00 2039.23,107.19,30.00 2038.76,107.20,30.00 2038.12,107.20,30.00 2038.12,120.00,30.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="M3" type="priority" x="3000.00" y="120.00" z="40.00" incLanes="ON3M3_0 M2M3_0 M2M3_1 M2M3_2" intLanes=":M3_0_0 :M3_1_0 :M3_1_1 :M3_1_2" shape="2961.88,120.00,40.00 2961.88,107.20,40.00 2960.77,107.19,40.00 2960.38,107.16,40.00 2960.00,107.10,40.00 2959.54,107.00,40.00 2958.92,106.85,40.00 2958.17,109.96,40.00 2958.50,110.40,40.00 2958.50,120.00,40.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="M4" type="priority" x="4000.00" y="120.00" z="30.00" incLanes="M3M4_0 M3M4_1 M3M4_2 M3M4_3" intLanes=":M4_0_0 :M4_1_0 :M4_1_1 :M4_1_2" shape="4041.50,120.00,30.00 4041.50,110.40,30.00 4041.83,109.96,30.00 4041.08,106.85,30.00 4040.00,107.10,30.00 4039.62,107.16,30.00 4039.23,107.19,30.00 4038.76,107.20,30.00 4038.12,107.20,30.00 4038.12,120.00,30.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="M5" type="priority" x="5000.00" y="120.00" z="10.00" incLanes="M4M5_0 M4M5_1 M4M5_2" intLanes=":M5_0_0 :M5_0_1 :M5_0_2" shape="5000.00,120.00,10.00 5000.00,110.40,10.00 5000.00,120.00,10.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="M6" type="dead_end" x="6000.00" y="120.00" incLanes="M5M6_0 M5M6_1 M5M6_2" intLanes="" shape="6000.00,110.40 6000.00,120.00"/>
    <junction id="OFF2" type="dead_end" x="2500.00" y="0.00" z="30.00" incLanes="M2OFF2_0" intLanes="" shape="2499.25,-3.11,30.00 2500.00,0.00,30.00"/>
    <junction id="OFF4" type="dead_end" x="4500.00" y="0.00" z="30.00" incLanes="M4OFF4_0" intLanes="" shape="4499.25,-3.11,30.00 4500.00,0.00,30.00"/>
    <junction id="ON1" type="dead_end" x="500.00" y="0.00" z="10.00" incLanes="" intLanes="" shape="500.00,0.00,10.00 500.75,-3.11,10.00"/>
    <junction id="ON3" type="dead_end" x="2500.00" y="0.00" z="40.00" incLanes="" intLanes="" shape="2500.00,-0.00,40.00 2500.75,-3.11,40.00"/>

    <connection from="M0M1" to="M1M2" fromLane="0" toLane="1" via=":M1_1_0" dir="s" state="M"/>
    <connection from="M0M1" to="M1M2" fromLane="1" toLane="2" via=":M1_1_1" dir="s" state="M"/>
    <connection from="M0M1" to="M1M2" fromLane="2" toLane="3" via=":M1_1_2" dir="s" state="M"/>
    <connection from="M1M2" to="M2OFF2" fromLane="0" toLane="0" via=":M2_0_0" dir="R" state="M"/>
    <connection from="M1M2" to="M2M3" fromLane="1" toLane="0" via=":M2_1_0" dir="s" state="M"/>
    <connection from="M1M2" to="M2M3" fromLane="2" toLane="1" via=":M2_1_1" dir="s" state="M"/>
    <connection from="M1M2" to="M2M3" fromLane="3" toLane="2" via=":M2_1_2" dir="s" state="M"/>
    <connection from="M2M3" to="M3M4" fromLane="0" toLane="1" via=":M3_1_0" dir="s" state="M"/>
    <connection from="M2M3" to="M3M4" fromLane="1" toLane="2" via=":M3_1_1" dir="s" state="M"/>
    <connection from="M2M3" to="M3M4" fromLane="2" toLane="3" via=":M3_1_2" dir="s" state="M"/>
    <connection from="M3M4" to="M4OFF4" fromLane="0" toLane="0" via=":M4_0_0" dir="R" state="M"/>
    <connection from="M3M4" to="M4M5" fromLane="1" toLane="0" via=":M4_1_0" dir="s" state="M"/>
    <connection from="M3M4" to="M4M5" fromLane="2" toLane="1" via=":M4_1_1" dir="s" state="M"/>
    <connection from="M3M4" to="M4M5" fromLane="3" toLane="2" via=":M4_1_2" dir="s" state="M"/>
    <connection from="M4M5" to="M5M6" fromLane="0" toLane="0" via=":M5_0_0" dir="s" state="M"/>
    <connection from="M4M5" to="M5M6" fromLane="1" toLane="1" via=":M5_0_1" dir="s" state="M"/>
    <connection from="M4M5" to="M5M6" fromLane="2" toLane="2" via=":M5_0_2" dir="s" state="M"/>
    <connection from="ON1M1" to="M1M2" fromLane="0" toLane="0" via=":M1_0_0" dir="s" state="M"/>
    <connection from="ON3M3" to="M3M4" fromLane="0" toLane="0" via=":M3_0_0" dir="s" state="M"/>

    <connection from=":M1_0" to="M1M2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M1_1" to="M1M2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M1_1" to="M1M2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":M1_1" to="M1M2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":M2_0" to="M2OFF2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":M2_1" to="M2M3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M2_1" to="M2M3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":M2_1" to="M2M3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":M3_0" to="M3M4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M3_1" to="M3M4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M3_1" to="M3M4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":M3_1" to="M3M4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":M4_0" to="M4OFF4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":M4_1" to="M4M5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M4_1" to="M4M5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":M4_1" to="M4M5" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":M5_0" to="M5M6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M5_0" to="M5M6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":M5_0" to="M5M6" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
