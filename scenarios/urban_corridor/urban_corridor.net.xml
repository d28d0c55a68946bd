<?xml version='1.0' encoding='UTF-8'?>
<net xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,200.00" convBoundary="0.00,0.00,2250.00,400.00" origBoundary="0.00,-200.00,2250.00,200.00" projParameter="!" />

    <type id="arterial" priority="3" numLanes="2" speed="13.89" />
    <type id="side" priority="1" numLanes="1" speed="8.33" />

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.51" length="9.03" shape="248.40,210.40,2.50 248.05,207.95,2.48 247.00,206.20,2.46 245.25,205.15,2.45 242.80,204.80,2.43" />
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="8.33" length="20.80" shape="248.40,210.40,2.50 248.40,189.60,2.50" />
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" speed="8.67" length="5.56" shape="248.40,210.40,2.50 248.95,205.15,2.52 249.06,204.89,2.52" />
    </edge>
    <edge id=":J1_14" function="internal">
        <lane id=":J1_14_0" index="0" speed="8.67" length="11.29" shape="249.06,204.89,2.52 250.60,201.40,2.54 253.35,199.15,2.56 257.20,198.40,2.57" />
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="6.51" length="9.03" shape="257.20,204.80,2.57 254.75,205.15,2.55 253.00,206.20,2.54 251.95,207.95,2.52 251.60,210.40,2.50" />
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="13.89" length="14.40" shape="257.20,204.80,2.57 242.80,204.80,2.43" />
        <lane id=":J1_4_1" index="1" speed="13.89" length="14.40" shape="257.20,201.60,2.57 242.80,201.60,2.43" />
    </edge>
    <edge id=":J1_6" function="internal">
        <lane id=":J1_6_0" index="0" speed="8.67" length="3.71" shape="257.20,201.60,2.57 253.56,200.89,2.56" />
    </edge>
    <edge id=":J1_15" function="internal">
        <lane id=":J1_15_0" index="0" speed="8.67" length="13.14" shape="253.56,200.89,2.56 253.35,200.85,2.56 250.60,198.60,2.54 248.95,194.85,2.52 248.40,189.60,2.50" />
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" speed="6.51" length="9.03" shape="251.60,189.60,2.50 251.95,192.05,2.52 253.00,193.80,2.54 254.75,194.85,2.55 257.20,195.20,2.57" />
    </edge>
    <edge id=":J1_8" function="internal">
        <lane id=":J1_8_0" index="0" speed="8.33" length="20.80" shape="251.60,189.60,2.50 251.60,210.40,2.50" />
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="8.67" length="5.56" shape="251.60,189.60,2.50 251.05,194.85,2.48 250.94,195.11,2.48" />
    </edge>
    <edge id=":J1_16" function="internal">
        <lane id=":J1_16_0" index="0" speed="8.67" length="11.29" shape="250.94,195.11,2.48 249.40,198.60,2.46 246.65,200.85,2.44 242.80,201.60,2.43" />
    </edge>
    <edge id=":J1_10" function="internal">
        <lane id=":J1_10_0" index="0" speed="6.51" length="9.03" shape="242.80,195.20,2.43 245.25,194.85,2.45 247.00,193.80,2.46 248.05,192.05,2.48 248.40,189.60,2.50" />
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" speed="13.89" length="14.40" shape="242.80,195.20,2.43 257.20,195.20,2.57" />
        <lane id=":J1_11_1" index="1" speed="13.89" length="14.40" shape="242.80,198.40,2.43 257.20,198.40,2.57" />
    </edge>
    <edge id=":J1_13" function="internal">
        <lane id=":J1_13_0" index="0" speed="8.67" length="3.71" shape="242.80,198.40,2.43 246.44,199.11,2.44" />
    </edge>
    <edge id=":J1_17" function="internal">
        <lane id=":J1_17_0" index="0" speed="8.67" length="13.14" shape="246.44,199.11,2.44 246.65,199.15,2.44 249.40,201.40,2.46 251.05,205.15,2.48 251.60,210.40,2.50" />
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.51" length="9.03" shape="498.40,210.40,5.00 498.05,207.95,4.98 497.00,206.20,4.96 495.25,205.15,4.95 492.80,204.80,4.93" />
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="8.33" length="20.80" shape="498.40,210.40,5.00 498.40,189.60,5.00" />
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" speed="8.67" length="5.56" shape="498.40,210.40,5.00 498.95,205.15,5.02 499.06,204.89,5.02" />
    </edge>
    <edge id=":J2_14" function="internal">
        <lane id=":J2_14_0" index="0" speed="8.67" length="11.29" shape="499.06,204.89,5.02 500.60,201.40,5.04 503.35,199.15,5.06 507.20,198.40,5.07" />
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="6.51" length="9.03" shape="507.20,204.80,5.07 504.75,205.15,5.05 503.00,206.20,5.04 501.95,207.95,5.02 501.60,210.40,5.00" />
    </edge>
    <edge id=":J2_4" function="internal">
        <lane id=":J2_4_0" index="0" speed="13.89" length="14.40" shape="507.20,204.80,5.07 492.80,204.80,4.93" />
        <lane id=":J2_4_1" index="1" speed="13.89" length="14.40" shape="507.20,201.60,5.07 492.80,201.60,4.93" />
    </edge>
    <edge id=":J2_6" function="internal">
        <lane id=":J2_6_0" index="0" speed="8.67" length="3.71" shape="507.20,201.60,5.07 503.56,200.89,5.06" />
    </edge>
    <edge id=":J2_15" function="internal">
        <lane id=":J2_15_0" index="0" speed="8.67" length="13.14" shape="503.56,200.89,5.06 503.35,200.85,5.06 500.60,198.60,5.04 498.95,194.85,5.02 498.40,189.60,5.00" />
    </edge>
    <edge id=":J2_7" function="internal">
        <lane id=":J2_7_0" index="0" speed="6.51" length="9.03" shape="501.60,189.60,5.00 501.95,192.05,5.02 503.00,193.80,5.04 504.75,194.85,5.05 507.20,195.20,5.07" />
    </edge>
    <edge id=":J2_8" function="internal">
        <lane id=":J2_8_0" index="0" speed="8.33" length="20.80" shape="501.60,189.60,5.00 501.60,210.40,5.00" />
    </edge>
    <edge id=":J2_9" function="internal">
        <lane id=":J2_9_0" index="0" speed="8.67" length="5.56" shape="501.60,189.60,5.00 501.05,194.85,4.98 500.94,195.11,4.98" />
    </edge>
    <edge id=":J2_16" function="internal">
        <lane id=":J2_16_0" index="0" speed="8.67" length="11.29" shape="500.94,195.11,4.98 499.40,198.60,4.96 496.65,200.85,4.94 492.80,201.60,4.93" />
    </edge>
    <edge id=":J2_10" function="internal">
        <lane id=":J2_10_0" index="0" speed="6.51" length="9.03" shape="492.80,195.20,4.93 495.25,194.85,4.95 497.00,193.80,4.96 498.05,192.05,4.98 498.40,189.60,5.00" />
    </edge>
    <edge id=":J2_11" function="internal">
        <lane id=":J2_11_0" index="0" speed="13.89" length="14.40" shape="492.80,195.20,4.93 507.20,195.20,5.07" />
        <lane id=":J2_11_1" index="1" speed="13.89" length="14.40" shape="492.80,198.40,4.93 507.20,198.40,5.07" />
    </edge>
    <edge id=":J2_13" function="internal">
        <lane id=":J2_13_0" index="0" speed="8.67" length="3.71" shape="492.80,198.40,4.93 496.44,199.11,4.94" />
    </edge>
    <edge id=":J2_17" function="internal">
        <lane id=":J2_17_0" index="0" speed="8.67" length="13.14" shape="496.44,199.11,4.94 496.65,199.15,4.94 499.40,201.40,4.96 501.05,205.15,4.98 501.60,210.40,5.00" />
    </edge>
    <edge id=":J3_0" function="internal">
        <lane id=":J3_0_0" index="0" speed="6.51" length="9.03" shape="748.40,210.40,7.50 748.05,207.95,7.48 747.00,206.20,7.46 745.25,205.15,7.45 742.80,204.80,7.43" />
    </edge>
    <edge id=":J3_1" function="internal">
        <lane id=":J3_1_0" index="0" speed="8.33" length="20.80" shape="748.40,210.40,7.50 748.40,189.60,7.50" />
    </edge>
    <edge id=":J3_2" function="internal">
        <lane id=":J3_2_0" index="0" speed="8.67" length="5.56" shape="748.40,210.40,7.50 748.95,205.15,7.52 749.06,204.89,7.52" />
    </edge>
    <edge id=":J3_14" function="internal">
        <lane id=":J3_14_0" index="0" speed="8.67" length="11.29" shape="749.06,204.89,7.52 750.60,201.40,7.54 753.35,199.15,7.56 757.20,198.40,7.57" />
    </edge>
    <edge id=":J3_3" function="internal">
        <lane id=":J3_3_0" index="0" speed="6.51" length="9.03" shape="757.20,204.80,7.57 754.75,205.15,7.55 753.00,206.20,7.54 751.95,207.95,7.52 751.60,210.40,7.50" />
    </edge>
    <edge id=":J3_4" function="internal">
        <lane id=":J3_4_0" index="0" speed="13.89" length="14.40" shape="757.20,204.80,7.57 742.80,204.80,7.43" />
        <lane id=":J3_4_1" index="1" speed="13.89" length="14.40" shape="757.20,201.60,7.57 742.80,201.60,7.43" />
    </edge>
    <edge id=":J3_6" function="internal">
        <lane id=":J3_6_0" index="0" speed="8.67" length="3.71" shape="757.20,201.60,7.57 753.56,200.89,7.56" />
    </edge>
    <edge id=":J3_15" function="internal">
        <lane id=":J3_15_0" index="0" speed="8.67" length="13.14" shape="753.56,200.89,7.56 753.35,200.85,7.56 750.60,198.60,7.54 748.95,194.85,7.52 748.40,189.60,7.50" />
    </edge>
    <edge id=":J3_7" function="internal">
        <lane id=":J3_7_0" index="0" speed="6.51" length="9.03" shape="751.60,189.60,7.50 751.95,192.05,7.52 753.00,193.80,7.54 754.75,194.85,7.55 757.20,195.20,7.57" />
    </edge>
    <edge id=":J3_8" function="internal">
        <lane id=":J3_8_0" index="0" speed="8.33" length="20.80" shape="751.60,189.60,7.50 751.60,210.40,7.50" />
    </edge>
    <edge id=":J3_9" function="internal">
        <lane id=":J3_9_0" index="0" speed="8.67" length="5.56" shape="751.60,189.60,7.50 751.05,194.85,7.48 750.94,195.11,7.48" />
    </edge>
    <edge id=":J3_16" function="internal">
        <lane id=":J3_16_0" index="0" speed="8.67" length="11.29" shape="750.94,195.11,7.48 749.40,198.60,7.46 746.65,200.85,7.44 742.80,201.60,7.43" />
    </edge>
    <edge id=":J3_10" function="internal">
        <lane id=":J3_10_0" index="0" speed="6.51" length="9.03" shape="742.80,195.20,7.43 745.25,194.85,7.45 747.00,193.80,7.46 748.05,192.05,7.48 748.40,189.60,7.50" />
    </edge>
    <edge id=":J3_11" function="internal">
        <lane id=":J3_11_0" index="0" speed="13.89" length="14.40" shape="742.80,195.20,7.43 757.20,195.20,7.57" />
        <lane id=":J3_11_1" index="1" speed="13.89" length="14.40" shape="742.80,198.40,7.43 757.20,198.40,7.57" />
    </edge>
    <edge id=":J3_13" function="internal">
        <lane id=":J3_13_0" index="0" speed="8.67" length="3.71" shape="742.80,198.40,7.43 746.44,199.11,7.44" />
    </edge>
    <edge id=":J3_17" function="internal">
        <lane id=":J3_17_0" index="0" speed="8.67" length="13.14" shape="746.44,199.11,7.44 746.65,199.15,7.44 749.40,201.40,7.46 751.05,205.15,7.48 751.60,210.40,7.50" />
    </edge>
    <edge id=":J4_0" function="internal">
        <lane id=":J4_0_0" index="0" speed="6.51" length="9.03" shape="998.40,210.40,10.00 998.05,207.95,9.98 997.00,206.20,9.96 995.25,205.15,9.95 992.80,204.80,9.93" />
    </edge>
    <edge id=":J4_1" function="internal">
        <lane id=":J4_1_0" index="0" speed="8.33" length="20.80" shape="998.40,210.40,10.00 998.40,189.60,10.00" />
    </edge>
    <edge id=":J4_2" function="internal">
        <lane id=":J4_2_0" index="0" speed="8.67" length="5.56" shape="998.40,210.40,10.00 998.95,205.15,10.02 999.06,204.89,10.02" />
    </edge>
    <edge id=":J4_14" function="internal">
        <lane id=":J4_14_0" index="0" speed="8.67" length="11.29" shape="999.06,204.89,10.02 1000.60,201.40,10.04 1003.35,199.15,10.06 1007.20,198.40,10.07" />
    </edge>
    <edge id=":J4_3" function="internal">
        <lane id=":J4_3_0" index="0" speed="6.51" length="9.03" shape="1007.20,204.80,10.07 1004.75,205.15,10.05 1003.00,206.20,10.04 1001.95,207.95,10.02 1001.60,210.40,10.00" />
    </edge>
    <edge id=":J4_4" function="internal">
        <lane id=":J4_4_0" index="0" speed="13.89" length="14.40" shape="1007.20,204.80,10.07 992.80,204.80,9.93" />
        <lane id=":J4_4_1" index="1" speed="13.89" length="14.40" shape="1007.20,201.60,10.07 992.80,201.60,9.93" />
    </edge>
    <edge id=":J4_6" function="internal">
        <lane id=":J4_6_0" index="0" speed="8.67" length="3.71" shape="1007.20,201.60,10.07 1003.56,200.89,10.06" />
    </edge>
    <edge id=":J4_15" function="internal">
        <lane id=":J4_15_0" index="0" speed="8.67" length="13.14" shape="1003.56,200.89,10.06 1003.35,200.85,10.06 1000.60,198.60,10.04 998.95,194.85,10.02 998.40,189.60,10.00" />
    </edge>
    <edge id=":J4_7" function="internal">
        <lane id=":J4_7_0" index="0" speed="6.51" length="9.03" shape="1001.60,189.60,10.00 1001.95,192.05,10.02 1003.00,193.80,10.04 1004.75,194.85,10.05 1007.20,195.20,10.07" />
    </edge>
    <edge id=":J4_8" function="internal">
        <lane id=":J4_8_0" index="0" speed="8.33" length="20.80" shape="1001.60,189.60,10.00 1001.60,210.40,10.00" />
    </edge>
    <edge id=":J4_9" function="internal">
        <lane id=":J4_9_0" index="0" speed="8.67" length="5.56" shape="1001.60,189.60,10.00 1001.05,194.85,9.98 1000.94,195.11,9.98" />
    </edge>
    <edge id=":J4_16" function="internal">
        <lane id=":J4_16_0" index="0" speed="8.67" length="11.29" shape="1000.94,195.11,9.98 999.40,198.60,9.96 996.65,200.85,9.94 992.80,201.60,9.93" />
    </edge>
    <edge id=":J4_10" function="internal">
        <lane id=":J4_10_0" index="0" speed="6.51" length="9.03" shape="992.80,195.20,9.93 995.25,194.85,9.95 997.00,193.80,9.96 998.05,192.05,9.98 998.40,189.60,10.00" />
    </edge>
    <edge id=":J4_11" function="internal">
        <lane id=":J4_11_0" index="0" speed="13.89" length="14.40" shape="992.80,195.20,9.93 1007.20,195.20,10.07" />
        <lane id=":J4_11_1" index="1" speed="13.89" length="14.40" shape="992.80,198.40,9.93 1007.20,198.40,10.07" />
    </edge>
    <edge id=":J4_13" function="internal">
        <lane id=":J4_13_0" index="0" speed="8.67" length="3.71" shape="992.80,198.40,9.93 996.44,199.11,9.94" />
    </edge>
    <edge id=":J4_17" function="internal">
        <lane id=":J4_17_0" index="0" speed="8.67" length="13.14" shape="996.44,199.11,9.94 996.65,199.15,9.94 999.40,201.40,9.96 1001.05,205.15,9.98 1001.60,210.40,10.00" />
    </edge>
    <edge id=":J5_0" function="internal">
        <lane id=":J5_0_0" index="0" speed="6.51" length="9.03" shape="1248.40,210.40,12.50 1248.05,207.95,12.48 1247.00,206.20,12.46 1245.25,205.15,12.45 1242.80,204.80,12.43" />
    </edge>
    <edge id=":J5_1" function="internal">
        <lane id=":J5_1_0" index="0" speed="8.33" length="20.80" shape="1248.40,210.40,12.50 1248.40,189.60,12.50" />
    </edge>
    <edge id=":J5_2" function="internal">
        <lane id=":J5_2_0" index="0" speed="8.67" length="5.56" shape="1248.40,210.40,12.50 1248.95,205.15,12.52 1249.06,204.89,12.52" />
    </edge>
    <edge id=":J5_14" function="internal">
        <lane id=":J5_14_0" index="0" speed="8.67" length="11.29" shape="1249.06,204.89,12.52 1250.60,201.40,12.54 1253.35,199.15,12.56 1257.20,198.40,12.57" />
    </edge>
    <edge id=":J5_3" function="internal">
        <lane id=":J5_3_0" index="0" speed="6.51" length="9.03" shape="1257.20,204.80,12.57 1254.75,205.15,12.55 1253.00,206.20,12.54 1251.95,207.95,12.52 1251.60,210.40,12.50" />
    </edge>
    <edge id=":J5_4" function="internal">
        <lane id=":J5_4_0" index="0" speed="13.89" length="14.40" shape="1257.20,204.80,12.57 1242.80,204.80,12.43" />
        <lane id=":J5_4_1" index="1" speed="13.89" length="14.40" shape="1257.20,201.60,12.57 1242.80,201.60,12.43" />
    </edge>
    <edge id=":J5_6" function="internal">
        <lane id=":J5_6_0" index="0" speed="8.67" length="3.71" shape="1257.20,201.60,12.57 1253.56,200.89,12.56" />
    </edge>
    <edge id=":J5_15" function="internal">
        <lane id=":J5_15_0" index="0" speed="8.67" length="13.14" shape="1253.56,200.89,12.56 1253.35,200.85,12.56 1250.60,198.60,12.54 1248.95,194.85,12.52 1248.40,189.60,12.50" />
    </edge>
    <edge id=":J5_7" function="internal">
        <lane id=":J5_7_0" index="0" speed="6.51" length="9.03" shape="1251.60,189.60,12.50 1251.95,192.05,12.52 1253.00,193.80,12.54 1254.75,194.85,12.55 1257.20,195.20,12.57" />
    </edge>
    <edge id=":J5_8" function="internal">
        <lane id=":J5_8_0" index="0" speed="8.33" length="20.80" shape="1251.60,189.60,12.50 1251.60,210.40,12.50" />
    </edge>
    <edge id=":J5_9" function="internal">
        <lane id=":J5_9_0" index="0" speed="8.67" length="5.56" shape="1251.60,189.60,12.50 1251.05,194.85,12.48 1250.94,195.11,12.48" />
    </edge>
    <edge id=":J5_16" function="internal">
        <lane id=":J5_16_0" index="0" speed="8.67" length="11.29" shape="1250.94,195.11,12.48 1249.40,198.60,12.46 1246.65,200.85,12.44 1242.80,201.60,12.43" />
    </edge>
    <edge id=":J5_10" function="internal">
        <lane id=":J5_10_0" index="0" speed="6.51" length="9.03" shape="1242.80,195.20,12.43 1245.25,194.85,12.45 1247.00,193.80,12.46 1248.05,192.05,12.48 1248.40,189.60,12.50" />
    </edge>
    <edge id=":J5_11" function="internal">
        <lane id=":J5_11_0" index="0" speed="13.89" length="14.40" shape="1242.80,195.20,12.43 1257.20,195.20,12.57" />
        <lane id=":J5_11_1" index="1" speed="13.89" length="14.40" shape="1242.80,198.40,12.43 1257.20,198.40,12.57" />
    </edge>
    <edge id=":J5_13" function="internal">
        <lane id=":J5_13_0" index="0" speed="8.67" length="3.71" shape="1242.80,198.40,12.43 1246.44,199.11,12.44" />
    </edge>
    <edge id=":J5_17" function="internal">
        <lane id=":J5_17_0" index="0" speed="8.67" length="13.14" shape="1246.44,199.11,12.44 1246.65,199.15,12.44 1249.40,201.40,12.46 1251.05,205.15,12.48 1251.60,210.40,12.50" />
    </edge>
    <edge id=":J6_0" function="internal">
        <lane id=":J6_0_0" index="0" speed="6.51" length="9.03" shape="1498.40,210.40,15.00 1498.05,207.95,14.98 1497.00,206.20,14.96 1495.25,205.15,14.95 1492.80,204.80,14.93" />
    </edge>
    <edge id=":J6_1" function="internal">
        <lane id=":J6_1_0" index="0" speed="8.33" length="20.80" shape="1498.40,210.40,15.00 1498.40,189.60,15.00" />
    </edge>
    <edge id=":J6_2" function="internal">
        <lane id=":J6_2_0" index="0" speed="8.67" length="5.56" shape="1498.40,210.40,15.00 1498.95,205.15,15.02 1499.06,204.89,15.02" />
    </edge>
    <edge id=":J6_14" function="internal">
        <lane id=":J6_14_0" index="0" speed="8.67" length="11.29" shape="1499.06,204.89,15.02 1500.60,201.40,15.04 1503.35,199.15,15.06 1507.20,198.40,15.07" />
    </edge>
    <edge id=":J6_3" function="internal">
        <lane id=":J6_3_0" index="0" speed="6.51" length="9.03" shape="1507.20,204.80,15.07 1504.75,205.15,15.05 1503.00,206.20,15.04 1501.95,207.95,15.02 1501.60,210.40,15.00" />
    </edge>
    <edge id=":J6_4" function="internal">
        <lane id=":J6_4_0" index="0" speed="13.89" length="14.40" shape="1507.20,204.80,15.07 1492.80,204.80,14.93" />
        <lane id=":J6_4_1" index="1" speed="13.89" length="14.40" shape="1507.20,201.60,15.07 1492.80,201.60,14.93" />
    </edge>
    <edge id=":J6_6" function="internal">
        <lane id=":J6_6_0" index="0" speed="8.67" length="3.71" shape="1507.20,201.60,15.07 1503.56,200.89,15.06" />
    </edge>
    <edge id=":J6_15" function="internal">
        <lane id=":J6_15_0" index="0" speed="8.67" length="13.14" shape="1503.56,200.89,15.06 1503.35,200.85,15.06 1500.60,198.60,15.04 1498.95,194.85,15.02 1498.40,189.60,15.00" />
    </edge>
    <edge id=":J6_7" function="internal">
        <lane id=":J6_7_0" index="0" speed="6.51" length="9.03" shape="1501.60,189.60,15.00 1501.95,192.05,15.02 1503.00,193.80,15.04 1504.75,194.85,15.05 1507.20,195.20,15.07" />
    </edge>
    <edge id=":J6_8" function="internal">
        <lane id=":J6_8_0" index="0" speed="8.33" length="20.80" shape="1501.60,189.60,15.00 1501.60,210.40,15.00" />
    </edge>
    <edge id=":J6_9" function="internal">
        <lane id=":J6_9_0" index="0" speed="8.67" length="5.56" shape="1501.60,189.60,15.00 1501.05,194.85,14.98 1500.94,195.11,14.98" />
    </edge>
    <edge id=":J6_16" function="internal">
        <lane id=":J6_16_0" index="0" speed="8.67" length="11.29" shape="1500.94,195.11,14.98 1499.40,198.60,14.96 1496.65,200.85,14.94 1492.80,201.60,14.93" />
    </edge>
    <edge id=":J6_10" function="internal">
        <lane id=":J6_10_0" index="0" speed="6.51" length="9.03" shape="1492.80,195.20,14.93 1495.25,194.85,14.95 1497.00,193.80,14.96 1498.05,192.05,14.98 1498.40,189.60,15.00" />
    </edge>
    <edge id=":J6_11" function="internal">
        <lane id=":J6_11_0" index="0" speed="13.89" length="14.40" shape="1492.80,195.20,14.93 1507.20,195.20,15.07" />
        <lane id=":J6_11_1" index="1" speed="13.89" length="14.40" shape="1492.80,198.40,14.93 1507.20,198.40,15.07" />
    </edge>
    <edge id=":J6_13" function="internal">
        <lane id=":J6_13_0" index="0" speed="8.67" length="3.71" shape="1492.80,198.40,14.93 1496.44,199.11,14.94" />
    </edge>
    <edge id=":J6_17" function="internal">
        <lane id=":J6_17_0" index="0" speed="8.67" length="13.14" shape="1496.44,199.11,14.94 1496.65,199.15,14.94 1499.40,201.40,14.96 1501.05,205.15,14.98 1501.60,210.40,15.00" />
    </edge>
    <edge id=":J7_0" function="internal">
        <lane id=":J7_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,210.40,17.50 1748.05,207.95,17.48 1747.00,206.20,17.46 1745.25,205.15,17.45 1742.80,204.80,17.43" />
    </edge>
    <edge id=":J7_1" function="internal">
        <lane id=":J7_1_0" index="0" speed="8.33" length="20.80" shape="1748.40,210.40,17.50 1748.40,189.60,17.50" />
    </edge>
    <edge id=":J7_2" function="internal">
        <lane id=":J7_2_0" index="0" speed="8.67" length="5.56" shape="1748.40,210.40,17.50 1748.95,205.15,17.52 1749.06,204.89,17.52" />
    </edge>
    <edge id=":J7_14" function="internal">
        <lane id=":J7_14_0" index="0" speed="8.67" length="11.29" shape="1749.06,204.89,17.52 1750.60,201.40,17.54 1753.35,199.15,17.56 1757.20,198.40,17.57" />
    </edge>
    <edge id=":J7_3" function="internal">
        <lane id=":J7_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,204.80,17.57 1754.75,205.15,17.55 1753.00,206.20,17.54 1751.95,207.95,17.52 1751.60,210.40,17.50" />
    </edge>
    <edge id=":J7_4" function="internal">
        <lane id=":J7_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,204.80,17.57 1742.80,204.80,17.43" />
        <lane id=":J7_4_1" index="1" speed="13.89" length="14.40" shape="1757.20,201.60,17.57 1742.80,201.60,17.43" />
    </edge>
    <edge id=":J7_6" function="internal">
        <lane id=":J7_6_0" index="0" speed="8.67" length="3.71" shape="1757.20,201.60,17.57 1753.56,200.89,17.56" />
    </edge>
    <edge id=":J7_15" function="internal">
        <lane id=":J7_15_0" index="0" speed="8.67" length="13.14" shape="1753.56,200.89,17.56 1753.35,200.85,17.56 1750.60,198.60,17.54 1748.95,194.85,17.52 1748.40,189.60,17.50" />
    </edge>
    <edge id=":J7_7" function="internal">
        <lane id=":J7_7_0" index="0" speed="6.51" length="9.03" shape="1751.60,189.60,17.50 1751.95,192.05,17.52 1753.00,193.80,17.54 1754.75,194.85,17.55 1757.20,195.20,17.57" />
    </edge>
    <edge id=":J7_8" function="internal">
        <lane id=":J7_8_0" index="0" speed="8.33" length="20.80" shape="1751.60,189.60,17.50 1751.60,210.40,17.50" />
    </edge>
    <edge id=":J7_9" function="internal">
        <lane id=":J7_9_0" index="0" speed="8.67" length="5.56" shape="1751.60,189.60,17.50 1751.05,194.85,17.48 1750.94,195.11,17.48" />
    </edge>
    <edge id=":J7_16" function="internal">
        <lane id=":J7_16_0" index="0" speed="8.67" length="11.29" shape="1750.94,195.11,17.48 1749.40,198.60,17.46 1746.65,200.85,17.44 1742.80,201.60,17.43" />
    </edge>
    <edge id=":J7_10" function="internal">
        <lane id=":J7_10_0" index="0" speed="6.51" length="9.03" shape="1742.80,195.20,17.43 1745.25,194.85,17.45 1747.00,193.80,17.46 1748.05,192.05,17.48 1748.40,189.60,17.50" />
    </edge>
    <edge id=":J7_11" function="internal">
        <lane id=":J7_11_0" index="0" speed="13.89" length="14.40" shape="1742.80,195.20,17.43 1757.20,195.20,17.57" />
        <lane id=":J7_11_1" index="1" speed="13.89" length="14.40" shape="1742.80,198.40,17.43 1757.20,198.40,17.57" />
    </edge>
    <edge id=":J7_13" function="internal">
        <lane id=":J7_13_0" index="0" speed="8.67" length="3.71" shape="1742.80,198.40,17.43 1746.44,199.11,17.44" />
    </edge>
    <edge id=":J7_17" function="internal">
        <lane id=":J7_17_0" index="0" speed="8.67" length="13.14" shape="1746.44,199.11,17.44 1746.65,199.15,17.44 1749.40,201.40,17.46 1751.05,205.15,17.48 1751.60,210.40,17.50" />
    </edge>
    <edge id=":J8_0" function="internal">
        <lane id=":J8_0_0" index="0" speed="6.51" length="9.03" shape="1998.40,210.40,20.00 1998.05,207.95,19.98 1997.00,206.20,19.96 1995.25,205.15,19.95 1992.80,204.80,19.93" />
    </edge>
    <edge id=":J8_1" function="internal">
        <lane id=":J8_1_0" index="0" speed="8.33" length="20.80" shape="1998.40,210.40,20.00 1998.40,189.60,20.00" />
    </edge>
    <edge id=":J8_2" function="internal">
        <lane id=":J8_2_0" index="0" speed="8.67" length="5.56" shape="1998.40,210.40,20.00 1998.95,205.15,20.02 1999.06,204.89,20.02" />
    </edge>
    <edge id=":J8_14" function="internal">
        <lane id=":J8_14_0" index="0" speed="8.67" length="11.29" shape="1999.06,204.89,20.02 2000.60,201.40,20.04 2003.35,199.15,20.06 2007.20,198.40,20.07" />
    </edge>
    <edge id=":J8_3" function="internal">
        <lane id=":J8_3_0" index="0" speed="6.51" length="9.03" shape="2007.20,204.80,20.07 2004.75,205.15,20.05 2003.00,206.20,20.04 2001.95,207.95,20.02 2001.60,210.40,20.00" />
    </edge>
    <edge id=":J8_4" function="internal">
        <lane id=":J8_4_0" index="0" speed="13.89" length="14.40" shape="2007.20,204.80,20.07 1992.80,204.80,19.93" />
        <lane id=":J8_4_1" index="1" speed="13.89" length="14.40" shape="2007.20,201.60,20.07 1992.80,201.60,19.93" />
    </edge>
    <edge id=":J8_6" function="internal">
        <lane id=":J8_6_0" index="0" speed="8.67" length="3.71" shape="2007.20,201.60,20.07 2003.56,200.89,20.06" />
    </edge>
    <edge id=":J8_15" function="internal">
        <lane id=":J8_15_0" index="0" speed="8.67" length="13.14" shape="2003.56,200.89,20.06 2003.35,200.85,20.06 2000.60,198.60,20.04 1998.95,194.85,20.02 1998.40,189.60,20.00" />
    </edge>
    <edge id=":J8_7" function="internal">
        <lane id=":J8_7_0" index="0" speed="6.51" length="9.03" shape="2001.60,189.60,20.00 2001.95,192.05,20.02 2003.00,193.80,20.04 2004.75,194.85,20.05 2007.20,195.20,20.07" />
    </edge>
    <edge id=":J8_8" function="internal">
        <lane id=":J8_8_0" index="0" speed="8.33" length="20.80" shape="2001.60,189.60,20.00 2001.60,210.40,20.00" />
    </edge>
    <edge id=":J8_9" function="internal">
        <lane id=":J8_9_0" index="0" speed="8.67" length="5.56" shape="2001.60,189.60,20.00 2001.05,194.85,19.98 2000.94,195.11,19.98" />
    </edge>
    <edge id=":J8_16" function="internal">
        <lane id=":J8_16_0" index="0" speed="8.67" length="11.29" shape="2000.94,195.11,19.98 1999.40,198.60,19.96 1996.65,200.85,19.94 1992.80,201.60,19.93" />
    </edge>
    <edge id=":J8_10" function="internal">
        <lane id=":J8_10_0" index="0" speed="6.51" length="9.03" shape="1992.80,195.20,19.93 1995.25,194.85,19.95 1997.00,193.80,19.96 1998.05,192.05,19.98 1998.40,189.60,20.00" />
    </edge>
    <edge id=":J8_11" function="internal">
        <lane id=":J8_11_0" index="0" speed="13.89" length="14.40" shape="1992.80,195.20,19.93 2007.20,195.20,20.07" />
        <lane id=":J8_11_1" index="1" speed="13.89" length="14.40" shape="1992.80,198.40,19.93 2007.20,198.40,20.07" />
    </edge>
    <edge id=":J8_13" function="internal">
        <lane id=":J8_13_0" index="0" speed="8.67" length="3.71" shape="1992.80,198.40,19.93 1996.44,199.11,19.94" />
    </edge>
    <edge id=":J8_17" function="internal">
        <lane id=":J8_17_0" index="0" speed="8.67" length="13.14" shape="1996.44,199.11,19.94 1996.65,199.15,19.94 1999.40,201.40,19.96 2001.05,205.15,19.98 2001.60,210.40,20.00" />
    </edge>

    <edge id="EJ8" from="E" to="J8" priority="3" type="arterial">
        <lane id="EJ8_0" index="0" speed="13.89" length="242.81" shape="2250.00,204.80,22.50 2007.20,204.80,20.07" />
        <lane id="EJ8_1" index="1" speed="13.89" length="242.81" shape="2250.00,201.60,22.50 2007.20,201.60,20.07" />
    </edge>
    <edge id="J1J2" from="J1" to="J2" priority="3" type="arterial">
        <lane id="J1J2_0" index="0" speed="13.89" length="235.61" shape="257.20,195.20,2.57 492.80,195.20,4.93" />
        <lane id="J1J2_1" index="1" speed="13.89" length="235.61" shape="257.20,198.40,2.57 492.80,198.40,4.93" />
    </edge>
    <edge id="J1N1" from="J1" to="N1" priority="1" type="side">
        <lane id="J1N1_0" index="0" speed="8.33" length="189.60" shape="251.60,210.40,2.50 251.60,400.00,2.50" />
    </edge>
    <edge id="J1S1" from="J1" to="S1" priority="1" type="side">
        <lane id="J1S1_0" index="0" speed="8.33" length="189.60" shape="248.40,189.60,2.50 248.40,0.00,2.50" />
    </edge>
    <edge id="J1W" from="J1" to="W" priority="3" type="arterial">
        <lane id="J1W_0" index="0" speed="13.89" length="242.81" shape="242.80,204.80,2.43 0.00,204.80" />
        <lane id="J1W_1" index="1" speed="13.89" length="242.81" shape="242.80,201.60,2.43 0.00,201.60" />
    </edge>
    <edge id="J2J1" from="J2" to="J1" priority="3" type="arterial">
        <lane id="J2J1_0" index="0" speed="13.89" length="235.61" shape="492.80,204.80,4.93 257.20,204.80,2.57" />
        <lane id="J2J1_1" index="1" speed="13.89" length="235.61" shape="492.80,201.60,4.93 257.20,201.60,2.57" />
    </edge>
    <edge id="J2J3" from="J2" to="J3" priority="3" type="arterial">
        <lane id="J2J3_0" index="0" speed="13.89" length="235.61" shape="507.20,195.20,5.07 742.80,195.20,7.43" />
        <lane id="J2J3_1" index="1" speed="13.89" length="235.61" shape="507.20,198.40,5.07 742.80,198.40,7.43" />
    </edge>
    <edge id="J2N2" from="J2" to="N2" priority="1" type="side">
        <lane id="J2N2_0" index="0" speed="8.33" length="189.60" shape="501.60,210.40,5.00 501.60,400.00,5.00" />
    </edge>
    <edge id="J2S2" from="J2" to="S2" priority="1" type="side">
        <lane id="J2S2_0" index="0" speed="8.33" length="189.60" shape="498.40,189.60,5.00 498.40,0.00,5.00" />
    </edge>
    <edge id="J3J2" from="J3" to="J2" priority="3" type="arterial">
        <lane id="J3J2_0" index="0" speed="13.89" length="235.61" shape="742.80,204.80,7.43 507.20,204.80,5.07" />
        <lane id="J3J2_1" index="1" speed="13.89" length="235.61" shape="742.80,201.60,7.43 507.20,201.60,5.07" />
    </edge>
    <edge id="J3J4" from="J3" to="J4" priority="3" type="arterial">
        <lane id="J3J4_0" index="0" speed="13.89" length="235.61" shape="757.20,195.20,7.57 992.80,195.20,9.93" />
        <lane id="J3J4_1" index="1" speed="13.89" length="235.61" shape="757.20,198.40,7.57 992.80,198.40,9.93" />
    </edge>
    <edge id="J3N3" from="J3" to="N3" priority="1" type="side">
        <lane id="J3N3_0" index="0" speed="8.33" length="189.60" shape="751.60,210.40,7.50 751.60,400.00,7.50" />
    </edge>
    <edge id="J3S3" from="J3" to="S3" priority="1" type="side">
        <lane id="J3S3_0" index="0" speed="8.33" length="189.60" shape="748.40,189.60,7.50 748.40,0.00,7.50" />
    </edge>
    <edge id="J4J3" from="J4" to="J3" priority="3" type="arterial">
        <lane id="J4J3_0" index="0" speed="13.89" length="235.61" shape="992.80,204.80,9.93 757.20,204.80,7.57" />
        <lane id="J4J3_1" index="1" speed="13.89" length="235.61" shape="992.80,201.60,9.93 757.20,201.60,7.57" />
    </edge>
    <edge id="J4J5" from="J4" to="J5" priority="3" type="arterial">
        <lane id="J4J5_0" index="0" speed="13.89" length="235.61" shape="1007.20,195.20,10.07 1242.80,195.20,12.43" />
        <lane id="J4J5_1" index="1" speed="13.89" length="235.61" shape="1007.20,198.40,10.07 1242.80,198.40,12.43" />
    </edge>
    <edge id="J4N4" from="J4" to="N4" priority="1" type="side">
        <lane id="J4N4_0" index="0" speed="8.33" length="189.60" shape="1001.60,210.40,10.00 1001.60,400.00,10.00" />
    </edge>
    <edge id="J4S4" from="J4" to="S4" priority="1" type="side">
        <lane id="J4S4_0" index="0" speed="8.33" length="189.60" shape="998.40,189.60,10.00 998.40,0.00,10.00" />
    </edge>
    <edge id="J5J4" from="J5" to="J4" priority="3" type="arterial">
        <lane id="J5J4_0" index="0" speed="13.89" length="235.61" shape="1242.80,204.80,12.43 1007.20,204.80,10.07" />
        <lane id="J5J4_1" index="1" speed="13.89" length="235.61" shape="1242.80,201.60,12.43 1007.20,201.60,10.07" />
    </edge>
    <edge id="J5J6" from="J5" to="J6" priority="3" type="arterial">
        <lane id="J5J6_0" index="0" speed="13.89" length="235.61" shape="1257.20,195.20,12.57 1492.80,195.20,14.93" />
        <lane id="J5J6_1" index="1" speed="13.89" length="235.61" shape="1257.20,198.40,12.57 1492.80,198.40,14.93" />
    </edge>
    <edge id="J5N5" from="J5" to="N5" priority="1" type="side">
        <lane id="J5N5_0" index="0" speed="8.33" length="189.60" shape="1251.60,210.40,12.50 1251.60,400.00,12.50" />
    </edge>
    <edge id="J5S5" from="J5" to="S5" priority="1" type="side">
        <lane id="J5S5_0" index="0" speed="8.33" length="189.60" shape="1248.40,189.60,12.50 1248.40,0.00,12.50" />
    </edge>
    <edge id="J6J5" from="J6" to="J5" priority="3" type="arterial">
        <lane id="J6J5_0" index="0" speed="13.89" length="235.61" shape="1492.80,204.80,14.93 1257.20,204.80,12.57" />
        <lane id="J6J5_1" index="1" speed="13.89" length="235.61" shape="1492.80,201.60,14.93 1257.20,201.60,12.57" />
    </edge>
    <edge id="J6J7" from="J6" to="J7" priority="3" type="arterial">
        <lane id="J6J7_0" index="0" speed="13.89" length="235.61" shape="1507.20,195.20,15.07 1742.80,195.20,17.43" />
        <lane id="J6J7_1" index="1" speed="13.89" length="235.61" shape="1507.20,198.40,15.07 1742.80,198.40,17.43" />
    </edge>
    <edge id="J6N6" from="J6" to="N6" priority="1" type="side">
        <lane id="J6N6_0" index="0" speed="8.33" length="189.60" shape="1501.60,210.40,15.00 1501.60,400.00,15.00" />
    </edge>
    <edge id="J6S6" from="J6" to="S6" priority="1" type="side">
        <lane id="J6S6_0" index="0" speed="8.33" length="189.60" shape="1498.40,189.60,15.00 1498.40,0.00,15.00" />
    </edge>
    <edge id="J7J6" from="J7" to="J6" priority="3" type="arterial">
        <lane id="J7J6_0" index="0" speed="13.89" length="235.61" shape="1742.80,204.80,17.43 1507.20,204.80,15.07" />
        <lane id="J7J6_1" index="1" speed="13.89" length="235.61" shape="1742.80,201.60,17.43 1507.20,201.60,15.07" />
    </edge>
    <edge id="J7J8" from="J7" to="J8" priority="3" type="arterial">
        <lane id="J7J8_0" index="0" speed="13.89" length="235.61" shape="1757.20,195.20,17.57 1992.80,195.20,19.93" />
        <lane id="J7J8_1" index="1" speed="13.89" length="235.61" shape="1757.20,198.40,17.57 1992.80,198.40,19.93" />
    </edge>
    <edge id="J7N7" from="J7" to="N7" priority="1" type="side">
        <lane id="J7N7_0" index="0" speed="8.33" length="189.60" shape="1751.60,210.40,17.50 1751.60,400.00,17.50" />
    </edge>
    <edge id="J7S7" from="J7" to="S7" priority="1" type="side">
        <lane id="J7S7_0" index="0" speed="8.33" length="189.60" shape="1748.40,189.60,17.50 1748.40,0.00,17.50" />
    </edge>
    <edge id="J8E" from="J8" to="E" priority="3" type="arterial">
        <lane id="J8E_0" index="0" speed="13.89" length="242.81" shape="2007.20,195.20,20.07 2250.00,195.20,22.50" />
        <lane id="J8E_1" index="1" speed="13.89" length="242.81" shape="2007.20,198.40,20.07 2250.00,198.40,22.50" />
    </edge>
    <edge id="J8J7" from="J8" to="J7" priority="3" type="arterial">
        <lane id="J8J7_0" index="0" speed="13.89" length="235.61" shape="1992.80,204.80,19.93 1757.20,204.80,17.57" />
        <lane id="J8J7_1" index="1" speed="13.89" length="235.61" shape="1992.80,201.60,19.93 1757.20,201.60,17.57" />
    </edge>
    <edge id="J8N8" from="J8" to="N8" priority="1" type="side">
        <lane id="J8N8_0" index="0" speed="8.33" length="189.60" shape="2001.60,210.40,20.00 2001.60,400.00,20.00" />
    </edge>
    <edge id="J8S8" from="J8" to="S8" priority="1" type="side">
        <lane id="J8S8_0" index="0" speed="8.33" length="189.60" shape="1998.40,189.60,20.00 1998.40,0.00,20.00" />
    </edge>
    <edge id="N1J1" from="N1" to="J1" priority="1" type="side">
        <lane id="N1J1_0" index="0" speed="8.33" length="189.60" shape="248.40,400.00,2.50 248.40,210.40,2.50" />
    </edge>
    <edge id="N2J2" from="N2" to="J2" priority="1" type="side">
        <lane id="N2J2_0" index="0" speed="8.33" length="189.60" shape="498.40,400.00,5.00 498.40,210.40,5.00" />
    </edge>
    <edge id="N3J3" from="N3" to="J3" priority="1" type="side">
        <lane id="N3J3_0" index="0" speed="8.33" length="189.60" shape="748.40,400.00,7.50 748.40,210.40,7.50" />
    </edge>
    <edge id="N4J4" from="N4" to="J4" priority="1" type="side">
        <lane id="N4J4_0" index="0" speed="8.33" length="189.60" shape="998.40,400.00,10.00 998.40,210.40,10.00" />
    </edge>
    <edge id="N5J5" from="N5" to="J5" priority="1" type="side">
        <lane id="N5J5_0" index="0" speed="8.33" length="189.60" shape="1248.40,400.00,12.50 1248.40,210.40,12.50" />
    </edge>
    <edge id="N6J6" from="N6" to="J6" priority="1" type="side">
        <lane id="N6J6_0" index="0" speed="8.33" length="189.60" shape="1498.40,400.00,15.00 1498.40,210.40,15.00" />
    </edge>
    <edge id="N7J7" from="N7" to="J7" priority="1" type="side">
        <lane id="N7J7_0" index="0" speed="8.33" length="189.60" shape="1748.40,400.00,17.50 1748.40,210.40,17.50" />
    </edge>
    <edge id="N8J8" from="N8" to="J8" priority="1" type="side">
        <lane id="N8J8_0" index="0" speed="8.33" length="189.60" shape="1998.40,400.00,20.00 1998.40,210.40,20.00" />
    </edge>
    <edge id="S1J1" from="S1" to="J1" priority="1" type="side">
        <lane id="S1J1_0" index="0" speed="8.33" length="189.60" shape="251.60,0.00,2.50 251.60,189.60,2.50" />
    </edge>
    <edge id="S2J2" from="S2" to="J2" priority="1" type="side">
        <lane id="S2J2_0" index="0" speed="8.33" length="189.60" shape="501.60,0.00,5.00 501.60,189.60,5.00" />
    </edge>
    <edge id="S3J3" from="S3" to="J3" priority="1" type="side">
        <lane id="S3J3_0" index="0" speed="8.33" length="189.60" shape="751.60,0.00,7.50 751.60,189.60,7.50" />
    </edge>
    <edge id="S4J4" from="S4" to="J4" priority="1" type="side">
        <lane id="S4J4_0" index="0" speed="8.33" length="189.60" shape="1001.60,0.00,10.00 1001.60,189.60,10.00" />
    </edge>
    <edge id="S5J5" from="S5" to="J5" priority="1" type="side">
        <lane id="S5J5_0" index="0" speed="8.33" length="189.60" shape="1251.60,0.00,12.50 1251.60,189.60,12.50" />
    </edge>
    <edge id="S6J6" from="S6" to="J6" priority="1" type="side">
        <lane id="S6J6_0" index="0" speed="8.33" length="189.60" shape="1501.60,0.00,15.00 1501.60,189.60,15.00" />
    </edge>
    <edge id="S7J7" from="S7" to="J7" priority="1" type="side">
        <lane id="S7J7_0" index="0" speed="8.33" length="189.60" shape="1751.60,0.00,17.50 1751.60,189.60,17.50" />
    </edge>
    <edge id="S8J8" from="S8" to="J8" priority="1" type="side">
        <lane id="S8J8_0" index="0" speed="8.33" length="189.60" shape="2001.60,0.00,20.00 2001.60,189.60,20.00" />
    </edge>
    <edge id="WJ1" from="W" to="J1" priority="3" type="arterial">
        <lane id="WJ1_0" index="0" speed="13.89" length="242.81" shape="0.00,195.20 242.80,195.20,2.43" />
        <lane id="WJ1_1" index="1" speed="13.89" length="242.81" shape="0.00,198.40 242.80,198.40,2.43" />
    </edge>

    <tlLogic id="J1" type="static" programID="0" offset="20">
        <phase duration="37" state="rrrGGGgrrrGGGg" />
        <phase duration="3" state="rrryyyyrrryyyy" />
        <phase duration="37" state="GGgrrrrGGgrrrr" />
        <phase duration="3" state="yyyrrrryyyrrrr" />
    </tlLogic>
    <tlLogic id="J2" type="static" programID="0" offset="40">
        <phase duration="37" state="rrrGGGgrrrGGGg" />
        <phase duration="3" state="rrryyyyrrryyyy" />
        <phase duration="37" state="GGgrrrrGGgrrrr" />
        <phase duration="3" state="yyyrrrryyyrrrr" />
    </tlLogic>
    <tlLogic id="J3" type="static" programID="0" offset="60">
        <phase duration="37" state="rrrGGGgrrrGGGg" />
        <phase duration="3" state="rrryyyyrrryyyy" />
        <phase duration="37" state="GGgrrrrGGgrrrr" />
        <phase duration="3" state="yyyrrrryyyrrrr" />
    </tlLogic>
    <tlLogic id="J4" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGgrrrGGGg" />
        <phase duration="3" state="rrryyyyrrryyyy" />
        <phase duration="37" state="GGgrrrrGGgrrrr" />
        <phase duration="3" state="yyyrrrryyyrrrr" />
    </tlLogic>
    <tlLogic id="J5" type="static" programID="0" offset="20">
        <phase duration="37" state="rrrGGGgrrrGGGg" />
        <phase duration="3" state="rrryyyyrrryyyy" />
        <phase duration="37" state="GGgrrrrGGgrrrr" />
        <phase duration="3" state="yyyrrrryyyrrrr" />
    </tlLogic>
    <tlLogic id="J6" type="static" programID="0" offset="40">
        <phase duration="37" state="rrrGGGgrrrGGGg" />
        <phase duration="3" state="rrryyyyrrryyyy" />
        <phase duration="37" state="GGgrrrrGGgrrrr" />
        <phase duration="3" state="yyyrrrryyyrrrr" />
    </tlLogic>
    <tlLogic id="J7" type="static" programID="0" offset="60">
        <phase duration="37" state="rrrGGGgrrrGGGg" />
        <phase duration="3" state="rrryyyyrrryyyy" />
        <phase duration="37" state="GGgrrrrGGgrrrr" />
        <phase duration="3" state="yyyrrrryyyrrrr" />
    </tlLogic>
    <tlLogic id="J8" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGgrrrGGGg" />
        <phase duration="3" state="rrryyyyrrryyyy" />
        <phase duration="37" state="GGgrrrrGGgrrrr" />
        <phase duration="3" state="yyyrrrryyyrrrr" />
    </tlLogic>

    <junction id="E" type="dead_end" x="2250.00" y="200.00" z="22.50" incLanes="J8E_0 J8E_1" intLanes="" shape="2250.00,200.00,22.50 2250.00,193.60,22.50 2250.00,200.00,22.50" />
    <junction id="J1" type="traffic_light" x="250.00" y="200.00" z="2.50" incLanes="N1J1_0 J2J1_0 J2J1_1 S1J1_0 WJ1_0 WJ1_1" intLanes=":J1_0_0 :J1_1_0 :J1_14_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_15_0 :J1_7_0 :J1_8_0 :J1_16_0 :J1_10_0 :J1_11_0 :J1_11_1 :J1_17_0" shape="246.80,210.40,2.50 253.20,210.40,2.50 253.64,208.18,2.50 254.20,207.40,2.50 254.98,206.84,2.50 255.98,206.51,2.50 257.20,206.40,2.50 257.20,193.60,2.50 254.98,193.16,2.50 254.20,192.60,2.50 253.64,191.82,2.50 253.31,190.82,2.50 253.20,189.60,2.50 246.80,189.60,2.50 246.36,191.82,2.50 245.80,192.60,2.50 245.02,193.16,2.50 244.02,193.49,2.50 242.80,193.60,2.50 242.80,206.40,2.50 245.02,206.84,2.50 245.80,207.40,2.50 246.36,208.18,2.50 246.69,209.18,2.50">
        <request index="0" response="00000000110000" foes="00000000110000" cont="0" />
        <request index="1" response="11110001110000" foes="11111001110000" cont="0" />
        <request index="2" response="11100101110000" foes="11100101110000" cont="1" />
        <request index="3" response="00000000000000" foes="10000100000000" cont="0" />
        <request index="4" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="5" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="6" response="01111000000100" foes="01111100000110" cont="1" />
        <request index="7" response="01100000000000" foes="01100000000000" cont="0" />
        <request index="8" response="11100001111000" foes="11100001111100" cont="0" />
        <request index="9" response="11100001110010" foes="11100001110010" cont="1" />
        <request index="10" response="00000000000000" foes="00000001000010" cont="0" />
        <request index="11" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="12" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="13" response="00001000111100" foes="00001100111110" cont="1" />
    </junction>
    <junction id="J2" type="traffic_light" x="500.00" y="200.00" z="5.00" incLanes="N2J2_0 J3J2_0 J3J2_1 S2J2_0 J1J2_0 J1J2_1" intLanes=":J2_0_0 :J2_1_0 :J2_14_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_15_0 :J2_7_0 :J2_8_0 :J2_16_0 :J2_10_0 :J2_11_0 :J2_11_1 :J2_17_0" shape="496.80,210.40,5.00 503.20,210.40,5.00 503.64,208.18,5.00 504.20,207.40,5.00 504.98,206.84,5.00 505.98,206.51,5.00 507.20,206.40,5.00 507.20,193.60,5.00 504.98,193.16,5.00 504.20,192.60,5.00 503.64,191.82,5.00 503.31,190.82,5.00 503.20,189.60,5.00 496.80,189.60,5.00 496.36,191.82,5.00 495.80,192.60,5.00 495.02,193.16,5.00 494.02,193.49,5.00 492.80,193.60,5.00 492.80,206.40,5.00 495.02,206.84,5.00 495.80,207.40,5.00 496.36,208.18,5.00 496.69,209.18,5.00">
        <request index="0" response="00000000110000" foes="00000000110000" cont="0" />
        <request index="1" response="11110001110000" foes="11111001110000" cont="0" />
        <request index="2" response="11100101110000" foes="11100101110000" cont="1" />
        <request index="3" response="00000000000000" foes="10000100000000" cont="0" />
        <request index="4" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="5" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="6" response="01111000000100" foes="01111100000110" cont="1" />
        <request index="7" response="01100000000000" foes="01100000000000" cont="0" />
        <request index="8" response="11100001111000" foes="11100001111100" cont="0" />
        <request index="9" response="11100001110010" foes="11100001110010" cont="1" />
        <request index="10" response="00000000000000" foes="00000001000010" cont="0" />
        <request index="11" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="12" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="13" response="00001000111100" foes="00001100111110" cont="1" />
    </junction>
    <junction id="J3" type="traffic_light" x="750.00" y="200.00" z="7.50" incLanes="N3J3_0 J4J3_0 J4J3_1 S3J3_0 J2J3_0 J2J3_1" intLanes=":J3_0_0 :J3_1_0 :J3_14_0 :J3_3_0 :J3_4_0 :J3_4_1 :J3_15_0 :J3_7_0 :J3_8_0 :J3_16_0 :J3_10_0 :J3_11_0 :J3_11_1 :J3_17_0" shape="746.80,210.40,7.50 753.20,210.40,7.50 753.64,208.18,7.50 754.20,207.40,7.50 754.98,206.84,7.50 755.98,206.51,7.50 757.20,206.40,7.50 757.20,193.60,7.50 754.98,193.16,7.50 754.20,192.60,7.50 753.64,191.82,7.50 753.31,190.82,7.50 753.20,189.60,7.50 746.80,189.60,7.50 746.36,191.82,7.50 745.80,192.60,7.50 745.02,193.16,7.50 744.02,193.49,7.50 742.80,193.60,7.50 742.80,206.40,7.50 745.02,206.84,7.50 745.80,207.40,7.50 746.36,208.18,7.50 746.69,209.18,7.50">
        <request index="0" response="00000000110000" foes="00000000110000" cont="0" />
        <request index="1" response="11110001110000" foes="11111001110000" cont="0" />
        <request index="2" response="11100101110000" foes="11100101110000" cont="1" />
        <request index="3" response="00000000000000" foes="10000100000000" cont="0" />
        <request index="4" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="5" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="6" response="01111000000100" foes="01111100000110" cont="1" />
        <request index="7" response="01100000000000" foes="01100000000000" cont="0" />
        <request index="8" response="11100001111000" foes="11100001111100" cont="0" />
        <request index="9" response="11100001110010" foes="11100001110010" cont="1" />
        <request index="10" response="00000000000000" foes="00000001000010" cont="0" />
        <request index="11" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="12" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="13" response="00001000111100" foes="00001100111110" cont="1" />
    </junction>
    <junction id="J4" type="traffic_light" x="1000.00" y="200.00" z="10.00" incLanes="N4J4_0 J5J4_0 J5J4_1 S4J4_0 J3J4_0 J3J4_1" intLanes=":J4_0_0 :J4_1_0 :J4_14_0 :J4_3_0 :J4_4_0 :J4_4_1 :J4_15_0 :J4_7_0 :J4_8_0 :J4_16_0 :J4_10_0 :J4_11_0 :J4_11_1 :J4_17_0" shape="996.80,210.40,10.00 1003.20,210.40,10.00 1003.64,208.18,10.00 1004.20,207.40,10.00 1004.98,206.84,10.00 1005.98,206.51,10.00 1007.20,206.40,10.00 1007.20,193.60,10.00 1004.98,193.16,10.00 1004.20,192.60,10.00 1003.64,191.82,10.00 1003.31,190.82,10.00 1003.20,189.60,10.00 996.80,189.60,10.00 996.36,191.82,10.00 995.80,192.60,10.00 995.02,193.16,10.00 994.02,193.49,10.00 992.80,193.60,10.00 992.80,206.40,10.00 995.02,206.84,10.00 995.80,207.40,10.00 996.36,208.18,10.00 996.69,209.18,10.00">
        <request index="0" response="00000000110000" foes="00000000110000" cont="0" />
        <request index="1" response="11110001110000" foes="11111001110000" cont="0" />
        <request index="2" response="11100101110000" foes="11100101110000" cont="1" />
        <request index="3" response="00000000000000" foes="10000100000000" cont="0" />
        <request index="4" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="5" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="6" response="01111000000100" foes="01111100000110" cont="1" />
        <request index="7" response="01100000000000" foes="01100000000000" cont="0" />
        <request index="8" response="11100001111000" foes="11100001111100" cont="0" />
        <request index="9" response="11100001110010" foes="11100001110010" cont="1" />
        <request index="10" response="00000000000000" foes="00000001000010" cont="0" />
        <request index="11" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="12" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="13" response="00001000111100" foes="00001100111110" cont="1" />
    </junction>
    <junction id="J5" type="traffic_light" x="1250.00" y="200.00" z="12.50" incLanes="N5J5_0 J6J5_0 J6J5_1 S5J5_0 J4J5_0 J4J5_1" intLanes=":J5_0_0 :J5_1_0 :J5_14_0 :J5_3_0 :J5_4_0 :J5_4_1 :J5_15_0 :J5_7_0 :J5_8_0 :J5_16_0 :J5_10_0 :J5_11_0 :J5_11_1 :J5_17_0" shape="1246.80,210.40,12.50 1253.20,210.40,12.50 1253.64,208.18,12.50 1254.20,207.40,12.50 1254.98,206.84,12.50 1255.98,206.51,12.50 1257.20,206.40,12.50 1257.20,193.60,12.50 1254.98,193.16,12.50 1254.20,192.60,12.50 1253.64,191.82,12.50 1253.31,190.82,12.50 1253.20,189.60,12.50 1246.80,189.60,12.50 1246.36,191.82,12.50 1245.80,192.60,12.50 1245.02,193.16,12.50 1244.02,193.49,12.50 1242.80,193.60,12.50 1242.80,206.40,12.50 1245.02,206.84,12.50 1245.80,207.40,12.50 1246.36,208.18,12.50 1246.69,209.18,12.50">
        <request index="0" response="00000000110000" foes="00000000110000" cont="0" />
        <request index="1" response="11110001110000" foes="11111001110000" cont="0" />
        <request index="2" response="11100101110000" foes="11100101110000" cont="1" />
        <request index="3" response="00000000000000" foes="10000100000000" cont="0" />
        <request index="4" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="5" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="6" response="01111000000100" foes="01111100000110" cont="1" />
        <request index="7" response="01100000000000" foes="01100000000000" cont="0" />
        <request index="8" response="11100001111000" foes="11100001111100" cont="0" />
        <request index="9" response="11100001110010" foes="11100001110010" cont="1" />
        <request index="10" response="00000000000000" foes="00000001000010" cont="0" />
        <request index="11" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="12" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="13" response="00001000111100" foes="00001100111110" cont="1" />
    </junction>
    <junction id="J6" type="traffic_light" x="1500.00" y="200.00" z="15.00" incLanes="N6J6_0 J7J6_0 J7J6_1 S6J6_0 J5J6_0 J5J6_1" intLanes=":J6_0_0 :J6_1_0 :J6_14_0 :J6_3_0 :J6_4_0 :J6_4_1 :J6_15_0 :J6_7_0 :J6_8_0 :J6_16_0 :J6_10_0 :J6_11_0 :J6_11_1 :J6_17_0" shape="1496.80,210.40,15.00 1503.20,210.40,15.00 1503.64,208.18,15.00 1504.20,207.40,15.00 1504.98,206.84,15.00 1505.98,206.51,15.00 1507.20,206.40,15.00 1507.20,193.60,15.00 1504.98,193.16,15.00 1504.20,192.60,15.00 1503.64,191.82,15.00 1503.31,190.82,15.00 1503.20,189.60,15.00 1496.80,189.60,15.00 1496.36,191.82,15.00 1495.80,192.60,15.00 1495.02,193.16,15.00 1494.02,193.49,15.00 1492.80,193.60,15.00 1492.80,206.40,15.00 1495.02,206.84,15.00 1495.80,207.40,15.00 1496.36,208.18,15.00 1496.69,209.18,15.00">
        <request index="0" response="00000000110000" foes="00000000110000" cont="0" />
        <request index="1" response="11110001110000" foes="11111001110000" cont="0" />
        <request index="2" response="11100101110000" foes="11100101110000" cont="1" />
        <request index="3" response="00000000000000" foes="10000100000000" cont="0" />
        <request index="4" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="5" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="6" response="01111000000100" foes="01111100000110" cont="1" />
        <request index="7" response="01100000000000" foes="01100000000000" cont="0" />
        <request index="8" response="11100001111000" foes="11100001111100" cont="0" />
        <request index="9" response="11100001110010" foes="11100001110010" cont="1" />
        <request index="10" response="00000000000000" foes="00000001000010" cont="0" />
        <request index="11" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="12" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="13" response="00001000111100" foes="00001100111110" cont="1" />
    </junction>
    <junction id="J7" type="traffic_light" x="1750.00" y="200.00" z="17.50" incLanes="N7J7_0 J8J7_0 J8J7_1 S7J7_0 J6J7_0 J6J7_1" intLanes=":J7_0_0 :J7_1_0 :J7_14_0 :J7_3_0 :J7_4_0 :J7_4_1 :J7_15_0 :J7_7_0 :J7_8_0 :J7_16_0 :J7_10_0 :J7_11_0 :J7_11_1 :J7_17_0" shape="1746.80,210.40,17.50 1753.20,210.40,17.50 1753.64,208.18,17.50 1754.20,207.40,17.50 1754.98,206.84,17.50 1755.98,206.51,17.50 1757.20,206.40,17.50 1757.20,193.60,17.50 1754.98,193.16,17.50 1754.20,192.60,17.50 1753.64,191.82,17.50 1753.31,190.82,17.50 1753.20,189.60,17.50 1746.80,189.60,17.50 1746.36,191.82,17.50 1745.80,192.60,17.50 1745.02,193.16,17.50 1744.02,193.49,17.50 1742.80,193.60,17.50 1742.80,206.40,17.50 1745.02,206.84,17.50 1745.80,207.40,17.50 1746.36,208.18,17.50 1746.69,209.18,17.50">
        <request index="0" response="00000000110000" foes="00000000110000" cont="0" />
        <request index="1" response="11110001110000" foes="11111001110000" cont="0" />
        <request index="2" response="11100101110000" foes="11100101110000" cont="1" />
        <request index="3" response="00000000000000" foes="10000100000000" cont="0" />
        <request index="4" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="5" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="6" response="01111000000100" foes="01111100000110" cont="1" />
        <request index="7" response="01100000000000" foes="01100000000000" cont="0" />
        <request index="8" response="11100001111000" foes="11100001111100" cont="0" />
        <request index="9" response="11100001110010" foes="11100001110010" cont="1" />
        <request index="10" response="00000000000000" foes="00000001000010" cont="0" />
        <request index="11" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="12" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="13" response="00001000111100" foes="00001100111110" cont="1" />
    </junction>
    <junction id="J8" type="traffic_light" x="2000.00" y="200.00" z="20.00" incLanes="N8J8_0 EJ8_0 EJ8_1 S8J8_0 J7J8_0 J7J8_1" intLanes=":J8_0_0 :J8_1_0 :J8_14_0 :J8_3_0 :J8_4_0 :J8_4_1 :J8_15_0 :J8_7_0 :J8_8_0 :J8_16_0 :J8_10_0 :J8_11_0 :J8_11_1 :J8_17_0" shape="1996.80,210.40,20.00 2003.20,210.40,20.00 2003.64,208.18,20.00 2004.20,207.40,20.00 2004.98,206.84,20.00 2005.98,206.51,20.00 2007.20,206.40,20.00 2007.20,193.60,20.00 2004.98,193.16,20.00 2004.20,192.60,20.00 2003.64,191.82,20.00 2003.31,190.82,20.00 2003.20,189.60,20.00 1996.80,189.60,20.00 1996.36,191.82,20.00 1995.80,192.60,20.00 1995.02,193.16,20.00 1994.02,193.49,20.00 1992.80,193.60,20.00 1992.80,206.40,20.00 1995.02,206.84,20.00 1995.80,207.40,20.00 1996.36,208.18,20.00 1996.69,209.18,20.00">
        <request index="0" response="00000000110000" foes="00000000110000" cont="0" />
        <request index="1" response="11110001110000" foes="11111001110000" cont="0" />
        <request index="2" response="11100101110000" foes="11100101110000" cont="1" />
        <request index="3" response="00000000000000" foes="10000100000000" cont="0" />
        <request index="4" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="5" response="00001000000100" foes="10001100000111" cont="0" />
        <request index="6" response="01111000000100" foes="01111100000110" cont="1" />
        <request index="7" response="01100000000000" foes="01100000000000" cont="0" />
        <request index="8" response="11100001111000" foes="11100001111100" cont="0" />
        <request index="9" response="11100001110010" foes="11100001110010" cont="1" />
        <request index="10" response="00000000000000" foes="00000001000010" cont="0" />
        <request index="11" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="12" response="00001000000100" foes="00001111000110" cont="0" />
        <request index="13" response="00001000111100" foes="00001100111110" cont="1" />
    </junction>
    <junction id="N1" type="dead_end" x="250.00" y="400.00" z="2.50" incLanes="J1N1_0" intLanes="" shape="250.00,400.00,2.50 253.20,400.00,2.50 250.00,400.00,2.50" />
    <junction id="N2" type="dead_end" x="500.00" y="400.00" z="5.00" incLanes="J2N2_0" intLanes="" shape="500.00,400.00,5.00 503.20,400.00,5.00 500.00,400.00,5.00" />
    <junction id="N3" type="dead_end" x="750.00" y="400.00" z="7.50" incLanes="J3N3_0" intLanes="" shape="750.00,400.00,7.50 753.20,400.00,7.50 750.00,400.00,7.50" />
    <junction id="N4" type="dead_end" x="1000.00" y="400.00" z="10.00" incLanes="J4N4_0" intLanes="" shape="1000.00,400.00,10.00 1003.20,400.00,10.00 1000.00,400.00,10.00" />
    <junction id="N5" type="dead_end" x="1250.00" y="400.00" z="12.50" incLanes="J5N5_0" intLanes="" shape="1250.00,400.00,12.50 1253.20,400.00,12.50 1250.00,400.00,12.50" />
    <junction id="N6" type="dead_end" x="1500.00" y="400.00" z="15.00" incLanes="J6N6_0" intLanes="" shape="1500.00,400.00,15.00 1503.20,400.00,15.00 1500.00,400.00,15.00" />
    <junction id="N7" type="dead_end" x="1750.00" y="400.00" z="17.50" incLanes="J7N7_0" intLanes="" shape="1750.00,400.00,17.50 1753.20,400.00,17.50 1750.00,400.00,17.50" />
    <junction id="N8" type="dead_end" x="2000.00" y="400.00" z="20.00" incLanes="J8N8_0" intLanes="" shape="2000.00,400.00,20.00 2003.20,400.00,20.00 2000.00,400.00,20.00" />
    <junction id="S1" type="dead_end" x="250.00" y="0.00" z="2.50" incLanes="J1S1_0" intLanes="" shape="250.00,0.00,2.50 246.80,0.00,2.50 250.00,0.00,2.50" />
    <junction id="S2" type="dead_end" x="500.00" y="0.00" z="5.00" incLanes="J2S2_0" intLanes="" shape="500.00,0.00,5.00 496.80,0.00,5.00 500.00,0.00,5.00" />
    <junction id="S3" type="dead_end" x="750.00" y="0.00" z="7.50" incLanes="J3S3_0" intLanes="" shape="750.00,0.00,7.50 746.80,0.00,7.50 750.00,0.00,7.50" />
    <junction id="S4" type="dead_end" x="1000.00" y="0.00" z="10.00" incLanes="J4S4_0" intLanes="" shape="1000.00,0.00,10.00 996.80,0.00,10.00 1000.00,0.00,10.00" />
    <junction id="S5" type="dead_end" x="1250.00" y="0.00" z="12.50" incLanes="J5S5_0" intLanes="" shape="1250.00,0.00,12.50 1246.80,0.00,12.50 1250.00,0.00,12.50" />
    <junction id="S6" type="dead_end" x="1500.00" y="0.00" z="15.00" incLanes="J6S6_0" intLanes="" shape="1500.00,0.00,15.00 1496.80,0.00,15.00 1500.00,0.00,15.00" />
    <junction id="S7" type="dead_end" x="1750.00" y="0.00" z="17.50" incLanes="J7S7_0" intLanes="" shape="1750.00,0.00,17.50 1746.80,0.00,17.50 1750.00,0.00,17.50" />
    <junction id="S8" type="dead_end" x="2000.00" y="0.00" z="20.00" incLanes="J8S8_0" intLanes="" shape="2000.00,0.00,20.00 1996.80,0.00,20.00 2000.00,0.00,20.00" />
    <junction id="W" type="dead_end" x="0.00" y="200.00" incLanes="J1W_0 J1W_1" intLanes="" shape="0.00,200.00 0.00,206.40 0.00,200.00" />

    <junction id=":J1_14_0" type="internal" x="249.06" y="204.89" z="2.52" incLanes=":J1_2_0 S1J1_0" intLanes=":J1_4_0 :J1_4_1 :J1_6_0 :J1_7_0 :J1_8_0 :J1_11_0 :J1_11_1 :J1_13_0" />
    <junction id=":J1_15_0" type="internal" x="253.56" y="200.89" z="2.56" incLanes=":J1_6_0 WJ1_0 WJ1_1" intLanes=":J1_1_0 :J1_2_0 :J1_8_0 :J1_9_0 :J1_10_0 :J1_11_0 :J1_11_1" />
    <junction id=":J1_16_0" type="internal" x="250.94" y="195.11" z="2.48" incLanes=":J1_9_0 N1J1_0" intLanes=":J1_0_0 :J1_1_0 :J1_4_0 :J1_4_1 :J1_6_0 :J1_11_0 :J1_11_1 :J1_13_0" />
    <junction id=":J1_17_0" type="internal" x="246.44" y="199.11" z="2.44" incLanes=":J1_13_0 J2J1_0 J2J1_1" intLanes=":J1_1_0 :J1_2_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_8_0 :J1_9_0" />
    <junction id=":J2_14_0" type="internal" x="499.06" y="204.89" z="5.02" incLanes=":J2_2_0 S2J2_0" intLanes=":J2_4_0 :J2_4_1 :J2_6_0 :J2_7_0 :J2_8_0 :J2_11_0 :J2_11_1 :J2_13_0" />
    <junction id=":J2_15_0" type="internal" x="503.56" y="200.89" z="5.06" incLanes=":J2_6_0 J1J2_0 J1J2_1" intLanes=":J2_1_0 :J2_2_0 :J2_8_0 :J2_9_0 :J2_10_0 :J2_11_0 :J2_11_1" />
    <junction id=":J2_16_0" type="internal" x="500.94" y="195.11" z="4.98" incLanes=":J2_9_0 N2J2_0" intLanes=":J2_0_0 :J2_1_0 :J2_4_0 :J2_4_1 :J2_6_0 :J2_11_0 :J2_11_1 :J2_13_0" />
    <junction id=":J2_17_0" type="internal" x="496.44" y="199.11" z="4.94" incLanes=":J2_13_0 J3J2_0 J3J2_1" intLanes=":J2_1_0 :J2_2_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_8_0 :J2_9_0" />
    <junction id=":J3_14_0" type="internal" x="749.06" y="204.89" z="7.52" incLanes=":J3_2_0 S3J3_0" intLanes=":J3_4_0 :J3_4_1 :J3_6_0 :J3_7_0 :J3_8_0 :J3_11_0 :J3_11_1 :J3_13_0" />
    <junction id=":J3_15_0" type="internal" x="753.56" y="200.89" z="7.56" incLanes=":J3_6_0 J2J3_0 J2J3_1" intLanes=":J3_1_0 :J3_2_0 :J3_8_0 :J3_9_0 :J3_10_0 :J3_11_0 :J3_11_1" />
    <junction id=":J3_16_0" type="internal" x="750.94" y="195.11" z="7.48" incLanes=":J3_9_0 N3J3_0" intLanes=":J3_0_0 :J3_1_0 :J3_4_0 :J3_4_1 :J3_6_0 :J3_11_0 :J3_11_1 :J3_13_0" />
    <junction id=":J3_17_0" type="internal" x="746.44" y="199.11" z="7.44" incLanes=":J3_13_0 J4J3_0 J4J3_1" intLanes=":J3_1_0 :J3_2_0 :J3_3_0 :J3_4_0 :J3_4_1 :J3_8_0 :J3_9_0" />
    <junction id=":J4_14_0" type="internal" x="999.06" y="204.89" z="10.02" incLanes=":J4_2_0 S4J4_0" intLanes=":J4_4_0 :J4_4_1 :J4_6_0 :J4_7_0 :J4_8_0 :J4_11_0 :J4_11_1 :J4_13_0" />
    <junction id=":J4_15_0" type="internal" x="1003.56" y="200.89" z="10.06" incLanes=":J4_6_0 J3J4_0 J3J4_1" intLanes=":J4_1_0 :J4_2_0 :J4_8_0 :J4_9_0 :J4_10_0 :J4_11_0 :J4_11_1" />
    <junction id=":J4_16_0" type="internal" x="1000.94" y="195.11" z="9.98" incLanes=":J4_9_0 N4J4_0" intLanes=":J4_0_0 :J4_1_0 :J4_4_0 :J4_4_1 :J4_6_0 :J4_11_0 :J4_11_1 :J4_13_0" />
    <junction id=":J4_17_0" type="internal" x="996.44" y="199.11" z="9.94" incLanes=":J4_13_0 J5J4_0 J5J4_1" intLanes=":J4_1_0 :J4_2_0 :J4_3_0 :J4_4_0 :J4_4_1 :J4_8_0 :J4_9_0" />
    <junction id=":J5_14_0" type="internal" x="1249.06" y="204.89" z="12.52" incLanes=":J5_2_0 S5J5_0" intLanes=":J5_4_0 :J5_4_1 :J5_6_0 :J5_7_0 :J5_8_0 :J5_11_0 :J5_11_1 :J5_13_0" />
    <junction id=":J5_15_0" type="internal" x="1253.56" y="200.89" z="12.56" incLanes=":J5_6_0 J4J5_0 J4J5_1" intLanes=":J5_1_0 :J5_2_0 :J5_8_0 :J5_9_0 :J5_10_0 :J5_11_0 :J5_11_1" />
    <junction id=":J5_16_0" type="internal" x="1250.94" y="195.11" z="12.48" incLanes=":J5_9_0 N5J5_0" intLanes=":J5_0_0 :J5_1_0 :J5_4_0 :J5_4_1 :J5_6_0 :J5_11_0 :J5_11_1 :J5_13_0" />
    <junction id=":J5_17_0" type="internal" x="1246.44" y="199.11" z="12.44" incLanes=":J5_13_0 J6J5_0 J6J5_1" intLanes=":J5_1_0 :J5_2_0 :J5_3_0 :J5_4_0 :J5_4_1 :J5_8_0 :J5_9_0" />
    <junction id=":J6_14_0" type="internal" x="1499.06" y="204.89" z="15.02" incLanes=":J6_2_0 S6J6_0" intLanes=":J6_4_0 :J6_4_1 :J6_6_0 :J6_7_0 :J6_8_0 :J6_11_0 :J6_11_1 :J6_13_0" />
    <junction id=":J6_15_0" type="internal" x="1503.56" y="200.89" z="15.06" incLanes=":J6_6_0 J5J6_0 J5J6_1" intLanes=":J6_1_0 :J6_2_0 :J6_8_0 :J6_9_0 :J6_10_0 :J6_11_0 :J6_11_1" />
    <junction id=":J6_16_0" type="internal" x="1500.94" y="195.11" z="14.98" incLanes=":J6_9_0 N6J6_0" intLanes=":J6_0_0 :J6_1_0 :J6_4_0 :J6_4_1 :J6_6_0 :J6_11_0 :J6_11_1 :J6_13_0" />
    <junction id=":J6_17_0" type="internal" x="1496.44" y="199.11" z="14.94" incLanes=":J6_13_0 J7J6_0 J7J6_1" intLanes=":J6_1_0 :J6_2_0 :J6_3_0 :J6_4_0 :J6_4_1 :J6_8_0 :J6_9_0" />
    <junction id=":J7_14_0" type="internal" x="1749.06" y="204.89" z="17.52" incLanes=":J7_2_0 S7J7_0" intLanes=":J7_4_0 :J7_4_1 :J7_6_0 :J7_7_0 :J7_8_0 :J7_11_0 :J7_11_1 :J7_13_0" />
    <junction id=":J7_15_0" type="internal" x="1753.56" y="200.89" z="17.56" incLanes=":J7_6_0 J6J7_0 J6J7_1" intLanes=":J7_1_0 :J7_2_0 :J7_8_0 :J7_9_0 :J7_10_0 :J7_11_0 :J7_11_1" />
    <junction id=":J7_16_0" type="internal" x="1750.94" y="195.11" z="17.48" incLanes=":J7_9_0 N7J7_0" intLanes=":J7_0_0 :J7_1_0 :J7_4_0 :J7_4_1 :J7_6_0 :J7_11_0 :J7_11_1 :J7_13_0" />
    <junction id=":J7_17_0" type="internal" x="1746.44" y="199.11" z="17.44" incLanes=":J7_13_0 J8J7_0 J8J7_1" intLanes=":J7_1_0 :J7_2_0 :J7_3_0 :J7_4_0 :J7_4_1 :J7_8_0 :J7_9_0" />
    <junction id=":J8_14_0" type="internal" x="1999.06" y="204.89" z="20.02" incLanes=":J8_2_0 S8J8_0" intLanes=":J8_4_0 :J8_4_1 :J8_6_0 :J8_7_0 :J8_8_0 :J8_11_0 :J8_11_1 :J8_13_0" />
    <junction id=":J8_15_0" type="internal" x="2003.56" y="200.89" z="20.06" incLanes=":J8_6_0 J7J8_0 J7J8_1" intLanes=":J8_1_0 :J8_2_0 :J8_8_0 :J8_9_0 :J8_10_0 :J8_11_0 :J8_11_1" />
    <junction id=":J8_16_0" type="internal" x="2000.94" y="195.11" z="19.98" incLanes=":J8_9_0 N8J8_0" intLanes=":J8_0_0 :J8_1_0 :J8_4_0 :J8_4_1 :J8_6_0 :J8_11_0 :J8_11_1 :J8_13_0" />
    <junction id=":J8_17_0" type="internal" x="1996.44" y="199.11" z="19.94" incLanes=":J8_13_0 EJ8_0 EJ8_1" intLanes=":J8_1_0 :J8_2_0 :J8_3_0 :J8_4_0 :J8_4_1 :J8_8_0 :J8_9_0" />

    <connection from="EJ8" to="J8N8" fromLane="0" toLane="0" via=":J8_3_0" tl="J8" linkIndex="3" dir="r" state="O" />
    <connection from="EJ8" to="J8J7" fromLane="0" toLane="0" via=":J8_4_0" tl="J8" linkIndex="4" dir="s" state="O" />
    <connection from="EJ8" to="J8J7" fromLane="1" toLane="1" via=":J8_4_1" tl="J8" linkIndex="5" dir="s" state="O" />
    <connection from="EJ8" to="J8S8" fromLane="1" toLane="0" via=":J8_6_0" tl="J8" linkIndex="6" dir="l" state="o" />
    <connection from="J1J2" to="J2S2" fromLane="0" toLane="0" via=":J2_10_0" tl="J2" linkIndex="10" dir="r" state="O" />
    <connection from="J1J2" to="J2J3" fromLane="0" toLane="0" via=":J2_11_0" tl="J2" linkIndex="11" dir="s" state="O" />
    <connection from="J1J2" to="J2J3" fromLane="1" toLane="1" via=":J2_11_1" tl="J2" linkIndex="12" dir="s" state="O" />
    <connection from="J1J2" to="J2N2" fromLane="1" toLane="0" via=":J2_13_0" tl="J2" linkIndex="13" dir="l" state="o" />
    <connection from="J2J1" to="J1N1" fromLane="0" toLane="0" via=":J1_3_0" tl="J1" linkIndex="3" dir="r" state="O" />
    <connection from="J2J1" to="J1W" fromLane="0" toLane="0" via=":J1_4_0" tl="J1" linkIndex="4" dir="s" state="O" />
    <connection from="J2J1" to="J1W" fromLane="1" toLane="1" via=":J1_4_1" tl="J1" linkIndex="5" dir="s" state="O" />
    <connection from="J2J1" to="J1S1" fromLane="1" toLane="0" via=":J1_6_0" tl="J1" linkIndex="6" dir="l" state="o" />
    <connection from="J2J3" to="J3S3" fromLane="0" toLane="0" via=":J3_10_0" tl="J3" linkIndex="10" dir="r" state="O" />
    <connection from="J2J3" to="J3J4" fromLane="0" toLane="0" via=":J3_11_0" tl="J3" linkIndex="11" dir="s" state="O" />
    <connection from="J2J3" to="J3J4" fromLane="1" toLane="1" via=":J3_11_1" tl="J3" linkIndex="12" dir="s" state="O" />
    <connection from="J2J3" to="J3N3" fromLane="1" toLane="0" via=":J3_13_0" tl="J3" linkIndex="13" dir="l" state="o" />
    <connection from="J3J2" to="J2N2" fromLane="0" toLane="0" via=":J2_3_0" tl="J2" linkIndex="3" dir="r" state="O" />
    <connection from="J3J2" to="J2J1" fromLane="0" toLane="0" via=":J2_4_0" tl="J2" linkIndex="4" dir="s" state="O" />
    <connection from="J3J2" to="J2J1" fromLane="1" toLane="1" via=":J2_4_1" tl="J2" linkIndex="5" dir="s" state="O" />
    <connection from="J3J2" to="J2S2" fromLane="1" toLane="0" via=":J2_6_0" tl="J2" linkIndex="6" dir="l" state="o" />
    <connection from="J3J4" to="J4S4" fromLane="0" toLane="0" via=":J4_10_0" tl="J4" linkIndex="10" dir="r" state="O" />
    <connection from="J3J4" to="J4J5" fromLane="0" toLane="0" via=":J4_11_0" tl="J4" linkIndex="11" dir="s" state="O" />
    <connection from="J3J4" to="J4J5" fromLane="1" toLane="1" via=":J4_11_1" tl="J4" linkIndex="12" dir="s" state="O" />
    <connection from="J3J4" to="J4N4" fromLane="1" toLane="0" via=":J4_13_0" tl="J4" linkIndex="13" dir="l" state="o" />
    <connection from="J4J3" to="J3N3" fromLane="0" toLane="0" via=":J3_3_0" tl="J3" linkIndex="3" dir="r" state="O" />
    <connection from="J4J3" to="J3J2" fromLane="0" toLane="0" via=":J3_4_0" tl="J3" linkIndex="4" dir="s" state="O" />
    <connection from="J4J3" to="J3J2" fromLane="1" toLane="1" via=":J3_4_1" tl="J3" linkIndex="5" dir="s" state="O" />
    <connection from="J4J3" to="J3S3" fromLane="1" toLane="0" via=":J3_6_0" tl="J3" linkIndex="6" dir="l" state="o" />
    <connection from="J4J5" to="J5S5" fromLane="0" toLane="0" via=":J5_10_0" tl="J5" linkIndex="10" dir="r" state="O" />
    <connection from="J4J5" to="J5J6" fromLane="0" toLane="0" via=":J5_11_0" tl="J5" linkIndex="11" dir="s" state="O" />
    <connection from="J4J5" to="J5J6" fromLane="1" toLane="1" via=":J5_11_1" tl="J5" linkIndex="12" dir="s" state="O" />
    <connection from="J4J5" to="J5N5" fromLane="1" toLane="0" via=":J5_13_0" tl="J5" linkIndex="13" dir="l" state="o" />
    <connection from="J5J4" to="J4N4" fromLane="0" toLane="0" via=":J4_3_0" tl="J4" linkIndex="3" dir="r" state="O" />
    <connection from="J5J4" to="J4J3" fromLane="0" toLane="0" via=":J4_4_0" tl="J4" linkIndex="4" dir="s" state="O" />
    <connection from="J5J4" to="J4J3" fromLane="1" toLane="1" via=":J4_4_1" tl="J4" linkIndex="5" dir="s" state="O" />
    <connection from="J5J4" to="J4S4" fromLane="1" toLane="0" via=":J4_6_0" tl="J4" linkIndex="6" dir="l" state="o" />
    <connection from="J5J6" to="J6S6" fromLane="0" toLane="0" via=":J6_10_0" tl="J6" linkIndex="10" dir="r" state="O" />
    <connection from="J5J6" to="J6J7" fromLane="0" toLane="0" via=":J6_11_0" tl="J6" linkIndex="11" dir="s" state="O" />
    <connection from="J5J6" to="J6J7" fromLane="1" toLane="1" via=":J6_11_1" tl="J6" linkIndex="12" dir="s" state="O" />
    <connection from="J5J6" to="J6N6" fromLane="1" toLane="0" via=":J6_13_0" tl="J6" linkIndex="13" dir="l" state="o" />
    <connection from="J6J5" to="J5N5" fromLane="0" toLane="0" via=":J5_3_0" tl="J5" linkIndex="3" dir="r" state="O" />
    <connection from="J6J5" to="J5J4" fromLane="0" toLane="0" via=":J5_4_0" tl="J5" linkIndex="4" dir="s" state="O" />
    <connection from="J6J5" to="J5J4" fromLane="1" toLane="1" via=":J5_4_1" tl="J5" linkIndex="5" dir="s" state="O" />
    <connection from="J6J5" to="J5S5" fromLane="1" toLane="0" via=":J5_6_0" tl="J5" linkIndex="6" dir="l" state="o" />
    <connection from="J6J7" to="J7S7" fromLane="0" toLane="0" via=":J7_10_0" tl="J7" linkIndex="10" dir="r" state="O" />
    <connection from="J6J7" to="J7J8" fromLane="0" toLane="0" via=":J7_11_0" tl="J7" linkIndex="11" dir="s" state="O" />
    <connection from="J6J7" to="J7J8" fromLane="1" toLane="1" via=":J7_11_1" tl="J7" linkIndex="12" dir="s" state="O" />
    <connection from="J6J7" to="J7N7" fromLane="1" toLane="0" via=":J7_13_0" tl="J7" linkIndex="13" dir="l" state="o" />
    <connection from="J7J6" to="J6N6" fromLane="0" toLane="0" via=":J6_3_0" tl="J6" linkIndex="3" dir="r" state="O" />
    <connection from="J7J6" to="J6J5" fromLane="0" toLane="0" via=":J6_4_0" tl="J6" linkIndex="4" dir="s" state="O" />
    <connection from="J7J6" to="J6J5" fromLane="1" toLane="1" via=":J6_4_1" tl="J6" linkIndex="5" dir="s" state="O" />
    <connection from="J7J6" to="J6S6" fromLane="1" toLane="0" via=":J6_6_0" tl="J6" linkIndex="6" dir="l" state="o" />
    <connection from="J7J8" to="J8S8" fromLane="0" toLane="0" via=":J8_10_0" tl="J8" linkIndex="10" dir="r" state="O" />
    <connection from="J7J8" to="J8E" fromLane="0" toLane="0" via=":J8_11_0" tl="J8" linkIndex="11" dir="s" state="O" />
    <connection from="J7J8" to="J8E" fromLane="1" toLane="1" via=":J8_11_1" tl="J8" linkIndex="12" dir="s" state="O" />
    <connection from="J7J8" to="J8N8" fromLane="1" toLane="0" via=":J8_13_0" tl="J8" linkIndex="13" dir="l" state="o" />
    <connection from="J8J7" to="J7N7" fromLane="0" toLane="0" via=":J7_3_0" tl="J7" linkIndex="3" dir="r" state="O" />
    <connection from="J8J7" to="J7J6" fromLane="0" toLane="0" via=":J7_4_0" tl="J7" linkIndex="4" dir="s" state="O" />
    <connection from="J8J7" to="J7J6" fromLane="1" toLane="1" via=":J7_4_1" tl="J7" linkIndex="5" dir="s" state="O" />
    <connection from="J8J7" to="J7S7" fromLane="1" toLane="0" via=":J7_6_0" tl="J7" linkIndex="6" dir="l" state="o" />
    <connection from="N1J1" to="J1W" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="o" />
    <connection from="N1J1" to="J1S1" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="o" />
    <connection from="N1J1" to="J1J2" fromLane="0" toLane="1" via=":J1_2_0" tl="J1" linkIndex="2" dir="l" state="o" />
    <connection from="N2J2" to="J2J1" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="r" state="o" />
    <connection from="N2J2" to="J2S2" fromLane="0" toLane="0" via=":J2_1_0" tl="J2" linkIndex="1" dir="s" state="o" />
    <connection from="N2J2" to="J2J3" fromLane="0" toLane="1" via=":J2_2_0" tl="J2" linkIndex="2" dir="l" state="o" />
    <connection from="N3J3" to="J3J2" fromLane="0" toLane="0" via=":J3_0_0" tl="J3" linkIndex="0" dir="r" state="o" />
    <connection from="N3J3" to="J3S3" fromLane="0" toLane="0" via=":J3_1_0" tl="J3" linkIndex="1" dir="s" state="o" />
    <connection from="N3J3" to="J3J4" fromLane="0" toLane="1" via=":J3_2_0" tl="J3" linkIndex="2" dir="l" state="o" />
    <connection from="N4J4" to="J4J3" fromLane="0" toLane="0" via=":J4_0_0" tl="J4" linkIndex="0" dir="r" state="o" />
    <connection from="N4J4" to="J4S4" fromLane="0" toLane="0" via=":J4_1_0" tl="J4" linkIndex="1" dir="s" state="o" />
    <connection from="N4J4" to="J4J5" fromLane="0" toLane="1" via=":J4_2_0" tl="J4" linkIndex="2" dir="l" state="o" />
    <connection from="N5J5" to="J5J4" fromLane="0" toLane="0" via=":J5_0_0" tl="J5" linkIndex="0" dir="r" state="o" />
    <connection from="N5J5" to="J5S5" fromLane="0" toLane="0" via=":J5_1_0" tl="J5" linkIndex="1" dir="s" state="o" />
    <connection from="N5J5" to="J5J6" fromLane="0" toLane="1" via=":J5_2_0" tl="J5" linkIndex="2" dir="l" state="o" />
    <connection from="N6J6" to="J6J5" fromLane="0" toLane="0" via=":J6_0_0" tl="J6" linkIndex="0" dir="r" state="o" />
    <connection from="N6J6" to="J6S6" fromLane="0" toLane="0" via=":J6_1_0" tl="J6" linkIndex="1" dir="s" state="o" />
    <connection from="N6J6" to="J6J7" fromLane="0" toLane="1" via=":J6_2_0" tl="J6" linkIndex="2" dir="l" state="o" />
    <connection from="N7J7" to="J7J6" fromLane="0" toLane="0" via=":J7_0_0" tl="J7" linkIndex="0" dir="r" state="o" />
    <connection from="N7J7" to="J7S7" fromLane="0" toLane="0" via=":J7_1_0" tl="J7" linkIndex="1" dir="s" state="o" />
    <connection from="N7J7" to="J7J8" fromLane="0" toLane="1" via=":J7_2_0" tl="J7" linkIndex="2" dir="l" state="o" />
    <connection from="N8J8" to="J8J7" fromLane="0" toLane="0" via=":J8_0_0" tl="J8" linkIndex="0" dir="r" state="o" />
    <connection from="N8J8" to="J8S8" fromLane="0" toLane="0" via=":J8_1_0" tl="J8" linkIndex="1" dir="s" state="o" />
    <connection from="N8J8" to="J8E" fromLane="0" toLane="1" via=":J8_2_0" tl="J8" linkIndex="2" dir="l" state="o" />
    <connection from="S1J1" to="J1J2" fromLane="0" toLane="0" via=":J1_7_0" tl="J1" linkIndex="7" dir="r" state="o" />
    <connection from="S1J1" to="J1N1" fromLane="0" toLane="0" via=":J1_8_0" tl="J1" linkIndex="8" dir="s" state="o" />
    <connection from="S1J1" to="J1W" fromLane="0" toLane="1" via=":J1_9_0" tl="J1" linkIndex="9" dir="l" state="o" />
    <connection from="S2J2" to="J2J3" fromLane="0" toLane="0" via=":J2_7_0" tl="J2" linkIndex="7" dir="r" state="o" />
    <connection from="S2J2" to="J2N2" fromLane="0" toLane="0" via=":J2_8_0" tl="J2" linkIndex="8" dir="s" state="o" />
    <connection from="S2J2" to="J2J1" fromLane="0" toLane="1" via=":J2_9_0" tl="J2" linkIndex="9" dir="l" state="o" />
    <connection from="S3J3" to="J3J4" fromLane="0" toLane="0" via=":J3_7_0" tl="J3" linkIndex="7" dir="r" state="o" />
    <connection from="S3J3" to="J3N3" fromLane="0" toLane="0" via=":J3_8_0" tl="J3" linkIndex="8" dir="s" state="o" />
    <connection from="S3J3" to="J3J2" fromLane="0" toLane="1" via=":J3_9_0" tl="J3" linkIndex="9" dir="l" state="o" />
    <connection from="S4J4" to="J4J5" fromLane="0" toLane="0" via=":J4_7_0" tl="J4" linkIndex="7" dir="r" state="o" />
    <connection from="S4J4" to="J4N4" fromLane="0" toLane="0" via=":J4_8_0" tl="J4" linkIndex="8" dir="s" state="o" />
    <connection from="S4J4" to="J4J3" fromLane="0" toLane="1" via=":J4_9_0" tl="J4" linkIndex="9" dir="l" state="o" />
    <connection from="S5J5" to="J5J6" fromLane="0" toLane="0" via=":J5_7_0" tl="J5" linkIndex="7" dir="r" state="o" />
    <connection from="S5J5" to="J5N5" fromLane="0" toLane="0" via=":J5_8_0" tl="J5" linkIndex="8" dir="s" state="o" />
    <connection from="S5J5" to="J5J4" fromLane="0" toLane="1" via=":J5_9_0" tl="J5" linkIndex="9" dir="l" state="o" />
    <connection from="S6J6" to="J6J7" fromLane="0" toLane="0" via=":J6_7_0" tl="J6" linkIndex="7" dir="r" state="o" />
    <connection from="S6J6" to="J6N6" fromLane="0" toLane="0" via=":J6_8_0" tl="J6" linkIndex="8" dir="s" state="o" />
    <connection from="S6J6" to="J6J5" fromLane="0" toLane="1" via=":J6_9_0" tl="J6" linkIndex="9" dir="l" state="o" />
    <connection from="S7J7" to="J7J8" fromLane="0" toLane="0" via=":J7_7_0" tl="J7" linkIndex="7" dir="r" state="o" />
    <connection from="S7J7" to="J7N7" fromLane="0" toLane="0" via=":J7_8_0" tl="J7" linkIndex="8" dir="s" state="o" />
    <connection from="S7J7" to="J7J6" fromLane="0" toLane="1" via=":J7_9_0" tl="J7" linkIndex="9" dir="l" state="o" />
    <connection from="S8J8" to="J8E" fromLane="0" toLane="0" via=":J8_7_0" tl="J8" linkIndex="7" dir="r" state="o" />
    <connection from="S8J8" to="J8N8" fromLane="0" toLane="0" via=":J8_8_0" tl="J8" linkIndex="8" dir="s" state="o" />
    <connection from="S8J8" to="J8J7" fromLane="0" toLane="1" via=":J8_9_0" tl="J8" linkIndex="9" dir="l" state="o" />
    <connection from="WJ1" to="J1S1" fromLane="0" toLane="0" via=":J1_10_0" tl="J1" linkIndex="10" dir="r" state="O" />
    <connection from="WJ1" to="J1J2" fromLane="0" toLane="0" via=":J1_11_0" tl="J1" linkIndex="11" dir="s" state="O" />
    <connection from="WJ1" to="J1J2" fromLane="1" toLane="1" via=":J1_11_1" tl="J1" linkIndex="12" dir="s" state="O" />
    <connection from="WJ1" to="J1N1" fromLane="1" toLane="0" via=":J1_13_0" tl="J1" linkIndex="13" dir="l" state="o" />

    <connection from=":J1_0" to="J1W" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J1_1" to="J1S1" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J1_2" to="J1J2" fromLane="0" toLane="1" via=":J1_14_0" dir="l" state="m" />
    <connection from=":J1_14" to="J1J2" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J1_3" to="J1N1" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J1_4" to="J1W" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J1_4" to="J1W" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J1_6" to="J1S1" fromLane="0" toLane="0" via=":J1_15_0" dir="l" state="m" />
    <connection from=":J1_15" to="J1S1" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J1_7" to="J1J2" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J1_8" to="J1N1" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J1_9" to="J1W" fromLane="0" toLane="1" via=":J1_16_0" dir="l" state="m" />
    <connection from=":J1_16" to="J1W" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J1_10" to="J1S1" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J1_11" to="J1J2" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J1_11" to="J1J2" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J1_13" to="J1N1" fromLane="0" toLane="0" via=":J1_17_0" dir="l" state="m" />
    <connection from=":J1_17" to="J1N1" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J2_0" to="J2J1" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J2_1" to="J2S2" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J2_2" to="J2J3" fromLane="0" toLane="1" via=":J2_14_0" dir="l" state="m" />
    <connection from=":J2_14" to="J2J3" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J2_3" to="J2N2" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J2_4" to="J2J1" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J2_4" to="J2J1" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J2_6" to="J2S2" fromLane="0" toLane="0" via=":J2_15_0" dir="l" state="m" />
    <connection from=":J2_15" to="J2S2" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J2_7" to="J2J3" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J2_8" to="J2N2" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J2_9" to="J2J1" fromLane="0" toLane="1" via=":J2_16_0" dir="l" state="m" />
    <connection from=":J2_16" to="J2J1" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J2_10" to="J2S2" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J2_11" to="J2J3" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J2_11" to="J2J3" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J2_13" to="J2N2" fromLane="0" toLane="0" via=":J2_17_0" dir="l" state="m" />
    <connection from=":J2_17" to="J2N2" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J3_0" to="J3J2" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J3_1" to="J3S3" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J3_2" to="J3J4" fromLane="0" toLane="1" via=":J3_14_0" dir="l" state="m" />
    <connection from=":J3_14" to="J3J4" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J3_3" to="J3N3" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J3_4" to="J3J2" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J3_4" to="J3J2" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J3_6" to="J3S3" fromLane="0" toLane="0" via=":J3_15_0" dir="l" state="m" />
    <connection from=":J3_15" to="J3S3" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J3_7" to="J3J4" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J3_8" to="J3N3" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J3_9" to="J3J2" fromLane="0" toLane="1" via=":J3_16_0" dir="l" state="m" />
    <connection from=":J3_16" to="J3J2" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J3_10" to="J3S3" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J3_11" to="J3J4" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J3_11" to="J3J4" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J3_13" to="J3N3" fromLane="0" toLane="0" via=":J3_17_0" dir="l" state="m" />
    <connection from=":J3_17" to="J3N3" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J4_0" to="J4J3" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J4_1" to="J4S4" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J4_2" to="J4J5" fromLane="0" toLane="1" via=":J4_14_0" dir="l" state="m" />
    <connection from=":J4_14" to="J4J5" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J4_3" to="J4N4" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J4_4" to="J4J3" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J4_4" to="J4J3" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J4_6" to="J4S4" fromLane="0" toLane="0" via=":J4_15_0" dir="l" state="m" />
    <connection from=":J4_15" to="J4S4" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J4_7" to="J4J5" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J4_8" to="J4N4" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J4_9" to="J4J3" fromLane="0" toLane="1" via=":J4_16_0" dir="l" state="m" />
    <connection from=":J4_16" to="J4J3" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J4_10" to="J4S4" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J4_11" to="J4J5" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J4_11" to="J4J5" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J4_13" to="J4N4" fromLane="0" toLane="0" via=":J4_17_0" dir="l" state="m" />
    <connection from=":J4_17" to="J4N4" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J5_0" to="J5J4" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J5_1" to="J5S5" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J5_2" to="J5J6" fromLane="0" toLane="1" via=":J5_14_0" dir="l" state="m" />
    <connection from=":J5_14" to="J5J6" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J5_3" to="J5N5" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J5_4" to="J5J4" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J5_4" to="J5J4" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J5_6" to="J5S5" fromLane="0" toLane="0" via=":J5_15_0" dir="l" state="m" />
    <connection from=":J5_15" to="J5S5" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J5_7" to="J5J6" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J5_8" to="J5N5" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J5_9" to="J5J4" fromLane="0" toLane="1" via=":J5_16_0" dir="l" state="m" />
    <connection from=":J5_16" to="J5J4" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J5_10" to="J5S5" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J5_11" to="J5J6" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J5_11" to="J5J6" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J5_13" to="J5N5" fromLane="0" toLane="0" via=":J5_17_0" dir="l" state="m" />
    <connection from=":J5_17" to="J5N5" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J6_0" to="J6J5" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J6_1" to="J6S6" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J6_2" to="J6J7" fromLane="0" toLane="1" via=":J6_14_0" dir="l" state="m" />
    <connection from=":J6_14" to="J6J7" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J6_3" to="J6N6" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J6_4" to="J6J5" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J6_4" to="J6J5" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J6_6" to="J6S6" fromLane="0" toLane="0" via=":J6_15_0" dir="l" state="m" />
    <connection from=":J6_15" to="J6S6" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J6_7" to="J6J7" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J6_8" to="J6N6" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J6_9" to="J6J5" fromLane="0" toLane="1" via=":J6_16_0" dir="l" state="m" />
    <connection from=":J6_16" to="J6J5" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J6_10" to="J6S6" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J6_11" to="J6J7" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J6_11" to="J6J7" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J6_13" to="J6N6" fromLane="0" toLane="0" via=":J6_17_0" dir="l" state="m" />
    <connection from=":J6_17" to="J6N6" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J7_0" to="J7J6" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J7_1" to="J7S7" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J7_2" to="J7J8" fromLane="0" toLane="1" via=":J7_14_0" dir="l" state="m" />
    <connection from=":J7_14" to="J7J8" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J7_3" to="J7N7" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J7_4" to="J7J6" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J7_4" to="J7J6" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J7_6" to="J7S7" fromLane="0" toLane="0" via=":J7_15_0" dir="l" state="m" />
    <connection from=":J7_15" to="J7S7" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J7_7" to="J7J8" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J7_8" to="J7N7" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J7_9" to="J7J6" fromLane="0" toLane="1" via=":J7_16_0" dir="l" state="m" />
    <connection from=":J7_16" to="J7J6" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J7_10" to="J7S7" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J7_11" to="J7J8" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J7_11" to="J7J8" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J7_13" to="J7N7" fromLane="0" toLane="0" via=":J7_17_0" dir="l" state="m" />
    <connection from=":J7_17" to="J7N7" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J8_0" to="J8J7" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J8_1" to="J8S8" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J8_2" to="J8E" fromLane="0" toLane="1" via=":J8_14_0" dir="l" state="m" />
    <connection from=":J8_14" to="J8E" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J8_3" to="J8N8" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J8_4" to="J8J7" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J8_4" to="J8J7" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J8_6" to="J8S8" fromLane="0" toLane="0" via=":J8_15_0" dir="l" state="m" />
    <connection from=":J8_15" to="J8S8" fromLane="0" toLane="0" dir="l" state="M" />
    <connection from=":J8_7" to="J8E" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J8_8" to="J8N8" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J8_9" to="J8J7" fromLane="0" toLane="1" via=":J8_16_0" dir="l" state="m" />
    <connection from=":J8_16" to="J8J7" fromLane="0" toLane="1" dir="l" state="M" />
    <connection from=":J8_10" to="J8S8" fromLane="0" toLane="0" dir="r" state="M" />
    <connection from=":J8_11" to="J8E" fromLane="0" toLane="0" dir="s" state="M" />
    <connection from=":J8_11" to="J8E" fromLane="1" toLane="1" dir="s" state="M" />
    <connection from=":J8_13" to="J8N8" fromLane="0" toLane="0" via=":J8_17_0" dir="l" state="m" />
    <connection from=":J8_17" to="J8N8" fromLane="0" toLane="0" dir="l" state="M" />

</net>