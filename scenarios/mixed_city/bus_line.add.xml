<!-- The bus line's routes and stops (lane 1: lane 0 is the sidewalk). -->
<additional>
    <route id="line_east" edges="A1B1 B1C1 C1D1"/>
    <route id="line_west" edges="D1C1 C1B1 B1A1"/>
    <busStop id="stop_b1_e" lane="B1C1_1" startPos="80" endPos="110"/>
    <busStop id="stop_c1_e" lane="C1D1_1" startPos="80" endPos="110"/>
    <busStop id="stop_c1_w" lane="C1B1_1" startPos="80" endPos="110"/>
    <busStop id="stop_b1_w" lane="B1A1_1" startPos="80" endPos="110"/>
</additional>
