<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 15:16:30 by Eclipse SUMO sumo Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">

    <input>
        <net-file value="hill.net.xml"/>
        <route-files value="hill.rou.xml"/>
    </input>

    <output>
        <fcd-output value="/tmp/h4_fcd.xml"/>
        <fcd-output.attributes value="x,y,z,speed,acceleration,slope,type,lane"/>
    </output>

    <time>
        <begin value="0"/>
        <end value="60"/>
        <step-length value="1"/>
    </time>

    <report>
        <no-step-log value="true"/>
    </report>

</configuration>
-->

<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="20.00">
        <vehicle id="east.0" x="461.45" y="-1.60" z="23.07" type="small_petrol" speed="23.46" lane="AB_0" slope="2.86" acceleration="1.14"/>
        <vehicle id="east.1" x="266.24" y="-1.60" z="13.31" type="small_petrol" speed="21.57" lane="AB_0" slope="2.86" acceleration="-0.70"/>
        <vehicle id="east.2" x="117.23" y="-1.60" z="5.86" type="small_petrol" speed="22.82" lane="AB_0" slope="2.86" acceleration="0.69"/>
        <vehicle id="west.0" x="1589.35" y="1.60" z="20.53" type="small_petrol" speed="20.53" lane="CB_0" slope="2.86" acceleration="0.52"/>
        <vehicle id="west.1" x="1713.73" y="1.60" z="14.31" type="small_petrol" speed="23.50" lane="CB_0" slope="2.86" acceleration="-0.34"/>
        <vehicle id="west.2" x="1906.20" y="1.60" z="4.69" type="small_petrol" speed="17.47" lane="CB_0" slope="2.86" acceleration="-0.01"/>
    </timestep>
<timestep time="21.00">
        <vehicle id="east.0" x="484.23" y="-1.60" z="24.21" type="small_petrol" speed="22.80" lane="AB_0" slope="2.86" acceleration="-0.66"/>
        <vehicle id="east.1" x="288.17" y="-1.60" z="14.41" type="small_petrol" speed="21.96" lane="AB_0" slope="2.86" acceleration="0.39"/>
        <vehicle id="east.2" x="138.82" y="-1.60" z="6.94" type="small_petrol" speed="21.62" lane="AB_0" slope="2.86" acceleration="-1.21"/>
        <vehicle id="west.0" x="1569.65" y="1.60" z="21.52" type="small_petrol" speed="19.72" lane="CB_0" slope="2.86" acceleration="-0.81"/>
        <vehicle id="west.1" x="1689.95" y="1.60" z="15.50" type="small_petrol" speed="23.80" lane="CB_0" slope="2.86" acceleration="0.30"/>
        <vehicle id="west.2" x="1888.56" y="1.60" z="5.57" type="small_petrol" speed="17.66" lane="CB_0" slope="2.86" acceleration="0.19"/>
    </timestep>
<timestep time="22.00">
        <vehicle id="east.0" x="507.33" y="-1.60" z="25.37" type="small_petrol" speed="23.13" lane="AB_0" slope="2.86" acceleration="0.32"/>
        <vehicle id="east.1" x="310.26" y="-1.60" z="15.51" type="small_petrol" speed="22.12" lane="AB_0" slope="2.86" acceleration="0.16"/>
        <vehicle id="east.2" x="161.31" y="-1.60" z="8.07" type="small_petrol" speed="22.51" lane="AB_0" slope="2.86" acceleration="0.90"/>
        <vehicle id="west.0" x="1548.96" y="1.60" z="22.55" type="small_petrol" speed="20.72" lane="CB_0" slope="2.86" acceleration="1.00"/>
        <vehicle id="west.1" x="1666.14" y="1.60" z="16.69" type="small_petrol" speed="23.85" lane="CB_0" slope="2.86" acceleration="0.05"/>
        <vehicle id="west.2" x="1870.12" y="1.60" z="6.49" type="small_petrol" speed="18.46" lane="CB_0" slope="2.86" acceleration="0.79"/>
    </timestep>
<timestep time="23.00">
        <vehicle id="east.0" x="530.27" y="-1.60" z="26.51" type="small_petrol" speed="22.97" lane="AB_0" slope="2.86" acceleration="-0.16"/>
        <vehicle id="east.1" x="332.27" y="-1.60" z="16.61" type="small_petrol" speed="22.04" lane="AB_0" slope="2.86" acceleration="-0.08"/>
        <vehicle id="east.2" x="183.75" y="-1.60" z="9.19" type="small_petrol" speed="22.47" lane="AB_0" slope="2.86" acceleration="-0.04"/>
        <vehicle id="east.3" x="5.09" y="-1.60" z="0.25" type="small_petrol" speed="23.24" lane="AB_0" slope="2.86" acceleration="0.00"/>
        <vehicle id="west.0" x="1529.30" y="1.60" z="23.54" type="small_petrol" speed="19.68" lane="CB_0" slope="2.86" acceleration="-1.04"/>
        <vehicle id="west.1" x="1642.74" y="1.60" z="17.86" type="small_petrol" speed="23.42" lane="CB_0" slope="2.86" acceleration="-0.42"/>
        <vehicle id="west.2" x="1851.82" y="1.60" z="7.41" type="small_petrol" speed="18.32" lane="CB_0" slope="2.86" acceleration="-0.13"/>
        <vehicle id="west.3" x="1994.91" y="1.60" z="0.25" type="small_petrol" speed="19.69" lane="CB_0" slope="2.86" acceleration="0.00"/>
    </timestep>
<timestep time="24.00">
        <vehicle id="east.0" x="553.32" y="-1.60" z="27.67" type="small_petrol" speed="23.08" lane="AB_0" slope="2.86" acceleration="0.11"/>
        <vehicle id="east.1" x="353.53" y="-1.60" z="17.68" type="small_petrol" speed="21.29" lane="AB_0" slope="2.86" acceleration="-0.75"/>
        <vehicle id="east.2" x="205.66" y="-1.60" z="10.28" type="small_petrol" speed="21.94" lane="AB_0" slope="2.86" acceleration="-0.53"/>
        <vehicle id="east.3" x="27.47" y="-1.60" z="1.37" type="small_petrol" speed="22.40" lane="AB_0" slope="2.86" acceleration="-0.84"/>
        <vehicle id="west.0" x="1508.76" y="1.60" z="24.56" type="small_petrol" speed="20.57" lane="CB_0" slope="2.86" acceleration="0.89"/>
        <vehicle id="west.1" x="1619.24" y="1.60" z="19.04" type="small_petrol" speed="23.53" lane="CB_0" slope="2.86" acceleration="0.11"/>
        <vehicle id="west.2" x="1834.18" y="1.60" z="8.29" type="small_petrol" speed="17.67" lane="CB_0" slope="2.86" acceleration="-0.66"/>
        <vehicle id="west.3" x="1976.21" y="1.60" z="1.19" type="small_petrol" speed="18.71" lane="CB_0" slope="2.86" acceleration="-0.97"/>
    </timestep>
<timestep time="25.00">
        <vehicle id="east.0" x="576.00" y="-1.60" z="28.80" type="small_petrol" speed="22.71" lane="AB_0" slope="2.86" acceleration="-0.36"/>
        <vehicle id="east.1" x="375.84" y="-1.60" z="18.79" type="small_petrol" speed="22.34" lane="AB_0" slope="2.86" acceleration="1.05"/>
        <vehicle id="east.2" x="227.32" y="-1.60" z="11.37" type="small_petrol" speed="21.69" lane="AB_0" slope="2.86" acceleration="-0.25"/>
        <vehicle id="east.3" x="50.64" y="-1.60" z="2.53" type="small_petrol" speed="23.21" lane="AB_0" slope="2.86" acceleration="0.81"/>
        <vehicle id="west.0" x="1488.25" y="1.60" z="25.59" type="small_petrol" speed="20.53" lane="CB_0" slope="2.86" acceleration="-0.03"/>
        <vehicle id="west.1" x="1595.50" y="1.60" z="20.23" type="small_petrol" speed="23.77" lane="CB_0" slope="2.86" acceleration="0.24"/>
        <vehicle id="west.2" x="1816.45" y="1.60" z="9.18" type="small_petrol" speed="17.75" lane="CB_0" slope="2.86" acceleration="0.08"/>
        <vehicle id="west.3" x="1956.86" y="1.60" z="2.16" type="small_petrol" speed="19.38" lane="CB_0" slope="2.86" acceleration="0.66"/>
    </timestep>
<timestep time="26.00">
        <vehicle id="east.0" x="598.60" y="-1.60" z="29.93" type="small_petrol" speed="22.63" lane="AB_0" slope="2.86" acceleration="-0.09"/>
        <vehicle id="east.1" x="397.78" y="-1.60" z="19.89" type="small_petrol" speed="21.97" lane="AB_0" slope="2.86" acceleration="-0.37"/>
        <vehicle id="east.2" x="248.98" y="-1.60" z="12.45" type="small_petrol" speed="21.69" lane="AB_0" slope="2.86" acceleration="-0.00"/>
        <vehicle id="east.3" x="73.73" y="-1.60" z="3.69" type="small_petrol" speed="23.12" lane="AB_0" slope="2.86" acceleration="-0.09"/>
        <vehicle id="west.0" x="1468.49" y="1.60" z="26.58" type="small_petrol" speed="19.79" lane="CB_0" slope="2.86" acceleration="-0.75"/>
        <vehicle id="west.1" x="1572.09" y="1.60" z="21.40" type="small_petrol" speed="23.43" lane="CB_0" slope="2.86" acceleration="-0.34"/>
        <vehicle id="west.2" x="1798.68" y="1.60" z="10.07" type="small_petrol" speed="17.79" lane="CB_0" slope="2.86" acceleration="0.05"/>
        <vehicle id="west.3" x="1937.86" y="1.60" z="3.11" type="small_petrol" speed="19.03" lane="CB_0" slope="2.86" acceleration="-0.35"/>
    </timestep>
<timestep time="27.00">
        <vehicle id="east.0" x="621.93" y="-1.60" z="31.10" type="small_petrol" speed="23.36" lane="AB_0" slope="2.86" acceleration="0.73"/>
        <vehicle id="east.1" x="419.21" y="-1.60" z="20.96" type="small_petrol" speed="21.46" lane="AB_0" slope="2.86" acceleration="-0.51"/>
        <vehicle id="east.2" x="270.72" y="-1.60" z="13.54" type="small_petrol" speed="21.77" lane="AB_0" slope="2.86" acceleration="0.08"/>
        <vehicle id="east.3" x="95.92" y="-1.60" z="4.80" type="small_petrol" speed="22.21" lane="AB_0" slope="2.86" acceleration="-0.90"/>
        <vehicle id="west.0" x="1448.58" y="1.60" z="27.57" type="small_petrol" speed="19.94" lane="CB_0" slope="2.86" acceleration="0.15"/>
        <vehicle id="west.1" x="1548.87" y="1.60" z="22.56" type="small_petrol" speed="23.26" lane="CB_0" slope="2.86" acceleration="-0.18"/>
        <vehicle id="west.2" x="1781.20" y="1.60" z="10.94" type="small_petrol" speed="17.50" lane="CB_0" slope="2.86" acceleration="-0.29"/>
        <vehicle id="west.3" x="1918.25" y="1.60" z="4.09" type="small_petrol" speed="19.64" lane="CB_0" slope="2.86" acceleration="0.61"/>
    </timestep>
<timestep time="28.00">
        <vehicle id="east.0" x="644.56" y="-1.60" z="32.23" type="small_petrol" speed="22.66" lane="AB_0" slope="2.86" acceleration="-0.70"/>
        <vehicle id="east.1" x="440.54" y="-1.60" z="22.03" type="small_petrol" speed="21.35" lane="AB_0" slope="2.86" acceleration="-0.11"/>
        <vehicle id="east.2" x="293.47" y="-1.60" z="14.67" type="small_petrol" speed="22.78" lane="AB_0" slope="2.86" acceleration="1.01"/>
        <vehicle id="east.3" x="118.40" y="-1.60" z="5.92" type="small_petrol" speed="22.51" lane="AB_0" slope="2.86" acceleration="0.29"/>
        <vehicle id="west.0" x="1428.88" y="1.60" z="28.56" type="small_petrol" speed="19.72" lane="CB_0" slope="2.86" acceleration="-0.22"/>
        <vehicle id="west.1" x="1525.17" y="1.60" z="23.74" type="small_petrol" speed="23.72" lane="CB_0" slope="2.86" acceleration="0.47"/>
        <vehicle id="west.2" x="1764.00" y="1.60" z="11.80" type="small_petrol" speed="17.23" lane="CB_0" slope="2.86" acceleration="-0.27"/>
        <vehicle id="west.3" x="1898.62" y="1.60" z="5.07" type="small_petrol" speed="19.65" lane="CB_0" slope="2.86" acceleration="0.01"/>
    </timestep>
<timestep time="29.00">
        <vehicle id="east.0" x="667.02" y="-1.60" z="33.35" type="small_petrol" speed="22.49" lane="AB_0" slope="2.86" acceleration="-0.18"/>
        <vehicle id="east.1" x="462.32" y="-1.60" z="23.12" type="small_petrol" speed="21.81" lane="AB_0" slope="2.86" acceleration="0.46"/>
        <vehicle id="east.2" x="315.23" y="-1.60" z="15.76" type="small_petrol" speed="21.79" lane="AB_0" slope="2.86" acceleration="-0.99"/>
        <vehicle id="east.3" x="140.75" y="-1.60" z="7.04" type="small_petrol" speed="22.38" lane="AB_0" slope="2.86" acceleration="-0.13"/>
        <vehicle id="west.0" x="1408.81" y="1.60" z="29.56" type="small_petrol" speed="20.10" lane="CB_0" slope="2.86" acceleration="0.38"/>
        <vehicle id="west.1" x="1501.80" y="1.60" z="24.91" type="small_petrol" speed="23.40" lane="CB_0" slope="2.86" acceleration="-0.32"/>
        <vehicle id="west.2" x="1746.67" y="1.60" z="12.67" type="small_petrol" speed="17.36" lane="CB_0" slope="2.86" acceleration="0.13"/>
        <vehicle id="west.3" x="1880.22" y="1.60" z="5.99" type="small_petrol" speed="18.42" lane="CB_0" slope="2.86" acceleration="-1.23"/>
    </timestep>
<timestep time="30.00">
        <vehicle id="east.0" x="689.40" y="-1.60" z="34.47" type="small_petrol" speed="22.40" lane="AB_0" slope="2.86" acceleration="-0.09"/>
        <vehicle id="east.1" x="483.46" y="-1.60" z="24.17" type="small_petrol" speed="21.16" lane="AB_0" slope="2.86" acceleration="-0.65"/>
        <vehicle id="east.2" x="337.61" y="-1.60" z="16.88" type="small_petrol" speed="22.41" lane="AB_0" slope="2.86" acceleration="0.63"/>
        <vehicle id="east.3" x="163.30" y="-1.60" z="8.17" type="small_petrol" speed="22.58" lane="AB_0" slope="2.86" acceleration="0.21"/>
        <vehicle id="east.4" x="5.09" y="-1.60" z="0.25" type="small_petrol" speed="20.84" lane="AB_0" slope="2.86" acceleration="0.00"/>
        <vehicle id="west.0" x="1388.32" y="1.60" z="30.58" type="small_petrol" speed="20.52" lane="CB_0" slope="2.86" acceleration="0.42"/>
        <vehicle id="west.1" x="1478.63" y="1.60" z="26.07" type="small_petrol" speed="23.20" lane="CB_0" slope="2.86" acceleration="-0.21"/>
        <vehicle id="west.2" x="1728.83" y="1.60" z="13.56" type="small_petrol" speed="17.85" lane="CB_0" slope="2.86" acceleration="0.50"/>
        <vehicle id="west.3" x="1861.02" y="1.60" z="6.95" type="small_petrol" speed="19.23" lane="CB_0" slope="2.86" acceleration="0.81"/>
        <vehicle id="west.4" x="1994.91" y="1.60" z="0.25" type="small_petrol" speed="19.04" lane="CB_0" slope="2.86" acceleration="0.00"/>
    </timestep>
<timestep time="31.00">
        <vehicle id="east.0" x="712.80" y="-1.60" z="35.64" type="small_petrol" speed="23.44" lane="AB_0" slope="2.86" acceleration="1.04"/>
        <vehicle id="east.1" x="505.43" y="-1.60" z="25.27" type="small_petrol" speed="22.00" lane="AB_0" slope="2.86" acceleration="0.84"/>
        <vehicle id="east.2" x="359.59" y="-1.60" z="17.98" type="small_petrol" speed="22.01" lane="AB_0" slope="2.86" acceleration="-0.40"/>
        <vehicle id="east.3" x="185.91" y="-1.60" z="9.30" type="small_petrol" speed="22.64" lane="AB_0" slope="2.86" acceleration="0.05"/>
        <vehicle id="east.4" x="25.32" y="-1.60" z="1.27" type="small_petrol" speed="20.25" lane="AB_0" slope="2.86" acceleration="-0.59"/>
        <vehicle id="west.0" x="1368.44" y="1.60" z="31.58" type="small_petrol" speed="19.90" lane="CB_0" slope="2.86" acceleration="-0.62"/>
        <vehicle id="west.1" x="1455.57" y="1.60" z="27.22" type="small_petrol" speed="23.09" lane="CB_0" slope="2.86" acceleration="-0.10"/>
        <vehicle id="west.2" x="1711.37" y="1.60" z="14.43" type="small_petrol" speed="17.49" lane="CB_0" slope="2.86" acceleration="-0.37"/>
        <vehicle id="west.3" x="1842.19" y="1.60" z="7.89" type="small_petrol" speed="18.85" lane="CB_0" slope="2.86" acceleration="-0.37"/>
        <vehicle id="west.4" x="1976.37" y="1.60" z="1.18" type="small_petrol" speed="18.56" lane="CB_0" slope="2.86" acceleration="-0.48"/>
    </timestep>
</fcd-export>
