<!-- The fleet: each vType names its calibrated model (paths relative to this file). -->
<additional>
    <vTypeDistribution id="town_fleet">
        <vType id="petrol_small" probability="0.25" vClass="passenger">
            <param key="lab2road.vehicle" value="../../calibrations/paper_vehicle_6.vehicle.json"/>
        </vType>
        <vType id="petrol_turbo" probability="0.2" vClass="passenger">
            <param key="lab2road.vehicle" value="../../calibrations/paper_vehicle_4.vehicle.json"/>
        </vType>
        <vType id="diesel_dct" probability="0.2" vClass="passenger">
            <param key="lab2road.vehicle" value="../../calibrations/paper_vehicle_7.vehicle.json"/>
        </vType>
        <vType id="diesel_wagon" probability="0.15" vClass="passenger">
            <param key="lab2road.vehicle" value="../../calibrations/paper_vehicle_3.vehicle.json"/>
        </vType>
        <vType id="suv_automatic" probability="0.1" vClass="passenger">
            <param key="lab2road.vehicle" value="../../calibrations/paper_vehicle_5.vehicle.json"/>
        </vType>
        <vType id="camry" probability="0.1" vClass="passenger">
            <param key="lab2road.vehicle" value="../../calibrations/camry_2018_xle.vehicle.json"/>
        </vType>
    </vTypeDistribution>
</additional>
