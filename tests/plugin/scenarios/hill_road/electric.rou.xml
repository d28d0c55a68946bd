<routes>
    <!-- Electric vehicles beside combustion cars over the hill (tests/plugin/run_electric_test.cpp):
         SUMO's electric vClass, an Energy emission class with SUMO's battery capacity (Wh), a zero-
         emission bus; down the hill's 5 % they recuperate more than they draw. Paths relative to this file. -->
    <vType id="small_petrol" vClass="passenger">
        <param key="lab2road.vehicle" value="../../../../calibrations/paper_vehicle_6.vehicle.json"/>
    </vType>
    <vType id="ev_car" vClass="evehicle"/>
    <vType id="ev_van" vClass="delivery" emissionClass="Energy/unknown">
        <param key="maximumBatteryCapacity" value="80000"/>
    </vType>
    <vType id="ev_bus" vClass="bus" emissionClass="Zero/default"/>
    <flow id="petrol_east" type="small_petrol" begin="0" end="60" number="6" from="AB" to="BC" departSpeed="max"/>
    <flow id="petrol_west" type="small_petrol" begin="0" end="60" number="6" from="CB" to="BA" departSpeed="max"/>
    <flow id="car_east" type="ev_car" begin="0" end="60" number="6" from="AB" to="BC" departSpeed="max"/>
    <flow id="car_west" type="ev_car" begin="0" end="60" number="6" from="CB" to="BA" departSpeed="max"/>
    <flow id="van_east" type="ev_van" begin="0" end="60" number="3" from="AB" to="BC" departSpeed="max"/>
    <flow id="bus_west" type="ev_bus" begin="0" end="60" number="2" from="CB" to="BA" departSpeed="max"/>
</routes>
