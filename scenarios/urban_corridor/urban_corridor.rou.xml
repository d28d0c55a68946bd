<routes>
    <flow id="east" type="corridor_fleet" begin="0" end="3600" vehsPerHour="700" from="WJ1" to="J8E" departSpeed="max" departLane="best"/>
    <flow id="west" type="corridor_fleet" begin="0" end="3600" vehsPerHour="600" from="EJ8" to="J1W" departSpeed="max" departLane="best"/>
    <flow id="n1" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="N1J1" to="J1S1" departSpeed="max"/>
    <flow id="s1" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="S1J1" to="J1N1" departSpeed="max"/>
    <flow id="n1e" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="N1J1" to="J8E" departSpeed="max"/>
    <flow id="s1w" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="S1J1" to="J1W" departSpeed="max"/>
    <flow id="n2" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="N2J2" to="J2S2" departSpeed="max"/>
    <flow id="s2" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="S2J2" to="J2N2" departSpeed="max"/>
    <flow id="n2e" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="N2J2" to="J8E" departSpeed="max"/>
    <flow id="s2w" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="S2J2" to="J1W" departSpeed="max"/>
    <flow id="n3" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="N3J3" to="J3S3" departSpeed="max"/>
    <flow id="s3" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="S3J3" to="J3N3" departSpeed="max"/>
    <flow id="n3e" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="N3J3" to="J8E" departSpeed="max"/>
    <flow id="s3w" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="S3J3" to="J1W" departSpeed="max"/>
    <flow id="n4" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="N4J4" to="J4S4" departSpeed="max"/>
    <flow id="s4" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="S4J4" to="J4N4" departSpeed="max"/>
    <flow id="n4e" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="N4J4" to="J8E" departSpeed="max"/>
    <flow id="s4w" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="S4J4" to="J1W" departSpeed="max"/>
    <flow id="n5" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="N5J5" to="J5S5" departSpeed="max"/>
    <flow id="s5" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="S5J5" to="J5N5" departSpeed="max"/>
    <flow id="n5e" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="N5J5" to="J8E" departSpeed="max"/>
    <flow id="s5w" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="S5J5" to="J1W" departSpeed="max"/>
    <flow id="n6" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="N6J6" to="J6S6" departSpeed="max"/>
    <flow id="s6" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="S6J6" to="J6N6" departSpeed="max"/>
    <flow id="n6e" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="N6J6" to="J8E" departSpeed="max"/>
    <flow id="s6w" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="S6J6" to="J1W" departSpeed="max"/>
    <flow id="n7" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="N7J7" to="J7S7" departSpeed="max"/>
    <flow id="s7" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="S7J7" to="J7N7" departSpeed="max"/>
    <flow id="n7e" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="N7J7" to="J8E" departSpeed="max"/>
    <flow id="s7w" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="S7J7" to="J1W" departSpeed="max"/>
    <flow id="n8" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="N8J8" to="J8S8" departSpeed="max"/>
    <flow id="s8" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="S8J8" to="J8N8" departSpeed="max"/>
    <flow id="n8e" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="N8J8" to="J8E" departSpeed="max"/>
    <flow id="s8w" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="S8J8" to="J1W" departSpeed="max"/>
</routes>
