<routes>
    <flow id="through" type="motorway_fleet" begin="0" end="3600" vehsPerHour="2000" from="M0M1" to="M5M6" departSpeed="max" departLane="best"/>
    <flow id="exit2" type="motorway_fleet" begin="0" end="3600" vehsPerHour="300" from="M0M1" to="M2OFF2" departSpeed="max" departLane="best"/>
    <flow id="exit4" type="motorway_fleet" begin="0" end="3600" vehsPerHour="300" from="M0M1" to="M4OFF4" departSpeed="max" departLane="best"/>
    <flow id="on1" type="motorway_fleet" begin="0" end="3600" vehsPerHour="500" from="ON1M1" to="M5M6" departSpeed="max" departLane="best"/>
    <flow id="on1exit4" type="motorway_fleet" begin="0" end="3600" vehsPerHour="100" from="ON1M1" to="M4OFF4" departSpeed="max" departLane="best"/>
    <flow id="on3" type="motorway_fleet" begin="0" end="3600" vehsPerHour="500" from="ON3M3" to="M5M6" departSpeed="max" departLane="best"/>
</routes>
