<routes>
    <!-- Paths relative to this file. -->
    <vType id="small_petrol" vClass="passenger">
        <param key="lab2road.vehicle" value="../../../../calibrations/paper_vehicle_6.vehicle.json"/>
    </vType>
    <vType id="unmapped" vClass="passenger"/>
    <flow id="east" type="small_petrol" begin="0" end="300" number="40" from="AB" to="BC" departSpeed="max"/>
    <flow id="west" type="small_petrol" begin="0" end="300" number="40" from="CB" to="BA" departSpeed="max"/>
</routes>
