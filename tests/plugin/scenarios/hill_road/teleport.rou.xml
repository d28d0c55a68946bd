<routes>
    <!-- A broken-down car blocks the one-lane uphill road; the cars behind it teleport past. -->
    <vType id="small_petrol" vClass="passenger">
        <param key="lab2road.vehicle" value="../../../../calibrations/paper_vehicle_6.vehicle.json"/>
    </vType>
    <vehicle id="broken" type="small_petrol" depart="0" departSpeed="max">
        <route edges="AB BC"/>
        <stop lane="AB_0" endPos="500" duration="400"/>
    </vehicle>
    <flow id="east" type="small_petrol" begin="5" end="120" number="10" from="AB" to="BC" departSpeed="max"/>
</routes>
