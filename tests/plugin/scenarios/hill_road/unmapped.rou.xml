<routes>
    <vType id="unmapped" vClass="passenger"/>
    <flow id="east" type="unmapped" begin="0" end="60" number="5" from="AB" to="BC" departSpeed="max"/>
</routes>
