<routes>
    <vType id="car_petrol" vClass="passenger"><param key="lab2road.vehicle" value="../../calibrations/paper_vehicle_6.vehicle.json"/></vType>
    <vType id="car_ignoring" vClass="ignoring" emissionClass="HBEFA3/PC_G_EU4" length="4.5"/>
    <vType id="car_electric" vClass="passenger" emissionClass="Energy/unknown"/>
    <vType id="van" vClass="delivery"/>
    <vType id="truck" vClass="truck"/>
    <vType id="trailer" vClass="trailer"/>
    <vType id="motorcycle" vClass="motorcycle"/>
    <vType id="moped" vClass="moped"/>
    <vType id="bicycle" vClass="bicycle"/>
    <vType id="city_bus" vClass="bus"/>
    <flow id="car_petrol_0" type="car_petrol" begin="0" end="600" vehsPerHour="240" from="A1B1" to="C2D2" departLane="best"/>
    <flow id="car_petrol_1" type="car_petrol" begin="0" end="600" vehsPerHour="240" from="D2C2" to="B1A1" departLane="best"/>
    <flow id="car_petrol_2" type="car_petrol" begin="0" end="600" vehsPerHour="240" from="B0B1" to="C2C3" departLane="best"/>
    <flow id="car_petrol_3" type="car_petrol" begin="0" end="600" vehsPerHour="240" from="C3C2" to="B1B0" departLane="best"/>
    <flow id="car_ignoring_0" type="car_ignoring" begin="0" end="600" vehsPerHour="60" from="A1B1" to="C2D2" departLane="best"/>
    <flow id="car_ignoring_1" type="car_ignoring" begin="0" end="600" vehsPerHour="60" from="D2C2" to="B1A1" departLane="best"/>
    <flow id="car_ignoring_2" type="car_ignoring" begin="0" end="600" vehsPerHour="60" from="B0B1" to="C2C3" departLane="best"/>
    <flow id="car_ignoring_3" type="car_ignoring" begin="0" end="600" vehsPerHour="60" from="C3C2" to="B1B0" departLane="best"/>
    <flow id="car_electric_0" type="car_electric" begin="0" end="600" vehsPerHour="30" from="A1B1" to="C2D2" departLane="best"/>
    <flow id="car_electric_1" type="car_electric" begin="0" end="600" vehsPerHour="30" from="D2C2" to="B1A1" departLane="best"/>
    <flow id="car_electric_2" type="car_electric" begin="0" end="600" vehsPerHour="30" from="B0B1" to="C2C3" departLane="best"/>
    <flow id="car_electric_3" type="car_electric" begin="0" end="600" vehsPerHour="30" from="C3C2" to="B1B0" departLane="best"/>
    <flow id="van_0" type="van" begin="0" end="600" vehsPerHour="60" from="A1B1" to="C2D2" departLane="best"/>
    <flow id="van_1" type="van" begin="0" end="600" vehsPerHour="60" from="D2C2" to="B1A1" departLane="best"/>
    <flow id="van_2" type="van" begin="0" end="600" vehsPerHour="60" from="B0B1" to="C2C3" departLane="best"/>
    <flow id="van_3" type="van" begin="0" end="600" vehsPerHour="60" from="C3C2" to="B1B0" departLane="best"/>
    <flow id="truck_0" type="truck" begin="0" end="600" vehsPerHour="30" from="A1B1" to="C2D2" departLane="best"/>
    <flow id="truck_1" type="truck" begin="0" end="600" vehsPerHour="30" from="D2C2" to="B1A1" departLane="best"/>
    <flow id="truck_2" type="truck" begin="0" end="600" vehsPerHour="30" from="B0B1" to="C2C3" departLane="best"/>
    <flow id="truck_3" type="truck" begin="0" end="600" vehsPerHour="30" from="C3C2" to="B1B0" departLane="best"/>
    <flow id="trailer_0" type="trailer" begin="0" end="600" vehsPerHour="12" from="A1B1" to="C2D2" departLane="best"/>
    <flow id="trailer_1" type="trailer" begin="0" end="600" vehsPerHour="12" from="D2C2" to="B1A1" departLane="best"/>
    <flow id="trailer_2" type="trailer" begin="0" end="600" vehsPerHour="12" from="B0B1" to="C2C3" departLane="best"/>
    <flow id="trailer_3" type="trailer" begin="0" end="600" vehsPerHour="12" from="C3C2" to="B1B0" departLane="best"/>
    <flow id="motorcycle_0" type="motorcycle" begin="0" end="600" vehsPerHour="30" from="A1B1" to="C2D2" departLane="best"/>
    <flow id="motorcycle_1" type="motorcycle" begin="0" end="600" vehsPerHour="30" from="D2C2" to="B1A1" departLane="best"/>
    <flow id="motorcycle_2" type="motorcycle" begin="0" end="600" vehsPerHour="30" from="B0B1" to="C2C3" departLane="best"/>
    <flow id="motorcycle_3" type="motorcycle" begin="0" end="600" vehsPerHour="30" from="C3C2" to="B1B0" departLane="best"/>
    <flow id="moped_0" type="moped" begin="0" end="600" vehsPerHour="30" from="A1B1" to="C2D2" departLane="best"/>
    <flow id="moped_1" type="moped" begin="0" end="600" vehsPerHour="30" from="D2C2" to="B1A1" departLane="best"/>
    <flow id="moped_2" type="moped" begin="0" end="600" vehsPerHour="30" from="B0B1" to="C2C3" departLane="best"/>
    <flow id="moped_3" type="moped" begin="0" end="600" vehsPerHour="30" from="C3C2" to="B1B0" departLane="best"/>
    <flow id="bicycle_0" type="bicycle" begin="0" end="600" vehsPerHour="40" from="A1B1" to="C2D2" departLane="best"/>
    <flow id="bicycle_1" type="bicycle" begin="0" end="600" vehsPerHour="40" from="D2C2" to="B1A1" departLane="best"/>
    <flow id="bicycle_2" type="bicycle" begin="0" end="600" vehsPerHour="40" from="B0B1" to="C2C3" departLane="best"/>
    <flow id="bicycle_3" type="bicycle" begin="0" end="600" vehsPerHour="40" from="C3C2" to="B1B0" departLane="best"/>
    <flow id="bus_east" type="city_bus" begin="0" end="600" period="120" route="line_east" line="1"><stop busStop="stop_b1_e" duration="20"/><stop busStop="stop_c1_e" duration="20"/></flow>
    <flow id="bus_west" type="city_bus" begin="60" end="600" period="120" route="line_west" line="1"><stop busStop="stop_c1_w" duration="20"/><stop busStop="stop_b1_w" duration="20"/></flow>
    <personFlow id="walkers_0" begin="0" end="600" period="60"><walk from="A1B1" to="C2D2"/></personFlow>
    <personFlow id="walkers_1" begin="0" end="600" period="60"><walk from="D2C2" to="B1A1"/></personFlow>
    <personFlow id="walkers_2" begin="0" end="600" period="60"><walk from="B0B1" to="C2C3"/></personFlow>
    <personFlow id="walkers_3" begin="0" end="600" period="60"><walk from="C3C2" to="B1B0"/></personFlow>
</routes>
