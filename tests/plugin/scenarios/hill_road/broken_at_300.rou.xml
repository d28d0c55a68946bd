<routes>
    <!-- The hill's traffic, then a vehicle departing at 300 s on an edge the network does not have:
         SUMO reads routes as it goes, so it fails mid-run (the failure injection tests). -->
    <vType id="small_petrol" vClass="passenger">
        <param key="lab2road.vehicle" value="../../../../calibrations/paper_vehicle_6.vehicle.json"/>
    </vType>
    <flow id="east" type="small_petrol" begin="0" end="300" number="40" from="AB" to="BC" departSpeed="max"/>
    <flow id="west" type="small_petrol" begin="0" end="300" number="40" from="CB" to="BA" departSpeed="max"/>
    <!-- SUMO parses one element beyond what it needs: this one keeps "lost" unread until about 280 s. -->
    <vehicle id="late" type="small_petrol" depart="280" departSpeed="max">
        <route edges="AB BC"/>
    </vehicle>
    <vehicle id="lost" type="small_petrol" depart="300">
        <route edges="AB NO_SUCH_EDGE"/>
    </vehicle>
</routes>
