<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1750.00,1750.00" origBoundary="0.00,0.00,1750.00,1750.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40,4.85 -4.10,1.50,4.91 -2.00,-2.00,4.95 1.50,-4.10,5.00 6.40,-4.80,5.05"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40,4.85 -1.10,2.90,4.91 0.40,0.40,4.95 2.90,-1.10,5.00 6.40,-1.60,5.05"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.59" shape="6.40,4.80,5.07 5.70,4.90,5.01 5.20,5.20,4.96 4.90,5.70,4.91 4.80,6.40,4.85"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60,5.07 4.30,1.90,5.01 2.80,2.80,4.96 1.90,4.30,4.91 1.60,6.40,4.85"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,260.40,8.17 -4.80,239.60,7.89"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,260.40,8.17 -1.60,239.60,7.89"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,260.40,8.17 -0.89,255.44,8.13"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="9.26" length="14.34" shape="-0.89,255.44,8.13 -0.85,255.15,8.13 1.40,251.40,8.10 5.15,249.15,8.07 10.40,248.40,8.03"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="10.40,254.80,8.03 7.95,255.15,8.07 6.20,256.20,8.10 5.15,257.95,8.13 4.80,260.40,8.17"/>
        <lane id=":A1_3_1" index="1" speed="8.00" length="14.19" shape="10.40,251.60,8.03 6.55,252.15,8.07 3.80,253.80,8.10 2.15,256.55,8.13 1.60,260.40,8.17"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="9.26" length="19.35" shape="10.40,251.60,8.03 5.15,250.85,7.99 1.40,248.60,7.96 -0.85,244.85,7.93 -1.60,239.60,7.89"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="4.80,239.60,7.89 5.15,242.05,7.93 6.20,243.80,7.96 7.95,244.85,7.99 10.40,245.20,8.03"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="20.80" shape="4.80,239.60,7.89 4.80,260.40,8.17"/>
        <lane id=":A1_7_1" index="1" speed="13.89" length="20.80" shape="1.60,239.60,7.89 1.60,260.40,8.17"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,510.40,11.45 -4.80,489.60,11.22"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,510.40,11.45 -1.60,489.60,11.22"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,510.40,11.45 -0.89,505.44,11.43"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="9.26" length="14.34" shape="-0.89,505.44,11.43 -0.85,505.15,11.43 1.40,501.40,11.40 5.15,499.15,11.38 10.40,498.40,11.36"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" shape="10.40,504.80,11.36 7.95,505.15,11.38 6.20,506.20,11.40 5.15,507.95,11.43 4.80,510.40,11.45"/>
        <lane id=":A2_3_1" index="1" speed="8.00" length="14.19" shape="10.40,501.60,11.36 6.55,502.15,11.38 3.80,503.80,11.40 2.15,506.55,11.43 1.60,510.40,11.45"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="9.26" length="19.35" shape="10.40,501.60,11.36 5.15,500.85,11.32 1.40,498.60,11.29 -0.85,494.85,11.26 -1.60,489.60,11.22"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="6.51" length="9.03" shape="4.80,489.60,11.22 5.15,492.05,11.26 6.20,493.80,11.29 7.95,494.85,11.32 10.40,495.20,11.36"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="13.89" length="20.80" shape="4.80,489.60,11.22 4.80,510.40,11.45"/>
        <lane id=":A2_7_1" index="1" speed="13.89" length="20.80" shape="1.60,489.60,11.22 1.60,510.40,11.45"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,760.40,13.52 -4.80,739.60,13.43"/>
        <lane id=":A3_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,760.40,13.52 -1.60,739.60,13.43"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,760.40,13.52 -0.89,755.44,13.52"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="9.26" length="14.34" shape="-0.89,755.44,13.52 -0.85,755.15,13.52 1.40,751.40,13.52 5.15,749.15,13.52 10.40,748.40,13.52"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="6.51" length="9.03" shape="10.40,754.80,13.52 7.95,755.15,13.52 6.20,756.20,13.52 5.15,757.95,13.52 4.80,760.40,13.52"/>
        <lane id=":A3_3_1" index="1" speed="8.00" length="14.19" shape="10.40,751.60,13.52 6.55,752.15,13.52 3.80,753.80,13.52 2.15,756.55,13.52 1.60,760.40,13.52"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="9.26" length="19.35" shape="10.40,751.60,13.52 5.15,750.85,13.50 1.40,748.60,13.48 -0.85,744.85,13.45 -1.60,739.60,13.43"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="6.51" length="9.03" shape="4.80,739.60,13.43 5.15,742.05,13.45 6.20,743.80,13.48 7.95,744.85,13.50 10.40,745.20,13.52"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="13.89" length="20.80" shape="4.80,739.60,13.43 4.80,760.40,13.52"/>
        <lane id=":A3_7_1" index="1" speed="13.89" length="20.80" shape="1.60,739.60,13.43 1.60,760.40,13.52"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,1010.40,13.43 -4.80,989.60,13.52"/>
        <lane id=":A4_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,1010.40,13.43 -1.60,989.60,13.52"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,1010.40,13.43 -0.89,1005.44,13.45"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="9.26" length="14.34" shape="-0.89,1005.44,13.45 -0.85,1005.15,13.45 1.40,1001.40,13.48 5.15,999.15,13.50 10.40,998.40,13.52"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="6.51" length="9.03" shape="10.40,1004.80,13.52 7.95,1005.15,13.50 6.20,1006.20,13.48 5.15,1007.95,13.45 4.80,1010.40,13.43"/>
        <lane id=":A4_3_1" index="1" speed="8.00" length="14.19" shape="10.40,1001.60,13.52 6.55,1002.15,13.50 3.80,1003.80,13.48 2.15,1006.55,13.45 1.60,1010.40,13.43"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="9.26" length="19.35" shape="10.40,1001.60,13.52 5.15,1000.85,13.52 1.40,998.60,13.52 -0.85,994.85,13.52 -1.60,989.60,13.52"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="6.51" length="9.03" shape="4.80,989.60,13.52 5.15,992.05,13.52 6.20,993.80,13.52 7.95,994.85,13.52 10.40,995.20,13.52"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" speed="13.89" length="20.80" shape="4.80,989.60,13.52 4.80,1010.40,13.43"/>
        <lane id=":A4_7_1" index="1" speed="13.89" length="20.80" shape="1.60,989.60,13.52 1.60,1010.40,13.43"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,1260.40,11.22 -4.80,1239.60,11.45"/>
        <lane id=":A5_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,1260.40,11.22 -1.60,1239.60,11.45"/>
    </edge>
    <edge id=":A5_2" function="internal">
        <lane id=":A5_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,1260.40,11.22 -0.89,1255.44,11.26"/>
    </edge>
    <edge id=":A5_9" function="internal">
        <lane id=":A5_9_0" index="0" speed="9.26" length="14.34" shape="-0.89,1255.44,11.26 -0.85,1255.15,11.26 1.40,1251.40,11.29 5.15,1249.15,11.32 10.40,1248.40,11.36"/>
    </edge>
    <edge id=":A5_3" function="internal">
        <lane id=":A5_3_0" index="0" speed="6.51" length="9.03" shape="10.40,1254.80,11.36 7.95,1255.15,11.32 6.20,1256.20,11.29 5.15,1257.95,11.26 4.80,1260.40,11.22"/>
        <lane id=":A5_3_1" index="1" speed="8.00" length="14.19" shape="10.40,1251.60,11.36 6.55,1252.15,11.32 3.80,1253.80,11.29 2.15,1256.55,11.26 1.60,1260.40,11.22"/>
    </edge>
    <edge id=":A5_5" function="internal">
        <lane id=":A5_5_0" index="0" speed="9.26" length="19.35" shape="10.40,1251.60,11.36 5.15,1250.85,11.38 1.40,1248.60,11.40 -0.85,1244.85,11.43 -1.60,1239.60,11.45"/>
    </edge>
    <edge id=":A5_6" function="internal">
        <lane id=":A5_6_0" index="0" speed="6.51" length="9.03" shape="4.80,1239.60,11.45 5.15,1242.05,11.43 6.20,1243.80,11.40 7.95,1244.85,11.38 10.40,1245.20,11.36"/>
    </edge>
    <edge id=":A5_7" function="internal">
        <lane id=":A5_7_0" index="0" speed="13.89" length="20.80" shape="4.80,1239.60,11.45 4.80,1260.40,11.22"/>
        <lane id=":A5_7_1" index="1" speed="13.89" length="20.80" shape="1.60,1239.60,11.45 1.60,1260.40,11.22"/>
    </edge>
    <edge id=":A6_0" function="internal">
        <lane id=":A6_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,1510.40,7.89 -4.80,1489.60,8.17"/>
        <lane id=":A6_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,1510.40,7.89 -1.60,1489.60,8.17"/>
    </edge>
    <edge id=":A6_2" function="internal">
        <lane id=":A6_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,1510.40,7.89 -0.89,1505.44,7.93"/>
    </edge>
    <edge id=":A6_9" function="internal">
        <lane id=":A6_9_0" index="0" speed="9.26" length="14.34" shape="-0.89,1505.44,7.93 -0.85,1505.15,7.93 1.40,1501.40,7.96 5.15,1499.15,7.99 10.40,1498.40,8.03"/>
    </edge>
    <edge id=":A6_3" function="internal">
        <lane id=":A6_3_0" index="0" speed="6.51" length="9.03" shape="10.40,1504.80,8.03 7.95,1505.15,7.99 6.20,1506.20,7.96 5.15,1507.95,7.93 4.80,1510.40,7.89"/>
        <lane id=":A6_3_1" index="1" speed="8.00" length="14.19" shape="10.40,1501.60,8.03 6.55,1502.15,7.99 3.80,1503.80,7.96 2.15,1506.55,7.93 1.60,1510.40,7.89"/>
    </edge>
    <edge id=":A6_5" function="internal">
        <lane id=":A6_5_0" index="0" speed="9.26" length="19.35" shape="10.40,1501.60,8.03 5.15,1500.85,8.07 1.40,1498.60,8.10 -0.85,1494.85,8.13 -1.60,1489.60,8.17"/>
    </edge>
    <edge id=":A6_6" function="internal">
        <lane id=":A6_6_0" index="0" speed="6.51" length="9.03" shape="4.80,1489.60,8.17 5.15,1492.05,8.13 6.20,1493.80,8.10 7.95,1494.85,8.07 10.40,1495.20,8.03"/>
    </edge>
    <edge id=":A6_7" function="internal">
        <lane id=":A6_7_0" index="0" speed="13.89" length="20.80" shape="4.80,1489.60,8.17 4.80,1510.40,7.89"/>
        <lane id=":A6_7_1" index="1" speed="13.89" length="20.80" shape="1.60,1489.60,8.17 1.60,1510.40,7.89"/>
    </edge>
    <edge id=":A7_0" function="internal">
        <lane id=":A7_0_0" index="0" speed="8.96" length="18.06" shape="6.40,1754.80,5.07 1.50,1754.10,5.01 -2.00,1752.00,4.96 -4.10,1748.50,4.91 -4.80,1743.60,4.85"/>
        <lane id=":A7_0_1" index="1" speed="7.66" length="12.90" shape="6.40,1751.60,5.07 2.90,1751.10,5.01 0.40,1749.60,4.96 -1.10,1747.10,4.91 -1.60,1743.60,4.85"/>
    </edge>
    <edge id=":A7_2" function="internal">
        <lane id=":A7_2_0" index="0" speed="3.90" length="2.59" shape="4.80,1743.60,4.85 4.90,1744.30,4.91 5.20,1744.80,4.95 5.70,1745.10,5.00 6.40,1745.20,5.05"/>
        <lane id=":A7_2_1" index="1" speed="6.08" length="7.74" shape="1.60,1743.60,4.85 1.90,1745.70,4.91 2.80,1747.20,4.95 4.30,1748.10,5.00 6.40,1748.40,5.05"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="245.20,10.40,15.89 244.85,7.95,15.89 243.80,6.20,15.89 242.05,5.15,15.89 239.60,4.80,15.89"/>
        <lane id=":B0_0_1" index="1" speed="8.00" length="14.19" shape="248.40,10.40,15.89 247.85,6.55,15.89 246.20,3.80,15.89 243.45,2.15,15.89 239.60,1.60,15.89"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="9.26" length="19.35" shape="248.40,10.40,15.89 249.15,5.15,15.89 251.40,1.40,15.89 255.15,-0.85,15.89 260.40,-1.60,15.89"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" shape="260.40,4.80,15.89 257.95,5.15,15.89 256.20,6.20,15.89 255.15,7.95,15.89 254.80,10.40,15.89"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="20.80" shape="260.40,4.80,15.89 239.60,4.80,15.89"/>
        <lane id=":B0_4_1" index="1" speed="13.89" length="20.80" shape="260.40,1.60,15.89 239.60,1.60,15.89"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="13.89" length="20.80" shape="239.60,-4.80,15.89 260.40,-4.80,15.89"/>
        <lane id=":B0_6_1" index="1" speed="13.89" length="20.80" shape="239.60,-1.60,15.89 260.40,-1.60,15.89"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.26" length="5.01" shape="239.60,-1.60,15.89 244.56,-0.89,15.89"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="9.26" length="14.34" shape="244.56,-0.89,15.89 244.85,-0.85,15.89 248.60,1.40,15.89 250.85,5.15,15.89 251.60,10.40,15.89"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="245.20,260.40,21.38 244.85,257.95,21.38 243.80,256.20,21.38 242.05,255.15,21.38 239.60,254.80,21.38"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="245.20,260.40,21.38 245.20,239.60,21.38"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="248.40,260.40,21.38 248.40,239.60,21.38"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="248.40,260.40,21.38 249.11,255.44,21.38"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" shape="249.11,255.44,21.38 249.15,255.15,21.38 251.40,251.40,21.38 255.15,249.15,21.38 260.40,248.40,21.38"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="260.40,254.80,21.38 257.95,255.15,21.38 256.20,256.20,21.38 255.15,257.95,21.38 254.80,260.40,21.38"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" shape="260.40,254.80,21.38 239.60,254.80,21.38"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" shape="260.40,251.60,21.38 239.60,251.60,21.38"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="5.01" shape="260.40,251.60,21.38 255.44,250.89,21.38"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" shape="255.44,250.89,21.38 255.15,250.85,21.38 251.40,248.60,21.38 249.15,244.85,21.38 248.40,239.60,21.38"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="254.80,239.60,21.38 255.15,242.05,21.38 256.20,243.80,21.38 257.95,244.85,21.38 260.40,245.20,21.38"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" shape="254.80,239.60,21.38 254.80,260.40,21.38"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" shape="251.60,239.60,21.38 251.60,260.40,21.38"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" shape="251.60,239.60,21.38 250.89,244.56,21.38"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="14.34" shape="250.89,244.56,21.38 250.85,244.85,21.38 248.60,248.60,21.38 244.85,250.85,21.38 239.60,251.60,21.38"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="239.60,245.20,21.38 242.05,244.85,21.38 243.80,243.80,21.38 244.85,242.05,21.38 245.20,239.60,21.38"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" shape="239.60,245.20,21.38 260.40,245.20,21.38"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" shape="239.60,248.40,21.38 260.40,248.40,21.38"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="5.01" shape="239.60,248.40,21.38 244.56,249.11,21.38"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.26" length="14.34" shape="244.56,249.11,21.38 244.85,249.15,21.38 248.60,251.40,21.38 250.85,255.15,21.38 251.60,260.40,21.38"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="245.20,510.40,27.14 244.85,507.95,27.10 243.80,506.20,27.07 242.05,505.15,27.03 239.60,504.80,26.99"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="245.20,510.40,27.14 245.20,489.60,26.99"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="248.40,510.40,27.14 248.40,489.60,26.99"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="248.40,510.40,27.14 249.11,505.44,27.10"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" shape="249.11,505.44,27.10 249.15,505.15,27.10 251.40,501.40,27.07 255.15,499.15,27.03 260.40,498.40,26.99"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" shape="260.40,504.80,26.99 257.95,505.15,27.03 256.20,506.20,27.07 255.15,507.95,27.10 254.80,510.40,27.14"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" shape="260.40,504.80,26.99 239.60,504.80,26.99"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" shape="260.40,501.60,26.99 239.60,501.60,26.99"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="5.01" shape="260.40,501.60,26.99 255.44,500.89,26.99"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" shape="255.44,500.89,26.99 255.15,500.85,26.99 251.40,498.60,26.99 249.15,494.85,26.99 248.40,489.60,26.99"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" shape="254.80,489.60,26.99 255.15,492.05,26.99 256.20,493.80,26.99 257.95,494.85,26.99 260.40,495.20,26.99"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" shape="254.80,489.60,26.99 254.80,510.40,27.14"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" shape="251.60,489.60,26.99 251.60,510.40,27.14"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" shape="251.60,489.60,26.99 250.89,494.56,26.99"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="14.34" shape="250.89,494.56,26.99 250.85,494.85,26.99 248.60,498.60,26.99 244.85,500.85,26.99 239.60,501.60,26.99"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" shape="239.60,495.20,26.99 242.05,494.85,26.99 243.80,493.80,26.99 244.85,492.05,26.99 245.20,489.60,26.99"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" shape="239.60,495.20,26.99 260.40,495.20,26.99"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" shape="239.60,498.40,26.99 260.40,498.40,26.99"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="5.01" shape="239.60,498.40,26.99 244.56,499.11,27.03"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="9.26" length="14.34" shape="244.56,499.11,27.03 244.85,499.15,27.03 248.60,501.40,27.07 250.85,505.15,27.10 251.60,510.40,27.14"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="245.20,760.40,30.61 244.85,757.95,30.61 243.80,756.20,30.61 242.05,755.15,30.61 239.60,754.80,30.61"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" shape="245.20,760.40,30.61 245.20,739.60,30.46"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" shape="248.40,760.40,30.61 248.40,739.60,30.46"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" shape="248.40,760.40,30.61 249.11,755.44,30.61"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.26" length="14.34" shape="249.11,755.44,30.61 249.15,755.15,30.61 251.40,751.40,30.61 255.15,749.15,30.61 260.40,748.40,30.61"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" shape="260.40,754.80,30.61 257.95,755.15,30.61 256.20,756.20,30.61 255.15,757.95,30.61 254.80,760.40,30.61"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="20.80" shape="260.40,754.80,30.61 239.60,754.80,30.61"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="20.80" shape="260.40,751.60,30.61 239.60,751.60,30.61"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.26" length="5.01" shape="260.40,751.60,30.61 255.44,750.89,30.57"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="9.26" length="14.34" shape="255.44,750.89,30.57 255.15,750.85,30.57 251.40,748.60,30.53 249.15,744.85,30.50 248.40,739.60,30.46"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.51" length="9.03" shape="254.80,739.60,30.46 255.15,742.05,30.50 256.20,743.80,30.53 257.95,744.85,30.57 260.40,745.20,30.61"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="20.80" shape="254.80,739.60,30.46 254.80,760.40,30.61"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="20.80" shape="251.60,739.60,30.46 251.60,760.40,30.61"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="5.01" shape="251.60,739.60,30.46 250.89,744.56,30.50"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.26" length="14.34" shape="250.89,744.56,30.50 250.85,744.85,30.50 248.60,748.60,30.53 244.85,750.85,30.57 239.60,751.60,30.61"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="6.51" length="9.03" shape="239.60,745.20,30.61 242.05,744.85,30.57 243.80,743.80,30.53 244.85,742.05,30.50 245.20,739.60,30.46"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="20.80" shape="239.60,745.20,30.61 260.40,745.20,30.61"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="20.80" shape="239.60,748.40,30.61 260.40,748.40,30.61"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="9.26" length="5.01" shape="239.60,748.40,30.61 244.56,749.11,30.61"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="9.26" length="14.34" shape="244.56,749.11,30.61 244.85,749.15,30.61 248.60,751.40,30.61 250.85,755.15,30.61 251.60,760.40,30.61"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" shape="245.20,1010.40,30.46 244.85,1007.95,30.50 243.80,1006.20,30.53 242.05,1005.15,30.57 239.60,1004.80,30.61"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="20.80" shape="245.20,1010.40,30.46 245.20,989.60,30.61"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="20.80" shape="248.40,1010.40,30.46 248.40,989.60,30.61"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="9.26" length="5.01" shape="248.40,1010.40,30.46 249.11,1005.44,30.50"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="9.26" length="14.34" shape="249.11,1005.44,30.50 249.15,1005.15,30.50 251.40,1001.40,30.53 255.15,999.15,30.57 260.40,998.40,30.61"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="6.51" length="9.03" shape="260.40,1004.80,30.61 257.95,1005.15,30.57 256.20,1006.20,30.53 255.15,1007.95,30.50 254.80,1010.40,30.46"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="13.89" length="20.80" shape="260.40,1004.80,30.61 239.60,1004.80,30.61"/>
        <lane id=":B4_5_1" index="1" speed="13.89" length="20.80" shape="260.40,1001.60,30.61 239.60,1001.60,30.61"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="9.26" length="5.01" shape="260.40,1001.60,30.61 255.44,1000.89,30.61"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="9.26" length="14.34" shape="255.44,1000.89,30.61 255.15,1000.85,30.61 251.40,998.60,30.61 249.15,994.85,30.61 248.40,989.60,30.61"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="6.51" length="9.03" shape="254.80,989.60,30.61 255.15,992.05,30.61 256.20,993.80,30.61 257.95,994.85,30.61 260.40,995.20,30.61"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="13.89" length="20.80" shape="254.80,989.60,30.61 254.80,1010.40,30.46"/>
        <lane id=":B4_9_1" index="1" speed="13.89" length="20.80" shape="251.60,989.60,30.61 251.60,1010.40,30.46"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="9.26" length="5.01" shape="251.60,989.60,30.61 250.89,994.56,30.61"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="9.26" length="14.34" shape="250.89,994.56,30.61 250.85,994.85,30.61 248.60,998.60,30.61 244.85,1000.85,30.61 239.60,1001.60,30.61"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="6.51" length="9.03" shape="239.60,995.20,30.61 242.05,994.85,30.61 243.80,993.80,30.61 244.85,992.05,30.61 245.20,989.60,30.61"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="13.89" length="20.80" shape="239.60,995.20,30.61 260.40,995.20,30.61"/>
        <lane id=":B4_13_1" index="1" speed="13.89" length="20.80" shape="239.60,998.40,30.61 260.40,998.40,30.61"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="9.26" length="5.01" shape="239.60,998.40,30.61 244.56,999.11,30.57"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="9.26" length="14.34" shape="244.56,999.11,30.57 244.85,999.15,30.57 248.60,1001.40,30.53 250.85,1005.15,30.50 251.60,1010.40,30.46"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.51" length="9.03" shape="245.20,1260.40,26.99 244.85,1257.95,26.99 243.80,1256.20,26.99 242.05,1255.15,26.99 239.60,1254.80,26.99"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.89" length="20.80" shape="245.20,1260.40,26.99 245.20,1239.60,27.14"/>
        <lane id=":B5_1_1" index="1" speed="13.89" length="20.80" shape="248.40,1260.40,26.99 248.40,1239.60,27.14"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="9.26" length="5.01" shape="248.40,1260.40,26.99 249.11,1255.44,26.99"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" speed="9.26" length="14.34" shape="249.11,1255.44,26.99 249.15,1255.15,26.99 251.40,1251.40,26.99 255.15,1249.15,26.99 260.40,1248.40,26.99"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="6.51" length="9.03" shape="260.40,1254.80,26.99 257.95,1255.15,26.99 256.20,1256.20,26.99 255.15,1257.95,26.99 254.80,1260.40,26.99"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="13.89" length="20.80" shape="260.40,1254.80,26.99 239.60,1254.80,26.99"/>
        <lane id=":B5_5_1" index="1" speed="13.89" length="20.80" shape="260.40,1251.60,26.99 239.60,1251.60,26.99"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="9.26" length="5.01" shape="260.40,1251.60,26.99 255.44,1250.89,27.03"/>
    </edge>
    <edge id=":B5_17" function="internal">
        <lane id=":B5_17_0" index="0" speed="9.26" length="14.34" shape="255.44,1250.89,27.03 255.15,1250.85,27.03 251.40,1248.60,27.07 249.15,1244.85,27.10 248.40,1239.60,27.14"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="6.51" length="9.03" shape="254.80,1239.60,27.14 255.15,1242.05,27.10 256.20,1243.80,27.07 257.95,1244.85,27.03 260.40,1245.20,26.99"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="13.89" length="20.80" shape="254.80,1239.60,27.14 254.80,1260.40,26.99"/>
        <lane id=":B5_9_1" index="1" speed="13.89" length="20.80" shape="251.60,1239.60,27.14 251.60,1260.40,26.99"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="9.26" length="5.01" shape="251.60,1239.60,27.14 250.89,1244.56,27.10"/>
    </edge>
    <edge id=":B5_18" function="internal">
        <lane id=":B5_18_0" index="0" speed="9.26" length="14.34" shape="250.89,1244.56,27.10 250.85,1244.85,27.10 248.60,1248.60,27.07 244.85,1250.85,27.03 239.60,1251.60,26.99"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="6.51" length="9.03" shape="239.60,1245.20,26.99 242.05,1244.85,27.03 243.80,1243.80,27.07 244.85,1242.05,27.10 245.20,1239.60,27.14"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="13.89" length="20.80" shape="239.60,1245.20,26.99 260.40,1245.20,26.99"/>
        <lane id=":B5_13_1" index="1" speed="13.89" length="20.80" shape="239.60,1248.40,26.99 260.40,1248.40,26.99"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="9.26" length="5.01" shape="239.60,1248.40,26.99 244.56,1249.11,26.99"/>
    </edge>
    <edge id=":B5_19" function="internal">
        <lane id=":B5_19_0" index="0" speed="9.26" length="14.34" shape="244.56,1249.11,26.99 244.85,1249.15,26.99 248.60,1251.40,26.99 250.85,1255.15,26.99 251.60,1260.40,26.99"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="6.51" length="9.03" shape="245.20,1510.40,21.38 244.85,1507.95,21.38 243.80,1506.20,21.38 242.05,1505.15,21.38 239.60,1504.80,21.38"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="13.89" length="20.80" shape="245.20,1510.40,21.38 245.20,1489.60,21.38"/>
        <lane id=":B6_1_1" index="1" speed="13.89" length="20.80" shape="248.40,1510.40,21.38 248.40,1489.60,21.38"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="9.26" length="5.01" shape="248.40,1510.40,21.38 249.11,1505.44,21.38"/>
    </edge>
    <edge id=":B6_16" function="internal">
        <lane id=":B6_16_0" index="0" speed="9.26" length="14.34" shape="249.11,1505.44,21.38 249.15,1505.15,21.38 251.40,1501.40,21.38 255.15,1499.15,21.38 260.40,1498.40,21.38"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="6.51" length="9.03" shape="260.40,1504.80,21.38 257.95,1505.15,21.38 256.20,1506.20,21.38 255.15,1507.95,21.38 254.80,1510.40,21.38"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="13.89" length="20.80" shape="260.40,1504.80,21.38 239.60,1504.80,21.38"/>
        <lane id=":B6_5_1" index="1" speed="13.89" length="20.80" shape="260.40,1501.60,21.38 239.60,1501.60,21.38"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" speed="9.26" length="5.01" shape="260.40,1501.60,21.38 255.44,1500.89,21.38"/>
    </edge>
    <edge id=":B6_17" function="internal">
        <lane id=":B6_17_0" index="0" speed="9.26" length="14.34" shape="255.44,1500.89,21.38 255.15,1500.85,21.38 251.40,1498.60,21.38 249.15,1494.85,21.38 248.40,1489.60,21.38"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="6.51" length="9.03" shape="254.80,1489.60,21.38 255.15,1492.05,21.38 256.20,1493.80,21.38 257.95,1494.85,21.38 260.40,1495.20,21.38"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="13.89" length="20.80" shape="254.80,1489.60,21.38 254.80,1510.40,21.38"/>
        <lane id=":B6_9_1" index="1" speed="13.89" length="20.80" shape="251.60,1489.60,21.38 251.60,1510.40,21.38"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="9.26" length="5.01" shape="251.60,1489.60,21.38 250.89,1494.56,21.38"/>
    </edge>
    <edge id=":B6_18" function="internal">
        <lane id=":B6_18_0" index="0" speed="9.26" length="14.34" shape="250.89,1494.56,21.38 250.85,1494.85,21.38 248.60,1498.60,21.38 244.85,1500.85,21.38 239.60,1501.60,21.38"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" speed="6.51" length="9.03" shape="239.60,1495.20,21.38 242.05,1494.85,21.38 243.80,1493.80,21.38 244.85,1492.05,21.38 245.20,1489.60,21.38"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" speed="13.89" length="20.80" shape="239.60,1495.20,21.38 260.40,1495.20,21.38"/>
        <lane id=":B6_13_1" index="1" speed="13.89" length="20.80" shape="239.60,1498.40,21.38 260.40,1498.40,21.38"/>
    </edge>
    <edge id=":B6_15" function="internal">
        <lane id=":B6_15_0" index="0" speed="9.26" length="5.01" shape="239.60,1498.40,21.38 244.56,1499.11,21.38"/>
    </edge>
    <edge id=":B6_19" function="internal">
        <lane id=":B6_19_0" index="0" speed="9.26" length="14.34" shape="244.56,1499.11,21.38 244.85,1499.15,21.38 248.60,1501.40,21.38 250.85,1505.15,21.38 251.60,1510.40,21.38"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="13.89" length="20.80" shape="260.40,1754.80,15.89 239.60,1754.80,15.89"/>
        <lane id=":B7_0_1" index="1" speed="13.89" length="20.80" shape="260.40,1751.60,15.89 239.60,1751.60,15.89"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" speed="9.26" length="5.01" shape="260.40,1751.60,15.89 255.44,1750.89,15.89"/>
    </edge>
    <edge id=":B7_9" function="internal">
        <lane id=":B7_9_0" index="0" speed="9.26" length="14.34" shape="255.44,1750.89,15.89 255.15,1750.85,15.89 251.40,1748.60,15.89 249.15,1744.85,15.89 248.40,1739.60,15.89"/>
    </edge>
    <edge id=":B7_3" function="internal">
        <lane id=":B7_3_0" index="0" speed="6.51" length="9.03" shape="254.80,1739.60,15.89 255.15,1742.05,15.89 256.20,1743.80,15.89 257.95,1744.85,15.89 260.40,1745.20,15.89"/>
        <lane id=":B7_3_1" index="1" speed="8.00" length="14.19" shape="251.60,1739.60,15.89 252.15,1743.45,15.89 253.80,1746.20,15.89 256.55,1747.85,15.89 260.40,1748.40,15.89"/>
    </edge>
    <edge id=":B7_5" function="internal">
        <lane id=":B7_5_0" index="0" speed="9.26" length="19.35" shape="251.60,1739.60,15.89 250.85,1744.85,15.89 248.60,1748.60,15.89 244.85,1750.85,15.89 239.60,1751.60,15.89"/>
    </edge>
    <edge id=":B7_6" function="internal">
        <lane id=":B7_6_0" index="0" speed="6.51" length="9.03" shape="239.60,1745.20,15.89 242.05,1744.85,15.89 243.80,1743.80,15.89 244.85,1742.05,15.89 245.20,1739.60,15.89"/>
    </edge>
    <edge id=":B7_7" function="internal">
        <lane id=":B7_7_0" index="0" speed="13.89" length="20.80" shape="239.60,1745.20,15.89 260.40,1745.20,15.89"/>
        <lane id=":B7_7_1" index="1" speed="13.89" length="20.80" shape="239.60,1748.40,15.89 260.40,1748.40,15.89"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="495.20,10.40,23.24 494.85,7.95,23.24 493.80,6.20,23.24 492.05,5.15,23.24 489.60,4.80,23.24"/>
        <lane id=":C0_0_1" index="1" speed="8.00" length="14.19" shape="498.40,10.40,23.24 497.85,6.55,23.24 496.20,3.80,23.24 493.45,2.15,23.24 489.60,1.60,23.24"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="9.26" length="19.35" shape="498.40,10.40,23.24 499.15,5.15,23.24 501.40,1.40,23.25 505.15,-0.85,23.25 510.40,-1.60,23.25"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" shape="510.40,4.80,23.25 507.95,5.15,23.25 506.20,6.20,23.25 505.15,7.95,23.24 504.80,10.40,23.24"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="20.80" shape="510.40,4.80,23.25 489.60,4.80,23.24"/>
        <lane id=":C0_4_1" index="1" speed="13.89" length="20.80" shape="510.40,1.60,23.25 489.60,1.60,23.24"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="13.89" length="20.80" shape="489.60,-4.80,23.24 510.40,-4.80,23.25"/>
        <lane id=":C0_6_1" index="1" speed="13.89" length="20.80" shape="489.60,-1.60,23.24 510.40,-1.60,23.25"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="9.26" length="5.01" shape="489.60,-1.60,23.24 494.56,-0.89,23.24"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="9.26" length="14.34" shape="494.56,-0.89,23.24 494.85,-0.85,23.24 498.60,1.40,23.24 500.85,5.15,23.24 501.60,10.40,23.24"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="495.20,260.40,31.00 494.85,257.95,31.00 493.80,256.20,31.00 492.05,255.15,31.00 489.60,254.80,31.00"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="495.20,260.40,31.00 495.20,239.60,31.00"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="498.40,260.40,31.00 498.40,239.60,31.00"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" shape="498.40,260.40,31.00 499.11,255.44,31.02"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.26" length="14.34" shape="499.11,255.44,31.02 499.15,255.15,31.02 501.40,251.40,31.04 505.15,249.15,31.06 510.40,248.40,31.08"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" shape="510.40,254.80,31.08 507.95,255.15,31.06 506.20,256.20,31.04 505.15,257.95,31.02 504.80,260.40,31.00"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="20.80" shape="510.40,254.80,31.08 489.60,254.80,31.00"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="20.80" shape="510.40,251.60,31.08 489.60,251.60,31.00"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="5.01" shape="510.40,251.60,31.08 505.44,250.89,31.06"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.26" length="14.34" shape="505.44,250.89,31.06 505.15,250.85,31.06 501.40,248.60,31.04 499.15,244.85,31.02 498.40,239.60,31.00"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" shape="504.80,239.60,31.00 505.15,242.05,31.02 506.20,243.80,31.04 507.95,244.85,31.06 510.40,245.20,31.08"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="20.80" shape="504.80,239.60,31.00 504.80,260.40,31.00"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="20.80" shape="501.60,239.60,31.00 501.60,260.40,31.00"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.26" length="5.01" shape="501.60,239.60,31.00 500.89,244.56,31.00"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="14.34" shape="500.89,244.56,31.00 500.85,244.85,31.00 498.60,248.60,31.00 494.85,250.85,31.00 489.60,251.60,31.00"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" shape="489.60,245.20,31.00 492.05,244.85,31.00 493.80,243.80,31.00 494.85,242.05,31.00 495.20,239.60,31.00"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="20.80" shape="489.60,245.20,31.00 510.40,245.20,31.08"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="20.80" shape="489.60,248.40,31.00 510.40,248.40,31.08"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.26" length="5.01" shape="489.60,248.40,31.00 494.56,249.11,31.00"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="9.26" length="14.34" shape="494.56,249.11,31.00 494.85,249.15,31.00 498.60,251.40,31.00 500.85,255.15,31.00 501.60,260.40,31.00"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="495.20,510.40,38.94 494.85,507.95,38.94 493.80,506.20,38.94 492.05,505.15,38.94 489.60,504.80,38.94"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="495.20,510.40,38.94 495.20,489.60,38.94"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="498.40,510.40,38.94 498.40,489.60,38.94"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" shape="498.40,510.40,38.94 499.11,505.44,38.98"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.26" length="14.34" shape="499.11,505.44,38.98 499.15,505.15,38.98 501.40,501.40,39.01 505.15,499.15,39.04 510.40,498.40,39.08"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" shape="510.40,504.80,39.08 507.95,505.15,39.04 506.20,506.20,39.01 505.15,507.95,38.98 504.80,510.40,38.94"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="20.80" shape="510.40,504.80,39.08 489.60,504.80,38.94"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="20.80" shape="510.40,501.60,39.08 489.60,501.60,38.94"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="5.01" shape="510.40,501.60,39.08 505.44,500.89,39.04"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.26" length="14.34" shape="505.44,500.89,39.04 505.15,500.85,39.04 501.40,498.60,39.01 499.15,494.85,38.98 498.40,489.60,38.94"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" shape="504.80,489.60,38.94 505.15,492.05,38.98 506.20,493.80,39.01 507.95,494.85,39.04 510.40,495.20,39.08"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="20.80" shape="504.80,489.60,38.94 504.80,510.40,38.94"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="20.80" shape="501.60,489.60,38.94 501.60,510.40,38.94"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.26" length="5.01" shape="501.60,489.60,38.94 500.89,494.56,38.94"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="14.34" shape="500.89,494.56,38.94 500.85,494.85,38.94 498.60,498.60,38.94 494.85,500.85,38.94 489.60,501.60,38.94"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" shape="489.60,495.20,38.94 492.05,494.85,38.94 493.80,493.80,38.94 494.85,492.05,38.94 495.20,489.60,38.94"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="20.80" shape="489.60,495.20,38.94 510.40,495.20,39.08"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="20.80" shape="489.60,498.40,38.94 510.40,498.40,39.08"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.26" length="5.01" shape="489.60,498.40,38.94 494.56,499.11,38.94"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="9.26" length="14.34" shape="494.56,499.11,38.94 494.85,499.15,38.94 498.60,501.40,38.94 500.85,505.15,38.94 501.60,510.40,38.94"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="495.20,760.40,44.08 494.85,757.95,44.08 493.80,756.20,44.08 492.05,755.15,44.08 489.60,754.80,44.08"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" shape="495.20,760.40,44.08 495.20,739.60,44.08"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" shape="498.40,760.40,44.08 498.40,739.60,44.08"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.26" length="5.01" shape="498.40,760.40,44.08 499.11,755.44,44.13"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="9.26" length="14.34" shape="499.11,755.44,44.13 499.15,755.15,44.13 501.40,751.40,44.17 505.15,749.15,44.21 510.40,748.40,44.26"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="9.03" shape="510.40,754.80,44.26 507.95,755.15,44.21 506.20,756.20,44.17 505.15,757.95,44.13 504.80,760.40,44.08"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="20.80" shape="510.40,754.80,44.26 489.60,754.80,44.08"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="20.80" shape="510.40,751.60,44.26 489.60,751.60,44.08"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.26" length="5.01" shape="510.40,751.60,44.26 505.44,750.89,44.21"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="9.26" length="14.34" shape="505.44,750.89,44.21 505.15,750.85,44.21 501.40,748.60,44.17 499.15,744.85,44.13 498.40,739.60,44.08"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="6.51" length="9.03" shape="504.80,739.60,44.08 505.15,742.05,44.13 506.20,743.80,44.17 507.95,744.85,44.21 510.40,745.20,44.26"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="20.80" shape="504.80,739.60,44.08 504.80,760.40,44.08"/>
        <lane id=":C3_9_1" index="1" speed="13.89" length="20.80" shape="501.60,739.60,44.08 501.60,760.40,44.08"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.26" length="5.01" shape="501.60,739.60,44.08 500.89,744.56,44.08"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="9.26" length="14.34" shape="500.89,744.56,44.08 500.85,744.85,44.08 498.60,748.60,44.08 494.85,750.85,44.08 489.60,751.60,44.08"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="6.51" length="9.03" shape="489.60,745.20,44.08 492.05,744.85,44.08 493.80,743.80,44.08 494.85,742.05,44.08 495.20,739.60,44.08"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="20.80" shape="489.60,745.20,44.08 510.40,745.20,44.26"/>
        <lane id=":C3_13_1" index="1" speed="13.89" length="20.80" shape="489.60,748.40,44.08 510.40,748.40,44.26"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="9.26" length="5.01" shape="489.60,748.40,44.08 494.56,749.11,44.08"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="9.26" length="14.34" shape="494.56,749.11,44.08 494.85,749.15,44.08 498.60,751.40,44.08 500.85,755.15,44.08 501.60,760.40,44.08"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" shape="495.20,1010.40,44.08 494.85,1007.95,44.08 493.80,1006.20,44.08 492.05,1005.15,44.08 489.60,1004.80,44.08"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="20.80" shape="495.20,1010.40,44.08 495.20,989.60,44.08"/>
        <lane id=":C4_1_1" index="1" speed="13.89" length="20.80" shape="498.40,1010.40,44.08 498.40,989.60,44.08"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="9.26" length="5.01" shape="498.40,1010.40,44.08 499.11,1005.44,44.13"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="9.26" length="14.34" shape="499.11,1005.44,44.13 499.15,1005.15,44.13 501.40,1001.40,44.17 505.15,999.15,44.21 510.40,998.40,44.26"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="6.51" length="9.03" shape="510.40,1004.80,44.26 507.95,1005.15,44.21 506.20,1006.20,44.17 505.15,1007.95,44.13 504.80,1010.40,44.08"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="13.89" length="20.80" shape="510.40,1004.80,44.26 489.60,1004.80,44.08"/>
        <lane id=":C4_5_1" index="1" speed="13.89" length="20.80" shape="510.40,1001.60,44.26 489.60,1001.60,44.08"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="9.26" length="5.01" shape="510.40,1001.60,44.26 505.44,1000.89,44.21"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="9.26" length="14.34" shape="505.44,1000.89,44.21 505.15,1000.85,44.21 501.40,998.60,44.17 499.15,994.85,44.13 498.40,989.60,44.08"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="6.51" length="9.03" shape="504.80,989.60,44.08 505.15,992.05,44.13 506.20,993.80,44.17 507.95,994.85,44.21 510.40,995.20,44.26"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="13.89" length="20.80" shape="504.80,989.60,44.08 504.80,1010.40,44.08"/>
        <lane id=":C4_9_1" index="1" speed="13.89" length="20.80" shape="501.60,989.60,44.08 501.60,1010.40,44.08"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="9.26" length="5.01" shape="501.60,989.60,44.08 500.89,994.56,44.08"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="9.26" length="14.34" shape="500.89,994.56,44.08 500.85,994.85,44.08 498.60,998.60,44.08 494.85,1000.85,44.08 489.60,1001.60,44.08"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="6.51" length="9.03" shape="489.60,995.20,44.08 492.05,994.85,44.08 493.80,993.80,44.08 494.85,992.05,44.08 495.20,989.60,44.08"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="13.89" length="20.80" shape="489.60,995.20,44.08 510.40,995.20,44.26"/>
        <lane id=":C4_13_1" index="1" speed="13.89" length="20.80" shape="489.60,998.40,44.08 510.40,998.40,44.26"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="9.26" length="5.01" shape="489.60,998.40,44.08 494.56,999.11,44.08"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="9.26" length="14.34" shape="494.56,999.11,44.08 494.85,999.15,44.08 498.60,1001.40,44.08 500.85,1005.15,44.08 501.60,1010.40,44.08"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="6.51" length="9.03" shape="495.20,1260.40,38.94 494.85,1257.95,38.94 493.80,1256.20,38.94 492.05,1255.15,38.94 489.60,1254.80,38.94"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.89" length="20.80" shape="495.20,1260.40,38.94 495.20,1239.60,38.94"/>
        <lane id=":C5_1_1" index="1" speed="13.89" length="20.80" shape="498.40,1260.40,38.94 498.40,1239.60,38.94"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="9.26" length="5.01" shape="498.40,1260.40,38.94 499.11,1255.44,38.98"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="9.26" length="14.34" shape="499.11,1255.44,38.98 499.15,1255.15,38.98 501.40,1251.40,39.01 505.15,1249.15,39.04 510.40,1248.40,39.08"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="6.51" length="9.03" shape="510.40,1254.80,39.08 507.95,1255.15,39.04 506.20,1256.20,39.01 505.15,1257.95,38.98 504.80,1260.40,38.94"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="13.89" length="20.80" shape="510.40,1254.80,39.08 489.60,1254.80,38.94"/>
        <lane id=":C5_5_1" index="1" speed="13.89" length="20.80" shape="510.40,1251.60,39.08 489.60,1251.60,38.94"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="9.26" length="5.01" shape="510.40,1251.60,39.08 505.44,1250.89,39.04"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="9.26" length="14.34" shape="505.44,1250.89,39.04 505.15,1250.85,39.04 501.40,1248.60,39.01 499.15,1244.85,38.98 498.40,1239.60,38.94"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="6.51" length="9.03" shape="504.80,1239.60,38.94 505.15,1242.05,38.98 506.20,1243.80,39.01 507.95,1244.85,39.04 510.40,1245.20,39.08"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="13.89" length="20.80" shape="504.80,1239.60,38.94 504.80,1260.40,38.94"/>
        <lane id=":C5_9_1" index="1" speed="13.89" length="20.80" shape="501.60,1239.60,38.94 501.60,1260.40,38.94"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="9.26" length="5.01" shape="501.60,1239.60,38.94 500.89,1244.56,38.94"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" speed="9.26" length="14.34" shape="500.89,1244.56,38.94 500.85,1244.85,38.94 498.60,1248.60,38.94 494.85,1250.85,38.94 489.60,1251.60,38.94"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="6.51" length="9.03" shape="489.60,1245.20,38.94 492.05,1244.85,38.94 493.80,1243.80,38.94 494.85,1242.05,38.94 495.20,1239.60,38.94"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="13.89" length="20.80" shape="489.60,1245.20,38.94 510.40,1245.20,39.08"/>
        <lane id=":C5_13_1" index="1" speed="13.89" length="20.80" shape="489.60,1248.40,38.94 510.40,1248.40,39.08"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="9.26" length="5.01" shape="489.60,1248.40,38.94 494.56,1249.11,38.94"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" speed="9.26" length="14.34" shape="494.56,1249.11,38.94 494.85,1249.15,38.94 498.60,1251.40,38.94 500.85,1255.15,38.94 501.60,1260.40,38.94"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="6.51" length="9.03" shape="495.20,1510.40,31.00 494.85,1507.95,31.00 493.80,1506.20,31.00 492.05,1505.15,31.00 489.60,1504.80,31.00"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="13.89" length="20.80" shape="495.20,1510.40,31.00 495.20,1489.60,31.00"/>
        <lane id=":C6_1_1" index="1" speed="13.89" length="20.80" shape="498.40,1510.40,31.00 498.40,1489.60,31.00"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="9.26" length="5.01" shape="498.40,1510.40,31.00 499.11,1505.44,31.02"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" speed="9.26" length="14.34" shape="499.11,1505.44,31.02 499.15,1505.15,31.02 501.40,1501.40,31.04 505.15,1499.15,31.06 510.40,1498.40,31.08"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="6.51" length="9.03" shape="510.40,1504.80,31.08 507.95,1505.15,31.06 506.20,1506.20,31.04 505.15,1507.95,31.02 504.80,1510.40,31.00"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="13.89" length="20.80" shape="510.40,1504.80,31.08 489.60,1504.80,31.00"/>
        <lane id=":C6_5_1" index="1" speed="13.89" length="20.80" shape="510.40,1501.60,31.08 489.60,1501.60,31.00"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="9.26" length="5.01" shape="510.40,1501.60,31.08 505.44,1500.89,31.06"/>
    </edge>
    <edge id=":C6_17" function="internal">
        <lane id=":C6_17_0" index="0" speed="9.26" length="14.34" shape="505.44,1500.89,31.06 505.15,1500.85,31.06 501.40,1498.60,31.04 499.15,1494.85,31.02 498.40,1489.60,31.00"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="6.51" length="9.03" shape="504.80,1489.60,31.00 505.15,1492.05,31.02 506.20,1493.80,31.04 507.95,1494.85,31.06 510.40,1495.20,31.08"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="13.89" length="20.80" shape="504.80,1489.60,31.00 504.80,1510.40,31.00"/>
        <lane id=":C6_9_1" index="1" speed="13.89" length="20.80" shape="501.60,1489.60,31.00 501.60,1510.40,31.00"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="9.26" length="5.01" shape="501.60,1489.60,31.00 500.89,1494.56,31.00"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" speed="9.26" length="14.34" shape="500.89,1494.56,31.00 500.85,1494.85,31.00 498.60,1498.60,31.00 494.85,1500.85,31.00 489.60,1501.60,31.00"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="6.51" length="9.03" shape="489.60,1495.20,31.00 492.05,1494.85,31.00 493.80,1493.80,31.00 494.85,1492.05,31.00 495.20,1489.60,31.00"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="13.89" length="20.80" shape="489.60,1495.20,31.00 510.40,1495.20,31.08"/>
        <lane id=":C6_13_1" index="1" speed="13.89" length="20.80" shape="489.60,1498.40,31.00 510.40,1498.40,31.08"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" speed="9.26" length="5.01" shape="489.60,1498.40,31.00 494.56,1499.11,31.00"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" speed="9.26" length="14.34" shape="494.56,1499.11,31.00 494.85,1499.15,31.00 498.60,1501.40,31.00 500.85,1505.15,31.00 501.60,1510.40,31.00"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="13.89" length="20.80" shape="510.40,1754.80,23.25 489.60,1754.80,23.24"/>
        <lane id=":C7_0_1" index="1" speed="13.89" length="20.80" shape="510.40,1751.60,23.25 489.60,1751.60,23.24"/>
    </edge>
    <edge id=":C7_2" function="internal">
        <lane id=":C7_2_0" index="0" speed="9.26" length="5.01" shape="510.40,1751.60,23.25 505.44,1750.89,23.25"/>
    </edge>
    <edge id=":C7_9" function="internal">
        <lane id=":C7_9_0" index="0" speed="9.26" length="14.34" shape="505.44,1750.89,23.25 505.15,1750.85,23.25 501.40,1748.60,23.25 499.15,1744.85,23.24 498.40,1739.60,23.24"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" speed="6.51" length="9.03" shape="504.80,1739.60,23.24 505.15,1742.05,23.24 506.20,1743.80,23.25 507.95,1744.85,23.25 510.40,1745.20,23.25"/>
        <lane id=":C7_3_1" index="1" speed="8.00" length="14.19" shape="501.60,1739.60,23.24 502.15,1743.45,23.24 503.80,1746.20,23.25 506.55,1747.85,23.25 510.40,1748.40,23.25"/>
    </edge>
    <edge id=":C7_5" function="internal">
        <lane id=":C7_5_0" index="0" speed="9.26" length="19.35" shape="501.60,1739.60,23.24 500.85,1744.85,23.24 498.60,1748.60,23.24 494.85,1750.85,23.24 489.60,1751.60,23.24"/>
    </edge>
    <edge id=":C7_6" function="internal">
        <lane id=":C7_6_0" index="0" speed="6.51" length="9.03" shape="489.60,1745.20,23.24 492.05,1744.85,23.24 493.80,1743.80,23.24 494.85,1742.05,23.24 495.20,1739.60,23.24"/>
    </edge>
    <edge id=":C7_7" function="internal">
        <lane id=":C7_7_0" index="0" speed="13.89" length="20.80" shape="489.60,1745.20,23.24 510.40,1745.20,23.25"/>
        <lane id=":C7_7_1" index="1" speed="13.89" length="20.80" shape="489.60,1748.40,23.24 510.40,1748.40,23.25"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="745.20,10.40,23.60 744.85,7.95,23.60 743.80,6.20,23.59 742.05,5.15,23.59 739.60,4.80,23.59"/>
        <lane id=":D0_0_1" index="1" speed="8.00" length="14.19" shape="748.40,10.40,23.60 747.85,6.55,23.60 746.20,3.80,23.59 743.45,2.15,23.59 739.60,1.60,23.59"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="9.26" length="19.35" shape="748.40,10.40,23.60 749.15,5.15,23.60 751.40,1.40,23.60 755.15,-0.85,23.60 760.40,-1.60,23.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="6.51" length="9.03" shape="760.40,4.80,23.60 757.95,5.15,23.60 756.20,6.20,23.60 755.15,7.95,23.60 754.80,10.40,23.60"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="20.80" shape="760.40,4.80,23.60 739.60,4.80,23.59"/>
        <lane id=":D0_4_1" index="1" speed="13.89" length="20.80" shape="760.40,1.60,23.60 739.60,1.60,23.59"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="13.89" length="20.80" shape="739.60,-4.80,23.59 760.40,-4.80,23.60"/>
        <lane id=":D0_6_1" index="1" speed="13.89" length="20.80" shape="739.60,-1.60,23.59 760.40,-1.60,23.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="9.26" length="5.01" shape="739.60,-1.60,23.59 744.56,-0.89,23.59"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="9.26" length="14.34" shape="744.56,-0.89,23.59 744.85,-0.85,23.59 748.60,1.40,23.59 750.85,5.15,23.60 751.60,10.40,23.60"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="745.20,260.40,32.84 744.85,257.95,32.82 743.80,256.20,32.80 742.05,255.15,32.78 739.60,254.80,32.76"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" shape="745.20,260.40,32.84 745.20,239.60,32.84"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" shape="748.40,260.40,32.84 748.40,239.60,32.84"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.26" length="5.01" shape="748.40,260.40,32.84 749.11,255.44,32.84"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="9.26" length="14.34" shape="749.11,255.44,32.84 749.15,255.15,32.84 751.40,251.40,32.84 755.15,249.15,32.84 760.40,248.40,32.84"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.51" length="9.03" shape="760.40,254.80,32.84 757.95,255.15,32.84 756.20,256.20,32.84 755.15,257.95,32.84 754.80,260.40,32.84"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="20.80" shape="760.40,254.80,32.84 739.60,254.80,32.76"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="20.80" shape="760.40,251.60,32.84 739.60,251.60,32.76"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="9.26" length="5.01" shape="760.40,251.60,32.84 755.44,250.89,32.84"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="9.26" length="14.34" shape="755.44,250.89,32.84 755.15,250.85,32.84 751.40,248.60,32.84 749.15,244.85,32.84 748.40,239.60,32.84"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" shape="754.80,239.60,32.84 755.15,242.05,32.84 756.20,243.80,32.84 757.95,244.85,32.84 760.40,245.20,32.84"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="20.80" shape="754.80,239.60,32.84 754.80,260.40,32.84"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="20.80" shape="751.60,239.60,32.84 751.60,260.40,32.84"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.26" length="5.01" shape="751.60,239.60,32.84 750.89,244.56,32.82"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.26" length="14.34" shape="750.89,244.56,32.82 750.85,244.85,32.82 748.60,248.60,32.80 744.85,250.85,32.78 739.60,251.60,32.76"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="6.51" length="9.03" shape="739.60,245.20,32.76 742.05,244.85,32.78 743.80,243.80,32.80 744.85,242.05,32.82 745.20,239.60,32.84"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="20.80" shape="739.60,245.20,32.76 760.40,245.20,32.84"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="20.80" shape="739.60,248.40,32.76 760.40,248.40,32.84"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.26" length="5.01" shape="739.60,248.40,32.76 744.56,249.11,32.78"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="9.26" length="14.34" shape="744.56,249.11,32.78 744.85,249.15,32.78 748.60,251.40,32.80 750.85,255.15,32.82 751.60,260.40,32.84"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="745.20,510.40,42.29 744.85,507.95,42.25 743.80,506.20,42.22 742.05,505.15,42.19 739.60,504.80,42.15"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" shape="745.20,510.40,42.29 745.20,489.60,42.29"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" shape="748.40,510.40,42.29 748.40,489.60,42.29"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.26" length="5.01" shape="748.40,510.40,42.29 749.11,505.44,42.29"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="9.26" length="14.34" shape="749.11,505.44,42.29 749.15,505.15,42.29 751.40,501.40,42.29 755.15,499.15,42.29 760.40,498.40,42.29"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.51" length="9.03" shape="760.40,504.80,42.29 757.95,505.15,42.29 756.20,506.20,42.29 755.15,507.95,42.29 754.80,510.40,42.29"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="20.80" shape="760.40,504.80,42.29 739.60,504.80,42.15"/>
        <lane id=":D2_5_1" index="1" speed="13.89" length="20.80" shape="760.40,501.60,42.29 739.60,501.60,42.15"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="9.26" length="5.01" shape="760.40,501.60,42.29 755.44,500.89,42.29"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="9.26" length="14.34" shape="755.44,500.89,42.29 755.15,500.85,42.29 751.40,498.60,42.29 749.15,494.85,42.29 748.40,489.60,42.29"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" shape="754.80,489.60,42.29 755.15,492.05,42.29 756.20,493.80,42.29 757.95,494.85,42.29 760.40,495.20,42.29"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="13.89" length="20.80" shape="754.80,489.60,42.29 754.80,510.40,42.29"/>
        <lane id=":D2_9_1" index="1" speed="13.89" length="20.80" shape="751.60,489.60,42.29 751.60,510.40,42.29"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.26" length="5.01" shape="751.60,489.60,42.29 750.89,494.56,42.25"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="9.26" length="14.34" shape="750.89,494.56,42.25 750.85,494.85,42.25 748.60,498.60,42.22 744.85,500.85,42.19 739.60,501.60,42.15"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="6.51" length="9.03" shape="739.60,495.20,42.15 742.05,494.85,42.19 743.80,493.80,42.22 744.85,492.05,42.25 745.20,489.60,42.29"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="13.89" length="20.80" shape="739.60,495.20,42.15 760.40,495.20,42.29"/>
        <lane id=":D2_13_1" index="1" speed="13.89" length="20.80" shape="739.60,498.40,42.15 760.40,498.40,42.29"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="9.26" length="5.01" shape="739.60,498.40,42.15 744.56,499.11,42.19"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="9.26" length="14.34" shape="744.56,499.11,42.19 744.85,499.15,42.19 748.60,501.40,42.22 750.85,505.15,42.25 751.60,510.40,42.29"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="745.20,760.40,48.39 744.85,757.95,48.34 743.80,756.20,48.30 742.05,755.15,48.26 739.60,754.80,48.21"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="20.80" shape="745.20,760.40,48.39 745.20,739.60,48.39"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="20.80" shape="748.40,760.40,48.39 748.40,739.60,48.39"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.26" length="5.01" shape="748.40,760.40,48.39 749.11,755.44,48.39"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="9.26" length="14.34" shape="749.11,755.44,48.39 749.15,755.15,48.39 751.40,751.40,48.39 755.15,749.15,48.39 760.40,748.40,48.39"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="6.51" length="9.03" shape="760.40,754.80,48.39 757.95,755.15,48.39 756.20,756.20,48.39 755.15,757.95,48.39 754.80,760.40,48.39"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="13.89" length="20.80" shape="760.40,754.80,48.39 739.60,754.80,48.21"/>
        <lane id=":D3_5_1" index="1" speed="13.89" length="20.80" shape="760.40,751.60,48.39 739.60,751.60,48.21"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="9.26" length="5.01" shape="760.40,751.60,48.39 755.44,750.89,48.39"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="9.26" length="14.34" shape="755.44,750.89,48.39 755.15,750.85,48.39 751.40,748.60,48.39 749.15,744.85,48.39 748.40,739.60,48.39"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="6.51" length="9.03" shape="754.80,739.60,48.39 755.15,742.05,48.39 756.20,743.80,48.39 757.95,744.85,48.39 760.40,745.20,48.39"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="13.89" length="20.80" shape="754.80,739.60,48.39 754.80,760.40,48.39"/>
        <lane id=":D3_9_1" index="1" speed="13.89" length="20.80" shape="751.60,739.60,48.39 751.60,760.40,48.39"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="9.26" length="5.01" shape="751.60,739.60,48.39 750.89,744.56,48.34"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="9.26" length="14.34" shape="750.89,744.56,48.34 750.85,744.85,48.34 748.60,748.60,48.30 744.85,750.85,48.26 739.60,751.60,48.21"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="6.51" length="9.03" shape="739.60,745.20,48.21 742.05,744.85,48.26 743.80,743.80,48.30 744.85,742.05,48.34 745.20,739.60,48.39"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="13.89" length="20.80" shape="739.60,745.20,48.21 760.40,745.20,48.39"/>
        <lane id=":D3_13_1" index="1" speed="13.89" length="20.80" shape="739.60,748.40,48.21 760.40,748.40,48.39"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="9.26" length="5.01" shape="739.60,748.40,48.21 744.56,749.11,48.26"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="9.26" length="14.34" shape="744.56,749.11,48.26 744.85,749.15,48.26 748.60,751.40,48.30 750.85,755.15,48.34 751.60,760.40,48.39"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" shape="745.20,1010.40,48.39 744.85,1007.95,48.34 743.80,1006.20,48.30 742.05,1005.15,48.26 739.60,1004.80,48.21"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="20.80" shape="745.20,1010.40,48.39 745.20,989.60,48.39"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="20.80" shape="748.40,1010.40,48.39 748.40,989.60,48.39"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="9.26" length="5.01" shape="748.40,1010.40,48.39 749.11,1005.44,48.39"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="9.26" length="14.34" shape="749.11,1005.44,48.39 749.15,1005.15,48.39 751.40,1001.40,48.39 755.15,999.15,48.39 760.40,998.40,48.39"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="6.51" length="9.03" shape="760.40,1004.80,48.39 757.95,1005.15,48.39 756.20,1006.20,48.39 755.15,1007.95,48.39 754.80,1010.40,48.39"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="13.89" length="20.80" shape="760.40,1004.80,48.39 739.60,1004.80,48.21"/>
        <lane id=":D4_5_1" index="1" speed="13.89" length="20.80" shape="760.40,1001.60,48.39 739.60,1001.60,48.21"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="9.26" length="5.01" shape="760.40,1001.60,48.39 755.44,1000.89,48.39"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" speed="9.26" length="14.34" shape="755.44,1000.89,48.39 755.15,1000.85,48.39 751.40,998.60,48.39 749.15,994.85,48.39 748.40,989.60,48.39"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="6.51" length="9.03" shape="754.80,989.60,48.39 755.15,992.05,48.39 756.20,993.80,48.39 757.95,994.85,48.39 760.40,995.20,48.39"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="13.89" length="20.80" shape="754.80,989.60,48.39 754.80,1010.40,48.39"/>
        <lane id=":D4_9_1" index="1" speed="13.89" length="20.80" shape="751.60,989.60,48.39 751.60,1010.40,48.39"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="9.26" length="5.01" shape="751.60,989.60,48.39 750.89,994.56,48.34"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" speed="9.26" length="14.34" shape="750.89,994.56,48.34 750.85,994.85,48.34 748.60,998.60,48.30 744.85,1000.85,48.26 739.60,1001.60,48.21"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="6.51" length="9.03" shape="739.60,995.20,48.21 742.05,994.85,48.26 743.80,993.80,48.30 744.85,992.05,48.34 745.20,989.60,48.39"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="13.89" length="20.80" shape="739.60,995.20,48.21 760.40,995.20,48.39"/>
        <lane id=":D4_13_1" index="1" speed="13.89" length="20.80" shape="739.60,998.40,48.21 760.40,998.40,48.39"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="9.26" length="5.01" shape="739.60,998.40,48.21 744.56,999.11,48.26"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" speed="9.26" length="14.34" shape="744.56,999.11,48.26 744.85,999.15,48.26 748.60,1001.40,48.30 750.85,1005.15,48.34 751.60,1010.40,48.39"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="6.51" length="9.03" shape="745.20,1260.40,42.29 744.85,1257.95,42.25 743.80,1256.20,42.22 742.05,1255.15,42.19 739.60,1254.80,42.15"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.89" length="20.80" shape="745.20,1260.40,42.29 745.20,1239.60,42.29"/>
        <lane id=":D5_1_1" index="1" speed="13.89" length="20.80" shape="748.40,1260.40,42.29 748.40,1239.60,42.29"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="9.26" length="5.01" shape="748.40,1260.40,42.29 749.11,1255.44,42.29"/>
    </edge>
    <edge id=":D5_16" function="internal">
        <lane id=":D5_16_0" index="0" speed="9.26" length="14.34" shape="749.11,1255.44,42.29 749.15,1255.15,42.29 751.40,1251.40,42.29 755.15,1249.15,42.29 760.40,1248.40,42.29"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="6.51" length="9.03" shape="760.40,1254.80,42.29 757.95,1255.15,42.29 756.20,1256.20,42.29 755.15,1257.95,42.29 754.80,1260.40,42.29"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="13.89" length="20.80" shape="760.40,1254.80,42.29 739.60,1254.80,42.15"/>
        <lane id=":D5_5_1" index="1" speed="13.89" length="20.80" shape="760.40,1251.60,42.29 739.60,1251.60,42.15"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" speed="9.26" length="5.01" shape="760.40,1251.60,42.29 755.44,1250.89,42.29"/>
    </edge>
    <edge id=":D5_17" function="internal">
        <lane id=":D5_17_0" index="0" speed="9.26" length="14.34" shape="755.44,1250.89,42.29 755.15,1250.85,42.29 751.40,1248.60,42.29 749.15,1244.85,42.29 748.40,1239.60,42.29"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="6.51" length="9.03" shape="754.80,1239.60,42.29 755.15,1242.05,42.29 756.20,1243.80,42.29 757.95,1244.85,42.29 760.40,1245.20,42.29"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="13.89" length="20.80" shape="754.80,1239.60,42.29 754.80,1260.40,42.29"/>
        <lane id=":D5_9_1" index="1" speed="13.89" length="20.80" shape="751.60,1239.60,42.29 751.60,1260.40,42.29"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="9.26" length="5.01" shape="751.60,1239.60,42.29 750.89,1244.56,42.25"/>
    </edge>
    <edge id=":D5_18" function="internal">
        <lane id=":D5_18_0" index="0" speed="9.26" length="14.34" shape="750.89,1244.56,42.25 750.85,1244.85,42.25 748.60,1248.60,42.22 744.85,1250.85,42.19 739.60,1251.60,42.15"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" speed="6.51" length="9.03" shape="739.60,1245.20,42.15 742.05,1244.85,42.19 743.80,1243.80,42.22 744.85,1242.05,42.25 745.20,1239.60,42.29"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="13.89" length="20.80" shape="739.60,1245.20,42.15 760.40,1245.20,42.29"/>
        <lane id=":D5_13_1" index="1" speed="13.89" length="20.80" shape="739.60,1248.40,42.15 760.40,1248.40,42.29"/>
    </edge>
    <edge id=":D5_15" function="internal">
        <lane id=":D5_15_0" index="0" speed="9.26" length="5.01" shape="739.60,1248.40,42.15 744.56,1249.11,42.19"/>
    </edge>
    <edge id=":D5_19" function="internal">
        <lane id=":D5_19_0" index="0" speed="9.26" length="14.34" shape="744.56,1249.11,42.19 744.85,1249.15,42.19 748.60,1251.40,42.22 750.85,1255.15,42.25 751.60,1260.40,42.29"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="6.51" length="9.03" shape="745.20,1510.40,32.84 744.85,1507.95,32.82 743.80,1506.20,32.80 742.05,1505.15,32.78 739.60,1504.80,32.76"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="13.89" length="20.80" shape="745.20,1510.40,32.84 745.20,1489.60,32.84"/>
        <lane id=":D6_1_1" index="1" speed="13.89" length="20.80" shape="748.40,1510.40,32.84 748.40,1489.60,32.84"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="9.26" length="5.01" shape="748.40,1510.40,32.84 749.11,1505.44,32.84"/>
    </edge>
    <edge id=":D6_16" function="internal">
        <lane id=":D6_16_0" index="0" speed="9.26" length="14.34" shape="749.11,1505.44,32.84 749.15,1505.15,32.84 751.40,1501.40,32.84 755.15,1499.15,32.84 760.40,1498.40,32.84"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="6.51" length="9.03" shape="760.40,1504.80,32.84 757.95,1505.15,32.84 756.20,1506.20,32.84 755.15,1507.95,32.84 754.80,1510.40,32.84"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="13.89" length="20.80" shape="760.40,1504.80,32.84 739.60,1504.80,32.76"/>
        <lane id=":D6_5_1" index="1" speed="13.89" length="20.80" shape="760.40,1501.60,32.84 739.60,1501.60,32.76"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" speed="9.26" length="5.01" shape="760.40,1501.60,32.84 755.44,1500.89,32.84"/>
    </edge>
    <edge id=":D6_17" function="internal">
        <lane id=":D6_17_0" index="0" speed="9.26" length="14.34" shape="755.44,1500.89,32.84 755.15,1500.85,32.84 751.40,1498.60,32.84 749.15,1494.85,32.84 748.40,1489.60,32.84"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="6.51" length="9.03" shape="754.80,1489.60,32.84 755.15,1492.05,32.84 756.20,1493.80,32.84 757.95,1494.85,32.84 760.40,1495.20,32.84"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="13.89" length="20.80" shape="754.80,1489.60,32.84 754.80,1510.40,32.84"/>
        <lane id=":D6_9_1" index="1" speed="13.89" length="20.80" shape="751.60,1489.60,32.84 751.60,1510.40,32.84"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="9.26" length="5.01" shape="751.60,1489.60,32.84 750.89,1494.56,32.82"/>
    </edge>
    <edge id=":D6_18" function="internal">
        <lane id=":D6_18_0" index="0" speed="9.26" length="14.34" shape="750.89,1494.56,32.82 750.85,1494.85,32.82 748.60,1498.60,32.80 744.85,1500.85,32.78 739.60,1501.60,32.76"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" speed="6.51" length="9.03" shape="739.60,1495.20,32.76 742.05,1494.85,32.78 743.80,1493.80,32.80 744.85,1492.05,32.82 745.20,1489.60,32.84"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" speed="13.89" length="20.80" shape="739.60,1495.20,32.76 760.40,1495.20,32.84"/>
        <lane id=":D6_13_1" index="1" speed="13.89" length="20.80" shape="739.60,1498.40,32.76 760.40,1498.40,32.84"/>
    </edge>
    <edge id=":D6_15" function="internal">
        <lane id=":D6_15_0" index="0" speed="9.26" length="5.01" shape="739.60,1498.40,32.76 744.56,1499.11,32.78"/>
    </edge>
    <edge id=":D6_19" function="internal">
        <lane id=":D6_19_0" index="0" speed="9.26" length="14.34" shape="744.56,1499.11,32.78 744.85,1499.15,32.78 748.60,1501.40,32.80 750.85,1505.15,32.82 751.60,1510.40,32.84"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" speed="13.89" length="20.80" shape="760.40,1754.80,23.60 739.60,1754.80,23.59"/>
        <lane id=":D7_0_1" index="1" speed="13.89" length="20.80" shape="760.40,1751.60,23.60 739.60,1751.60,23.59"/>
    </edge>
    <edge id=":D7_2" function="internal">
        <lane id=":D7_2_0" index="0" speed="9.26" length="5.01" shape="760.40,1751.60,23.60 755.44,1750.89,23.60"/>
    </edge>
    <edge id=":D7_9" function="internal">
        <lane id=":D7_9_0" index="0" speed="9.26" length="14.34" shape="755.44,1750.89,23.60 755.15,1750.85,23.60 751.40,1748.60,23.60 749.15,1744.85,23.60 748.40,1739.60,23.60"/>
    </edge>
    <edge id=":D7_3" function="internal">
        <lane id=":D7_3_0" index="0" speed="6.51" length="9.03" shape="754.80,1739.60,23.60 755.15,1742.05,23.60 756.20,1743.80,23.60 757.95,1744.85,23.60 760.40,1745.20,23.60"/>
        <lane id=":D7_3_1" index="1" speed="8.00" length="14.19" shape="751.60,1739.60,23.60 752.15,1743.45,23.60 753.80,1746.20,23.60 756.55,1747.85,23.60 760.40,1748.40,23.60"/>
    </edge>
    <edge id=":D7_5" function="internal">
        <lane id=":D7_5_0" index="0" speed="9.26" length="19.35" shape="751.60,1739.60,23.60 750.85,1744.85,23.60 748.60,1748.60,23.59 744.85,1750.85,23.59 739.60,1751.60,23.59"/>
    </edge>
    <edge id=":D7_6" function="internal">
        <lane id=":D7_6_0" index="0" speed="6.51" length="9.03" shape="739.60,1745.20,23.59 742.05,1744.85,23.59 743.80,1743.80,23.59 744.85,1742.05,23.60 745.20,1739.60,23.60"/>
    </edge>
    <edge id=":D7_7" function="internal">
        <lane id=":D7_7_0" index="0" speed="13.89" length="20.80" shape="739.60,1745.20,23.59 760.40,1745.20,23.60"/>
        <lane id=":D7_7_1" index="1" speed="13.89" length="20.80" shape="739.60,1748.40,23.59 760.40,1748.40,23.60"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="995.20,10.40,16.88 994.85,7.95,16.88 993.80,6.20,16.88 992.05,5.15,16.88 989.60,4.80,16.88"/>
        <lane id=":E0_0_1" index="1" speed="8.00" length="14.19" shape="998.40,10.40,16.88 997.85,6.55,16.88 996.20,3.80,16.88 993.45,2.15,16.88 989.60,1.60,16.88"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="9.26" length="19.35" shape="998.40,10.40,16.88 999.15,5.15,16.88 1001.40,1.40,16.88 1005.15,-0.85,16.88 1010.40,-1.60,16.88"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="6.51" length="9.03" shape="1010.40,4.80,16.88 1007.95,5.15,16.88 1006.20,6.20,16.88 1005.15,7.95,16.88 1004.80,10.40,16.88"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="13.89" length="20.80" shape="1010.40,4.80,16.88 989.60,4.80,16.88"/>
        <lane id=":E0_4_1" index="1" speed="13.89" length="20.80" shape="1010.40,1.60,16.88 989.60,1.60,16.88"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="13.89" length="20.80" shape="989.60,-4.80,16.88 1010.40,-4.80,16.88"/>
        <lane id=":E0_6_1" index="1" speed="13.89" length="20.80" shape="989.60,-1.60,16.88 1010.40,-1.60,16.88"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="9.26" length="5.01" shape="989.60,-1.60,16.88 994.56,-0.89,16.88"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="9.26" length="14.34" shape="994.56,-0.89,16.88 994.85,-0.85,16.88 998.60,1.40,16.88 1000.85,5.15,16.88 1001.60,10.40,16.88"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="995.20,260.40,26.12 994.85,257.95,26.12 993.80,256.20,26.12 992.05,255.15,26.12 989.60,254.80,26.12"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="20.80" shape="995.20,260.40,26.12 995.20,239.60,26.12"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="20.80" shape="998.40,260.40,26.12 998.40,239.60,26.12"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="9.26" length="5.01" shape="998.40,260.40,26.12 999.11,255.44,26.12"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="9.26" length="14.34" shape="999.11,255.44,26.12 999.15,255.15,26.12 1001.40,251.40,26.12 1005.15,249.15,26.12 1010.40,248.40,26.12"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="6.51" length="9.03" shape="1010.40,254.80,26.12 1007.95,255.15,26.12 1006.20,256.20,26.12 1005.15,257.95,26.12 1004.80,260.40,26.12"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="13.89" length="20.80" shape="1010.40,254.80,26.12 989.60,254.80,26.12"/>
        <lane id=":E1_5_1" index="1" speed="13.89" length="20.80" shape="1010.40,251.60,26.12 989.60,251.60,26.12"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="9.26" length="5.01" shape="1010.40,251.60,26.12 1005.44,250.89,26.12"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" speed="9.26" length="14.34" shape="1005.44,250.89,26.12 1005.15,250.85,26.12 1001.40,248.60,26.12 999.15,244.85,26.12 998.40,239.60,26.12"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="6.51" length="9.03" shape="1004.80,239.60,26.12 1005.15,242.05,26.12 1006.20,243.80,26.12 1007.95,244.85,26.12 1010.40,245.20,26.12"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="13.89" length="20.80" shape="1004.80,239.60,26.12 1004.80,260.40,26.12"/>
        <lane id=":E1_9_1" index="1" speed="13.89" length="20.80" shape="1001.60,239.60,26.12 1001.60,260.40,26.12"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="9.26" length="5.01" shape="1001.60,239.60,26.12 1000.89,244.56,26.12"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" speed="9.26" length="14.34" shape="1000.89,244.56,26.12 1000.85,244.85,26.12 998.60,248.60,26.12 994.85,250.85,26.12 989.60,251.60,26.12"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="6.51" length="9.03" shape="989.60,245.20,26.12 992.05,244.85,26.12 993.80,243.80,26.12 994.85,242.05,26.12 995.20,239.60,26.12"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="13.89" length="20.80" shape="989.60,245.20,26.12 1010.40,245.20,26.12"/>
        <lane id=":E1_13_1" index="1" speed="13.89" length="20.80" shape="989.60,248.40,26.12 1010.40,248.40,26.12"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="9.26" length="5.01" shape="989.60,248.40,26.12 994.56,249.11,26.12"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" speed="9.26" length="14.34" shape="994.56,249.11,26.12 994.85,249.15,26.12 998.60,251.40,26.12 1000.85,255.15,26.12 1001.60,260.40,26.12"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="995.20,510.40,35.56 994.85,507.95,35.56 993.80,506.20,35.56 992.05,505.15,35.56 989.60,504.80,35.56"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="20.80" shape="995.20,510.40,35.56 995.20,489.60,35.56"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="20.80" shape="998.40,510.40,35.56 998.40,489.60,35.56"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="9.26" length="5.01" shape="998.40,510.40,35.56 999.11,505.44,35.56"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" speed="9.26" length="14.34" shape="999.11,505.44,35.56 999.15,505.15,35.56 1001.40,501.40,35.56 1005.15,499.15,35.56 1010.40,498.40,35.56"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.51" length="9.03" shape="1010.40,504.80,35.56 1007.95,505.15,35.56 1006.20,506.20,35.56 1005.15,507.95,35.56 1004.80,510.40,35.56"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="13.89" length="20.80" shape="1010.40,504.80,35.56 989.60,504.80,35.56"/>
        <lane id=":E2_5_1" index="1" speed="13.89" length="20.80" shape="1010.40,501.60,35.56 989.60,501.60,35.56"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="9.26" length="5.01" shape="1010.40,501.60,35.56 1005.44,500.89,35.56"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" speed="9.26" length="14.34" shape="1005.44,500.89,35.56 1005.15,500.85,35.56 1001.40,498.60,35.56 999.15,494.85,35.56 998.40,489.60,35.56"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="6.51" length="9.03" shape="1004.80,489.60,35.56 1005.15,492.05,35.56 1006.20,493.80,35.56 1007.95,494.85,35.56 1010.40,495.20,35.56"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="13.89" length="20.80" shape="1004.80,489.60,35.56 1004.80,510.40,35.56"/>
        <lane id=":E2_9_1" index="1" speed="13.89" length="20.80" shape="1001.60,489.60,35.56 1001.60,510.40,35.56"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="9.26" length="5.01" shape="1001.60,489.60,35.56 1000.89,494.56,35.56"/>
    </edge>
    <edge id=":E2_18" function="internal">
        <lane id=":E2_18_0" index="0" speed="9.26" length="14.34" shape="1000.89,494.56,35.56 1000.85,494.85,35.56 998.60,498.60,35.56 994.85,500.85,35.56 989.60,501.60,35.56"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="6.51" length="9.03" shape="989.60,495.20,35.56 992.05,494.85,35.56 993.80,493.80,35.56 994.85,492.05,35.56 995.20,489.60,35.56"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="13.89" length="20.80" shape="989.60,495.20,35.56 1010.40,495.20,35.56"/>
        <lane id=":E2_13_1" index="1" speed="13.89" length="20.80" shape="989.60,498.40,35.56 1010.40,498.40,35.56"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="9.26" length="5.01" shape="989.60,498.40,35.56 994.56,499.11,35.56"/>
    </edge>
    <edge id=":E2_19" function="internal">
        <lane id=":E2_19_0" index="0" speed="9.26" length="14.34" shape="994.56,499.11,35.56 994.85,499.15,35.56 998.60,501.40,35.56 1000.85,505.15,35.56 1001.60,510.40,35.56"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="995.20,760.40,41.67 994.85,757.95,41.67 993.80,756.20,41.67 992.05,755.15,41.67 989.60,754.80,41.67"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="20.80" shape="995.20,760.40,41.67 995.20,739.60,41.67"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="20.80" shape="998.40,760.40,41.67 998.40,739.60,41.67"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="9.26" length="5.01" shape="998.40,760.40,41.67 999.11,755.44,41.67"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" speed="9.26" length="14.34" shape="999.11,755.44,41.67 999.15,755.15,41.67 1001.40,751.40,41.67 1005.15,749.15,41.67 1010.40,748.40,41.67"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="6.51" length="9.03" shape="1010.40,754.80,41.67 1007.95,755.15,41.67 1006.20,756.20,41.67 1005.15,757.95,41.67 1004.80,760.40,41.67"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="13.89" length="20.80" shape="1010.40,754.80,41.67 989.60,754.80,41.67"/>
        <lane id=":E3_5_1" index="1" speed="13.89" length="20.80" shape="1010.40,751.60,41.67 989.60,751.60,41.67"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="9.26" length="5.01" shape="1010.40,751.60,41.67 1005.44,750.89,41.67"/>
    </edge>
    <edge id=":E3_17" function="internal">
        <lane id=":E3_17_0" index="0" speed="9.26" length="14.34" shape="1005.44,750.89,41.67 1005.15,750.85,41.67 1001.40,748.60,41.67 999.15,744.85,41.67 998.40,739.60,41.67"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="6.51" length="9.03" shape="1004.80,739.60,41.67 1005.15,742.05,41.67 1006.20,743.80,41.67 1007.95,744.85,41.67 1010.40,745.20,41.67"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="13.89" length="20.80" shape="1004.80,739.60,41.67 1004.80,760.40,41.67"/>
        <lane id=":E3_9_1" index="1" speed="13.89" length="20.80" shape="1001.60,739.60,41.67 1001.60,760.40,41.67"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="9.26" length="5.01" shape="1001.60,739.60,41.67 1000.89,744.56,41.67"/>
    </edge>
    <edge id=":E3_18" function="internal">
        <lane id=":E3_18_0" index="0" speed="9.26" length="14.34" shape="1000.89,744.56,41.67 1000.85,744.85,41.67 998.60,748.60,41.67 994.85,750.85,41.67 989.60,751.60,41.67"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="6.51" length="9.03" shape="989.60,745.20,41.67 992.05,744.85,41.67 993.80,743.80,41.67 994.85,742.05,41.67 995.20,739.60,41.67"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="13.89" length="20.80" shape="989.60,745.20,41.67 1010.40,745.20,41.67"/>
        <lane id=":E3_13_1" index="1" speed="13.89" length="20.80" shape="989.60,748.40,41.67 1010.40,748.40,41.67"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="9.26" length="5.01" shape="989.60,748.40,41.67 994.56,749.11,41.67"/>
    </edge>
    <edge id=":E3_19" function="internal">
        <lane id=":E3_19_0" index="0" speed="9.26" length="14.34" shape="994.56,749.11,41.67 994.85,749.15,41.67 998.60,751.40,41.67 1000.85,755.15,41.67 1001.60,760.40,41.67"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" shape="995.20,1010.40,41.67 994.85,1007.95,41.67 993.80,1006.20,41.67 992.05,1005.15,41.67 989.60,1004.80,41.67"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="20.80" shape="995.20,1010.40,41.67 995.20,989.60,41.67"/>
        <lane id=":E4_1_1" index="1" speed="13.89" length="20.80" shape="998.40,1010.40,41.67 998.40,989.60,41.67"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="9.26" length="5.01" shape="998.40,1010.40,41.67 999.11,1005.44,41.67"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" speed="9.26" length="14.34" shape="999.11,1005.44,41.67 999.15,1005.15,41.67 1001.40,1001.40,41.67 1005.15,999.15,41.67 1010.40,998.40,41.67"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="6.51" length="9.03" shape="1010.40,1004.80,41.67 1007.95,1005.15,41.67 1006.20,1006.20,41.67 1005.15,1007.95,41.67 1004.80,1010.40,41.67"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="13.89" length="20.80" shape="1010.40,1004.80,41.67 989.60,1004.80,41.67"/>
        <lane id=":E4_5_1" index="1" speed="13.89" length="20.80" shape="1010.40,1001.60,41.67 989.60,1001.60,41.67"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="9.26" length="5.01" shape="1010.40,1001.60,41.67 1005.44,1000.89,41.67"/>
    </edge>
    <edge id=":E4_17" function="internal">
        <lane id=":E4_17_0" index="0" speed="9.26" length="14.34" shape="1005.44,1000.89,41.67 1005.15,1000.85,41.67 1001.40,998.60,41.67 999.15,994.85,41.67 998.40,989.60,41.67"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="6.51" length="9.03" shape="1004.80,989.60,41.67 1005.15,992.05,41.67 1006.20,993.80,41.67 1007.95,994.85,41.67 1010.40,995.20,41.67"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="13.89" length="20.80" shape="1004.80,989.60,41.67 1004.80,1010.40,41.67"/>
        <lane id=":E4_9_1" index="1" speed="13.89" length="20.80" shape="1001.60,989.60,41.67 1001.60,1010.40,41.67"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="9.26" length="5.01" shape="1001.60,989.60,41.67 1000.89,994.56,41.67"/>
    </edge>
    <edge id=":E4_18" function="internal">
        <lane id=":E4_18_0" index="0" speed="9.26" length="14.34" shape="1000.89,994.56,41.67 1000.85,994.85,41.67 998.60,998.60,41.67 994.85,1000.85,41.67 989.60,1001.60,41.67"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="6.51" length="9.03" shape="989.60,995.20,41.67 992.05,994.85,41.67 993.80,993.80,41.67 994.85,992.05,41.67 995.20,989.60,41.67"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="13.89" length="20.80" shape="989.60,995.20,41.67 1010.40,995.20,41.67"/>
        <lane id=":E4_13_1" index="1" speed="13.89" length="20.80" shape="989.60,998.40,41.67 1010.40,998.40,41.67"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="9.26" length="5.01" shape="989.60,998.40,41.67 994.56,999.11,41.67"/>
    </edge>
    <edge id=":E4_19" function="internal">
        <lane id=":E4_19_0" index="0" speed="9.26" length="14.34" shape="994.56,999.11,41.67 994.85,999.15,41.67 998.60,1001.40,41.67 1000.85,1005.15,41.67 1001.60,1010.40,41.67"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="6.51" length="9.03" shape="995.20,1260.40,35.56 994.85,1257.95,35.56 993.80,1256.20,35.56 992.05,1255.15,35.56 989.60,1254.80,35.56"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" speed="13.89" length="20.80" shape="995.20,1260.40,35.56 995.20,1239.60,35.56"/>
        <lane id=":E5_1_1" index="1" speed="13.89" length="20.80" shape="998.40,1260.40,35.56 998.40,1239.60,35.56"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="9.26" length="5.01" shape="998.40,1260.40,35.56 999.11,1255.44,35.56"/>
    </edge>
    <edge id=":E5_16" function="internal">
        <lane id=":E5_16_0" index="0" speed="9.26" length="14.34" shape="999.11,1255.44,35.56 999.15,1255.15,35.56 1001.40,1251.40,35.56 1005.15,1249.15,35.56 1010.40,1248.40,35.56"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="6.51" length="9.03" shape="1010.40,1254.80,35.56 1007.95,1255.15,35.56 1006.20,1256.20,35.56 1005.15,1257.95,35.56 1004.80,1260.40,35.56"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="13.89" length="20.80" shape="1010.40,1254.80,35.56 989.60,1254.80,35.56"/>
        <lane id=":E5_5_1" index="1" speed="13.89" length="20.80" shape="1010.40,1251.60,35.56 989.60,1251.60,35.56"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" speed="9.26" length="5.01" shape="1010.40,1251.60,35.56 1005.44,1250.89,35.56"/>
    </edge>
    <edge id=":E5_17" function="internal">
        <lane id=":E5_17_0" index="0" speed="9.26" length="14.34" shape="1005.44,1250.89,35.56 1005.15,1250.85,35.56 1001.40,1248.60,35.56 999.15,1244.85,35.56 998.40,1239.60,35.56"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="6.51" length="9.03" shape="1004.80,1239.60,35.56 1005.15,1242.05,35.56 1006.20,1243.80,35.56 1007.95,1244.85,35.56 1010.40,1245.20,35.56"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" speed="13.89" length="20.80" shape="1004.80,1239.60,35.56 1004.80,1260.40,35.56"/>
        <lane id=":E5_9_1" index="1" speed="13.89" length="20.80" shape="1001.60,1239.60,35.56 1001.60,1260.40,35.56"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" speed="9.26" length="5.01" shape="1001.60,1239.60,35.56 1000.89,1244.56,35.56"/>
    </edge>
    <edge id=":E5_18" function="internal">
        <lane id=":E5_18_0" index="0" speed="9.26" length="14.34" shape="1000.89,1244.56,35.56 1000.85,1244.85,35.56 998.60,1248.60,35.56 994.85,1250.85,35.56 989.60,1251.60,35.56"/>
    </edge>
    <edge id=":E5_12" function="internal">
        <lane id=":E5_12_0" index="0" speed="6.51" length="9.03" shape="989.60,1245.20,35.56 992.05,1244.85,35.56 993.80,1243.80,35.56 994.85,1242.05,35.56 995.20,1239.60,35.56"/>
    </edge>
    <edge id=":E5_13" function="internal">
        <lane id=":E5_13_0" index="0" speed="13.89" length="20.80" shape="989.60,1245.20,35.56 1010.40,1245.20,35.56"/>
        <lane id=":E5_13_1" index="1" speed="13.89" length="20.80" shape="989.60,1248.40,35.56 1010.40,1248.40,35.56"/>
    </edge>
    <edge id=":E5_15" function="internal">
        <lane id=":E5_15_0" index="0" speed="9.26" length="5.01" shape="989.60,1248.40,35.56 994.56,1249.11,35.56"/>
    </edge>
    <edge id=":E5_19" function="internal">
        <lane id=":E5_19_0" index="0" speed="9.26" length="14.34" shape="994.56,1249.11,35.56 994.85,1249.15,35.56 998.60,1251.40,35.56 1000.85,1255.15,35.56 1001.60,1260.40,35.56"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="6.51" length="9.03" shape="995.20,1510.40,26.12 994.85,1507.95,26.12 993.80,1506.20,26.12 992.05,1505.15,26.12 989.60,1504.80,26.12"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="13.89" length="20.80" shape="995.20,1510.40,26.12 995.20,1489.60,26.12"/>
        <lane id=":E6_1_1" index="1" speed="13.89" length="20.80" shape="998.40,1510.40,26.12 998.40,1489.60,26.12"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="9.26" length="5.01" shape="998.40,1510.40,26.12 999.11,1505.44,26.12"/>
    </edge>
    <edge id=":E6_16" function="internal">
        <lane id=":E6_16_0" index="0" speed="9.26" length="14.34" shape="999.11,1505.44,26.12 999.15,1505.15,26.12 1001.40,1501.40,26.12 1005.15,1499.15,26.12 1010.40,1498.40,26.12"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="6.51" length="9.03" shape="1010.40,1504.80,26.12 1007.95,1505.15,26.12 1006.20,1506.20,26.12 1005.15,1507.95,26.12 1004.80,1510.40,26.12"/>
    </edge>
    <edge id=":E6_5" function="internal">
        <lane id=":E6_5_0" index="0" speed="13.89" length="20.80" shape="1010.40,1504.80,26.12 989.60,1504.80,26.12"/>
        <lane id=":E6_5_1" index="1" speed="13.89" length="20.80" shape="1010.40,1501.60,26.12 989.60,1501.60,26.12"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" speed="9.26" length="5.01" shape="1010.40,1501.60,26.12 1005.44,1500.89,26.12"/>
    </edge>
    <edge id=":E6_17" function="internal">
        <lane id=":E6_17_0" index="0" speed="9.26" length="14.34" shape="1005.44,1500.89,26.12 1005.15,1500.85,26.12 1001.40,1498.60,26.12 999.15,1494.85,26.12 998.40,1489.60,26.12"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="6.51" length="9.03" shape="1004.80,1489.60,26.12 1005.15,1492.05,26.12 1006.20,1493.80,26.12 1007.95,1494.85,26.12 1010.40,1495.20,26.12"/>
    </edge>
    <edge id=":E6_9" function="internal">
        <lane id=":E6_9_0" index="0" speed="13.89" length="20.80" shape="1004.80,1489.60,26.12 1004.80,1510.40,26.12"/>
        <lane id=":E6_9_1" index="1" speed="13.89" length="20.80" shape="1001.60,1489.60,26.12 1001.60,1510.40,26.12"/>
    </edge>
    <edge id=":E6_11" function="internal">
        <lane id=":E6_11_0" index="0" speed="9.26" length="5.01" shape="1001.60,1489.60,26.12 1000.89,1494.56,26.12"/>
    </edge>
    <edge id=":E6_18" function="internal">
        <lane id=":E6_18_0" index="0" speed="9.26" length="14.34" shape="1000.89,1494.56,26.12 1000.85,1494.85,26.12 998.60,1498.60,26.12 994.85,1500.85,26.12 989.60,1501.60,26.12"/>
    </edge>
    <edge id=":E6_12" function="internal">
        <lane id=":E6_12_0" index="0" speed="6.51" length="9.03" shape="989.60,1495.20,26.12 992.05,1494.85,26.12 993.80,1493.80,26.12 994.85,1492.05,26.12 995.20,1489.60,26.12"/>
    </edge>
    <edge id=":E6_13" function="internal">
        <lane id=":E6_13_0" index="0" speed="13.89" length="20.80" shape="989.60,1495.20,26.12 1010.40,1495.20,26.12"/>
        <lane id=":E6_13_1" index="1" speed="13.89" length="20.80" shape="989.60,1498.40,26.12 1010.40,1498.40,26.12"/>
    </edge>
    <edge id=":E6_15" function="internal">
        <lane id=":E6_15_0" index="0" speed="9.26" length="5.01" shape="989.60,1498.40,26.12 994.56,1499.11,26.12"/>
    </edge>
    <edge id=":E6_19" function="internal">
        <lane id=":E6_19_0" index="0" speed="9.26" length="14.34" shape="994.56,1499.11,26.12 994.85,1499.15,26.12 998.60,1501.40,26.12 1000.85,1505.15,26.12 1001.60,1510.40,26.12"/>
    </edge>
    <edge id=":E7_0" function="internal">
        <lane id=":E7_0_0" index="0" speed="13.89" length="20.80" shape="1010.40,1754.80,16.88 989.60,1754.80,16.88"/>
        <lane id=":E7_0_1" index="1" speed="13.89" length="20.80" shape="1010.40,1751.60,16.88 989.60,1751.60,16.88"/>
    </edge>
    <edge id=":E7_2" function="internal">
        <lane id=":E7_2_0" index="0" speed="9.26" length="5.01" shape="1010.40,1751.60,16.88 1005.44,1750.89,16.88"/>
    </edge>
    <edge id=":E7_9" function="internal">
        <lane id=":E7_9_0" index="0" speed="9.26" length="14.34" shape="1005.44,1750.89,16.88 1005.15,1750.85,16.88 1001.40,1748.60,16.88 999.15,1744.85,16.88 998.40,1739.60,16.88"/>
    </edge>
    <edge id=":E7_3" function="internal">
        <lane id=":E7_3_0" index="0" speed="6.51" length="9.03" shape="1004.80,1739.60,16.88 1005.15,1742.05,16.88 1006.20,1743.80,16.88 1007.95,1744.85,16.88 1010.40,1745.20,16.88"/>
        <lane id=":E7_3_1" index="1" speed="8.00" length="14.19" shape="1001.60,1739.60,16.88 1002.15,1743.45,16.88 1003.80,1746.20,16.88 1006.55,1747.85,16.88 1010.40,1748.40,16.88"/>
    </edge>
    <edge id=":E7_5" function="internal">
        <lane id=":E7_5_0" index="0" speed="9.26" length="19.35" shape="1001.60,1739.60,16.88 1000.85,1744.85,16.88 998.60,1748.60,16.88 994.85,1750.85,16.88 989.60,1751.60,16.88"/>
    </edge>
    <edge id=":E7_6" function="internal">
        <lane id=":E7_6_0" index="0" speed="6.51" length="9.03" shape="989.60,1745.20,16.88 992.05,1744.85,16.88 993.80,1743.80,16.88 994.85,1742.05,16.88 995.20,1739.60,16.88"/>
    </edge>
    <edge id=":E7_7" function="internal">
        <lane id=":E7_7_0" index="0" speed="13.89" length="20.80" shape="989.60,1745.20,16.88 1010.40,1745.20,16.88"/>
        <lane id=":E7_7_1" index="1" speed="13.89" length="20.80" shape="989.60,1748.40,16.88 1010.40,1748.40,16.88"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" speed="6.51" length="9.03" shape="1245.20,10.40,6.36 1244.85,7.95,6.36 1243.80,6.20,6.36 1242.05,5.15,6.36 1239.60,4.80,6.36"/>
        <lane id=":F0_0_1" index="1" speed="8.00" length="14.19" shape="1248.40,10.40,6.36 1247.85,6.55,6.36 1246.20,3.80,6.36 1243.45,2.15,6.36 1239.60,1.60,6.36"/>
    </edge>
    <edge id=":F0_2" function="internal">
        <lane id=":F0_2_0" index="0" speed="9.26" length="19.35" shape="1248.40,10.40,6.36 1249.15,5.15,6.36 1251.40,1.40,6.36 1255.15,-0.85,6.36 1260.40,-1.60,6.36"/>
    </edge>
    <edge id=":F0_3" function="internal">
        <lane id=":F0_3_0" index="0" speed="6.51" length="9.03" shape="1260.40,4.80,6.36 1257.95,5.15,6.36 1256.20,6.20,6.36 1255.15,7.95,6.36 1254.80,10.40,6.36"/>
    </edge>
    <edge id=":F0_4" function="internal">
        <lane id=":F0_4_0" index="0" speed="13.89" length="20.80" shape="1260.40,4.80,6.36 1239.60,4.80,6.36"/>
        <lane id=":F0_4_1" index="1" speed="13.89" length="20.80" shape="1260.40,1.60,6.36 1239.60,1.60,6.36"/>
    </edge>
    <edge id=":F0_6" function="internal">
        <lane id=":F0_6_0" index="0" speed="13.89" length="20.80" shape="1239.60,-4.80,6.36 1260.40,-4.80,6.36"/>
        <lane id=":F0_6_1" index="1" speed="13.89" length="20.80" shape="1239.60,-1.60,6.36 1260.40,-1.60,6.36"/>
    </edge>
    <edge id=":F0_8" function="internal">
        <lane id=":F0_8_0" index="0" speed="9.26" length="5.01" shape="1239.60,-1.60,6.36 1244.56,-0.89,6.36"/>
    </edge>
    <edge id=":F0_9" function="internal">
        <lane id=":F0_9_0" index="0" speed="9.26" length="14.34" shape="1244.56,-0.89,6.36 1244.85,-0.85,6.36 1248.60,1.40,6.36 1250.85,5.15,6.36 1251.60,10.40,6.36"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" speed="6.51" length="9.03" shape="1245.20,260.40,14.13 1244.85,257.95,14.13 1243.80,256.20,14.13 1242.05,255.15,14.13 1239.60,254.80,14.13"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" speed="13.89" length="20.80" shape="1245.20,260.40,14.13 1245.20,239.60,14.13"/>
        <lane id=":F1_1_1" index="1" speed="13.89" length="20.80" shape="1248.40,260.40,14.13 1248.40,239.60,14.13"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" speed="9.26" length="5.01" shape="1248.40,260.40,14.13 1249.11,255.44,14.13"/>
    </edge>
    <edge id=":F1_16" function="internal">
        <lane id=":F1_16_0" index="0" speed="9.26" length="14.34" shape="1249.11,255.44,14.13 1249.15,255.15,14.13 1251.40,251.40,14.13 1255.15,249.15,14.13 1260.40,248.40,14.13"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" speed="6.51" length="9.03" shape="1260.40,254.80,14.13 1257.95,255.15,14.13 1256.20,256.20,14.13 1255.15,257.95,14.13 1254.80,260.40,14.13"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" speed="13.89" length="20.80" shape="1260.40,254.80,14.13 1239.60,254.80,14.13"/>
        <lane id=":F1_5_1" index="1" speed="13.89" length="20.80" shape="1260.40,251.60,14.13 1239.60,251.60,14.13"/>
    </edge>
    <edge id=":F1_7" function="internal">
        <lane id=":F1_7_0" index="0" speed="9.26" length="5.01" shape="1260.40,251.60,14.13 1255.44,250.89,14.13"/>
    </edge>
    <edge id=":F1_17" function="internal">
        <lane id=":F1_17_0" index="0" speed="9.26" length="14.34" shape="1255.44,250.89,14.13 1255.15,250.85,14.13 1251.40,248.60,14.13 1249.15,244.85,14.13 1248.40,239.60,14.13"/>
    </edge>
    <edge id=":F1_8" function="internal">
        <lane id=":F1_8_0" index="0" speed="6.51" length="9.03" shape="1254.80,239.60,14.13 1255.15,242.05,14.13 1256.20,243.80,14.13 1257.95,244.85,14.13 1260.40,245.20,14.13"/>
    </edge>
    <edge id=":F1_9" function="internal">
        <lane id=":F1_9_0" index="0" speed="13.89" length="20.80" shape="1254.80,239.60,14.13 1254.80,260.40,14.13"/>
        <lane id=":F1_9_1" index="1" speed="13.89" length="20.80" shape="1251.60,239.60,14.13 1251.60,260.40,14.13"/>
    </edge>
    <edge id=":F1_11" function="internal">
        <lane id=":F1_11_0" index="0" speed="9.26" length="5.01" shape="1251.60,239.60,14.13 1250.89,244.56,14.13"/>
    </edge>
    <edge id=":F1_18" function="internal">
        <lane id=":F1_18_0" index="0" speed="9.26" length="14.34" shape="1250.89,244.56,14.13 1250.85,244.85,14.13 1248.60,248.60,14.13 1244.85,250.85,14.13 1239.60,251.60,14.13"/>
    </edge>
    <edge id=":F1_12" function="internal">
        <lane id=":F1_12_0" index="0" speed="6.51" length="9.03" shape="1239.60,245.20,14.13 1242.05,244.85,14.13 1243.80,243.80,14.13 1244.85,242.05,14.13 1245.20,239.60,14.13"/>
    </edge>
    <edge id=":F1_13" function="internal">
        <lane id=":F1_13_0" index="0" speed="13.89" length="20.80" shape="1239.60,245.20,14.13 1260.40,245.20,14.13"/>
        <lane id=":F1_13_1" index="1" speed="13.89" length="20.80" shape="1239.60,248.40,14.13 1260.40,248.40,14.13"/>
    </edge>
    <edge id=":F1_15" function="internal">
        <lane id=":F1_15_0" index="0" speed="9.26" length="5.01" shape="1239.60,248.40,14.13 1244.56,249.11,14.13"/>
    </edge>
    <edge id=":F1_19" function="internal">
        <lane id=":F1_19_0" index="0" speed="9.26" length="14.34" shape="1244.56,249.11,14.13 1244.85,249.15,14.13 1248.60,251.40,14.13 1250.85,255.15,14.13 1251.60,260.40,14.13"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" speed="6.51" length="9.03" shape="1245.20,510.40,22.06 1244.85,507.95,22.06 1243.80,506.20,22.06 1242.05,505.15,22.06 1239.60,504.80,22.06"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" speed="13.89" length="20.80" shape="1245.20,510.40,22.06 1245.20,489.60,22.06"/>
        <lane id=":F2_1_1" index="1" speed="13.89" length="20.80" shape="1248.40,510.40,22.06 1248.40,489.60,22.06"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" speed="9.26" length="5.01" shape="1248.40,510.40,22.06 1249.11,505.44,22.06"/>
    </edge>
    <edge id=":F2_16" function="internal">
        <lane id=":F2_16_0" index="0" speed="9.26" length="14.34" shape="1249.11,505.44,22.06 1249.15,505.15,22.06 1251.40,501.40,22.06 1255.15,499.15,22.06 1260.40,498.40,22.06"/>
    </edge>
    <edge id=":F2_4" function="internal">
        <lane id=":F2_4_0" index="0" speed="6.51" length="9.03" shape="1260.40,504.80,22.06 1257.95,505.15,22.06 1256.20,506.20,22.06 1255.15,507.95,22.06 1254.80,510.40,22.06"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" speed="13.89" length="20.80" shape="1260.40,504.80,22.06 1239.60,504.80,22.06"/>
        <lane id=":F2_5_1" index="1" speed="13.89" length="20.80" shape="1260.40,501.60,22.06 1239.60,501.60,22.06"/>
    </edge>
    <edge id=":F2_7" function="internal">
        <lane id=":F2_7_0" index="0" speed="9.26" length="5.01" shape="1260.40,501.60,22.06 1255.44,500.89,22.06"/>
    </edge>
    <edge id=":F2_17" function="internal">
        <lane id=":F2_17_0" index="0" speed="9.26" length="14.34" shape="1255.44,500.89,22.06 1255.15,500.85,22.06 1251.40,498.60,22.06 1249.15,494.85,22.06 1248.40,489.60,22.06"/>
    </edge>
    <edge id=":F2_8" function="internal">
        <lane id=":F2_8_0" index="0" speed="6.51" length="9.03" shape="1254.80,489.60,22.06 1255.15,492.05,22.06 1256.20,493.80,22.06 1257.95,494.85,22.06 1260.40,495.20,22.06"/>
    </edge>
    <edge id=":F2_9" function="internal">
        <lane id=":F2_9_0" index="0" speed="13.89" length="20.80" shape="1254.80,489.60,22.06 1254.80,510.40,22.06"/>
        <lane id=":F2_9_1" index="1" speed="13.89" length="20.80" shape="1251.60,489.60,22.06 1251.60,510.40,22.06"/>
    </edge>
    <edge id=":F2_11" function="internal">
        <lane id=":F2_11_0" index="0" speed="9.26" length="5.01" shape="1251.60,489.60,22.06 1250.89,494.56,22.06"/>
    </edge>
    <edge id=":F2_18" function="internal">
        <lane id=":F2_18_0" index="0" speed="9.26" length="14.34" shape="1250.89,494.56,22.06 1250.85,494.85,22.06 1248.60,498.60,22.06 1244.85,500.85,22.06 1239.60,501.60,22.06"/>
    </edge>
    <edge id=":F2_12" function="internal">
        <lane id=":F2_12_0" index="0" speed="6.51" length="9.03" shape="1239.60,495.20,22.06 1242.05,494.85,22.06 1243.80,493.80,22.06 1244.85,492.05,22.06 1245.20,489.60,22.06"/>
    </edge>
    <edge id=":F2_13" function="internal">
        <lane id=":F2_13_0" index="0" speed="13.89" length="20.80" shape="1239.60,495.20,22.06 1260.40,495.20,22.06"/>
        <lane id=":F2_13_1" index="1" speed="13.89" length="20.80" shape="1239.60,498.40,22.06 1260.40,498.40,22.06"/>
    </edge>
    <edge id=":F2_15" function="internal">
        <lane id=":F2_15_0" index="0" speed="9.26" length="5.01" shape="1239.60,498.40,22.06 1244.56,499.11,22.06"/>
    </edge>
    <edge id=":F2_19" function="internal">
        <lane id=":F2_19_0" index="0" speed="9.26" length="14.34" shape="1244.56,499.11,22.06 1244.85,499.15,22.06 1248.60,501.40,22.06 1250.85,505.15,22.06 1251.60,510.40,22.06"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" speed="6.51" length="9.03" shape="1245.20,760.40,27.20 1244.85,757.95,27.20 1243.80,756.20,27.20 1242.05,755.15,27.20 1239.60,754.80,27.20"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" speed="13.89" length="20.80" shape="1245.20,760.40,27.20 1245.20,739.60,27.20"/>
        <lane id=":F3_1_1" index="1" speed="13.89" length="20.80" shape="1248.40,760.40,27.20 1248.40,739.60,27.20"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" speed="9.26" length="5.01" shape="1248.40,760.40,27.20 1249.11,755.44,27.20"/>
    </edge>
    <edge id=":F3_16" function="internal">
        <lane id=":F3_16_0" index="0" speed="9.26" length="14.34" shape="1249.11,755.44,27.20 1249.15,755.15,27.20 1251.40,751.40,27.20 1255.15,749.15,27.20 1260.40,748.40,27.20"/>
    </edge>
    <edge id=":F3_4" function="internal">
        <lane id=":F3_4_0" index="0" speed="6.51" length="9.03" shape="1260.40,754.80,27.20 1257.95,755.15,27.20 1256.20,756.20,27.20 1255.15,757.95,27.20 1254.80,760.40,27.20"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" speed="13.89" length="20.80" shape="1260.40,754.80,27.20 1239.60,754.80,27.20"/>
        <lane id=":F3_5_1" index="1" speed="13.89" length="20.80" shape="1260.40,751.60,27.20 1239.60,751.60,27.20"/>
    </edge>
    <edge id=":F3_7" function="internal">
        <lane id=":F3_7_0" index="0" speed="9.26" length="5.01" shape="1260.40,751.60,27.20 1255.44,750.89,27.20"/>
    </edge>
    <edge id=":F3_17" function="internal">
        <lane id=":F3_17_0" index="0" speed="9.26" length="14.34" shape="1255.44,750.89,27.20 1255.15,750.85,27.20 1251.40,748.60,27.20 1249.15,744.85,27.20 1248.40,739.60,27.20"/>
    </edge>
    <edge id=":F3_8" function="internal">
        <lane id=":F3_8_0" index="0" speed="6.51" length="9.03" shape="1254.80,739.60,27.20 1255.15,742.05,27.20 1256.20,743.80,27.20 1257.95,744.85,27.20 1260.40,745.20,27.20"/>
    </edge>
    <edge id=":F3_9" function="internal">
        <lane id=":F3_9_0" index="0" speed="13.89" length="20.80" shape="1254.80,739.60,27.20 1254.80,760.40,27.20"/>
        <lane id=":F3_9_1" index="1" speed="13.89" length="20.80" shape="1251.60,739.60,27.20 1251.60,760.40,27.20"/>
    </edge>
    <edge id=":F3_11" function="internal">
        <lane id=":F3_11_0" index="0" speed="9.26" length="5.01" shape="1251.60,739.60,27.20 1250.89,744.56,27.20"/>
    </edge>
    <edge id=":F3_18" function="internal">
        <lane id=":F3_18_0" index="0" speed="9.26" length="14.34" shape="1250.89,744.56,27.20 1250.85,744.85,27.20 1248.60,748.60,27.20 1244.85,750.85,27.20 1239.60,751.60,27.20"/>
    </edge>
    <edge id=":F3_12" function="internal">
        <lane id=":F3_12_0" index="0" speed="6.51" length="9.03" shape="1239.60,745.20,27.20 1242.05,744.85,27.20 1243.80,743.80,27.20 1244.85,742.05,27.20 1245.20,739.60,27.20"/>
    </edge>
    <edge id=":F3_13" function="internal">
        <lane id=":F3_13_0" index="0" speed="13.89" length="20.80" shape="1239.60,745.20,27.20 1260.40,745.20,27.20"/>
        <lane id=":F3_13_1" index="1" speed="13.89" length="20.80" shape="1239.60,748.40,27.20 1260.40,748.40,27.20"/>
    </edge>
    <edge id=":F3_15" function="internal">
        <lane id=":F3_15_0" index="0" speed="9.26" length="5.01" shape="1239.60,748.40,27.20 1244.56,749.11,27.20"/>
    </edge>
    <edge id=":F3_19" function="internal">
        <lane id=":F3_19_0" index="0" speed="9.26" length="14.34" shape="1244.56,749.11,27.20 1244.85,749.15,27.20 1248.60,751.40,27.20 1250.85,755.15,27.20 1251.60,760.40,27.20"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" speed="6.51" length="9.03" shape="1245.20,1010.40,27.20 1244.85,1007.95,27.20 1243.80,1006.20,27.20 1242.05,1005.15,27.20 1239.60,1004.80,27.20"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" speed="13.89" length="20.80" shape="1245.20,1010.40,27.20 1245.20,989.60,27.20"/>
        <lane id=":F4_1_1" index="1" speed="13.89" length="20.80" shape="1248.40,1010.40,27.20 1248.40,989.60,27.20"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" speed="9.26" length="5.01" shape="1248.40,1010.40,27.20 1249.11,1005.44,27.20"/>
    </edge>
    <edge id=":F4_16" function="internal">
        <lane id=":F4_16_0" index="0" speed="9.26" length="14.34" shape="1249.11,1005.44,27.20 1249.15,1005.15,27.20 1251.40,1001.40,27.20 1255.15,999.15,27.20 1260.40,998.40,27.20"/>
    </edge>
    <edge id=":F4_4" function="internal">
        <lane id=":F4_4_0" index="0" speed="6.51" length="9.03" shape="1260.40,1004.80,27.20 1257.95,1005.15,27.20 1256.20,1006.20,27.20 1255.15,1007.95,27.20 1254.80,1010.40,27.20"/>
    </edge>
    <edge id=":F4_5" function="internal">
        <lane id=":F4_5_0" index="0" speed="13.89" length="20.80" shape="1260.40,1004.80,27.20 1239.60,1004.80,27.20"/>
        <lane id=":F4_5_1" index="1" speed="13.89" length="20.80" shape="1260.40,1001.60,27.20 1239.60,1001.60,27.20"/>
    </edge>
    <edge id=":F4_7" function="internal">
        <lane id=":F4_7_0" index="0" speed="9.26" length="5.01" shape="1260.40,1001.60,27.20 1255.44,1000.89,27.20"/>
    </edge>
    <edge id=":F4_17" function="internal">
        <lane id=":F4_17_0" index="0" speed="9.26" length="14.34" shape="1255.44,1000.89,27.20 1255.15,1000.85,27.20 1251.40,998.60,27.20 1249.15,994.85,27.20 1248.40,989.60,27.20"/>
    </edge>
    <edge id=":F4_8" function="internal">
        <lane id=":F4_8_0" index="0" speed="6.51" length="9.03" shape="1254.80,989.60,27.20 1255.15,992.05,27.20 1256.20,993.80,27.20 1257.95,994.85,27.20 1260.40,995.20,27.20"/>
    </edge>
    <edge id=":F4_9" function="internal">
        <lane id=":F4_9_0" index="0" speed="13.89" length="20.80" shape="1254.80,989.60,27.20 1254.80,1010.40,27.20"/>
        <lane id=":F4_9_1" index="1" speed="13.89" length="20.80" shape="1251.60,989.60,27.20 1251.60,1010.40,27.20"/>
    </edge>
    <edge id=":F4_11" function="internal">
        <lane id=":F4_11_0" index="0" speed="9.26" length="5.01" shape="1251.60,989.60,27.20 1250.89,994.56,27.20"/>
    </edge>
    <edge id=":F4_18" function="internal">
        <lane id=":F4_18_0" index="0" speed="9.26" length="14.34" shape="1250.89,994.56,27.20 1250.85,994.85,27.20 1248.60,998.60,27.20 1244.85,1000.85,27.20 1239.60,1001.60,27.20"/>
    </edge>
    <edge id=":F4_12" function="internal">
        <lane id=":F4_12_0" index="0" speed="6.51" length="9.03" shape="1239.60,995.20,27.20 1242.05,994.85,27.20 1243.80,993.80,27.20 1244.85,992.05,27.20 1245.20,989.60,27.20"/>
    </edge>
    <edge id=":F4_13" function="internal">
        <lane id=":F4_13_0" index="0" speed="13.89" length="20.80" shape="1239.60,995.20,27.20 1260.40,995.20,27.20"/>
        <lane id=":F4_13_1" index="1" speed="13.89" length="20.80" shape="1239.60,998.40,27.20 1260.40,998.40,27.20"/>
    </edge>
    <edge id=":F4_15" function="internal">
        <lane id=":F4_15_0" index="0" speed="9.26" length="5.01" shape="1239.60,998.40,27.20 1244.56,999.11,27.20"/>
    </edge>
    <edge id=":F4_19" function="internal">
        <lane id=":F4_19_0" index="0" speed="9.26" length="14.34" shape="1244.56,999.11,27.20 1244.85,999.15,27.20 1248.60,1001.40,27.20 1250.85,1005.15,27.20 1251.60,1010.40,27.20"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" speed="6.51" length="9.03" shape="1245.20,1260.40,22.06 1244.85,1257.95,22.06 1243.80,1256.20,22.06 1242.05,1255.15,22.06 1239.60,1254.80,22.06"/>
    </edge>
    <edge id=":F5_1" function="internal">
        <lane id=":F5_1_0" index="0" speed="13.89" length="20.80" shape="1245.20,1260.40,22.06 1245.20,1239.60,22.06"/>
        <lane id=":F5_1_1" index="1" speed="13.89" length="20.80" shape="1248.40,1260.40,22.06 1248.40,1239.60,22.06"/>
    </edge>
    <edge id=":F5_3" function="internal">
        <lane id=":F5_3_0" index="0" speed="9.26" length="5.01" shape="1248.40,1260.40,22.06 1249.11,1255.44,22.06"/>
    </edge>
    <edge id=":F5_16" function="internal">
        <lane id=":F5_16_0" index="0" speed="9.26" length="14.34" shape="1249.11,1255.44,22.06 1249.15,1255.15,22.06 1251.40,1251.40,22.06 1255.15,1249.15,22.06 1260.40,1248.40,22.06"/>
    </edge>
    <edge id=":F5_4" function="internal">
        <lane id=":F5_4_0" index="0" speed="6.51" length="9.03" shape="1260.40,1254.80,22.06 1257.95,1255.15,22.06 1256.20,1256.20,22.06 1255.15,1257.95,22.06 1254.80,1260.40,22.06"/>
    </edge>
    <edge id=":F5_5" function="internal">
        <lane id=":F5_5_0" index="0" speed="13.89" length="20.80" shape="1260.40,1254.80,22.06 1239.60,1254.80,22.06"/>
        <lane id=":F5_5_1" index="1" speed="13.89" length="20.80" shape="1260.40,1251.60,22.06 1239.60,1251.60,22.06"/>
    </edge>
    <edge id=":F5_7" function="internal">
        <lane id=":F5_7_0" index="0" speed="9.26" length="5.01" shape="1260.40,1251.60,22.06 1255.44,1250.89,22.06"/>
    </edge>
    <edge id=":F5_17" function="internal">
        <lane id=":F5_17_0" index="0" speed="9.26" length="14.34" shape="1255.44,1250.89,22.06 1255.15,1250.85,22.06 1251.40,1248.60,22.06 1249.15,1244.85,22.06 1248.40,1239.60,22.06"/>
    </edge>
    <edge id=":F5_8" function="internal">
        <lane id=":F5_8_0" index="0" speed="6.51" length="9.03" shape="1254.80,1239.60,22.06 1255.15,1242.05,22.06 1256.20,1243.80,22.06 1257.95,1244.85,22.06 1260.40,1245.20,22.06"/>
    </edge>
    <edge id=":F5_9" function="internal">
        <lane id=":F5_9_0" index="0" speed="13.89" length="20.80" shape="1254.80,1239.60,22.06 1254.80,1260.40,22.06"/>
        <lane id=":F5_9_1" index="1" speed="13.89" length="20.80" shape="1251.60,1239.60,22.06 1251.60,1260.40,22.06"/>
    </edge>
    <edge id=":F5_11" function="internal">
        <lane id=":F5_11_0" index="0" speed="9.26" length="5.01" shape="1251.60,1239.60,22.06 1250.89,1244.56,22.06"/>
    </edge>
    <edge id=":F5_18" function="internal">
        <lane id=":F5_18_0" index="0" speed="9.26" length="14.34" shape="1250.89,1244.56,22.06 1250.85,1244.85,22.06 1248.60,1248.60,22.06 1244.85,1250.85,22.06 1239.60,1251.60,22.06"/>
    </edge>
    <edge id=":F5_12" function="internal">
        <lane id=":F5_12_0" index="0" speed="6.51" length="9.03" shape="1239.60,1245.20,22.06 1242.05,1244.85,22.06 1243.80,1243.80,22.06 1244.85,1242.05,22.06 1245.20,1239.60,22.06"/>
    </edge>
    <edge id=":F5_13" function="internal">
        <lane id=":F5_13_0" index="0" speed="13.89" length="20.80" shape="1239.60,1245.20,22.06 1260.40,1245.20,22.06"/>
        <lane id=":F5_13_1" index="1" speed="13.89" length="20.80" shape="1239.60,1248.40,22.06 1260.40,1248.40,22.06"/>
    </edge>
    <edge id=":F5_15" function="internal">
        <lane id=":F5_15_0" index="0" speed="9.26" length="5.01" shape="1239.60,1248.40,22.06 1244.56,1249.11,22.06"/>
    </edge>
    <edge id=":F5_19" function="internal">
        <lane id=":F5_19_0" index="0" speed="9.26" length="14.34" shape="1244.56,1249.11,22.06 1244.85,1249.15,22.06 1248.60,1251.40,22.06 1250.85,1255.15,22.06 1251.60,1260.40,22.06"/>
    </edge>
    <edge id=":F6_0" function="internal">
        <lane id=":F6_0_0" index="0" speed="6.51" length="9.03" shape="1245.20,1510.40,14.13 1244.85,1507.95,14.13 1243.80,1506.20,14.13 1242.05,1505.15,14.13 1239.60,1504.80,14.13"/>
    </edge>
    <edge id=":F6_1" function="internal">
        <lane id=":F6_1_0" index="0" speed="13.89" length="20.80" shape="1245.20,1510.40,14.13 1245.20,1489.60,14.13"/>
        <lane id=":F6_1_1" index="1" speed="13.89" length="20.80" shape="1248.40,1510.40,14.13 1248.40,1489.60,14.13"/>
    </edge>
    <edge id=":F6_3" function="internal">
        <lane id=":F6_3_0" index="0" speed="9.26" length="5.01" shape="1248.40,1510.40,14.13 1249.11,1505.44,14.13"/>
    </edge>
    <edge id=":F6_16" function="internal">
        <lane id=":F6_16_0" index="0" speed="9.26" length="14.34" shape="1249.11,1505.44,14.13 1249.15,1505.15,14.13 1251.40,1501.40,14.13 1255.15,1499.15,14.13 1260.40,1498.40,14.13"/>
    </edge>
    <edge id=":F6_4" function="internal">
        <lane id=":F6_4_0" index="0" speed="6.51" length="9.03" shape="1260.40,1504.80,14.13 1257.95,1505.15,14.13 1256.20,1506.20,14.13 1255.15,1507.95,14.13 1254.80,1510.40,14.13"/>
    </edge>
    <edge id=":F6_5" function="internal">
        <lane id=":F6_5_0" index="0" speed="13.89" length="20.80" shape="1260.40,1504.80,14.13 1239.60,1504.80,14.13"/>
        <lane id=":F6_5_1" index="1" speed="13.89" length="20.80" shape="1260.40,1501.60,14.13 1239.60,1501.60,14.13"/>
    </edge>
    <edge id=":F6_7" function="internal">
        <lane id=":F6_7_0" index="0" speed="9.26" length="5.01" shape="1260.40,1501.60,14.13 1255.44,1500.89,14.13"/>
    </edge>
    <edge id=":F6_17" function="internal">
        <lane id=":F6_17_0" index="0" speed="9.26" length="14.34" shape="1255.44,1500.89,14.13 1255.15,1500.85,14.13 1251.40,1498.60,14.13 1249.15,1494.85,14.13 1248.40,1489.60,14.13"/>
    </edge>
    <edge id=":F6_8" function="internal">
        <lane id=":F6_8_0" index="0" speed="6.51" length="9.03" shape="1254.80,1489.60,14.13 1255.15,1492.05,14.13 1256.20,1493.80,14.13 1257.95,1494.85,14.13 1260.40,1495.20,14.13"/>
    </edge>
    <edge id=":F6_9" function="internal">
        <lane id=":F6_9_0" index="0" speed="13.89" length="20.80" shape="1254.80,1489.60,14.13 1254.80,1510.40,14.13"/>
        <lane id=":F6_9_1" index="1" speed="13.89" length="20.80" shape="1251.60,1489.60,14.13 1251.60,1510.40,14.13"/>
    </edge>
    <edge id=":F6_11" function="internal">
        <lane id=":F6_11_0" index="0" speed="9.26" length="5.01" shape="1251.60,1489.60,14.13 1250.89,1494.56,14.13"/>
    </edge>
    <edge id=":F6_18" function="internal">
        <lane id=":F6_18_0" index="0" speed="9.26" length="14.34" shape="1250.89,1494.56,14.13 1250.85,1494.85,14.13 1248.60,1498.60,14.13 1244.85,1500.85,14.13 1239.60,1501.60,14.13"/>
    </edge>
    <edge id=":F6_12" function="internal">
        <lane id=":F6_12_0" index="0" speed="6.51" length="9.03" shape="1239.60,1495.20,14.13 1242.05,1494.85,14.13 1243.80,1493.80,14.13 1244.85,1492.05,14.13 1245.20,1489.60,14.13"/>
    </edge>
    <edge id=":F6_13" function="internal">
        <lane id=":F6_13_0" index="0" speed="13.89" length="20.80" shape="1239.60,1495.20,14.13 1260.40,1495.20,14.13"/>
        <lane id=":F6_13_1" index="1" speed="13.89" length="20.80" shape="1239.60,1498.40,14.13 1260.40,1498.40,14.13"/>
    </edge>
    <edge id=":F6_15" function="internal">
        <lane id=":F6_15_0" index="0" speed="9.26" length="5.01" shape="1239.60,1498.40,14.13 1244.56,1499.11,14.13"/>
    </edge>
    <edge id=":F6_19" function="internal">
        <lane id=":F6_19_0" index="0" speed="9.26" length="14.34" shape="1244.56,1499.11,14.13 1244.85,1499.15,14.13 1248.60,1501.40,14.13 1250.85,1505.15,14.13 1251.60,1510.40,14.13"/>
    </edge>
    <edge id=":F7_0" function="internal">
        <lane id=":F7_0_0" index="0" speed="13.89" length="20.80" shape="1260.40,1754.80,6.36 1239.60,1754.80,6.36"/>
        <lane id=":F7_0_1" index="1" speed="13.89" length="20.80" shape="1260.40,1751.60,6.36 1239.60,1751.60,6.36"/>
    </edge>
    <edge id=":F7_2" function="internal">
        <lane id=":F7_2_0" index="0" speed="9.26" length="5.01" shape="1260.40,1751.60,6.36 1255.44,1750.89,6.36"/>
    </edge>
    <edge id=":F7_9" function="internal">
        <lane id=":F7_9_0" index="0" speed="9.26" length="14.34" shape="1255.44,1750.89,6.36 1255.15,1750.85,6.36 1251.40,1748.60,6.36 1249.15,1744.85,6.36 1248.40,1739.60,6.36"/>
    </edge>
    <edge id=":F7_3" function="internal">
        <lane id=":F7_3_0" index="0" speed="6.51" length="9.03" shape="1254.80,1739.60,6.36 1255.15,1742.05,6.36 1256.20,1743.80,6.36 1257.95,1744.85,6.36 1260.40,1745.20,6.36"/>
        <lane id=":F7_3_1" index="1" speed="8.00" length="14.19" shape="1251.60,1739.60,6.36 1252.15,1743.45,6.36 1253.80,1746.20,6.36 1256.55,1747.85,6.36 1260.40,1748.40,6.36"/>
    </edge>
    <edge id=":F7_5" function="internal">
        <lane id=":F7_5_0" index="0" speed="9.26" length="19.35" shape="1251.60,1739.60,6.36 1250.85,1744.85,6.36 1248.60,1748.60,6.36 1244.85,1750.85,6.36 1239.60,1751.60,6.36"/>
    </edge>
    <edge id=":F7_6" function="internal">
        <lane id=":F7_6_0" index="0" speed="6.51" length="9.03" shape="1239.60,1745.20,6.36 1242.05,1744.85,6.36 1243.80,1743.80,6.36 1244.85,1742.05,6.36 1245.20,1739.60,6.36"/>
    </edge>
    <edge id=":F7_7" function="internal">
        <lane id=":F7_7_0" index="0" speed="13.89" length="20.80" shape="1239.60,1745.20,6.36 1260.40,1745.20,6.36"/>
        <lane id=":F7_7_1" index="1" speed="13.89" length="20.80" shape="1239.60,1748.40,6.36 1260.40,1748.40,6.36"/>
    </edge>
    <edge id=":G0_0" function="internal">
        <lane id=":G0_0_0" index="0" speed="6.51" length="9.03" shape="1495.20,10.40,-2.90 1494.85,7.95,-2.90 1493.80,6.20,-2.90 1492.05,5.15,-2.90 1489.60,4.80,-2.90"/>
        <lane id=":G0_0_1" index="1" speed="8.00" length="14.19" shape="1498.40,10.40,-2.90 1497.85,6.55,-2.90 1496.20,3.80,-2.90 1493.45,2.15,-2.90 1489.60,1.60,-2.90"/>
    </edge>
    <edge id=":G0_2" function="internal">
        <lane id=":G0_2_0" index="0" speed="9.26" length="19.35" shape="1498.40,10.40,-2.90 1499.15,5.15,-2.94 1501.40,1.40,-2.98 1505.15,-0.85,-3.02 1510.40,-1.60,-3.06"/>
    </edge>
    <edge id=":G0_3" function="internal">
        <lane id=":G0_3_0" index="0" speed="6.51" length="9.03" shape="1510.40,4.80,-3.06 1507.95,5.15,-3.02 1506.20,6.20,-2.98 1505.15,7.95,-2.94 1504.80,10.40,-2.90"/>
    </edge>
    <edge id=":G0_4" function="internal">
        <lane id=":G0_4_0" index="0" speed="13.89" length="20.80" shape="1510.40,4.80,-3.06 1489.60,4.80,-2.90"/>
        <lane id=":G0_4_1" index="1" speed="13.89" length="20.80" shape="1510.40,1.60,-3.06 1489.60,1.60,-2.90"/>
    </edge>
    <edge id=":G0_6" function="internal">
        <lane id=":G0_6_0" index="0" speed="13.89" length="20.80" shape="1489.60,-4.80,-2.90 1510.40,-4.80,-3.06"/>
        <lane id=":G0_6_1" index="1" speed="13.89" length="20.80" shape="1489.60,-1.60,-2.90 1510.40,-1.60,-3.06"/>
    </edge>
    <edge id=":G0_8" function="internal">
        <lane id=":G0_8_0" index="0" speed="9.26" length="5.01" shape="1489.60,-1.60,-2.90 1494.56,-0.89,-2.90"/>
    </edge>
    <edge id=":G0_9" function="internal">
        <lane id=":G0_9_0" index="0" speed="9.26" length="14.34" shape="1494.56,-0.89,-2.90 1494.85,-0.85,-2.90 1498.60,1.40,-2.90 1500.85,5.15,-2.90 1501.60,10.40,-2.90"/>
    </edge>
    <edge id=":G1_0" function="internal">
        <lane id=":G1_0_0" index="0" speed="6.51" length="9.03" shape="1495.20,260.40,2.59 1494.85,257.95,2.59 1493.80,256.20,2.59 1492.05,255.15,2.59 1489.60,254.80,2.59"/>
    </edge>
    <edge id=":G1_1" function="internal">
        <lane id=":G1_1_0" index="0" speed="13.89" length="20.80" shape="1495.20,260.40,2.59 1495.20,239.60,2.59"/>
        <lane id=":G1_1_1" index="1" speed="13.89" length="20.80" shape="1498.40,260.40,2.59 1498.40,239.60,2.59"/>
    </edge>
    <edge id=":G1_3" function="internal">
        <lane id=":G1_3_0" index="0" speed="9.26" length="5.01" shape="1498.40,260.40,2.59 1499.11,255.44,2.59"/>
    </edge>
    <edge id=":G1_16" function="internal">
        <lane id=":G1_16_0" index="0" speed="9.26" length="14.34" shape="1499.11,255.44,2.59 1499.15,255.15,2.59 1501.40,251.40,2.59 1505.15,249.15,2.59 1510.40,248.40,2.59"/>
    </edge>
    <edge id=":G1_4" function="internal">
        <lane id=":G1_4_0" index="0" speed="6.51" length="9.03" shape="1510.40,254.80,2.59 1507.95,255.15,2.59 1506.20,256.20,2.59 1505.15,257.95,2.59 1504.80,260.40,2.59"/>
    </edge>
    <edge id=":G1_5" function="internal">
        <lane id=":G1_5_0" index="0" speed="13.89" length="20.80" shape="1510.40,254.80,2.59 1489.60,254.80,2.59"/>
        <lane id=":G1_5_1" index="1" speed="13.89" length="20.80" shape="1510.40,251.60,2.59 1489.60,251.60,2.59"/>
    </edge>
    <edge id=":G1_7" function="internal">
        <lane id=":G1_7_0" index="0" speed="9.26" length="5.01" shape="1510.40,251.60,2.59 1505.44,250.89,2.59"/>
    </edge>
    <edge id=":G1_17" function="internal">
        <lane id=":G1_17_0" index="0" speed="9.26" length="14.34" shape="1505.44,250.89,2.59 1505.15,250.85,2.59 1501.40,248.60,2.59 1499.15,244.85,2.59 1498.40,239.60,2.59"/>
    </edge>
    <edge id=":G1_8" function="internal">
        <lane id=":G1_8_0" index="0" speed="6.51" length="9.03" shape="1504.80,239.60,2.59 1505.15,242.05,2.59 1506.20,243.80,2.59 1507.95,244.85,2.59 1510.40,245.20,2.59"/>
    </edge>
    <edge id=":G1_9" function="internal">
        <lane id=":G1_9_0" index="0" speed="13.89" length="20.80" shape="1504.80,239.60,2.59 1504.80,260.40,2.59"/>
        <lane id=":G1_9_1" index="1" speed="13.89" length="20.80" shape="1501.60,239.60,2.59 1501.60,260.40,2.59"/>
    </edge>
    <edge id=":G1_11" function="internal">
        <lane id=":G1_11_0" index="0" speed="9.26" length="5.01" shape="1501.60,239.60,2.59 1500.89,244.56,2.59"/>
    </edge>
    <edge id=":G1_18" function="internal">
        <lane id=":G1_18_0" index="0" speed="9.26" length="14.34" shape="1500.89,244.56,2.59 1500.85,244.85,2.59 1498.60,248.60,2.59 1494.85,250.85,2.59 1489.60,251.60,2.59"/>
    </edge>
    <edge id=":G1_12" function="internal">
        <lane id=":G1_12_0" index="0" speed="6.51" length="9.03" shape="1489.60,245.20,2.59 1492.05,244.85,2.59 1493.80,243.80,2.59 1494.85,242.05,2.59 1495.20,239.60,2.59"/>
    </edge>
    <edge id=":G1_13" function="internal">
        <lane id=":G1_13_0" index="0" speed="13.89" length="20.80" shape="1489.60,245.20,2.59 1510.40,245.20,2.59"/>
        <lane id=":G1_13_1" index="1" speed="13.89" length="20.80" shape="1489.60,248.40,2.59 1510.40,248.40,2.59"/>
    </edge>
    <edge id=":G1_15" function="internal">
        <lane id=":G1_15_0" index="0" speed="9.26" length="5.01" shape="1489.60,248.40,2.59 1494.56,249.11,2.59"/>
    </edge>
    <edge id=":G1_19" function="internal">
        <lane id=":G1_19_0" index="0" speed="9.26" length="14.34" shape="1494.56,249.11,2.59 1494.85,249.15,2.59 1498.60,251.40,2.59 1500.85,255.15,2.59 1501.60,260.40,2.59"/>
    </edge>
    <edge id=":G2_0" function="internal">
        <lane id=":G2_0_0" index="0" speed="6.51" length="9.03" shape="1495.20,510.40,8.35 1494.85,507.95,8.31 1493.80,506.20,8.28 1492.05,505.15,8.24 1489.60,504.80,8.20"/>
    </edge>
    <edge id=":G2_1" function="internal">
        <lane id=":G2_1_0" index="0" speed="13.89" length="20.80" shape="1495.20,510.40,8.35 1495.20,489.60,8.20"/>
        <lane id=":G2_1_1" index="1" speed="13.89" length="20.80" shape="1498.40,510.40,8.35 1498.40,489.60,8.20"/>
    </edge>
    <edge id=":G2_3" function="internal">
        <lane id=":G2_3_0" index="0" speed="9.26" length="5.01" shape="1498.40,510.40,8.35 1499.11,505.44,8.31"/>
    </edge>
    <edge id=":G2_16" function="internal">
        <lane id=":G2_16_0" index="0" speed="9.26" length="14.34" shape="1499.11,505.44,8.31 1499.15,505.15,8.31 1501.40,501.40,8.28 1505.15,499.15,8.24 1510.40,498.40,8.20"/>
    </edge>
    <edge id=":G2_4" function="internal">
        <lane id=":G2_4_0" index="0" speed="6.51" length="9.03" shape="1510.40,504.80,8.20 1507.95,505.15,8.24 1506.20,506.20,8.28 1505.15,507.95,8.31 1504.80,510.40,8.35"/>
    </edge>
    <edge id=":G2_5" function="internal">
        <lane id=":G2_5_0" index="0" speed="13.89" length="20.80" shape="1510.40,504.80,8.20 1489.60,504.80,8.20"/>
        <lane id=":G2_5_1" index="1" speed="13.89" length="20.80" shape="1510.40,501.60,8.20 1489.60,501.60,8.20"/>
    </edge>
    <edge id=":G2_7" function="internal">
        <lane id=":G2_7_0" index="0" speed="9.26" length="5.01" shape="1510.40,501.60,8.20 1505.44,500.89,8.20"/>
    </edge>
    <edge id=":G2_17" function="internal">
        <lane id=":G2_17_0" index="0" speed="9.26" length="14.34" shape="1505.44,500.89,8.20 1505.15,500.85,8.20 1501.40,498.60,8.20 1499.15,494.85,8.20 1498.40,489.60,8.20"/>
    </edge>
    <edge id=":G2_8" function="internal">
        <lane id=":G2_8_0" index="0" speed="6.51" length="9.03" shape="1504.80,489.60,8.20 1505.15,492.05,8.20 1506.20,493.80,8.20 1507.95,494.85,8.20 1510.40,495.20,8.20"/>
    </edge>
    <edge id=":G2_9" function="internal">
        <lane id=":G2_9_0" index="0" speed="13.89" length="20.80" shape="1504.80,489.60,8.20 1504.80,510.40,8.35"/>
        <lane id=":G2_9_1" index="1" speed="13.89" length="20.80" shape="1501.60,489.60,8.20 1501.60,510.40,8.35"/>
    </edge>
    <edge id=":G2_11" function="internal">
        <lane id=":G2_11_0" index="0" speed="9.26" length="5.01" shape="1501.60,489.60,8.20 1500.89,494.56,8.20"/>
    </edge>
    <edge id=":G2_18" function="internal">
        <lane id=":G2_18_0" index="0" speed="9.26" length="14.34" shape="1500.89,494.56,8.20 1500.85,494.85,8.20 1498.60,498.60,8.20 1494.85,500.85,8.20 1489.60,501.60,8.20"/>
    </edge>
    <edge id=":G2_12" function="internal">
        <lane id=":G2_12_0" index="0" speed="6.51" length="9.03" shape="1489.60,495.20,8.20 1492.05,494.85,8.20 1493.80,493.80,8.20 1494.85,492.05,8.20 1495.20,489.60,8.20"/>
    </edge>
    <edge id=":G2_13" function="internal">
        <lane id=":G2_13_0" index="0" speed="13.89" length="20.80" shape="1489.60,495.20,8.20 1510.40,495.20,8.20"/>
        <lane id=":G2_13_1" index="1" speed="13.89" length="20.80" shape="1489.60,498.40,8.20 1510.40,498.40,8.20"/>
    </edge>
    <edge id=":G2_15" function="internal">
        <lane id=":G2_15_0" index="0" speed="9.26" length="5.01" shape="1489.60,498.40,8.20 1494.56,499.11,8.24"/>
    </edge>
    <edge id=":G2_19" function="internal">
        <lane id=":G2_19_0" index="0" speed="9.26" length="14.34" shape="1494.56,499.11,8.24 1494.85,499.15,8.24 1498.60,501.40,8.28 1500.85,505.15,8.31 1501.60,510.40,8.35"/>
    </edge>
    <edge id=":G3_0" function="internal">
        <lane id=":G3_0_0" index="0" speed="6.51" length="9.03" shape="1495.20,760.40,11.83 1494.85,757.95,11.83 1493.80,756.20,11.83 1492.05,755.15,11.83 1489.60,754.80,11.83"/>
    </edge>
    <edge id=":G3_1" function="internal">
        <lane id=":G3_1_0" index="0" speed="13.89" length="20.80" shape="1495.20,760.40,11.83 1495.20,739.60,11.68"/>
        <lane id=":G3_1_1" index="1" speed="13.89" length="20.80" shape="1498.40,760.40,11.83 1498.40,739.60,11.68"/>
    </edge>
    <edge id=":G3_3" function="internal">
        <lane id=":G3_3_0" index="0" speed="9.26" length="5.01" shape="1498.40,760.40,11.83 1499.11,755.44,11.83"/>
    </edge>
    <edge id=":G3_16" function="internal">
        <lane id=":G3_16_0" index="0" speed="9.26" length="14.34" shape="1499.11,755.44,11.83 1499.15,755.15,11.83 1501.40,751.40,11.83 1505.15,749.15,11.83 1510.40,748.40,11.83"/>
    </edge>
    <edge id=":G3_4" function="internal">
        <lane id=":G3_4_0" index="0" speed="6.51" length="9.03" shape="1510.40,754.80,11.83 1507.95,755.15,11.83 1506.20,756.20,11.83 1505.15,757.95,11.83 1504.80,760.40,11.83"/>
    </edge>
    <edge id=":G3_5" function="internal">
        <lane id=":G3_5_0" index="0" speed="13.89" length="20.80" shape="1510.40,754.80,11.83 1489.60,754.80,11.83"/>
        <lane id=":G3_5_1" index="1" speed="13.89" length="20.80" shape="1510.40,751.60,11.83 1489.60,751.60,11.83"/>
    </edge>
    <edge id=":G3_7" function="internal">
        <lane id=":G3_7_0" index="0" speed="9.26" length="5.01" shape="1510.40,751.60,11.83 1505.44,750.89,11.79"/>
    </edge>
    <edge id=":G3_17" function="internal">
        <lane id=":G3_17_0" index="0" speed="9.26" length="14.34" shape="1505.44,750.89,11.79 1505.15,750.85,11.79 1501.40,748.60,11.75 1499.15,744.85,11.72 1498.40,739.60,11.68"/>
    </edge>
    <edge id=":G3_8" function="internal">
        <lane id=":G3_8_0" index="0" speed="6.51" length="9.03" shape="1504.80,739.60,11.68 1505.15,742.05,11.72 1506.20,743.80,11.75 1507.95,744.85,11.79 1510.40,745.20,11.83"/>
    </edge>
    <edge id=":G3_9" function="internal">
        <lane id=":G3_9_0" index="0" speed="13.89" length="20.80" shape="1504.80,739.60,11.68 1504.80,760.40,11.83"/>
        <lane id=":G3_9_1" index="1" speed="13.89" length="20.80" shape="1501.60,739.60,11.68 1501.60,760.40,11.83"/>
    </edge>
    <edge id=":G3_11" function="internal">
        <lane id=":G3_11_0" index="0" speed="9.26" length="5.01" shape="1501.60,739.60,11.68 1500.89,744.56,11.72"/>
    </edge>
    <edge id=":G3_18" function="internal">
        <lane id=":G3_18_0" index="0" speed="9.26" length="14.34" shape="1500.89,744.56,11.72 1500.85,744.85,11.72 1498.60,748.60,11.75 1494.85,750.85,11.79 1489.60,751.60,11.83"/>
    </edge>
    <edge id=":G3_12" function="internal">
        <lane id=":G3_12_0" index="0" speed="6.51" length="9.03" shape="1489.60,745.20,11.83 1492.05,744.85,11.79 1493.80,743.80,11.75 1494.85,742.05,11.72 1495.20,739.60,11.68"/>
    </edge>
    <edge id=":G3_13" function="internal">
        <lane id=":G3_13_0" index="0" speed="13.89" length="20.80" shape="1489.60,745.20,11.83 1510.40,745.20,11.83"/>
        <lane id=":G3_13_1" index="1" speed="13.89" length="20.80" shape="1489.60,748.40,11.83 1510.40,748.40,11.83"/>
    </edge>
    <edge id=":G3_15" function="internal">
        <lane id=":G3_15_0" index="0" speed="9.26" length="5.01" shape="1489.60,748.40,11.83 1494.56,749.11,11.83"/>
    </edge>
    <edge id=":G3_19" function="internal">
        <lane id=":G3_19_0" index="0" speed="9.26" length="14.34" shape="1494.56,749.11,11.83 1494.85,749.15,11.83 1498.60,751.40,11.83 1500.85,755.15,11.83 1501.60,760.40,11.83"/>
    </edge>
    <edge id=":G4_0" function="internal">
        <lane id=":G4_0_0" index="0" speed="6.51" length="9.03" shape="1495.20,1010.40,11.68 1494.85,1007.95,11.72 1493.80,1006.20,11.75 1492.05,1005.15,11.79 1489.60,1004.80,11.83"/>
    </edge>
    <edge id=":G4_1" function="internal">
        <lane id=":G4_1_0" index="0" speed="13.89" length="20.80" shape="1495.20,1010.40,11.68 1495.20,989.60,11.83"/>
        <lane id=":G4_1_1" index="1" speed="13.89" length="20.80" shape="1498.40,1010.40,11.68 1498.40,989.60,11.83"/>
    </edge>
    <edge id=":G4_3" function="internal">
        <lane id=":G4_3_0" index="0" speed="9.26" length="5.01" shape="1498.40,1010.40,11.68 1499.11,1005.44,11.72"/>
    </edge>
    <edge id=":G4_16" function="internal">
        <lane id=":G4_16_0" index="0" speed="9.26" length="14.34" shape="1499.11,1005.44,11.72 1499.15,1005.15,11.72 1501.40,1001.40,11.75 1505.15,999.15,11.79 1510.40,998.40,11.83"/>
    </edge>
    <edge id=":G4_4" function="internal">
        <lane id=":G4_4_0" index="0" speed="6.51" length="9.03" shape="1510.40,1004.80,11.83 1507.95,1005.15,11.79 1506.20,1006.20,11.75 1505.15,1007.95,11.72 1504.80,1010.40,11.68"/>
    </edge>
    <edge id=":G4_5" function="internal">
        <lane id=":G4_5_0" index="0" speed="13.89" length="20.80" shape="1510.40,1004.80,11.83 1489.60,1004.80,11.83"/>
        <lane id=":G4_5_1" index="1" speed="13.89" length="20.80" shape="1510.40,1001.60,11.83 1489.60,1001.60,11.83"/>
    </edge>
    <edge id=":G4_7" function="internal">
        <lane id=":G4_7_0" index="0" speed="9.26" length="5.01" shape="1510.40,1001.60,11.83 1505.44,1000.89,11.83"/>
    </edge>
    <edge id=":G4_17" function="internal">
        <lane id=":G4_17_0" index="0" speed="9.26" length="14.34" shape="1505.44,1000.89,11.83 1505.15,1000.85,11.83 1501.40,998.60,11.83 1499.15,994.85,11.83 1498.40,989.60,11.83"/>
    </edge>
    <edge id=":G4_8" function="internal">
        <lane id=":G4_8_0" index="0" speed="6.51" length="9.03" shape="1504.80,989.60,11.83 1505.15,992.05,11.83 1506.20,993.80,11.83 1507.95,994.85,11.83 1510.40,995.20,11.83"/>
    </edge>
    <edge id=":G4_9" function="internal">
        <lane id=":G4_9_0" index="0" speed="13.89" length="20.80" shape="1504.80,989.60,11.83 1504.80,1010.40,11.68"/>
        <lane id=":G4_9_1" index="1" speed="13.89" length="20.80" shape="1501.60,989.60,11.83 1501.60,1010.40,11.68"/>
    </edge>
    <edge id=":G4_11" function="internal">
        <lane id=":G4_11_0" index="0" speed="9.26" length="5.01" shape="1501.60,989.60,11.83 1500.89,994.56,11.83"/>
    </edge>
    <edge id=":G4_18" function="internal">
        <lane id=":G4_18_0" index="0" speed="9.26" length="14.34" shape="1500.89,994.56,11.83 1500.85,994.85,11.83 1498.60,998.60,11.83 1494.85,1000.85,11.83 1489.60,1001.60,11.83"/>
    </edge>
    <edge id=":G4_12" function="internal">
        <lane id=":G4_12_0" index="0" speed="6.51" length="9.03" shape="1489.60,995.20,11.83 1492.05,994.85,11.83 1493.80,993.80,11.83 1494.85,992.05,11.83 1495.20,989.60,11.83"/>
    </edge>
    <edge id=":G4_13" function="internal">
        <lane id=":G4_13_0" index="0" speed="13.89" length="20.80" shape="1489.60,995.20,11.83 1510.40,995.20,11.83"/>
        <lane id=":G4_13_1" index="1" speed="13.89" length="20.80" shape="1489.60,998.40,11.83 1510.40,998.40,11.83"/>
    </edge>
    <edge id=":G4_15" function="internal">
        <lane id=":G4_15_0" index="0" speed="9.26" length="5.01" shape="1489.60,998.40,11.83 1494.56,999.11,11.79"/>
    </edge>
    <edge id=":G4_19" function="internal">
        <lane id=":G4_19_0" index="0" speed="9.26" length="14.34" shape="1494.56,999.11,11.79 1494.85,999.15,11.79 1498.60,1001.40,11.75 1500.85,1005.15,11.72 1501.60,1010.40,11.68"/>
    </edge>
    <edge id=":G5_0" function="internal">
        <lane id=":G5_0_0" index="0" speed="6.51" length="9.03" shape="1495.20,1260.40,8.20 1494.85,1257.95,8.20 1493.80,1256.20,8.20 1492.05,1255.15,8.20 1489.60,1254.80,8.20"/>
    </edge>
    <edge id=":G5_1" function="internal">
        <lane id=":G5_1_0" index="0" speed="13.89" length="20.80" shape="1495.20,1260.40,8.20 1495.20,1239.60,8.35"/>
        <lane id=":G5_1_1" index="1" speed="13.89" length="20.80" shape="1498.40,1260.40,8.20 1498.40,1239.60,8.35"/>
    </edge>
    <edge id=":G5_3" function="internal">
        <lane id=":G5_3_0" index="0" speed="9.26" length="5.01" shape="1498.40,1260.40,8.20 1499.11,1255.44,8.20"/>
    </edge>
    <edge id=":G5_16" function="internal">
        <lane id=":G5_16_0" index="0" speed="9.26" length="14.34" shape="1499.11,1255.44,8.20 1499.15,1255.15,8.20 1501.40,1251.40,8.20 1505.15,1249.15,8.20 1510.40,1248.40,8.20"/>
    </edge>
    <edge id=":G5_4" function="internal">
        <lane id=":G5_4_0" index="0" speed="6.51" length="9.03" shape="1510.40,1254.80,8.20 1507.95,1255.15,8.20 1506.20,1256.20,8.20 1505.15,1257.95,8.20 1504.80,1260.40,8.20"/>
    </edge>
    <edge id=":G5_5" function="internal">
        <lane id=":G5_5_0" index="0" speed="13.89" length="20.80" shape="1510.40,1254.80,8.20 1489.60,1254.80,8.20"/>
        <lane id=":G5_5_1" index="1" speed="13.89" length="20.80" shape="1510.40,1251.60,8.20 1489.60,1251.60,8.20"/>
    </edge>
    <edge id=":G5_7" function="internal">
        <lane id=":G5_7_0" index="0" speed="9.26" length="5.01" shape="1510.40,1251.60,8.20 1505.44,1250.89,8.24"/>
    </edge>
    <edge id=":G5_17" function="internal">
        <lane id=":G5_17_0" index="0" speed="9.26" length="14.34" shape="1505.44,1250.89,8.24 1505.15,1250.85,8.24 1501.40,1248.60,8.28 1499.15,1244.85,8.31 1498.40,1239.60,8.35"/>
    </edge>
    <edge id=":G5_8" function="internal">
        <lane id=":G5_8_0" index="0" speed="6.51" length="9.03" shape="1504.80,1239.60,8.35 1505.15,1242.05,8.31 1506.20,1243.80,8.28 1507.95,1244.85,8.24 1510.40,1245.20,8.20"/>
    </edge>
    <edge id=":G5_9" function="internal">
        <lane id=":G5_9_0" index="0" speed="13.89" length="20.80" shape="1504.80,1239.60,8.35 1504.80,1260.40,8.20"/>
        <lane id=":G5_9_1" index="1" speed="13.89" length="20.80" shape="1501.60,1239.60,8.35 1501.60,1260.40,8.20"/>
    </edge>
    <edge id=":G5_11" function="internal">
        <lane id=":G5_11_0" index="0" speed="9.26" length="5.01" shape="1501.60,1239.60,8.35 1500.89,1244.56,8.31"/>
    </edge>
    <edge id=":G5_18" function="internal">
        <lane id=":G5_18_0" index="0" speed="9.26" length="14.34" shape="1500.89,1244.56,8.31 1500.85,1244.85,8.31 1498.60,1248.60,8.28 1494.85,1250.85,8.24 1489.60,1251.60,8.20"/>
    </edge>
    <edge id=":G5_12" function="internal">
        <lane id=":G5_12_0" index="0" speed="6.51" length="9.03" shape="1489.60,1245.20,8.20 1492.05,1244.85,8.24 1493.80,1243.80,8.28 1494.85,1242.05,8.31 1495.20,1239.60,8.35"/>
    </edge>
    <edge id=":G5_13" function="internal">
        <lane id=":G5_13_0" index="0" speed="13.89" length="20.80" shape="1489.60,1245.20,8.20 1510.40,1245.20,8.20"/>
        <lane id=":G5_13_1" index="1" speed="13.89" length="20.80" shape="1489.60,1248.40,8.20 1510.40,1248.40,8.20"/>
    </edge>
    <edge id=":G5_15" function="internal">
        <lane id=":G5_15_0" index="0" speed="9.26" length="5.01" shape="1489.60,1248.40,8.20 1494.56,1249.11,8.20"/>
    </edge>
    <edge id=":G5_19" function="internal">
        <lane id=":G5_19_0" index="0" speed="9.26" length="14.34" shape="1494.56,1249.11,8.20 1494.85,1249.15,8.20 1498.60,1251.40,8.20 1500.85,1255.15,8.20 1501.60,1260.40,8.20"/>
    </edge>
    <edge id=":G6_0" function="internal">
        <lane id=":G6_0_0" index="0" speed="6.51" length="9.03" shape="1495.20,1510.40,2.59 1494.85,1507.95,2.59 1493.80,1506.20,2.59 1492.05,1505.15,2.59 1489.60,1504.80,2.59"/>
    </edge>
    <edge id=":G6_1" function="internal">
        <lane id=":G6_1_0" index="0" speed="13.89" length="20.80" shape="1495.20,1510.40,2.59 1495.20,1489.60,2.59"/>
        <lane id=":G6_1_1" index="1" speed="13.89" length="20.80" shape="1498.40,1510.40,2.59 1498.40,1489.60,2.59"/>
    </edge>
    <edge id=":G6_3" function="internal">
        <lane id=":G6_3_0" index="0" speed="9.26" length="5.01" shape="1498.40,1510.40,2.59 1499.11,1505.44,2.59"/>
    </edge>
    <edge id=":G6_16" function="internal">
        <lane id=":G6_16_0" index="0" speed="9.26" length="14.34" shape="1499.11,1505.44,2.59 1499.15,1505.15,2.59 1501.40,1501.40,2.59 1505.15,1499.15,2.59 1510.40,1498.40,2.59"/>
    </edge>
    <edge id=":G6_4" function="internal">
        <lane id=":G6_4_0" index="0" speed="6.51" length="9.03" shape="1510.40,1504.80,2.59 1507.95,1505.15,2.59 1506.20,1506.20,2.59 1505.15,1507.95,2.59 1504.80,1510.40,2.59"/>
    </edge>
    <edge id=":G6_5" function="internal">
        <lane id=":G6_5_0" index="0" speed="13.89" length="20.80" shape="1510.40,1504.80,2.59 1489.60,1504.80,2.59"/>
        <lane id=":G6_5_1" index="1" speed="13.89" length="20.80" shape="1510.40,1501.60,2.59 1489.60,1501.60,2.59"/>
    </edge>
    <edge id=":G6_7" function="internal">
        <lane id=":G6_7_0" index="0" speed="9.26" length="5.01" shape="1510.40,1501.60,2.59 1505.44,1500.89,2.59"/>
    </edge>
    <edge id=":G6_17" function="internal">
        <lane id=":G6_17_0" index="0" speed="9.26" length="14.34" shape="1505.44,1500.89,2.59 1505.15,1500.85,2.59 1501.40,1498.60,2.59 1499.15,1494.85,2.59 1498.40,1489.60,2.59"/>
    </edge>
    <edge id=":G6_8" function="internal">
        <lane id=":G6_8_0" index="0" speed="6.51" length="9.03" shape="1504.80,1489.60,2.59 1505.15,1492.05,2.59 1506.20,1493.80,2.59 1507.95,1494.85,2.59 1510.40,1495.20,2.59"/>
    </edge>
    <edge id=":G6_9" function="internal">
        <lane id=":G6_9_0" index="0" speed="13.89" length="20.80" shape="1504.80,1489.60,2.59 1504.80,1510.40,2.59"/>
        <lane id=":G6_9_1" index="1" speed="13.89" length="20.80" shape="1501.60,1489.60,2.59 1501.60,1510.40,2.59"/>
    </edge>
    <edge id=":G6_11" function="internal">
        <lane id=":G6_11_0" index="0" speed="9.26" length="5.01" shape="1501.60,1489.60,2.59 1500.89,1494.56,2.59"/>
    </edge>
    <edge id=":G6_18" function="internal">
        <lane id=":G6_18_0" index="0" speed="9.26" length="14.34" shape="1500.89,1494.56,2.59 1500.85,1494.85,2.59 1498.60,1498.60,2.59 1494.85,1500.85,2.59 1489.60,1501.60,2.59"/>
    </edge>
    <edge id=":G6_12" function="internal">
        <lane id=":G6_12_0" index="0" speed="6.51" length="9.03" shape="1489.60,1495.20,2.59 1492.05,1494.85,2.59 1493.80,1493.80,2.59 1494.85,1492.05,2.59 1495.20,1489.60,2.59"/>
    </edge>
    <edge id=":G6_13" function="internal">
        <lane id=":G6_13_0" index="0" speed="13.89" length="20.80" shape="1489.60,1495.20,2.59 1510.40,1495.20,2.59"/>
        <lane id=":G6_13_1" index="1" speed="13.89" length="20.80" shape="1489.60,1498.40,2.59 1510.40,1498.40,2.59"/>
    </edge>
    <edge id=":G6_15" function="internal">
        <lane id=":G6_15_0" index="0" speed="9.26" length="5.01" shape="1489.60,1498.40,2.59 1494.56,1499.11,2.59"/>
    </edge>
    <edge id=":G6_19" function="internal">
        <lane id=":G6_19_0" index="0" speed="9.26" length="14.34" shape="1494.56,1499.11,2.59 1494.85,1499.15,2.59 1498.60,1501.40,2.59 1500.85,1505.15,2.59 1501.60,1510.40,2.59"/>
    </edge>
    <edge id=":G7_0" function="internal">
        <lane id=":G7_0_0" index="0" speed="13.89" length="20.80" shape="1510.40,1754.80,-3.06 1489.60,1754.80,-2.90"/>
        <lane id=":G7_0_1" index="1" speed="13.89" length="20.80" shape="1510.40,1751.60,-3.06 1489.60,1751.60,-2.90"/>
    </edge>
    <edge id=":G7_2" function="internal">
        <lane id=":G7_2_0" index="0" speed="9.26" length="5.01" shape="1510.40,1751.60,-3.06 1505.44,1750.89,-3.02"/>
    </edge>
    <edge id=":G7_9" function="internal">
        <lane id=":G7_9_0" index="0" speed="9.26" length="14.34" shape="1505.44,1750.89,-3.02 1505.15,1750.85,-3.02 1501.40,1748.60,-2.98 1499.15,1744.85,-2.94 1498.40,1739.60,-2.90"/>
    </edge>
    <edge id=":G7_3" function="internal">
        <lane id=":G7_3_0" index="0" speed="6.51" length="9.03" shape="1504.80,1739.60,-2.90 1505.15,1742.05,-2.94 1506.20,1743.80,-2.98 1507.95,1744.85,-3.02 1510.40,1745.20,-3.06"/>
        <lane id=":G7_3_1" index="1" speed="8.00" length="14.19" shape="1501.60,1739.60,-2.90 1502.15,1743.45,-2.94 1503.80,1746.20,-2.98 1506.55,1747.85,-3.02 1510.40,1748.40,-3.06"/>
    </edge>
    <edge id=":G7_5" function="internal">
        <lane id=":G7_5_0" index="0" speed="9.26" length="19.35" shape="1501.60,1739.60,-2.90 1500.85,1744.85,-2.90 1498.60,1748.60,-2.90 1494.85,1750.85,-2.90 1489.60,1751.60,-2.90"/>
    </edge>
    <edge id=":G7_6" function="internal">
        <lane id=":G7_6_0" index="0" speed="6.51" length="9.03" shape="1489.60,1745.20,-2.90 1492.05,1744.85,-2.90 1493.80,1743.80,-2.90 1494.85,1742.05,-2.90 1495.20,1739.60,-2.90"/>
    </edge>
    <edge id=":G7_7" function="internal">
        <lane id=":G7_7_0" index="0" speed="13.89" length="20.80" shape="1489.60,1745.20,-2.90 1510.40,1745.20,-3.06"/>
        <lane id=":G7_7_1" index="1" speed="13.89" length="20.80" shape="1489.60,1748.40,-2.90 1510.40,1748.40,-3.06"/>
    </edge>
    <edge id=":H0_0" function="internal">
        <lane id=":H0_0_0" index="0" speed="3.90" length="2.58" shape="1745.20,6.40,-6.66 1745.10,5.70,-6.65 1744.80,5.20,-6.65 1744.30,4.90,-6.65 1743.60,4.80,-6.64"/>
        <lane id=":H0_0_1" index="1" speed="6.08" length="7.74" shape="1748.40,6.40,-6.66 1748.10,4.30,-6.65 1747.20,2.80,-6.65 1745.70,1.90,-6.65 1743.60,1.60,-6.64"/>
    </edge>
    <edge id=":H0_2" function="internal">
        <lane id=":H0_2_0" index="0" speed="8.96" length="18.06" shape="1743.60,-4.80,-6.64 1748.50,-4.10,-6.65 1752.00,-2.00,-6.65 1754.10,1.50,-6.65 1754.80,6.40,-6.66"/>
        <lane id=":H0_2_1" index="1" speed="7.66" length="12.90" shape="1743.60,-1.60,-6.64 1747.10,-1.10,-6.65 1749.60,0.40,-6.65 1751.10,2.90,-6.65 1751.60,6.40,-6.66"/>
    </edge>
    <edge id=":H1_0" function="internal">
        <lane id=":H1_0_0" index="0" speed="6.51" length="9.03" shape="1745.20,260.40,-3.34 1744.85,257.95,-3.38 1743.80,256.20,-3.41 1742.05,255.15,-3.44 1739.60,254.80,-3.48"/>
    </edge>
    <edge id=":H1_1" function="internal">
        <lane id=":H1_1_0" index="0" speed="13.89" length="20.80" shape="1745.20,260.40,-3.34 1745.20,239.60,-3.62"/>
        <lane id=":H1_1_1" index="1" speed="13.89" length="20.80" shape="1748.40,260.40,-3.34 1748.40,239.60,-3.62"/>
    </edge>
    <edge id=":H1_3" function="internal">
        <lane id=":H1_3_0" index="0" speed="13.89" length="20.80" shape="1754.80,239.60,-3.62 1754.80,260.40,-3.34"/>
        <lane id=":H1_3_1" index="1" speed="13.89" length="20.80" shape="1751.60,239.60,-3.62 1751.60,260.40,-3.34"/>
    </edge>
    <edge id=":H1_5" function="internal">
        <lane id=":H1_5_0" index="0" speed="9.26" length="5.01" shape="1751.60,239.60,-3.62 1750.89,244.56,-3.58"/>
    </edge>
    <edge id=":H1_9" function="internal">
        <lane id=":H1_9_0" index="0" speed="9.26" length="14.34" shape="1750.89,244.56,-3.58 1750.85,244.85,-3.58 1748.60,248.60,-3.55 1744.85,250.85,-3.52 1739.60,251.60,-3.48"/>
    </edge>
    <edge id=":H1_6" function="internal">
        <lane id=":H1_6_0" index="0" speed="6.51" length="9.03" shape="1739.60,245.20,-3.48 1742.05,244.85,-3.52 1743.80,243.80,-3.55 1744.85,242.05,-3.58 1745.20,239.60,-3.62"/>
        <lane id=":H1_6_1" index="1" speed="8.00" length="14.19" shape="1739.60,248.40,-3.48 1743.45,247.85,-3.52 1746.20,246.20,-3.55 1747.85,243.45,-3.58 1748.40,239.60,-3.62"/>
    </edge>
    <edge id=":H1_8" function="internal">
        <lane id=":H1_8_0" index="0" speed="9.26" length="19.35" shape="1739.60,248.40,-3.48 1744.85,249.15,-3.44 1748.60,251.40,-3.41 1750.85,255.15,-3.38 1751.60,260.40,-3.34"/>
    </edge>
    <edge id=":H2_0" function="internal">
        <lane id=":H2_0_0" index="0" speed="6.51" length="9.03" shape="1745.20,510.40,-0.06 1744.85,507.95,-0.08 1743.80,506.20,-0.11 1742.05,505.15,-0.13 1739.60,504.80,-0.15"/>
    </edge>
    <edge id=":H2_1" function="internal">
        <lane id=":H2_1_0" index="0" speed="13.89" length="20.80" shape="1745.20,510.40,-0.06 1745.20,489.60,-0.29"/>
        <lane id=":H2_1_1" index="1" speed="13.89" length="20.80" shape="1748.40,510.40,-0.06 1748.40,489.60,-0.29"/>
    </edge>
    <edge id=":H2_3" function="internal">
        <lane id=":H2_3_0" index="0" speed="13.89" length="20.80" shape="1754.80,489.60,-0.29 1754.80,510.40,-0.06"/>
        <lane id=":H2_3_1" index="1" speed="13.89" length="20.80" shape="1751.60,489.60,-0.29 1751.60,510.40,-0.06"/>
    </edge>
    <edge id=":H2_5" function="internal">
        <lane id=":H2_5_0" index="0" speed="9.26" length="5.01" shape="1751.60,489.60,-0.29 1750.89,494.56,-0.25"/>
    </edge>
    <edge id=":H2_9" function="internal">
        <lane id=":H2_9_0" index="0" speed="9.26" length="14.34" shape="1750.89,494.56,-0.25 1750.85,494.85,-0.25 1748.60,498.60,-0.22 1744.85,500.85,-0.19 1739.60,501.60,-0.15"/>
    </edge>
    <edge id=":H2_6" function="internal">
        <lane id=":H2_6_0" index="0" speed="6.51" length="9.03" shape="1739.60,495.20,-0.15 1742.05,494.85,-0.19 1743.80,493.80,-0.22 1744.85,492.05,-0.25 1745.20,489.60,-0.29"/>
        <lane id=":H2_6_1" index="1" speed="8.00" length="14.19" shape="1739.60,498.40,-0.15 1743.45,497.85,-0.19 1746.20,496.20,-0.22 1747.85,493.45,-0.25 1748.40,489.60,-0.29"/>
    </edge>
    <edge id=":H2_8" function="internal">
        <lane id=":H2_8_0" index="0" speed="9.26" length="19.35" shape="1739.60,498.40,-0.15 1744.85,499.15,-0.13 1748.60,501.40,-0.11 1750.85,505.15,-0.08 1751.60,510.40,-0.06"/>
    </edge>
    <edge id=":H3_0" function="internal">
        <lane id=":H3_0_0" index="0" speed="6.51" length="9.03" shape="1745.20,760.40,2.01 1744.85,757.95,2.01 1743.80,756.20,2.01 1742.05,755.15,2.01 1739.60,754.80,2.01"/>
    </edge>
    <edge id=":H3_1" function="internal">
        <lane id=":H3_1_0" index="0" speed="13.89" length="20.80" shape="1745.20,760.40,2.01 1745.20,739.60,1.92"/>
        <lane id=":H3_1_1" index="1" speed="13.89" length="20.80" shape="1748.40,760.40,2.01 1748.40,739.60,1.92"/>
    </edge>
    <edge id=":H3_3" function="internal">
        <lane id=":H3_3_0" index="0" speed="13.89" length="20.80" shape="1754.80,739.60,1.92 1754.80,760.40,2.01"/>
        <lane id=":H3_3_1" index="1" speed="13.89" length="20.80" shape="1751.60,739.60,1.92 1751.60,760.40,2.01"/>
    </edge>
    <edge id=":H3_5" function="internal">
        <lane id=":H3_5_0" index="0" speed="9.26" length="5.01" shape="1751.60,739.60,1.92 1750.89,744.56,1.94"/>
    </edge>
    <edge id=":H3_9" function="internal">
        <lane id=":H3_9_0" index="0" speed="9.26" length="14.34" shape="1750.89,744.56,1.94 1750.85,744.85,1.94 1748.60,748.60,1.97 1744.85,750.85,1.99 1739.60,751.60,2.01"/>
    </edge>
    <edge id=":H3_6" function="internal">
        <lane id=":H3_6_0" index="0" speed="6.51" length="9.03" shape="1739.60,745.20,2.01 1742.05,744.85,1.99 1743.80,743.80,1.97 1744.85,742.05,1.94 1745.20,739.60,1.92"/>
        <lane id=":H3_6_1" index="1" speed="8.00" length="14.19" shape="1739.60,748.40,2.01 1743.45,747.85,1.99 1746.20,746.20,1.97 1747.85,743.45,1.94 1748.40,739.60,1.92"/>
    </edge>
    <edge id=":H3_8" function="internal">
        <lane id=":H3_8_0" index="0" speed="9.26" length="19.35" shape="1739.60,748.40,2.01 1744.85,749.15,2.01 1748.60,751.40,2.01 1750.85,755.15,2.01 1751.60,760.40,2.01"/>
    </edge>
    <edge id=":H4_0" function="internal">
        <lane id=":H4_0_0" index="0" speed="6.51" length="9.03" shape="1745.20,1010.40,1.92 1744.85,1007.95,1.94 1743.80,1006.20,1.97 1742.05,1005.15,1.99 1739.60,1004.80,2.01"/>
    </edge>
    <edge id=":H4_1" function="internal">
        <lane id=":H4_1_0" index="0" speed="13.89" length="20.80" shape="1745.20,1010.40,1.92 1745.20,989.60,2.01"/>
        <lane id=":H4_1_1" index="1" speed="13.89" length="20.80" shape="1748.40,1010.40,1.92 1748.40,989.60,2.01"/>
    </edge>
    <edge id=":H4_3" function="internal">
        <lane id=":H4_3_0" index="0" speed="13.89" length="20.80" shape="1754.80,989.60,2.01 1754.80,1010.40,1.92"/>
        <lane id=":H4_3_1" index="1" speed="13.89" length="20.80" shape="1751.60,989.60,2.01 1751.60,1010.40,1.92"/>
    </edge>
    <edge id=":H4_5" function="internal">
        <lane id=":H4_5_0" index="0" speed="9.26" length="5.01" shape="1751.60,989.60,2.01 1750.89,994.56,2.01"/>
    </edge>
    <edge id=":H4_9" function="internal">
        <lane id=":H4_9_0" index="0" speed="9.26" length="14.34" shape="1750.89,994.56,2.01 1750.85,994.85,2.01 1748.60,998.60,2.01 1744.85,1000.85,2.01 1739.60,1001.60,2.01"/>
    </edge>
    <edge id=":H4_6" function="internal">
        <lane id=":H4_6_0" index="0" speed="6.51" length="9.03" shape="1739.60,995.20,2.01 1742.05,994.85,2.01 1743.80,993.80,2.01 1744.85,992.05,2.01 1745.20,989.60,2.01"/>
        <lane id=":H4_6_1" index="1" speed="8.00" length="14.19" shape="1739.60,998.40,2.01 1743.45,997.85,2.01 1746.20,996.20,2.01 1747.85,993.45,2.01 1748.40,989.60,2.01"/>
    </edge>
    <edge id=":H4_8" function="internal">
        <lane id=":H4_8_0" index="0" speed="9.26" length="19.35" shape="1739.60,998.40,2.01 1744.85,999.15,1.99 1748.60,1001.40,1.97 1750.85,1005.15,1.94 1751.60,1010.40,1.92"/>
    </edge>
    <edge id=":H5_0" function="internal">
        <lane id=":H5_0_0" index="0" speed="6.51" length="9.03" shape="1745.20,1260.40,-0.29 1744.85,1257.95,-0.25 1743.80,1256.20,-0.22 1742.05,1255.15,-0.19 1739.60,1254.80,-0.15"/>
    </edge>
    <edge id=":H5_1" function="internal">
        <lane id=":H5_1_0" index="0" speed="13.89" length="20.80" shape="1745.20,1260.40,-0.29 1745.20,1239.60,-0.06"/>
        <lane id=":H5_1_1" index="1" speed="13.89" length="20.80" shape="1748.40,1260.40,-0.29 1748.40,1239.60,-0.06"/>
    </edge>
    <edge id=":H5_3" function="internal">
        <lane id=":H5_3_0" index="0" speed="13.89" length="20.80" shape="1754.80,1239.60,-0.06 1754.80,1260.40,-0.29"/>
        <lane id=":H5_3_1" index="1" speed="13.89" length="20.80" shape="1751.60,1239.60,-0.06 1751.60,1260.40,-0.29"/>
    </edge>
    <edge id=":H5_5" function="internal">
        <lane id=":H5_5_0" index="0" speed="9.26" length="5.01" shape="1751.60,1239.60,-0.06 1750.89,1244.56,-0.08"/>
    </edge>
    <edge id=":H5_9" function="internal">
        <lane id=":H5_9_0" index="0" speed="9.26" length="14.34" shape="1750.89,1244.56,-0.08 1750.85,1244.85,-0.08 1748.60,1248.60,-0.11 1744.85,1250.85,-0.13 1739.60,1251.60,-0.15"/>
    </edge>
    <edge id=":H5_6" function="internal">
        <lane id=":H5_6_0" index="0" speed="6.51" length="9.03" shape="1739.60,1245.20,-0.15 1742.05,1244.85,-0.13 1743.80,1243.80,-0.11 1744.85,1242.05,-0.08 1745.20,1239.60,-0.06"/>
        <lane id=":H5_6_1" index="1" speed="8.00" length="14.19" shape="1739.60,1248.40,-0.15 1743.45,1247.85,-0.13 1746.20,1246.20,-0.11 1747.85,1243.45,-0.08 1748.40,1239.60,-0.06"/>
    </edge>
    <edge id=":H5_8" function="internal">
        <lane id=":H5_8_0" index="0" speed="9.26" length="19.35" shape="1739.60,1248.40,-0.15 1744.85,1249.15,-0.19 1748.60,1251.40,-0.22 1750.85,1255.15,-0.25 1751.60,1260.40,-0.29"/>
    </edge>
    <edge id=":H6_0" function="internal">
        <lane id=":H6_0_0" index="0" speed="6.51" length="9.03" shape="1745.20,1510.40,-3.62 1744.85,1507.95,-3.58 1743.80,1506.20,-3.55 1742.05,1505.15,-3.52 1739.60,1504.80,-3.48"/>
    </edge>
    <edge id=":H6_1" function="internal">
        <lane id=":H6_1_0" index="0" speed="13.89" length="20.80" shape="1745.20,1510.40,-3.62 1745.20,1489.60,-3.34"/>
        <lane id=":H6_1_1" index="1" speed="13.89" length="20.80" shape="1748.40,1510.40,-3.62 1748.40,1489.60,-3.34"/>
    </edge>
    <edge id=":H6_3" function="internal">
        <lane id=":H6_3_0" index="0" speed="13.89" length="20.80" shape="1754.80,1489.60,-3.34 1754.80,1510.40,-3.62"/>
        <lane id=":H6_3_1" index="1" speed="13.89" length="20.80" shape="1751.60,1489.60,-3.34 1751.60,1510.40,-3.62"/>
    </edge>
    <edge id=":H6_5" function="internal">
        <lane id=":H6_5_0" index="0" speed="9.26" length="5.01" shape="1751.60,1489.60,-3.34 1750.89,1494.56,-3.38"/>
    </edge>
    <edge id=":H6_9" function="internal">
        <lane id=":H6_9_0" index="0" speed="9.26" length="14.34" shape="1750.89,1494.56,-3.38 1750.85,1494.85,-3.38 1748.60,1498.60,-3.41 1744.85,1500.85,-3.44 1739.60,1501.60,-3.48"/>
    </edge>
    <edge id=":H6_6" function="internal">
        <lane id=":H6_6_0" index="0" speed="6.51" length="9.03" shape="1739.60,1495.20,-3.48 1742.05,1494.85,-3.44 1743.80,1493.80,-3.41 1744.85,1492.05,-3.38 1745.20,1489.60,-3.34"/>
        <lane id=":H6_6_1" index="1" speed="8.00" length="14.19" shape="1739.60,1498.40,-3.48 1743.45,1497.85,-3.44 1746.20,1496.20,-3.41 1747.85,1493.45,-3.38 1748.40,1489.60,-3.34"/>
    </edge>
    <edge id=":H6_8" function="internal">
        <lane id=":H6_8_0" index="0" speed="9.26" length="19.35" shape="1739.60,1498.40,-3.48 1744.85,1499.15,-3.52 1748.60,1501.40,-3.55 1750.85,1505.15,-3.58 1751.60,1510.40,-3.62"/>
    </edge>
    <edge id=":H7_0" function="internal">
        <lane id=":H7_0_0" index="0" speed="8.96" length="18.06" shape="1754.80,1743.60,-6.66 1754.10,1748.50,-6.65 1752.00,1752.00,-6.65 1748.50,1754.10,-6.65 1743.60,1754.80,-6.64"/>
        <lane id=":H7_0_1" index="1" speed="7.66" length="12.90" shape="1751.60,1743.60,-6.66 1751.10,1747.10,-6.65 1749.60,1749.60,-6.65 1747.10,1751.10,-6.65 1743.60,1751.60,-6.64"/>
    </edge>
    <edge id=":H7_2" function="internal">
        <lane id=":H7_2_0" index="0" speed="3.90" length="2.58" shape="1743.60,1745.20,-6.64 1744.30,1745.10,-6.65 1744.80,1744.80,-6.65 1745.10,1744.30,-6.65 1745.20,1743.60,-6.66"/>
        <lane id=":H7_2_1" index="1" speed="6.08" length="7.74" shape="1743.60,1748.40,-6.64 1745.70,1748.10,-6.65 1747.20,1747.20,-6.65 1748.10,1745.70,-6.65 1748.40,1743.60,-6.66"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="233.22" shape="4.80,6.40,4.85 4.80,239.60,7.89"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="233.22" shape="1.60,6.40,4.85 1.60,239.60,7.89"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="233.45" shape="6.40,-4.80,5.05 239.60,-4.80,15.89"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="233.45" shape="6.40,-1.60,5.05 239.60,-1.60,15.89"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="233.22" shape="-4.80,239.60,7.89 -4.80,6.40,4.85"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="233.22" shape="-1.60,239.60,7.89 -1.60,6.40,4.85"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="229.22" shape="4.80,260.40,8.17 4.80,489.60,11.22"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="229.22" shape="1.60,260.40,8.17 1.60,489.60,11.22"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="229.59" shape="10.40,245.20,8.03 239.60,245.20,21.38"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="229.59" shape="10.40,248.40,8.03 239.60,248.40,21.38"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="229.22" shape="-4.80,489.60,11.22 -4.80,260.40,8.17"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="229.22" shape="-1.60,489.60,11.22 -1.60,260.40,8.17"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="229.21" shape="4.80,510.40,11.45 4.80,739.60,13.43"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="229.21" shape="1.60,510.40,11.45 1.60,739.60,13.43"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="229.73" shape="10.40,495.20,11.36 239.60,495.20,26.99"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="229.73" shape="10.40,498.40,11.36 239.60,498.40,26.99"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="229.21" shape="-4.80,739.60,13.43 -4.80,510.40,11.45"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="229.21" shape="-1.60,739.60,13.43 -1.60,510.40,11.45"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="229.20" shape="4.80,760.40,13.52 4.80,989.60,13.52"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="229.20" shape="1.60,760.40,13.52 1.60,989.60,13.52"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="229.84" shape="10.40,745.20,13.52 239.60,745.20,30.61"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="229.84" shape="10.40,748.40,13.52 239.60,748.40,30.61"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="229.20" shape="-4.80,989.60,13.52 -4.80,760.40,13.52"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="229.20" shape="-1.60,989.60,13.52 -1.60,760.40,13.52"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="-1">
        <lane id="A4A5_0" index="0" speed="13.89" length="229.21" shape="4.80,1010.40,13.43 4.80,1239.60,11.45"/>
        <lane id="A4A5_1" index="1" speed="13.89" length="229.21" shape="1.60,1010.40,13.43 1.60,1239.60,11.45"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="229.84" shape="10.40,995.20,13.52 239.60,995.20,30.61"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="229.84" shape="10.40,998.40,13.52 239.60,998.40,30.61"/>
    </edge>
    <edge id="A5A4" from="A5" to="A4" priority="-1">
        <lane id="A5A4_0" index="0" speed="13.89" length="229.21" shape="-4.80,1239.60,11.45 -4.80,1010.40,13.43"/>
        <lane id="A5A4_1" index="1" speed="13.89" length="229.21" shape="-1.60,1239.60,11.45 -1.60,1010.40,13.43"/>
    </edge>
    <edge id="A5A6" from="A5" to="A6" priority="-1">
        <lane id="A5A6_0" index="0" speed="13.89" length="229.22" shape="4.80,1260.40,11.22 4.80,1489.60,8.17"/>
        <lane id="A5A6_1" index="1" speed="13.89" length="229.22" shape="1.60,1260.40,11.22 1.60,1489.60,8.17"/>
    </edge>
    <edge id="A5B5" from="A5" to="B5" priority="-1">
        <lane id="A5B5_0" index="0" speed="13.89" length="229.73" shape="10.40,1245.20,11.36 239.60,1245.20,26.99"/>
        <lane id="A5B5_1" index="1" speed="13.89" length="229.73" shape="10.40,1248.40,11.36 239.60,1248.40,26.99"/>
    </edge>
    <edge id="A6A5" from="A6" to="A5" priority="-1">
        <lane id="A6A5_0" index="0" speed="13.89" length="229.22" shape="-4.80,1489.60,8.17 -4.80,1260.40,11.22"/>
        <lane id="A6A5_1" index="1" speed="13.89" length="229.22" shape="-1.60,1489.60,8.17 -1.60,1260.40,11.22"/>
    </edge>
    <edge id="A6A7" from="A6" to="A7" priority="-1">
        <lane id="A6A7_0" index="0" speed="13.89" length="233.22" shape="4.80,1510.40,7.89 4.80,1743.60,4.85"/>
        <lane id="A6A7_1" index="1" speed="13.89" length="233.22" shape="1.60,1510.40,7.89 1.60,1743.60,4.85"/>
    </edge>
    <edge id="A6B6" from="A6" to="B6" priority="-1">
        <lane id="A6B6_0" index="0" speed="13.89" length="229.59" shape="10.40,1495.20,8.03 239.60,1495.20,21.38"/>
        <lane id="A6B6_1" index="1" speed="13.89" length="229.59" shape="10.40,1498.40,8.03 239.60,1498.40,21.38"/>
    </edge>
    <edge id="A7A6" from="A7" to="A6" priority="-1">
        <lane id="A7A6_0" index="0" speed="13.89" length="233.22" shape="-4.80,1743.60,4.85 -4.80,1510.40,7.89"/>
        <lane id="A7A6_1" index="1" speed="13.89" length="233.22" shape="-1.60,1743.60,4.85 -1.60,1510.40,7.89"/>
    </edge>
    <edge id="A7B7" from="A7" to="B7" priority="-1">
        <lane id="A7B7_0" index="0" speed="13.89" length="233.45" shape="6.40,1745.20,5.05 239.60,1745.20,15.89"/>
        <lane id="A7B7_1" index="1" speed="13.89" length="233.45" shape="6.40,1748.40,5.05 239.60,1748.40,15.89"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="233.45" shape="239.60,4.80,15.89 6.40,4.80,5.07"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="233.45" shape="239.60,1.60,15.89 6.40,1.60,5.07"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="229.27" shape="254.80,10.40,15.89 254.80,239.60,21.38"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="229.27" shape="251.60,10.40,15.89 251.60,239.60,21.38"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="229.32" shape="260.40,-4.80,15.89 489.60,-4.80,23.24"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="229.32" shape="260.40,-1.60,15.89 489.60,-1.60,23.24"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="229.59" shape="239.60,254.80,21.38 10.40,254.80,8.03"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="229.59" shape="239.60,251.60,21.38 10.40,251.60,8.03"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="229.27" shape="245.20,239.60,21.38 245.20,10.40,15.89"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="229.27" shape="248.40,239.60,21.38 248.40,10.40,15.89"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="229.27" shape="254.80,260.40,21.38 254.80,489.60,26.99"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="229.27" shape="251.60,260.40,21.38 251.60,489.60,26.99"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="229.40" shape="260.40,245.20,21.38 489.60,245.20,31.00"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="229.40" shape="260.40,248.40,21.38 489.60,248.40,31.00"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="229.73" shape="239.60,504.80,26.99 10.40,504.80,11.36"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="229.73" shape="239.60,501.60,26.99 10.40,501.60,11.36"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="229.27" shape="245.20,489.60,26.99 245.20,260.40,21.38"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="229.27" shape="248.40,489.60,26.99 248.40,260.40,21.38"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="229.22" shape="254.80,510.40,27.14 254.80,739.60,30.46"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="229.22" shape="251.60,510.40,27.14 251.60,739.60,30.46"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="229.51" shape="260.40,495.20,26.99 489.60,495.20,38.94"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="229.51" shape="260.40,498.40,26.99 489.60,498.40,38.94"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="229.84" shape="239.60,754.80,30.61 10.40,754.80,13.52"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="229.84" shape="239.60,751.60,30.61 10.40,751.60,13.52"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="229.22" shape="245.20,739.60,30.46 245.20,510.40,27.14"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="229.22" shape="248.40,739.60,30.46 248.40,510.40,27.14"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="229.20" shape="254.80,760.40,30.61 254.80,989.60,30.61"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="229.20" shape="251.60,760.40,30.61 251.60,989.60,30.61"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="229.60" shape="260.40,745.20,30.61 489.60,745.20,44.08"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="229.60" shape="260.40,748.40,30.61 489.60,748.40,44.08"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="229.84" shape="239.60,1004.80,30.61 10.40,1004.80,13.52"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="229.84" shape="239.60,1001.60,30.61 10.40,1001.60,13.52"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="229.20" shape="245.20,989.60,30.61 245.20,760.40,30.61"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="229.20" shape="248.40,989.60,30.61 248.40,760.40,30.61"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="229.22" shape="254.80,1010.40,30.46 254.80,1239.60,27.14"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="229.22" shape="251.60,1010.40,30.46 251.60,1239.60,27.14"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="229.60" shape="260.40,995.20,30.61 489.60,995.20,44.08"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="229.60" shape="260.40,998.40,30.61 489.60,998.40,44.08"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="-1">
        <lane id="B5A5_0" index="0" speed="13.89" length="229.73" shape="239.60,1254.80,26.99 10.40,1254.80,11.36"/>
        <lane id="B5A5_1" index="1" speed="13.89" length="229.73" shape="239.60,1251.60,26.99 10.40,1251.60,11.36"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="229.22" shape="245.20,1239.60,27.14 245.20,1010.40,30.46"/>
        <lane id="B5B4_1" index="1" speed="13.89" length="229.22" shape="248.40,1239.60,27.14 248.40,1010.40,30.46"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="229.27" shape="254.80,1260.40,26.99 254.80,1489.60,21.38"/>
        <lane id="B5B6_1" index="1" speed="13.89" length="229.27" shape="251.60,1260.40,26.99 251.60,1489.60,21.38"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="229.51" shape="260.40,1245.20,26.99 489.60,1245.20,38.94"/>
        <lane id="B5C5_1" index="1" speed="13.89" length="229.51" shape="260.40,1248.40,26.99 489.60,1248.40,38.94"/>
    </edge>
    <edge id="B6A6" from="B6" to="A6" priority="-1">
        <lane id="B6A6_0" index="0" speed="13.89" length="229.59" shape="239.60,1504.80,21.38 10.40,1504.80,8.03"/>
        <lane id="B6A6_1" index="1" speed="13.89" length="229.59" shape="239.60,1501.60,21.38 10.40,1501.60,8.03"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="229.27" shape="245.20,1489.60,21.38 245.20,1260.40,26.99"/>
        <lane id="B6B5_1" index="1" speed="13.89" length="229.27" shape="248.40,1489.60,21.38 248.40,1260.40,26.99"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="-1">
        <lane id="B6B7_0" index="0" speed="13.89" length="229.27" shape="254.80,1510.40,21.38 254.80,1739.60,15.89"/>
        <lane id="B6B7_1" index="1" speed="13.89" length="229.27" shape="251.60,1510.40,21.38 251.60,1739.60,15.89"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="229.40" shape="260.40,1495.20,21.38 489.60,1495.20,31.00"/>
        <lane id="B6C6_1" index="1" speed="13.89" length="229.40" shape="260.40,1498.40,21.38 489.60,1498.40,31.00"/>
    </edge>
    <edge id="B7A7" from="B7" to="A7" priority="-1">
        <lane id="B7A7_0" index="0" speed="13.89" length="233.45" shape="239.60,1754.80,15.89 6.40,1754.80,5.07"/>
        <lane id="B7A7_1" index="1" speed="13.89" length="233.45" shape="239.60,1751.60,15.89 6.40,1751.60,5.07"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="-1">
        <lane id="B7B6_0" index="0" speed="13.89" length="229.27" shape="245.20,1739.60,15.89 245.20,1510.40,21.38"/>
        <lane id="B7B6_1" index="1" speed="13.89" length="229.27" shape="248.40,1739.60,15.89 248.40,1510.40,21.38"/>
    </edge>
    <edge id="B7C7" from="B7" to="C7" priority="-1">
        <lane id="B7C7_0" index="0" speed="13.89" length="229.32" shape="260.40,1745.20,15.89 489.60,1745.20,23.24"/>
        <lane id="B7C7_1" index="1" speed="13.89" length="229.32" shape="260.40,1748.40,15.89 489.60,1748.40,23.24"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="229.32" shape="489.60,4.80,23.24 260.40,4.80,15.89"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="229.32" shape="489.60,1.60,23.24 260.40,1.60,15.89"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="229.33" shape="504.80,10.40,23.24 504.80,239.60,31.00"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="229.33" shape="501.60,10.40,23.24 501.60,239.60,31.00"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="229.20" shape="510.40,-4.80,23.25 739.60,-4.80,23.59"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="229.20" shape="510.40,-1.60,23.25 739.60,-1.60,23.59"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="229.40" shape="489.60,254.80,31.00 260.40,254.80,21.38"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="229.40" shape="489.60,251.60,31.00 260.40,251.60,21.38"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="229.33" shape="495.20,239.60,31.00 495.20,10.40,23.24"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="229.33" shape="498.40,239.60,31.00 498.40,10.40,23.24"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="229.34" shape="504.80,260.40,31.00 504.80,489.60,38.94"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="229.34" shape="501.60,260.40,31.00 501.60,489.60,38.94"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="229.21" shape="510.40,245.20,31.08 739.60,245.20,32.76"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="229.21" shape="510.40,248.40,31.08 739.60,248.40,32.76"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="229.51" shape="489.60,504.80,38.94 260.40,504.80,26.99"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="229.51" shape="489.60,501.60,38.94 260.40,501.60,26.99"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="229.34" shape="495.20,489.60,38.94 495.20,260.40,31.00"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="229.34" shape="498.40,489.60,38.94 498.40,260.40,31.00"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="229.26" shape="504.80,510.40,38.94 504.80,739.60,44.08"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="229.26" shape="501.60,510.40,38.94 501.60,739.60,44.08"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="229.22" shape="510.40,495.20,39.08 739.60,495.20,42.15"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="229.22" shape="510.40,498.40,39.08 739.60,498.40,42.15"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="229.60" shape="489.60,754.80,44.08 260.40,754.80,30.61"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="229.60" shape="489.60,751.60,44.08 260.40,751.60,30.61"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="229.26" shape="495.20,739.60,44.08 495.20,510.40,38.94"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="229.26" shape="498.40,739.60,44.08 498.40,510.40,38.94"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="229.20" shape="504.80,760.40,44.08 504.80,989.60,44.08"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="229.20" shape="501.60,760.40,44.08 501.60,989.60,44.08"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="229.23" shape="510.40,745.20,44.26 739.60,745.20,48.21"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="229.23" shape="510.40,748.40,44.26 739.60,748.40,48.21"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="229.60" shape="489.60,1004.80,44.08 260.40,1004.80,30.61"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="229.60" shape="489.60,1001.60,44.08 260.40,1001.60,30.61"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="229.20" shape="495.20,989.60,44.08 495.20,760.40,44.08"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="229.20" shape="498.40,989.60,44.08 498.40,760.40,44.08"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="229.26" shape="504.80,1010.40,44.08 504.80,1239.60,38.94"/>
        <lane id="C4C5_1" index="1" speed="13.89" length="229.26" shape="501.60,1010.40,44.08 501.60,1239.60,38.94"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="229.23" shape="510.40,995.20,44.26 739.60,995.20,48.21"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="229.23" shape="510.40,998.40,44.26 739.60,998.40,48.21"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="229.51" shape="489.60,1254.80,38.94 260.40,1254.80,26.99"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="229.51" shape="489.60,1251.60,38.94 260.40,1251.60,26.99"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="229.26" shape="495.20,1239.60,38.94 495.20,1010.40,44.08"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="229.26" shape="498.40,1239.60,38.94 498.40,1010.40,44.08"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="229.34" shape="504.80,1260.40,38.94 504.80,1489.60,31.00"/>
        <lane id="C5C6_1" index="1" speed="13.89" length="229.34" shape="501.60,1260.40,38.94 501.60,1489.60,31.00"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="229.22" shape="510.40,1245.20,39.08 739.60,1245.20,42.15"/>
        <lane id="C5D5_1" index="1" speed="13.89" length="229.22" shape="510.40,1248.40,39.08 739.60,1248.40,42.15"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="229.40" shape="489.60,1504.80,31.00 260.40,1504.80,21.38"/>
        <lane id="C6B6_1" index="1" speed="13.89" length="229.40" shape="489.60,1501.60,31.00 260.40,1501.60,21.38"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="229.34" shape="495.20,1489.60,31.00 495.20,1260.40,38.94"/>
        <lane id="C6C5_1" index="1" speed="13.89" length="229.34" shape="498.40,1489.60,31.00 498.40,1260.40,38.94"/>
    </edge>
    <edge id="C6C7" from="C6" to="C7" priority="-1">
        <lane id="C6C7_0" index="0" speed="13.89" length="229.33" shape="504.80,1510.40,31.00 504.80,1739.60,23.24"/>
        <lane id="C6C7_1" index="1" speed="13.89" length="229.33" shape="501.60,1510.40,31.00 501.60,1739.60,23.24"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="229.21" shape="510.40,1495.20,31.08 739.60,1495.20,32.76"/>
        <lane id="C6D6_1" index="1" speed="13.89" length="229.21" shape="510.40,1498.40,31.08 739.60,1498.40,32.76"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="-1">
        <lane id="C7B7_0" index="0" speed="13.89" length="229.32" shape="489.60,1754.80,23.24 260.40,1754.80,15.89"/>
        <lane id="C7B7_1" index="1" speed="13.89" length="229.32" shape="489.60,1751.60,23.24 260.40,1751.60,15.89"/>
    </edge>
    <edge id="C7C6" from="C7" to="C6" priority="-1">
        <lane id="C7C6_0" index="0" speed="13.89" length="229.33" shape="495.20,1739.60,23.24 495.20,1510.40,31.00"/>
        <lane id="C7C6_1" index="1" speed="13.89" length="229.33" shape="498.40,1739.60,23.24 498.40,1510.40,31.00"/>
    </edge>
    <edge id="C7D7" from="C7" to="D7" priority="-1">
        <lane id="C7D7_0" index="0" speed="13.89" length="229.20" shape="510.40,1745.20,23.25 739.60,1745.20,23.59"/>
        <lane id="C7D7_1" index="1" speed="13.89" length="229.20" shape="510.40,1748.40,23.25 739.60,1748.40,23.59"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="229.20" shape="739.60,4.80,23.59 510.40,4.80,23.25"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="229.20" shape="739.60,1.60,23.59 510.40,1.60,23.25"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="229.39" shape="754.80,10.40,23.60 754.80,239.60,32.84"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="229.39" shape="751.60,10.40,23.60 751.60,239.60,32.84"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="229.30" shape="760.40,-4.80,23.60 989.60,-4.80,16.88"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="229.30" shape="760.40,-1.60,23.60 989.60,-1.60,16.88"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="229.21" shape="739.60,254.80,32.76 510.40,254.80,31.08"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="229.21" shape="739.60,251.60,32.76 510.40,251.60,31.08"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="229.39" shape="745.20,239.60,32.84 745.20,10.40,23.60"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="229.39" shape="748.40,239.60,32.84 748.40,10.40,23.60"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="229.39" shape="754.80,260.40,32.84 754.80,489.60,42.29"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="229.39" shape="751.60,260.40,32.84 751.60,489.60,42.29"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="229.30" shape="760.40,245.20,32.84 989.60,245.20,26.12"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="229.30" shape="760.40,248.40,32.84 989.60,248.40,26.12"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="229.22" shape="739.60,504.80,42.15 510.40,504.80,39.08"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="229.22" shape="739.60,501.60,42.15 510.40,501.60,39.08"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="229.39" shape="745.20,489.60,42.29 745.20,260.40,32.84"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="229.39" shape="748.40,489.60,42.29 748.40,260.40,32.84"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="229.28" shape="754.80,510.40,42.29 754.80,739.60,48.39"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="229.28" shape="751.60,510.40,42.29 751.60,739.60,48.39"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="229.30" shape="760.40,495.20,42.29 989.60,495.20,35.56"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="229.30" shape="760.40,498.40,42.29 989.60,498.40,35.56"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="229.23" shape="739.60,754.80,48.21 510.40,754.80,44.26"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="229.23" shape="739.60,751.60,48.21 510.40,751.60,44.26"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="229.28" shape="745.20,739.60,48.39 745.20,510.40,42.29"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="229.28" shape="748.40,739.60,48.39 748.40,510.40,42.29"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="229.20" shape="754.80,760.40,48.39 754.80,989.60,48.39"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="229.20" shape="751.60,760.40,48.39 751.60,989.60,48.39"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="229.30" shape="760.40,745.20,48.39 989.60,745.20,41.67"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="229.30" shape="760.40,748.40,48.39 989.60,748.40,41.67"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="229.23" shape="739.60,1004.80,48.21 510.40,1004.80,44.26"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="229.23" shape="739.60,1001.60,48.21 510.40,1001.60,44.26"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="229.20" shape="745.20,989.60,48.39 745.20,760.40,48.39"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="229.20" shape="748.40,989.60,48.39 748.40,760.40,48.39"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="229.28" shape="754.80,1010.40,48.39 754.80,1239.60,42.29"/>
        <lane id="D4D5_1" index="1" speed="13.89" length="229.28" shape="751.60,1010.40,48.39 751.60,1239.60,42.29"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="229.30" shape="760.40,995.20,48.39 989.60,995.20,41.67"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="229.30" shape="760.40,998.40,48.39 989.60,998.40,41.67"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="229.22" shape="739.60,1254.80,42.15 510.40,1254.80,39.08"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="229.22" shape="739.60,1251.60,42.15 510.40,1251.60,39.08"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="229.28" shape="745.20,1239.60,42.29 745.20,1010.40,48.39"/>
        <lane id="D5D4_1" index="1" speed="13.89" length="229.28" shape="748.40,1239.60,42.29 748.40,1010.40,48.39"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="229.39" shape="754.80,1260.40,42.29 754.80,1489.60,32.84"/>
        <lane id="D5D6_1" index="1" speed="13.89" length="229.39" shape="751.60,1260.40,42.29 751.60,1489.60,32.84"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="13.89" length="229.30" shape="760.40,1245.20,42.29 989.60,1245.20,35.56"/>
        <lane id="D5E5_1" index="1" speed="13.89" length="229.30" shape="760.40,1248.40,42.29 989.60,1248.40,35.56"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="13.89" length="229.21" shape="739.60,1504.80,32.76 510.40,1504.80,31.08"/>
        <lane id="D6C6_1" index="1" speed="13.89" length="229.21" shape="739.60,1501.60,32.76 510.40,1501.60,31.08"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="13.89" length="229.39" shape="745.20,1489.60,32.84 745.20,1260.40,42.29"/>
        <lane id="D6D5_1" index="1" speed="13.89" length="229.39" shape="748.40,1489.60,32.84 748.40,1260.40,42.29"/>
    </edge>
    <edge id="D6D7" from="D6" to="D7" priority="-1">
        <lane id="D6D7_0" index="0" speed="13.89" length="229.39" shape="754.80,1510.40,32.84 754.80,1739.60,23.60"/>
        <lane id="D6D7_1" index="1" speed="13.89" length="229.39" shape="751.60,1510.40,32.84 751.60,1739.60,23.60"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="13.89" length="229.30" shape="760.40,1495.20,32.84 989.60,1495.20,26.12"/>
        <lane id="D6E6_1" index="1" speed="13.89" length="229.30" shape="760.40,1498.40,32.84 989.60,1498.40,26.12"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="-1">
        <lane id="D7C7_0" index="0" speed="13.89" length="229.20" shape="739.60,1754.80,23.59 510.40,1754.80,23.25"/>
        <lane id="D7C7_1" index="1" speed="13.89" length="229.20" shape="739.60,1751.60,23.59 510.40,1751.60,23.25"/>
    </edge>
    <edge id="D7D6" from="D7" to="D6" priority="-1">
        <lane id="D7D6_0" index="0" speed="13.89" length="229.39" shape="745.20,1739.60,23.60 745.20,1510.40,32.84"/>
        <lane id="D7D6_1" index="1" speed="13.89" length="229.39" shape="748.40,1739.60,23.60 748.40,1510.40,32.84"/>
    </edge>
    <edge id="D7E7" from="D7" to="E7" priority="-1">
        <lane id="D7E7_0" index="0" speed="13.89" length="229.30" shape="760.40,1745.20,23.60 989.60,1745.20,16.88"/>
        <lane id="D7E7_1" index="1" speed="13.89" length="229.30" shape="760.40,1748.40,23.60 989.60,1748.40,16.88"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="229.30" shape="989.60,4.80,16.88 760.40,4.80,23.60"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="229.30" shape="989.60,1.60,16.88 760.40,1.60,23.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="229.39" shape="1004.80,10.40,16.88 1004.80,239.60,26.12"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="229.39" shape="1001.60,10.40,16.88 1001.60,239.60,26.12"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="-1">
        <lane id="E0F0_0" index="0" speed="13.89" length="229.44" shape="1010.40,-4.80,16.88 1239.60,-4.80,6.36"/>
        <lane id="E0F0_1" index="1" speed="13.89" length="229.44" shape="1010.40,-1.60,16.88 1239.60,-1.60,6.36"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="229.30" shape="989.60,254.80,26.12 760.40,254.80,32.84"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="229.30" shape="989.60,251.60,26.12 760.40,251.60,32.84"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="229.39" shape="995.20,239.60,26.12 995.20,10.40,16.88"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="229.39" shape="998.40,239.60,26.12 998.40,10.40,16.88"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="229.39" shape="1004.80,260.40,26.12 1004.80,489.60,35.56"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="229.39" shape="1001.60,260.40,26.12 1001.60,489.60,35.56"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="-1">
        <lane id="E1F1_0" index="0" speed="13.89" length="229.51" shape="1010.40,245.20,26.12 1239.60,245.20,14.13"/>
        <lane id="E1F1_1" index="1" speed="13.89" length="229.51" shape="1010.40,248.40,26.12 1239.60,248.40,14.13"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="229.30" shape="989.60,504.80,35.56 760.40,504.80,42.29"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="229.30" shape="989.60,501.60,35.56 760.40,501.60,42.29"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="229.39" shape="995.20,489.60,35.56 995.20,260.40,26.12"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="229.39" shape="998.40,489.60,35.56 998.40,260.40,26.12"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="229.28" shape="1004.80,510.40,35.56 1004.80,739.60,41.67"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="229.28" shape="1001.60,510.40,35.56 1001.60,739.60,41.67"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="-1">
        <lane id="E2F2_0" index="0" speed="13.89" length="229.60" shape="1010.40,495.20,35.56 1239.60,495.20,22.06"/>
        <lane id="E2F2_1" index="1" speed="13.89" length="229.60" shape="1010.40,498.40,35.56 1239.60,498.40,22.06"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="229.30" shape="989.60,754.80,41.67 760.40,754.80,48.39"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="229.30" shape="989.60,751.60,41.67 760.40,751.60,48.39"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="229.28" shape="995.20,739.60,41.67 995.20,510.40,35.56"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="229.28" shape="998.40,739.60,41.67 998.40,510.40,35.56"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="229.20" shape="1004.80,760.40,41.67 1004.80,989.60,41.67"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="229.20" shape="1001.60,760.40,41.67 1001.60,989.60,41.67"/>
    </edge>
    <edge id="E3F3" from="E3" to="F3" priority="-1">
        <lane id="E3F3_0" index="0" speed="13.89" length="229.66" shape="1010.40,745.20,41.67 1239.60,745.20,27.20"/>
        <lane id="E3F3_1" index="1" speed="13.89" length="229.66" shape="1010.40,748.40,41.67 1239.60,748.40,27.20"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="229.30" shape="989.60,1004.80,41.67 760.40,1004.80,48.39"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="229.30" shape="989.60,1001.60,41.67 760.40,1001.60,48.39"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="229.20" shape="995.20,989.60,41.67 995.20,760.40,41.67"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="229.20" shape="998.40,989.60,41.67 998.40,760.40,41.67"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="229.28" shape="1004.80,1010.40,41.67 1004.80,1239.60,35.56"/>
        <lane id="E4E5_1" index="1" speed="13.89" length="229.28" shape="1001.60,1010.40,41.67 1001.60,1239.60,35.56"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="-1">
        <lane id="E4F4_0" index="0" speed="13.89" length="229.66" shape="1010.40,995.20,41.67 1239.60,995.20,27.20"/>
        <lane id="E4F4_1" index="1" speed="13.89" length="229.66" shape="1010.40,998.40,41.67 1239.60,998.40,27.20"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="229.30" shape="989.60,1254.80,35.56 760.40,1254.80,42.29"/>
        <lane id="E5D5_1" index="1" speed="13.89" length="229.30" shape="989.60,1251.60,35.56 760.40,1251.60,42.29"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="229.28" shape="995.20,1239.60,35.56 995.20,1010.40,41.67"/>
        <lane id="E5E4_1" index="1" speed="13.89" length="229.28" shape="998.40,1239.60,35.56 998.40,1010.40,41.67"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="13.89" length="229.39" shape="1004.80,1260.40,35.56 1004.80,1489.60,26.12"/>
        <lane id="E5E6_1" index="1" speed="13.89" length="229.39" shape="1001.60,1260.40,35.56 1001.60,1489.60,26.12"/>
    </edge>
    <edge id="E5F5" from="E5" to="F5" priority="-1">
        <lane id="E5F5_0" index="0" speed="13.89" length="229.60" shape="1010.40,1245.20,35.56 1239.60,1245.20,22.06"/>
        <lane id="E5F5_1" index="1" speed="13.89" length="229.60" shape="1010.40,1248.40,35.56 1239.60,1248.40,22.06"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" speed="13.89" length="229.30" shape="989.60,1504.80,26.12 760.40,1504.80,32.84"/>
        <lane id="E6D6_1" index="1" speed="13.89" length="229.30" shape="989.60,1501.60,26.12 760.40,1501.60,32.84"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="13.89" length="229.39" shape="995.20,1489.60,26.12 995.20,1260.40,35.56"/>
        <lane id="E6E5_1" index="1" speed="13.89" length="229.39" shape="998.40,1489.60,26.12 998.40,1260.40,35.56"/>
    </edge>
    <edge id="E6E7" from="E6" to="E7" priority="-1">
        <lane id="E6E7_0" index="0" speed="13.89" length="229.39" shape="1004.80,1510.40,26.12 1004.80,1739.60,16.88"/>
        <lane id="E6E7_1" index="1" speed="13.89" length="229.39" shape="1001.60,1510.40,26.12 1001.60,1739.60,16.88"/>
    </edge>
    <edge id="E6F6" from="E6" to="F6" priority="-1">
        <lane id="E6F6_0" index="0" speed="13.89" length="229.51" shape="1010.40,1495.20,26.12 1239.60,1495.20,14.13"/>
        <lane id="E6F6_1" index="1" speed="13.89" length="229.51" shape="1010.40,1498.40,26.12 1239.60,1498.40,14.13"/>
    </edge>
    <edge id="E7D7" from="E7" to="D7" priority="-1">
        <lane id="E7D7_0" index="0" speed="13.89" length="229.30" shape="989.60,1754.80,16.88 760.40,1754.80,23.60"/>
        <lane id="E7D7_1" index="1" speed="13.89" length="229.30" shape="989.60,1751.60,16.88 760.40,1751.60,23.60"/>
    </edge>
    <edge id="E7E6" from="E7" to="E6" priority="-1">
        <lane id="E7E6_0" index="0" speed="13.89" length="229.39" shape="995.20,1739.60,16.88 995.20,1510.40,26.12"/>
        <lane id="E7E6_1" index="1" speed="13.89" length="229.39" shape="998.40,1739.60,16.88 998.40,1510.40,26.12"/>
    </edge>
    <edge id="E7F7" from="E7" to="F7" priority="-1">
        <lane id="E7F7_0" index="0" speed="13.89" length="229.44" shape="1010.40,1745.20,16.88 1239.60,1745.20,6.36"/>
        <lane id="E7F7_1" index="1" speed="13.89" length="229.44" shape="1010.40,1748.40,16.88 1239.60,1748.40,6.36"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="-1">
        <lane id="F0E0_0" index="0" speed="13.89" length="229.44" shape="1239.60,4.80,6.36 1010.40,4.80,16.88"/>
        <lane id="F0E0_1" index="1" speed="13.89" length="229.44" shape="1239.60,1.60,6.36 1010.40,1.60,16.88"/>
    </edge>
    <edge id="F0F1" from="F0" to="F1" priority="-1">
        <lane id="F0F1_0" index="0" speed="13.89" length="229.33" shape="1254.80,10.40,6.36 1254.80,239.60,14.13"/>
        <lane id="F0F1_1" index="1" speed="13.89" length="229.33" shape="1251.60,10.40,6.36 1251.60,239.60,14.13"/>
    </edge>
    <edge id="F0G0" from="F0" to="G0" priority="-1">
        <lane id="F0G0_0" index="0" speed="13.89" length="229.39" shape="1260.40,-4.80,6.36 1489.60,-4.80,-2.90"/>
        <lane id="F0G0_1" index="1" speed="13.89" length="229.39" shape="1260.40,-1.60,6.36 1489.60,-1.60,-2.90"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="-1">
        <lane id="F1E1_0" index="0" speed="13.89" length="229.51" shape="1239.60,254.80,14.13 1010.40,254.80,26.12"/>
        <lane id="F1E1_1" index="1" speed="13.89" length="229.51" shape="1239.60,251.60,14.13 1010.40,251.60,26.12"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="-1">
        <lane id="F1F0_0" index="0" speed="13.89" length="229.33" shape="1245.20,239.60,14.13 1245.20,10.40,6.36"/>
        <lane id="F1F0_1" index="1" speed="13.89" length="229.33" shape="1248.40,239.60,14.13 1248.40,10.40,6.36"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="-1">
        <lane id="F1F2_0" index="0" speed="13.89" length="229.34" shape="1254.80,260.40,14.13 1254.80,489.60,22.06"/>
        <lane id="F1F2_1" index="1" speed="13.89" length="229.34" shape="1251.60,260.40,14.13 1251.60,489.60,22.06"/>
    </edge>
    <edge id="F1G1" from="F1" to="G1" priority="-1">
        <lane id="F1G1_0" index="0" speed="13.89" length="229.49" shape="1260.40,245.20,14.13 1489.60,245.20,2.59"/>
        <lane id="F1G1_1" index="1" speed="13.89" length="229.49" shape="1260.40,248.40,14.13 1489.60,248.40,2.59"/>
    </edge>
    <edge id="F2E2" from="F2" to="E2" priority="-1">
        <lane id="F2E2_0" index="0" speed="13.89" length="229.60" shape="1239.60,504.80,22.06 1010.40,504.80,35.56"/>
        <lane id="F2E2_1" index="1" speed="13.89" length="229.60" shape="1239.60,501.60,22.06 1010.40,501.60,35.56"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="-1">
        <lane id="F2F1_0" index="0" speed="13.89" length="229.34" shape="1245.20,489.60,22.06 1245.20,260.40,14.13"/>
        <lane id="F2F1_1" index="1" speed="13.89" length="229.34" shape="1248.40,489.60,22.06 1248.40,260.40,14.13"/>
    </edge>
    <edge id="F2F3" from="F2" to="F3" priority="-1">
        <lane id="F2F3_0" index="0" speed="13.89" length="229.26" shape="1254.80,510.40,22.06 1254.80,739.60,27.20"/>
        <lane id="F2F3_1" index="1" speed="13.89" length="229.26" shape="1251.60,510.40,22.06 1251.60,739.60,27.20"/>
    </edge>
    <edge id="F2G2" from="F2" to="G2" priority="-1">
        <lane id="F2G2_0" index="0" speed="13.89" length="229.62" shape="1260.40,495.20,22.06 1489.60,495.20,8.20"/>
        <lane id="F2G2_1" index="1" speed="13.89" length="229.62" shape="1260.40,498.40,22.06 1489.60,498.40,8.20"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="-1">
        <lane id="F3E3_0" index="0" speed="13.89" length="229.66" shape="1239.60,754.80,27.20 1010.40,754.80,41.67"/>
        <lane id="F3E3_1" index="1" speed="13.89" length="229.66" shape="1239.60,751.60,27.20 1010.40,751.60,41.67"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="-1">
        <lane id="F3F2_0" index="0" speed="13.89" length="229.26" shape="1245.20,739.60,27.20 1245.20,510.40,22.06"/>
        <lane id="F3F2_1" index="1" speed="13.89" length="229.26" shape="1248.40,739.60,27.20 1248.40,510.40,22.06"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="-1">
        <lane id="F3F4_0" index="0" speed="13.89" length="229.20" shape="1254.80,760.40,27.20 1254.80,989.60,27.20"/>
        <lane id="F3F4_1" index="1" speed="13.89" length="229.20" shape="1251.60,760.40,27.20 1251.60,989.60,27.20"/>
    </edge>
    <edge id="F3G3" from="F3" to="G3" priority="-1">
        <lane id="F3G3_0" index="0" speed="13.89" length="229.71" shape="1260.40,745.20,27.20 1489.60,745.20,11.83"/>
        <lane id="F3G3_1" index="1" speed="13.89" length="229.71" shape="1260.40,748.40,27.20 1489.60,748.40,11.83"/>
    </edge>
    <edge id="F4E4" from="F4" to="E4" priority="-1">
        <lane id="F4E4_0" index="0" speed="13.89" length="229.66" shape="1239.60,1004.80,27.20 1010.40,1004.80,41.67"/>
        <lane id="F4E4_1" index="1" speed="13.89" length="229.66" shape="1239.60,1001.60,27.20 1010.40,1001.60,41.67"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="-1">
        <lane id="F4F3_0" index="0" speed="13.89" length="229.20" shape="1245.20,989.60,27.20 1245.20,760.40,27.20"/>
        <lane id="F4F3_1" index="1" speed="13.89" length="229.20" shape="1248.40,989.60,27.20 1248.40,760.40,27.20"/>
    </edge>
    <edge id="F4F5" from="F4" to="F5" priority="-1">
        <lane id="F4F5_0" index="0" speed="13.89" length="229.26" shape="1254.80,1010.40,27.20 1254.80,1239.60,22.06"/>
        <lane id="F4F5_1" index="1" speed="13.89" length="229.26" shape="1251.60,1010.40,27.20 1251.60,1239.60,22.06"/>
    </edge>
    <edge id="F4G4" from="F4" to="G4" priority="-1">
        <lane id="F4G4_0" index="0" speed="13.89" length="229.71" shape="1260.40,995.20,27.20 1489.60,995.20,11.83"/>
        <lane id="F4G4_1" index="1" speed="13.89" length="229.71" shape="1260.40,998.40,27.20 1489.60,998.40,11.83"/>
    </edge>
    <edge id="F5E5" from="F5" to="E5" priority="-1">
        <lane id="F5E5_0" index="0" speed="13.89" length="229.60" shape="1239.60,1254.80,22.06 1010.40,1254.80,35.56"/>
        <lane id="F5E5_1" index="1" speed="13.89" length="229.60" shape="1239.60,1251.60,22.06 1010.40,1251.60,35.56"/>
    </edge>
    <edge id="F5F4" from="F5" to="F4" priority="-1">
        <lane id="F5F4_0" index="0" speed="13.89" length="229.26" shape="1245.20,1239.60,22.06 1245.20,1010.40,27.20"/>
        <lane id="F5F4_1" index="1" speed="13.89" length="229.26" shape="1248.40,1239.60,22.06 1248.40,1010.40,27.20"/>
    </edge>
    <edge id="F5F6" from="F5" to="F6" priority="-1">
        <lane id="F5F6_0" index="0" speed="13.89" length="229.34" shape="1254.80,1260.40,22.06 1254.80,1489.60,14.13"/>
        <lane id="F5F6_1" index="1" speed="13.89" length="229.34" shape="1251.60,1260.40,22.06 1251.60,1489.60,14.13"/>
    </edge>
    <edge id="F5G5" from="F5" to="G5" priority="-1">
        <lane id="F5G5_0" index="0" speed="13.89" length="229.62" shape="1260.40,1245.20,22.06 1489.60,1245.20,8.20"/>
        <lane id="F5G5_1" index="1" speed="13.89" length="229.62" shape="1260.40,1248.40,22.06 1489.60,1248.40,8.20"/>
    </edge>
    <edge id="F6E6" from="F6" to="E6" priority="-1">
        <lane id="F6E6_0" index="0" speed="13.89" length="229.51" shape="1239.60,1504.80,14.13 1010.40,1504.80,26.12"/>
        <lane id="F6E6_1" index="1" speed="13.89" length="229.51" shape="1239.60,1501.60,14.13 1010.40,1501.60,26.12"/>
    </edge>
    <edge id="F6F5" from="F6" to="F5" priority="-1">
        <lane id="F6F5_0" index="0" speed="13.89" length="229.34" shape="1245.20,1489.60,14.13 1245.20,1260.40,22.06"/>
        <lane id="F6F5_1" index="1" speed="13.89" length="229.34" shape="1248.40,1489.60,14.13 1248.40,1260.40,22.06"/>
    </edge>
    <edge id="F6F7" from="F6" to="F7" priority="-1">
        <lane id="F6F7_0" index="0" speed="13.89" length="229.33" shape="1254.80,1510.40,14.13 1254.80,1739.60,6.36"/>
        <lane id="F6F7_1" index="1" speed="13.89" length="229.33" shape="1251.60,1510.40,14.13 1251.60,1739.60,6.36"/>
    </edge>
    <edge id="F6G6" from="F6" to="G6" priority="-1">
        <lane id="F6G6_0" index="0" speed="13.89" length="229.49" shape="1260.40,1495.20,14.13 1489.60,1495.20,2.59"/>
        <lane id="F6G6_1" index="1" speed="13.89" length="229.49" shape="1260.40,1498.40,14.13 1489.60,1498.40,2.59"/>
    </edge>
    <edge id="F7E7" from="F7" to="E7" priority="-1">
        <lane id="F7E7_0" index="0" speed="13.89" length="229.44" shape="1239.60,1754.80,6.36 1010.40,1754.80,16.88"/>
        <lane id="F7E7_1" index="1" speed="13.89" length="229.44" shape="1239.60,1751.60,6.36 1010.40,1751.60,16.88"/>
    </edge>
    <edge id="F7F6" from="F7" to="F6" priority="-1">
        <lane id="F7F6_0" index="0" speed="13.89" length="229.33" shape="1245.20,1739.60,6.36 1245.20,1510.40,14.13"/>
        <lane id="F7F6_1" index="1" speed="13.89" length="229.33" shape="1248.40,1739.60,6.36 1248.40,1510.40,14.13"/>
    </edge>
    <edge id="F7G7" from="F7" to="G7" priority="-1">
        <lane id="F7G7_0" index="0" speed="13.89" length="229.39" shape="1260.40,1745.20,6.36 1489.60,1745.20,-2.90"/>
        <lane id="F7G7_1" index="1" speed="13.89" length="229.39" shape="1260.40,1748.40,6.36 1489.60,1748.40,-2.90"/>
    </edge>
    <edge id="G0F0" from="G0" to="F0" priority="-1">
        <lane id="G0F0_0" index="0" speed="13.89" length="229.39" shape="1489.60,4.80,-2.90 1260.40,4.80,6.36"/>
        <lane id="G0F0_1" index="1" speed="13.89" length="229.39" shape="1489.60,1.60,-2.90 1260.40,1.60,6.36"/>
    </edge>
    <edge id="G0G1" from="G0" to="G1" priority="-1">
        <lane id="G0G1_0" index="0" speed="13.89" length="229.27" shape="1504.80,10.40,-2.90 1504.80,239.60,2.59"/>
        <lane id="G0G1_1" index="1" speed="13.89" length="229.27" shape="1501.60,10.40,-2.90 1501.60,239.60,2.59"/>
    </edge>
    <edge id="G0H0" from="G0" to="H0" priority="-1">
        <lane id="G0H0_0" index="0" speed="13.89" length="233.23" shape="1510.40,-4.80,-3.06 1743.60,-4.80,-6.64"/>
        <lane id="G0H0_1" index="1" speed="13.89" length="233.23" shape="1510.40,-1.60,-3.06 1743.60,-1.60,-6.64"/>
    </edge>
    <edge id="G1F1" from="G1" to="F1" priority="-1">
        <lane id="G1F1_0" index="0" speed="13.89" length="229.49" shape="1489.60,254.80,2.59 1260.40,254.80,14.13"/>
        <lane id="G1F1_1" index="1" speed="13.89" length="229.49" shape="1489.60,251.60,2.59 1260.40,251.60,14.13"/>
    </edge>
    <edge id="G1G0" from="G1" to="G0" priority="-1">
        <lane id="G1G0_0" index="0" speed="13.89" length="229.27" shape="1495.20,239.60,2.59 1495.20,10.40,-2.90"/>
        <lane id="G1G0_1" index="1" speed="13.89" length="229.27" shape="1498.40,239.60,2.59 1498.40,10.40,-2.90"/>
    </edge>
    <edge id="G1G2" from="G1" to="G2" priority="-1">
        <lane id="G1G2_0" index="0" speed="13.89" length="229.27" shape="1504.80,260.40,2.59 1504.80,489.60,8.20"/>
        <lane id="G1G2_1" index="1" speed="13.89" length="229.27" shape="1501.60,260.40,2.59 1501.60,489.60,8.20"/>
    </edge>
    <edge id="G1H1" from="G1" to="H1" priority="-1">
        <lane id="G1H1_0" index="0" speed="13.89" length="229.28" shape="1510.40,245.20,2.59 1739.60,245.20,-3.48"/>
        <lane id="G1H1_1" index="1" speed="13.89" length="229.28" shape="1510.40,248.40,2.59 1739.60,248.40,-3.48"/>
    </edge>
    <edge id="G2F2" from="G2" to="F2" priority="-1">
        <lane id="G2F2_0" index="0" speed="13.89" length="229.62" shape="1489.60,504.80,8.20 1260.40,504.80,22.06"/>
        <lane id="G2F2_1" index="1" speed="13.89" length="229.62" shape="1489.60,501.60,8.20 1260.40,501.60,22.06"/>
    </edge>
    <edge id="G2G1" from="G2" to="G1" priority="-1">
        <lane id="G2G1_0" index="0" speed="13.89" length="229.27" shape="1495.20,489.60,8.20 1495.20,260.40,2.59"/>
        <lane id="G2G1_1" index="1" speed="13.89" length="229.27" shape="1498.40,489.60,8.20 1498.40,260.40,2.59"/>
    </edge>
    <edge id="G2G3" from="G2" to="G3" priority="-1">
        <lane id="G2G3_0" index="0" speed="13.89" length="229.22" shape="1504.80,510.40,8.35 1504.80,739.60,11.68"/>
        <lane id="G2G3_1" index="1" speed="13.89" length="229.22" shape="1501.60,510.40,8.35 1501.60,739.60,11.68"/>
    </edge>
    <edge id="G2H2" from="G2" to="H2" priority="-1">
        <lane id="G2H2_0" index="0" speed="13.89" length="229.35" shape="1510.40,495.20,8.20 1739.60,495.20,-0.15"/>
        <lane id="G2H2_1" index="1" speed="13.89" length="229.35" shape="1510.40,498.40,8.20 1739.60,498.40,-0.15"/>
    </edge>
    <edge id="G3F3" from="G3" to="F3" priority="-1">
        <lane id="G3F3_0" index="0" speed="13.89" length="229.71" shape="1489.60,754.80,11.83 1260.40,754.80,27.20"/>
        <lane id="G3F3_1" index="1" speed="13.89" length="229.71" shape="1489.60,751.60,11.83 1260.40,751.60,27.20"/>
    </edge>
    <edge id="G3G2" from="G3" to="G2" priority="-1">
        <lane id="G3G2_0" index="0" speed="13.89" length="229.22" shape="1495.20,739.60,11.68 1495.20,510.40,8.35"/>
        <lane id="G3G2_1" index="1" speed="13.89" length="229.22" shape="1498.40,739.60,11.68 1498.40,510.40,8.35"/>
    </edge>
    <edge id="G3G4" from="G3" to="G4" priority="-1">
        <lane id="G3G4_0" index="0" speed="13.89" length="229.20" shape="1504.80,760.40,11.83 1504.80,989.60,11.83"/>
        <lane id="G3G4_1" index="1" speed="13.89" length="229.20" shape="1501.60,760.40,11.83 1501.60,989.60,11.83"/>
    </edge>
    <edge id="G3H3" from="G3" to="H3" priority="-1">
        <lane id="G3H3_0" index="0" speed="13.89" length="229.41" shape="1510.40,745.20,11.83 1739.60,745.20,2.01"/>
        <lane id="G3H3_1" index="1" speed="13.89" length="229.41" shape="1510.40,748.40,11.83 1739.60,748.40,2.01"/>
    </edge>
    <edge id="G4F4" from="G4" to="F4" priority="-1">
        <lane id="G4F4_0" index="0" speed="13.89" length="229.71" shape="1489.60,1004.80,11.83 1260.40,1004.80,27.20"/>
        <lane id="G4F4_1" index="1" speed="13.89" length="229.71" shape="1489.60,1001.60,11.83 1260.40,1001.60,27.20"/>
    </edge>
    <edge id="G4G3" from="G4" to="G3" priority="-1">
        <lane id="G4G3_0" index="0" speed="13.89" length="229.20" shape="1495.20,989.60,11.83 1495.20,760.40,11.83"/>
        <lane id="G4G3_1" index="1" speed="13.89" length="229.20" shape="1498.40,989.60,11.83 1498.40,760.40,11.83"/>
    </edge>
    <edge id="G4G5" from="G4" to="G5" priority="-1">
        <lane id="G4G5_0" index="0" speed="13.89" length="229.22" shape="1504.80,1010.40,11.68 1504.80,1239.60,8.35"/>
        <lane id="G4G5_1" index="1" speed="13.89" length="229.22" shape="1501.60,1010.40,11.68 1501.60,1239.60,8.35"/>
    </edge>
    <edge id="G4H4" from="G4" to="H4" priority="-1">
        <lane id="G4H4_0" index="0" speed="13.89" length="229.41" shape="1510.40,995.20,11.83 1739.60,995.20,2.01"/>
        <lane id="G4H4_1" index="1" speed="13.89" length="229.41" shape="1510.40,998.40,11.83 1739.60,998.40,2.01"/>
    </edge>
    <edge id="G5F5" from="G5" to="F5" priority="-1">
        <lane id="G5F5_0" index="0" speed="13.89" length="229.62" shape="1489.60,1254.80,8.20 1260.40,1254.80,22.06"/>
        <lane id="G5F5_1" index="1" speed="13.89" length="229.62" shape="1489.60,1251.60,8.20 1260.40,1251.60,22.06"/>
    </edge>
    <edge id="G5G4" from="G5" to="G4" priority="-1">
        <lane id="G5G4_0" index="0" speed="13.89" length="229.22" shape="1495.20,1239.60,8.35 1495.20,1010.40,11.68"/>
        <lane id="G5G4_1" index="1" speed="13.89" length="229.22" shape="1498.40,1239.60,8.35 1498.40,1010.40,11.68"/>
    </edge>
    <edge id="G5G6" from="G5" to="G6" priority="-1">
        <lane id="G5G6_0" index="0" speed="13.89" length="229.27" shape="1504.80,1260.40,8.20 1504.80,1489.60,2.59"/>
        <lane id="G5G6_1" index="1" speed="13.89" length="229.27" shape="1501.60,1260.40,8.20 1501.60,1489.60,2.59"/>
    </edge>
    <edge id="G5H5" from="G5" to="H5" priority="-1">
        <lane id="G5H5_0" index="0" speed="13.89" length="229.35" shape="1510.40,1245.20,8.20 1739.60,1245.20,-0.15"/>
        <lane id="G5H5_1" index="1" speed="13.89" length="229.35" shape="1510.40,1248.40,8.20 1739.60,1248.40,-0.15"/>
    </edge>
    <edge id="G6F6" from="G6" to="F6" priority="-1">
        <lane id="G6F6_0" index="0" speed="13.89" length="229.49" shape="1489.60,1504.80,2.59 1260.40,1504.80,14.13"/>
        <lane id="G6F6_1" index="1" speed="13.89" length="229.49" shape="1489.60,1501.60,2.59 1260.40,1501.60,14.13"/>
    </edge>
    <edge id="G6G5" from="G6" to="G5" priority="-1">
        <lane id="G6G5_0" index="0" speed="13.89" length="229.27" shape="1495.20,1489.60,2.59 1495.20,1260.40,8.20"/>
        <lane id="G6G5_1" index="1" speed="13.89" length="229.27" shape="1498.40,1489.60,2.59 1498.40,1260.40,8.20"/>
    </edge>
    <edge id="G6G7" from="G6" to="G7" priority="-1">
        <lane id="G6G7_0" index="0" speed="13.89" length="229.27" shape="1504.80,1510.40,2.59 1504.80,1739.60,-2.90"/>
        <lane id="G6G7_1" index="1" speed="13.89" length="229.27" shape="1501.60,1510.40,2.59 1501.60,1739.60,-2.90"/>
    </edge>
    <edge id="G6H6" from="G6" to="H6" priority="-1">
        <lane id="G6H6_0" index="0" speed="13.89" length="229.28" shape="1510.40,1495.20,2.59 1739.60,1495.20,-3.48"/>
        <lane id="G6H6_1" index="1" speed="13.89" length="229.28" shape="1510.40,1498.40,2.59 1739.60,1498.40,-3.48"/>
    </edge>
    <edge id="G7F7" from="G7" to="F7" priority="-1">
        <lane id="G7F7_0" index="0" speed="13.89" length="229.39" shape="1489.60,1754.80,-2.90 1260.40,1754.80,6.36"/>
        <lane id="G7F7_1" index="1" speed="13.89" length="229.39" shape="1489.60,1751.60,-2.90 1260.40,1751.60,6.36"/>
    </edge>
    <edge id="G7G6" from="G7" to="G6" priority="-1">
        <lane id="G7G6_0" index="0" speed="13.89" length="229.27" shape="1495.20,1739.60,-2.90 1495.20,1510.40,2.59"/>
        <lane id="G7G6_1" index="1" speed="13.89" length="229.27" shape="1498.40,1739.60,-2.90 1498.40,1510.40,2.59"/>
    </edge>
    <edge id="G7H7" from="G7" to="H7" priority="-1">
        <lane id="G7H7_0" index="0" speed="13.89" length="233.23" shape="1510.40,1745.20,-3.06 1743.60,1745.20,-6.64"/>
        <lane id="G7H7_1" index="1" speed="13.89" length="233.23" shape="1510.40,1748.40,-3.06 1743.60,1748.40,-6.64"/>
    </edge>
    <edge id="H0G0" from="H0" to="G0" priority="-1">
        <lane id="H0G0_0" index="0" speed="13.89" length="233.23" shape="1743.60,4.80,-6.64 1510.40,4.80,-3.06"/>
        <lane id="H0G0_1" index="1" speed="13.89" length="233.23" shape="1743.60,1.60,-6.64 1510.40,1.60,-3.06"/>
    </edge>
    <edge id="H0H1" from="H0" to="H1" priority="-1">
        <lane id="H0H1_0" index="0" speed="13.89" length="233.22" shape="1754.80,6.40,-6.66 1754.80,239.60,-3.62"/>
        <lane id="H0H1_1" index="1" speed="13.89" length="233.22" shape="1751.60,6.40,-6.66 1751.60,239.60,-3.62"/>
    </edge>
    <edge id="H1G1" from="H1" to="G1" priority="-1">
        <lane id="H1G1_0" index="0" speed="13.89" length="229.28" shape="1739.60,254.80,-3.48 1510.40,254.80,2.59"/>
        <lane id="H1G1_1" index="1" speed="13.89" length="229.28" shape="1739.60,251.60,-3.48 1510.40,251.60,2.59"/>
    </edge>
    <edge id="H1H0" from="H1" to="H0" priority="-1">
        <lane id="H1H0_0" index="0" speed="13.89" length="233.22" shape="1745.20,239.60,-3.62 1745.20,6.40,-6.66"/>
        <lane id="H1H0_1" index="1" speed="13.89" length="233.22" shape="1748.40,239.60,-3.62 1748.40,6.40,-6.66"/>
    </edge>
    <edge id="H1H2" from="H1" to="H2" priority="-1">
        <lane id="H1H2_0" index="0" speed="13.89" length="229.22" shape="1754.80,260.40,-3.34 1754.80,489.60,-0.29"/>
        <lane id="H1H2_1" index="1" speed="13.89" length="229.22" shape="1751.60,260.40,-3.34 1751.60,489.60,-0.29"/>
    </edge>
    <edge id="H2G2" from="H2" to="G2" priority="-1">
        <lane id="H2G2_0" index="0" speed="13.89" length="229.35" shape="1739.60,504.80,-0.15 1510.40,504.80,8.20"/>
        <lane id="H2G2_1" index="1" speed="13.89" length="229.35" shape="1739.60,501.60,-0.15 1510.40,501.60,8.20"/>
    </edge>
    <edge id="H2H1" from="H2" to="H1" priority="-1">
        <lane id="H2H1_0" index="0" speed="13.89" length="229.22" shape="1745.20,489.60,-0.29 1745.20,260.40,-3.34"/>
        <lane id="H2H1_1" index="1" speed="13.89" length="229.22" shape="1748.40,489.60,-0.29 1748.40,260.40,-3.34"/>
    </edge>
    <edge id="H2H3" from="H2" to="H3" priority="-1">
        <lane id="H2H3_0" index="0" speed="13.89" length="229.21" shape="1754.80,510.40,-0.06 1754.80,739.60,1.92"/>
        <lane id="H2H3_1" index="1" speed="13.89" length="229.21" shape="1751.60,510.40,-0.06 1751.60,739.60,1.92"/>
    </edge>
    <edge id="H3G3" from="H3" to="G3" priority="-1">
        <lane id="H3G3_0" index="0" speed="13.89" length="229.41" shape="1739.60,754.80,2.01 1510.40,754.80,11.83"/>
        <lane id="H3G3_1" index="1" speed="13.89" length="229.41" shape="1739.60,751.60,2.01 1510.40,751.60,11.83"/>
    </edge>
    <edge id="H3H2" from="H3" to="H2" priority="-1">
        <lane id="H3H2_0" index="0" speed="13.89" length="229.21" shape="1745.20,739.60,1.92 1745.20,510.40,-0.06"/>
        <lane id="H3H2_1" index="1" speed="13.89" length="229.21" shape="1748.40,739.60,1.92 1748.40,510.40,-0.06"/>
    </edge>
    <edge id="H3H4" from="H3" to="H4" priority="-1">
        <lane id="H3H4_0" index="0" speed="13.89" length="229.20" shape="1754.80,760.40,2.01 1754.80,989.60,2.01"/>
        <lane id="H3H4_1" index="1" speed="13.89" length="229.20" shape="1751.60,760.40,2.01 1751.60,989.60,2.01"/>
    </edge>
    <edge id="H4G4" from="H4" to="G4" priority="-1">
        <lane id="H4G4_0" index="0" speed="13.89" length="229.41" shape="1739.60,1004.80,2.01 1510.40,1004.80,11.83"/>
        <lane id="H4G4_1" index="1" speed="13.89" length="229.41" shape="1739.60,1001.60,2.01 1510.40,1001.60,11.83"/>
    </edge>
    <edge id="H4H3" from="H4" to="H3" priority="-1">
        <lane id="H4H3_0" index="0" speed="13.89" length="229.20" shape="1745.20,989.60,2.01 1745.20,760.40,2.01"/>
        <lane id="H4H3_1" index="1" speed="13.89" length="229.20" shape="1748.40,989.60,2.01 1748.40,760.40,2.01"/>
    </edge>
    <edge id="H4H5" from="H4" to="H5" priority="-1">
        <lane id="H4H5_0" index="0" speed="13.89" length="229.21" shape="1754.80,1010.40,1.92 1754.80,1239.60,-0.06"/>
        <lane id="H4H5_1" index="1" speed="13.89" length="229.21" shape="1751.60,1010.40,1.92 1751.60,1239.60,-0.06"/>
    </edge>
    <edge id="H5G5" from="H5" to="G5" priority="-1">
        <lane id="H5G5_0" index="0" speed="13.89" length="229.35" shape="1739.60,1254.80,-0.15 1510.40,1254.80,8.20"/>
        <lane id="H5G5_1" index="1" speed="13.89" length="229.35" shape="1739.60,1251.60,-0.15 1510.40,1251.60,8.20"/>
    </edge>
    <edge id="H5H4" from="H5" to="H4" priority="-1">
        <lane id="H5H4_0" index="0" speed="13.89" length="229.21" shape="1745.20,1239.60,-0.06 1745.20,1010.40,1.92"/>
        <lane id="H5H4_1" index="1" speed="13.89" length="229.21" shape="1748.40,1239.60,-0.06 1748.40,1010.40,1.92"/>
    </edge>
    <edge id="H5H6" from="H5" to="H6" priority="-1">
        <lane id="H5H6_0" index="0" speed="13.89" length="229.22" shape="1754.80,1260.40,-0.29 1754.80,1489.60,-3.34"/>
        <lane id="H5H6_1" index="1" speed="13.89" length="229.22" shape="1751.60,1260.40,-0.29 1751.60,1489.60,-3.34"/>
    </edge>
    <edge id="H6G6" from="H6" to="G6" priority="-1">
        <lane id="H6G6_0" index="0" speed="13.89" length="229.28" shape="1739.60,1504.80,-3.48 1510.40,1504.80,2.59"/>
        <lane id="H6G6_1" index="1" speed="13.89" length="229.28" shape="1739.60,1501.60,-3.48 1510.40,1501.60,2.59"/>
    </edge>
    <edge id="H6H5" from="H6" to="H5" priority="-1">
        <lane id="H6H5_0" index="0" speed="13.89" length="229.22" shape="1745.20,1489.60,-3.34 1745.20,1260.40,-0.29"/>
        <lane id="H6H5_1" index="1" speed="13.89" length="229.22" shape="1748.40,1489.60,-3.34 1748.40,1260.40,-0.29"/>
    </edge>
    <edge id="H6H7" from="H6" to="H7" priority="-1">
        <lane id="H6H7_0" index="0" speed="13.89" length="233.22" shape="1754.80,1510.40,-3.62 1754.80,1743.60,-6.66"/>
        <lane id="H6H7_1" index="1" speed="13.89" length="233.22" shape="1751.60,1510.40,-3.62 1751.60,1743.60,-6.66"/>
    </edge>
    <edge id="H7G7" from="H7" to="G7" priority="-1">
        <lane id="H7G7_0" index="0" speed="13.89" length="233.23" shape="1743.60,1754.80,-6.64 1510.40,1754.80,-3.06"/>
        <lane id="H7G7_1" index="1" speed="13.89" length="233.23" shape="1743.60,1751.60,-6.64 1510.40,1751.60,-3.06"/>
    </edge>
    <edge id="H7H6" from="H7" to="H6" priority="-1">
        <lane id="H7H6_0" index="0" speed="13.89" length="233.22" shape="1745.20,1743.60,-6.66 1745.20,1510.40,-3.62"/>
        <lane id="H7H6_1" index="1" speed="13.89" length="233.22" shape="1748.40,1743.60,-6.66 1748.40,1510.40,-3.62"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="A7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="F0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="F1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="F7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="G0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="G1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="H0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>
    <tlLogic id="H1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="H2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="H3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="H4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="H5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="H6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="H7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="42" state="GGGG"/>
        <phase duration="3"  state="yyyy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="0.00" y="0.00" z="4.77" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40,4.77 6.40,6.40,4.77 6.40,-6.40,4.77 2.49,-6.04,4.77 -0.71,-4.98,4.77 -3.20,-3.20,4.77 -4.98,-0.71,4.77 -6.04,2.49,4.77">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="0.00" y="250.00" z="8.03" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_9_0 :A1_3_0 :A1_3_1 :A1_5_0 :A1_6_0 :A1_7_0 :A1_7_1" shape="-6.40,260.40,8.03 6.40,260.40,8.03 6.84,258.18,8.03 7.40,257.40,8.03 8.18,256.84,8.03 9.18,256.51,8.03 10.40,256.40,8.03 10.40,243.60,8.03 8.18,243.16,8.03 7.40,242.60,8.03 6.84,241.82,8.03 6.51,240.82,8.03 6.40,239.60,8.03 -6.40,239.60,8.03">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="0.00" y="500.00" z="11.36" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_9_0 :A2_3_0 :A2_3_1 :A2_5_0 :A2_6_0 :A2_7_0 :A2_7_1" shape="-6.40,510.40,11.36 6.40,510.40,11.36 6.84,508.18,11.36 7.40,507.40,11.36 8.18,506.84,11.36 9.18,506.51,11.36 10.40,506.40,11.36 10.40,493.60,11.36 8.18,493.16,11.36 7.40,492.60,11.36 6.84,491.82,11.36 6.51,490.82,11.36 6.40,489.60,11.36 -6.40,489.60,11.36">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="0.00" y="750.00" z="13.52" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_9_0 :A3_3_0 :A3_3_1 :A3_5_0 :A3_6_0 :A3_7_0 :A3_7_1" shape="-6.40,760.40,13.52 6.40,760.40,13.52 6.84,758.18,13.52 7.40,757.40,13.52 8.18,756.84,13.52 9.18,756.51,13.52 10.40,756.40,13.52 10.40,743.60,13.52 8.18,743.16,13.52 7.40,742.60,13.52 6.84,741.82,13.52 6.51,740.82,13.52 6.40,739.60,13.52 -6.40,739.60,13.52">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A4" type="traffic_light" x="0.00" y="1000.00" z="13.52" incLanes="A5A4_0 A5A4_1 B4A4_0 B4A4_1 A3A4_0 A3A4_1" intLanes=":A4_0_0 :A4_0_1 :A4_9_0 :A4_3_0 :A4_3_1 :A4_5_0 :A4_6_0 :A4_7_0 :A4_7_1" shape="-6.40,1010.40,13.52 6.40,1010.40,13.52 6.84,1008.18,13.52 7.40,1007.40,13.52 8.18,1006.84,13.52 9.18,1006.51,13.52 10.40,1006.40,13.52 10.40,993.60,13.52 8.18,993.16,13.52 7.40,992.60,13.52 6.84,991.82,13.52 6.51,990.82,13.52 6.40,989.60,13.52 -6.40,989.60,13.52">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A5" type="traffic_light" x="0.00" y="1250.00" z="11.36" incLanes="A6A5_0 A6A5_1 B5A5_0 B5A5_1 A4A5_0 A4A5_1" intLanes=":A5_0_0 :A5_0_1 :A5_9_0 :A5_3_0 :A5_3_1 :A5_5_0 :A5_6_0 :A5_7_0 :A5_7_1" shape="-6.40,1260.40,11.36 6.40,1260.40,11.36 6.84,1258.18,11.36 7.40,1257.40,11.36 8.18,1256.84,11.36 9.18,1256.51,11.36 10.40,1256.40,11.36 10.40,1243.60,11.36 8.18,1243.16,11.36 7.40,1242.60,11.36 6.84,1241.82,11.36 6.51,1240.82,11.36 6.40,1239.60,11.36 -6.40,1239.60,11.36">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A6" type="traffic_light" x="0.00" y="1500.00" z="8.03" incLanes="A7A6_0 A7A6_1 B6A6_0 B6A6_1 A5A6_0 A5A6_1" intLanes=":A6_0_0 :A6_0_1 :A6_9_0 :A6_3_0 :A6_3_1 :A6_5_0 :A6_6_0 :A6_7_0 :A6_7_1" shape="-6.40,1510.40,8.03 6.40,1510.40,8.03 6.84,1508.18,8.03 7.40,1507.40,8.03 8.18,1506.84,8.03 9.18,1506.51,8.03 10.40,1506.40,8.03 10.40,1493.60,8.03 8.18,1493.16,8.03 7.40,1492.60,8.03 6.84,1491.82,8.03 6.51,1490.82,8.03 6.40,1489.60,8.03 -6.40,1489.60,8.03">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A7" type="traffic_light" x="0.00" y="1750.00" z="4.77" incLanes="B7A7_0 B7A7_1 A6A7_0 A6A7_1" intLanes=":A7_0_0 :A7_0_1 :A7_2_0 :A7_2_1" shape="6.40,1756.40,4.77 6.40,1743.60,4.77 -6.40,1743.60,4.77 -6.04,1747.51,4.77 -4.98,1750.71,4.77 -3.20,1753.20,4.77 -0.71,1754.98,4.77 2.49,1756.04,4.77">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="250.00" y="0.00" z="15.89" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_2_0 :B0_3_0 :B0_4_0 :B0_4_1 :B0_6_0 :B0_6_1 :B0_9_0" shape="243.60,10.40,15.89 256.40,10.40,15.89 256.84,8.18,15.89 257.40,7.40,15.89 258.18,6.84,15.89 259.18,6.51,15.89 260.40,6.40,15.89 260.40,-6.40,15.89 239.60,-6.40,15.89 239.60,6.40,15.89 241.82,6.84,15.89 242.60,7.40,15.89 243.16,8.18,15.89 243.49,9.18,15.89">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="250.00" y="250.00" z="21.38" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="243.60,260.40,21.38 256.40,260.40,21.38 256.84,258.18,21.38 257.40,257.40,21.38 258.18,256.84,21.38 259.18,256.51,21.38 260.40,256.40,21.38 260.40,243.60,21.38 258.18,243.16,21.38 257.40,242.60,21.38 256.84,241.82,21.38 256.51,240.82,21.38 256.40,239.60,21.38 243.60,239.60,21.38 243.16,241.82,21.38 242.60,242.60,21.38 241.82,243.16,21.38 240.82,243.49,21.38 239.60,243.60,21.38 239.60,256.40,21.38 241.82,256.84,21.38 242.60,257.40,21.38 243.16,258.18,21.38 243.49,259.18,21.38">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="250.00" y="500.00" z="26.99" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="243.60,510.40,26.99 256.40,510.40,26.99 256.84,508.18,26.99 257.40,507.40,26.99 258.18,506.84,26.99 259.18,506.51,26.99 260.40,506.40,26.99 260.40,493.60,26.99 258.18,493.16,26.99 257.40,492.60,26.99 256.84,491.82,26.99 256.51,490.82,26.99 256.40,489.60,26.99 243.60,489.60,26.99 243.16,491.82,26.99 242.60,492.60,26.99 241.82,493.16,26.99 240.82,493.49,26.99 239.60,493.60,26.99 239.60,506.40,26.99 241.82,506.84,26.99 242.60,507.40,26.99 243.16,508.18,26.99 243.49,509.18,26.99">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="250.00" y="750.00" z="30.61" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_17_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_18_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_19_0" shape="243.60,760.40,30.61 256.40,760.40,30.61 256.84,758.18,30.61 257.40,757.40,30.61 258.18,756.84,30.61 259.18,756.51,30.61 260.40,756.40,30.61 260.40,743.60,30.61 258.18,743.16,30.61 257.40,742.60,30.61 256.84,741.82,30.61 256.51,740.82,30.61 256.40,739.60,30.61 243.60,739.60,30.61 243.16,741.82,30.61 242.60,742.60,30.61 241.82,743.16,30.61 240.82,743.49,30.61 239.60,743.60,30.61 239.60,756.40,30.61 241.82,756.84,30.61 242.60,757.40,30.61 243.16,758.18,30.61 243.49,759.18,30.61">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="250.00" y="1000.00" z="30.61" incLanes="B5B4_0 B5B4_1 C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_16_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_17_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_18_0 :B4_12_0 :B4_13_0 :B4_13_1 :B4_19_0" shape="243.60,1010.40,30.61 256.40,1010.40,30.61 256.84,1008.18,30.61 257.40,1007.40,30.61 258.18,1006.84,30.61 259.18,1006.51,30.61 260.40,1006.40,30.61 260.40,993.60,30.61 258.18,993.16,30.61 257.40,992.60,30.61 256.84,991.82,30.61 256.51,990.82,30.61 256.40,989.60,30.61 243.60,989.60,30.61 243.16,991.82,30.61 242.60,992.60,30.61 241.82,993.16,30.61 240.82,993.49,30.61 239.60,993.60,30.61 239.60,1006.40,30.61 241.82,1006.84,30.61 242.60,1007.40,30.61 243.16,1008.18,30.61 243.49,1009.18,30.61">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B5" type="traffic_light" x="250.00" y="1250.00" z="26.99" incLanes="B6B5_0 B6B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1 A5B5_0 A5B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_16_0 :B5_4_0 :B5_5_0 :B5_5_1 :B5_17_0 :B5_8_0 :B5_9_0 :B5_9_1 :B5_18_0 :B5_12_0 :B5_13_0 :B5_13_1 :B5_19_0" shape="243.60,1260.40,26.99 256.40,1260.40,26.99 256.84,1258.18,26.99 257.40,1257.40,26.99 258.18,1256.84,26.99 259.18,1256.51,26.99 260.40,1256.40,26.99 260.40,1243.60,26.99 258.18,1243.16,26.99 257.40,1242.60,26.99 256.84,1241.82,26.99 256.51,1240.82,26.99 256.40,1239.60,26.99 243.60,1239.60,26.99 243.16,1241.82,26.99 242.60,1242.60,26.99 241.82,1243.16,26.99 240.82,1243.49,26.99 239.60,1243.60,26.99 239.60,1256.40,26.99 241.82,1256.84,26.99 242.60,1257.40,26.99 243.16,1258.18,26.99 243.49,1259.18,26.99">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B6" type="traffic_light" x="250.00" y="1500.00" z="21.38" incLanes="B7B6_0 B7B6_1 C6B6_0 C6B6_1 B5B6_0 B5B6_1 A6B6_0 A6B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_16_0 :B6_4_0 :B6_5_0 :B6_5_1 :B6_17_0 :B6_8_0 :B6_9_0 :B6_9_1 :B6_18_0 :B6_12_0 :B6_13_0 :B6_13_1 :B6_19_0" shape="243.60,1510.40,21.38 256.40,1510.40,21.38 256.84,1508.18,21.38 257.40,1507.40,21.38 258.18,1506.84,21.38 259.18,1506.51,21.38 260.40,1506.40,21.38 260.40,1493.60,21.38 258.18,1493.16,21.38 257.40,1492.60,21.38 256.84,1491.82,21.38 256.51,1490.82,21.38 256.40,1489.60,21.38 243.60,1489.60,21.38 243.16,1491.82,21.38 242.60,1492.60,21.38 241.82,1493.16,21.38 240.82,1493.49,21.38 239.60,1493.60,21.38 239.60,1506.40,21.38 241.82,1506.84,21.38 242.60,1507.40,21.38 243.16,1508.18,21.38 243.49,1509.18,21.38">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B7" type="traffic_light" x="250.00" y="1750.00" z="15.89" incLanes="C7B7_0 C7B7_1 B6B7_0 B6B7_1 A7B7_0 A7B7_1" intLanes=":B7_0_0 :B7_0_1 :B7_9_0 :B7_3_0 :B7_3_1 :B7_5_0 :B7_6_0 :B7_7_0 :B7_7_1" shape="260.40,1756.40,15.89 260.40,1743.60,15.89 258.18,1743.16,15.89 257.40,1742.60,15.89 256.84,1741.82,15.89 256.51,1740.82,15.89 256.40,1739.60,15.89 243.60,1739.60,15.89 243.16,1741.82,15.89 242.60,1742.60,15.89 241.82,1743.16,15.89 240.82,1743.49,15.89 239.60,1743.60,15.89 239.60,1756.40,15.89">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="500.00" y="0.00" z="23.24" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_3_0 :C0_4_0 :C0_4_1 :C0_6_0 :C0_6_1 :C0_9_0" shape="493.60,10.40,23.24 506.40,10.40,23.24 506.84,8.18,23.24 507.40,7.40,23.24 508.18,6.84,23.24 509.18,6.51,23.24 510.40,6.40,23.24 510.40,-6.40,23.24 489.60,-6.40,23.24 489.60,6.40,23.24 491.82,6.84,23.24 492.60,7.40,23.24 493.16,8.18,23.24 493.49,9.18,23.24">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="500.00" y="250.00" z="31.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="493.60,260.40,31.00 506.40,260.40,31.00 506.84,258.18,31.00 507.40,257.40,31.00 508.18,256.84,31.00 509.18,256.51,31.00 510.40,256.40,31.00 510.40,243.60,31.00 508.18,243.16,31.00 507.40,242.60,31.00 506.84,241.82,31.00 506.51,240.82,31.00 506.40,239.60,31.00 493.60,239.60,31.00 493.16,241.82,31.00 492.60,242.60,31.00 491.82,243.16,31.00 490.82,243.49,31.00 489.60,243.60,31.00 489.60,256.40,31.00 491.82,256.84,31.00 492.60,257.40,31.00 493.16,258.18,31.00 493.49,259.18,31.00">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="500.00" y="500.00" z="38.94" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="493.60,510.40,38.94 506.40,510.40,38.94 506.84,508.18,38.94 507.40,507.40,38.94 508.18,506.84,38.94 509.18,506.51,38.94 510.40,506.40,38.94 510.40,493.60,38.94 508.18,493.16,38.94 507.40,492.60,38.94 506.84,491.82,38.94 506.51,490.82,38.94 506.40,489.60,38.94 493.60,489.60,38.94 493.16,491.82,38.94 492.60,492.60,38.94 491.82,493.16,38.94 490.82,493.49,38.94 489.60,493.60,38.94 489.60,506.40,38.94 491.82,506.84,38.94 492.60,507.40,38.94 493.16,508.18,38.94 493.49,509.18,38.94">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="500.00" y="750.00" z="44.08" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_17_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_18_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_19_0" shape="493.60,760.40,44.08 506.40,760.40,44.08 506.84,758.18,44.08 507.40,757.40,44.08 508.18,756.84,44.08 509.18,756.51,44.08 510.40,756.40,44.08 510.40,743.60,44.08 508.18,743.16,44.08 507.40,742.60,44.08 506.84,741.82,44.08 506.51,740.82,44.08 506.40,739.60,44.08 493.60,739.60,44.08 493.16,741.82,44.08 492.60,742.60,44.08 491.82,743.16,44.08 490.82,743.49,44.08 489.60,743.60,44.08 489.60,756.40,44.08 491.82,756.84,44.08 492.60,757.40,44.08 493.16,758.18,44.08 493.49,759.18,44.08">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="500.00" y="1000.00" z="44.08" incLanes="C5C4_0 C5C4_1 D4C4_0 D4C4_1 C3C4_0 C3C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_16_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_17_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_18_0 :C4_12_0 :C4_13_0 :C4_13_1 :C4_19_0" shape="493.60,1010.40,44.08 506.40,1010.40,44.08 506.84,1008.18,44.08 507.40,1007.40,44.08 508.18,1006.84,44.08 509.18,1006.51,44.08 510.40,1006.40,44.08 510.40,993.60,44.08 508.18,993.16,44.08 507.40,992.60,44.08 506.84,991.82,44.08 506.51,990.82,44.08 506.40,989.60,44.08 493.60,989.60,44.08 493.16,991.82,44.08 492.60,992.60,44.08 491.82,993.16,44.08 490.82,993.49,44.08 489.60,993.60,44.08 489.60,1006.40,44.08 491.82,1006.84,44.08 492.60,1007.40,44.08 493.16,1008.18,44.08 493.49,1009.18,44.08">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C5" type="traffic_light" x="500.00" y="1250.00" z="38.94" incLanes="C6C5_0 C6C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_16_0 :C5_4_0 :C5_5_0 :C5_5_1 :C5_17_0 :C5_8_0 :C5_9_0 :C5_9_1 :C5_18_0 :C5_12_0 :C5_13_0 :C5_13_1 :C5_19_0" shape="493.60,1260.40,38.94 506.40,1260.40,38.94 506.84,1258.18,38.94 507.40,1257.40,38.94 508.18,1256.84,38.94 509.18,1256.51,38.94 510.40,1256.40,38.94 510.40,1243.60,38.94 508.18,1243.16,38.94 507.40,1242.60,38.94 506.84,1241.82,38.94 506.51,1240.82,38.94 506.40,1239.60,38.94 493.60,1239.60,38.94 493.16,1241.82,38.94 492.60,1242.60,38.94 491.82,1243.16,38.94 490.82,1243.49,38.94 489.60,1243.60,38.94 489.60,1256.40,38.94 491.82,1256.84,38.94 492.60,1257.40,38.94 493.16,1258.18,38.94 493.49,1259.18,38.94">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C6" type="traffic_light" x="500.00" y="1500.00" z="31.00" incLanes="C7C6_0 C7C6_1 D6C6_0 D6C6_1 C5C6_0 C5C6_1 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_16_0 :C6_4_0 :C6_5_0 :C6_5_1 :C6_17_0 :C6_8_0 :C6_9_0 :C6_9_1 :C6_18_0 :C6_12_0 :C6_13_0 :C6_13_1 :C6_19_0" shape="493.60,1510.40,31.00 506.40,1510.40,31.00 506.84,1508.18,31.00 507.40,1507.40,31.00 508.18,1506.84,31.00 509.18,1506.51,31.00 510.40,1506.40,31.00 510.40,1493.60,31.00 508.18,1493.16,31.00 507.40,1492.60,31.00 506.84,1491.82,31.00 506.51,1490.82,31.00 506.40,1489.60,31.00 493.60,1489.60,31.00 493.16,1491.82,31.00 492.60,1492.60,31.00 491.82,1493.16,31.00 490.82,1493.49,31.00 489.60,1493.60,31.00 489.60,1506.40,31.00 491.82,1506.84,31.00 492.60,1507.40,31.00 493.16,1508.18,31.00 493.49,1509.18,31.00">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C7" type="traffic_light" x="500.00" y="1750.00" z="23.24" incLanes="D7C7_0 D7C7_1 C6C7_0 C6C7_1 B7C7_0 B7C7_1" intLanes=":C7_0_0 :C7_0_1 :C7_9_0 :C7_3_0 :C7_3_1 :C7_5_0 :C7_6_0 :C7_7_0 :C7_7_1" shape="510.40,1756.40,23.24 510.40,1743.60,23.24 508.18,1743.16,23.24 507.40,1742.60,23.24 506.84,1741.82,23.24 506.51,1740.82,23.24 506.40,1739.60,23.24 493.60,1739.60,23.24 493.16,1741.82,23.24 492.60,1742.60,23.24 491.82,1743.16,23.24 490.82,1743.49,23.24 489.60,1743.60,23.24 489.60,1756.40,23.24">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="750.00" y="0.00" z="23.60" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_2_0 :D0_3_0 :D0_4_0 :D0_4_1 :D0_6_0 :D0_6_1 :D0_9_0" shape="743.60,10.40,23.60 756.40,10.40,23.60 756.84,8.18,23.60 757.40,7.40,23.60 758.18,6.84,23.60 759.18,6.51,23.60 760.40,6.40,23.60 760.40,-6.40,23.60 739.60,-6.40,23.60 739.60,6.40,23.60 741.82,6.84,23.60 742.60,7.40,23.60 743.16,8.18,23.60 743.49,9.18,23.60">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="750.00" y="250.00" z="32.84" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_17_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_18_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_19_0" shape="743.60,260.40,32.84 756.40,260.40,32.84 756.84,258.18,32.84 757.40,257.40,32.84 758.18,256.84,32.84 759.18,256.51,32.84 760.40,256.40,32.84 760.40,243.60,32.84 758.18,243.16,32.84 757.40,242.60,32.84 756.84,241.82,32.84 756.51,240.82,32.84 756.40,239.60,32.84 743.60,239.60,32.84 743.16,241.82,32.84 742.60,242.60,32.84 741.82,243.16,32.84 740.82,243.49,32.84 739.60,243.60,32.84 739.60,256.40,32.84 741.82,256.84,32.84 742.60,257.40,32.84 743.16,258.18,32.84 743.49,259.18,32.84">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="750.00" y="500.00" z="42.29" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_17_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_18_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_19_0" shape="743.60,510.40,42.29 756.40,510.40,42.29 756.84,508.18,42.29 757.40,507.40,42.29 758.18,506.84,42.29 759.18,506.51,42.29 760.40,506.40,42.29 760.40,493.60,42.29 758.18,493.16,42.29 757.40,492.60,42.29 756.84,491.82,42.29 756.51,490.82,42.29 756.40,489.60,42.29 743.60,489.60,42.29 743.16,491.82,42.29 742.60,492.60,42.29 741.82,493.16,42.29 740.82,493.49,42.29 739.60,493.60,42.29 739.60,506.40,42.29 741.82,506.84,42.29 742.60,507.40,42.29 743.16,508.18,42.29 743.49,509.18,42.29">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="750.00" y="750.00" z="48.39" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_16_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_17_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_18_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_19_0" shape="743.60,760.40,48.39 756.40,760.40,48.39 756.84,758.18,48.39 757.40,757.40,48.39 758.18,756.84,48.39 759.18,756.51,48.39 760.40,756.40,48.39 760.40,743.60,48.39 758.18,743.16,48.39 757.40,742.60,48.39 756.84,741.82,48.39 756.51,740.82,48.39 756.40,739.60,48.39 743.60,739.60,48.39 743.16,741.82,48.39 742.60,742.60,48.39 741.82,743.16,48.39 740.82,743.49,48.39 739.60,743.60,48.39 739.60,756.40,48.39 741.82,756.84,48.39 742.60,757.40,48.39 743.16,758.18,48.39 743.49,759.18,48.39">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D4" type="traffic_light" x="750.00" y="1000.00" z="48.39" incLanes="D5D4_0 D5D4_1 E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_16_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_17_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_18_0 :D4_12_0 :D4_13_0 :D4_13_1 :D4_19_0" shape="743.60,1010.40,48.39 756.40,1010.40,48.39 756.84,1008.18,48.39 757.40,1007.40,48.39 758.18,1006.84,48.39 759.18,1006.51,48.39 760.40,1006.40,48.39 760.40,993.60,48.39 758.18,993.16,48.39 757.40,992.60,48.39 756.84,991.82,48.39 756.51,990.82,48.39 756.40,989.60,48.39 743.60,989.60,48.39 743.16,991.82,48.39 742.60,992.60,48.39 741.82,993.16,48.39 740.82,993.49,48.39 739.60,993.60,48.39 739.60,1006.40,48.39 741.82,1006.84,48.39 742.60,1007.40,48.39 743.16,1008.18,48.39 743.49,1009.18,48.39">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D5" type="traffic_light" x="750.00" y="1250.00" z="42.29" incLanes="D6D5_0 D6D5_1 E5D5_0 E5D5_1 D4D5_0 D4D5_1 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_16_0 :D5_4_0 :D5_5_0 :D5_5_1 :D5_17_0 :D5_8_0 :D5_9_0 :D5_9_1 :D5_18_0 :D5_12_0 :D5_13_0 :D5_13_1 :D5_19_0" shape="743.60,1260.40,42.29 756.40,1260.40,42.29 756.84,1258.18,42.29 757.40,1257.40,42.29 758.18,1256.84,42.29 759.18,1256.51,42.29 760.40,1256.40,42.29 760.40,1243.60,42.29 758.18,1243.16,42.29 757.40,1242.60,42.29 756.84,1241.82,42.29 756.51,1240.82,42.29 756.40,1239.60,42.29 743.60,1239.60,42.29 743.16,1241.82,42.29 742.60,1242.60,42.29 741.82,1243.16,42.29 740.82,1243.49,42.29 739.60,1243.60,42.29 739.60,1256.40,42.29 741.82,1256.84,42.29 742.60,1257.40,42.29 743.16,1258.18,42.29 743.49,1259.18,42.29">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D6" type="traffic_light" x="750.00" y="1500.00" z="32.84" incLanes="D7D6_0 D7D6_1 E6D6_0 E6D6_1 D5D6_0 D5D6_1 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_16_0 :D6_4_0 :D6_5_0 :D6_5_1 :D6_17_0 :D6_8_0 :D6_9_0 :D6_9_1 :D6_18_0 :D6_12_0 :D6_13_0 :D6_13_1 :D6_19_0" shape="743.60,1510.40,32.84 756.40,1510.40,32.84 756.84,1508.18,32.84 757.40,1507.40,32.84 758.18,1506.84,32.84 759.18,1506.51,32.84 760.40,1506.40,32.84 760.40,1493.60,32.84 758.18,1493.16,32.84 757.40,1492.60,32.84 756.84,1491.82,32.84 756.51,1490.82,32.84 756.40,1489.60,32.84 743.60,1489.60,32.84 743.16,1491.82,32.84 742.60,1492.60,32.84 741.82,1493.16,32.84 740.82,1493.49,32.84 739.60,1493.60,32.84 739.60,1506.40,32.84 741.82,1506.84,32.84 742.60,1507.40,32.84 743.16,1508.18,32.84 743.49,1509.18,32.84">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D7" type="traffic_light" x="750.00" y="1750.00" z="23.60" incLanes="E7D7_0 E7D7_1 D6D7_0 D6D7_1 C7D7_0 C7D7_1" intLanes=":D7_0_0 :D7_0_1 :D7_9_0 :D7_3_0 :D7_3_1 :D7_5_0 :D7_6_0 :D7_7_0 :D7_7_1" shape="760.40,1756.40,23.60 760.40,1743.60,23.60 758.18,1743.16,23.60 757.40,1742.60,23.60 756.84,1741.82,23.60 756.51,1740.82,23.60 756.40,1739.60,23.60 743.60,1739.60,23.60 743.16,1741.82,23.60 742.60,1742.60,23.60 741.82,1743.16,23.60 740.82,1743.49,23.60 739.60,1743.60,23.60 739.60,1756.40,23.60">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="1000.00" y="0.00" z="16.88" incLanes="E1E0_0 E1E0_1 F0E0_0 F0E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_0_1 :E0_2_0 :E0_3_0 :E0_4_0 :E0_4_1 :E0_6_0 :E0_6_1 :E0_9_0" shape="993.60,10.40,16.88 1006.40,10.40,16.88 1006.84,8.18,16.88 1007.40,7.40,16.88 1008.18,6.84,16.88 1009.18,6.51,16.88 1010.40,6.40,16.88 1010.40,-6.40,16.88 989.60,-6.40,16.88 989.60,6.40,16.88 991.82,6.84,16.88 992.60,7.40,16.88 993.16,8.18,16.88 993.49,9.18,16.88">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="E1" type="traffic_light" x="1000.00" y="250.00" z="26.12" incLanes="E2E1_0 E2E1_1 F1E1_0 F1E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_16_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_17_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_18_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_19_0" shape="993.60,260.40,26.12 1006.40,260.40,26.12 1006.84,258.18,26.12 1007.40,257.40,26.12 1008.18,256.84,26.12 1009.18,256.51,26.12 1010.40,256.40,26.12 1010.40,243.60,26.12 1008.18,243.16,26.12 1007.40,242.60,26.12 1006.84,241.82,26.12 1006.51,240.82,26.12 1006.40,239.60,26.12 993.60,239.60,26.12 993.16,241.82,26.12 992.60,242.60,26.12 991.82,243.16,26.12 990.82,243.49,26.12 989.60,243.60,26.12 989.60,256.40,26.12 991.82,256.84,26.12 992.60,257.40,26.12 993.16,258.18,26.12 993.49,259.18,26.12">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E2" type="traffic_light" x="1000.00" y="500.00" z="35.56" incLanes="E3E2_0 E3E2_1 F2E2_0 F2E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_16_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_17_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_18_0 :E2_12_0 :E2_13_0 :E2_13_1 :E2_19_0" shape="993.60,510.40,35.56 1006.40,510.40,35.56 1006.84,508.18,35.56 1007.40,507.40,35.56 1008.18,506.84,35.56 1009.18,506.51,35.56 1010.40,506.40,35.56 1010.40,493.60,35.56 1008.18,493.16,35.56 1007.40,492.60,35.56 1006.84,491.82,35.56 1006.51,490.82,35.56 1006.40,489.60,35.56 993.60,489.60,35.56 993.16,491.82,35.56 992.60,492.60,35.56 991.82,493.16,35.56 990.82,493.49,35.56 989.60,493.60,35.56 989.60,506.40,35.56 991.82,506.84,35.56 992.60,507.40,35.56 993.16,508.18,35.56 993.49,509.18,35.56">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E3" type="traffic_light" x="1000.00" y="750.00" z="41.67" incLanes="E4E3_0 E4E3_1 F3E3_0 F3E3_1 E2E3_0 E2E3_1 D3E3_0 D3E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_16_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_17_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_18_0 :E3_12_0 :E3_13_0 :E3_13_1 :E3_19_0" shape="993.60,760.40,41.67 1006.40,760.40,41.67 1006.84,758.18,41.67 1007.40,757.40,41.67 1008.18,756.84,41.67 1009.18,756.51,41.67 1010.40,756.40,41.67 1010.40,743.60,41.67 1008.18,743.16,41.67 1007.40,742.60,41.67 1006.84,741.82,41.67 1006.51,740.82,41.67 1006.40,739.60,41.67 993.60,739.60,41.67 993.16,741.82,41.67 992.60,742.60,41.67 991.82,743.16,41.67 990.82,743.49,41.67 989.60,743.60,41.67 989.60,756.40,41.67 991.82,756.84,41.67 992.60,757.40,41.67 993.16,758.18,41.67 993.49,759.18,41.67">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E4" type="traffic_light" x="1000.00" y="1000.00" z="41.67" incLanes="E5E4_0 E5E4_1 F4E4_0 F4E4_1 E3E4_0 E3E4_1 D4E4_0 D4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_16_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_17_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_18_0 :E4_12_0 :E4_13_0 :E4_13_1 :E4_19_0" shape="993.60,1010.40,41.67 1006.40,1010.40,41.67 1006.84,1008.18,41.67 1007.40,1007.40,41.67 1008.18,1006.84,41.67 1009.18,1006.51,41.67 1010.40,1006.40,41.67 1010.40,993.60,41.67 1008.18,993.16,41.67 1007.40,992.60,41.67 1006.84,991.82,41.67 1006.51,990.82,41.67 1006.40,989.60,41.67 993.60,989.60,41.67 993.16,991.82,41.67 992.60,992.60,41.67 991.82,993.16,41.67 990.82,993.49,41.67 989.60,993.60,41.67 989.60,1006.40,41.67 991.82,1006.84,41.67 992.60,1007.40,41.67 993.16,1008.18,41.67 993.49,1009.18,41.67">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E5" type="traffic_light" x="1000.00" y="1250.00" z="35.56" incLanes="E6E5_0 E6E5_1 F5E5_0 F5E5_1 E4E5_0 E4E5_1 D5E5_0 D5E5_1" intLanes=":E5_0_0 :E5_1_0 :E5_1_1 :E5_16_0 :E5_4_0 :E5_5_0 :E5_5_1 :E5_17_0 :E5_8_0 :E5_9_0 :E5_9_1 :E5_18_0 :E5_12_0 :E5_13_0 :E5_13_1 :E5_19_0" shape="993.60,1260.40,35.56 1006.40,1260.40,35.56 1006.84,1258.18,35.56 1007.40,1257.40,35.56 1008.18,1256.84,35.56 1009.18,1256.51,35.56 1010.40,1256.40,35.56 1010.40,1243.60,35.56 1008.18,1243.16,35.56 1007.40,1242.60,35.56 1006.84,1241.82,35.56 1006.51,1240.82,35.56 1006.40,1239.60,35.56 993.60,1239.60,35.56 993.16,1241.82,35.56 992.60,1242.60,35.56 991.82,1243.16,35.56 990.82,1243.49,35.56 989.60,1243.60,35.56 989.60,1256.40,35.56 991.82,1256.84,35.56 992.60,1257.40,35.56 993.16,1258.18,35.56 993.49,1259.18,35.56">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E6" type="traffic_light" x="1000.00" y="1500.00" z="26.12" incLanes="E7E6_0 E7E6_1 F6E6_0 F6E6_1 E5E6_0 E5E6_1 D6E6_0 D6E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_1_1 :E6_16_0 :E6_4_0 :E6_5_0 :E6_5_1 :E6_17_0 :E6_8_0 :E6_9_0 :E6_9_1 :E6_18_0 :E6_12_0 :E6_13_0 :E6_13_1 :E6_19_0" shape="993.60,1510.40,26.12 1006.40,1510.40,26.12 1006.84,1508.18,26.12 1007.40,1507.40,26.12 1008.18,1506.84,26.12 1009.18,1506.51,26.12 1010.40,1506.40,26.12 1010.40,1493.60,26.12 1008.18,1493.16,26.12 1007.40,1492.60,26.12 1006.84,1491.82,26.12 1006.51,1490.82,26.12 1006.40,1489.60,26.12 993.60,1489.60,26.12 993.16,1491.82,26.12 992.60,1492.60,26.12 991.82,1493.16,26.12 990.82,1493.49,26.12 989.60,1493.60,26.12 989.60,1506.40,26.12 991.82,1506.84,26.12 992.60,1507.40,26.12 993.16,1508.18,26.12 993.49,1509.18,26.12">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E7" type="traffic_light" x="1000.00" y="1750.00" z="16.88" incLanes="F7E7_0 F7E7_1 E6E7_0 E6E7_1 D7E7_0 D7E7_1" intLanes=":E7_0_0 :E7_0_1 :E7_9_0 :E7_3_0 :E7_3_1 :E7_5_0 :E7_6_0 :E7_7_0 :E7_7_1" shape="1010.40,1756.40,16.88 1010.40,1743.60,16.88 1008.18,1743.16,16.88 1007.40,1742.60,16.88 1006.84,1741.82,16.88 1006.51,1740.82,16.88 1006.40,1739.60,16.88 993.60,1739.60,16.88 993.16,1741.82,16.88 992.60,1742.60,16.88 991.82,1743.16,16.88 990.82,1743.49,16.88 989.60,1743.60,16.88 989.60,1756.40,16.88">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="F0" type="traffic_light" x="1250.00" y="0.00" z="6.36" incLanes="F1F0_0 F1F0_1 G0F0_0 G0F0_1 E0F0_0 E0F0_1" intLanes=":F0_0_0 :F0_0_1 :F0_2_0 :F0_3_0 :F0_4_0 :F0_4_1 :F0_6_0 :F0_6_1 :F0_9_0" shape="1243.60,10.40,6.36 1256.40,10.40,6.36 1256.84,8.18,6.36 1257.40,7.40,6.36 1258.18,6.84,6.36 1259.18,6.51,6.36 1260.40,6.40,6.36 1260.40,-6.40,6.36 1239.60,-6.40,6.36 1239.60,6.40,6.36 1241.82,6.84,6.36 1242.60,7.40,6.36 1243.16,8.18,6.36 1243.49,9.18,6.36">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="F1" type="traffic_light" x="1250.00" y="250.00" z="14.13" incLanes="F2F1_0 F2F1_1 G1F1_0 G1F1_1 F0F1_0 F0F1_1 E1F1_0 E1F1_1" intLanes=":F1_0_0 :F1_1_0 :F1_1_1 :F1_16_0 :F1_4_0 :F1_5_0 :F1_5_1 :F1_17_0 :F1_8_0 :F1_9_0 :F1_9_1 :F1_18_0 :F1_12_0 :F1_13_0 :F1_13_1 :F1_19_0" shape="1243.60,260.40,14.13 1256.40,260.40,14.13 1256.84,258.18,14.13 1257.40,257.40,14.13 1258.18,256.84,14.13 1259.18,256.51,14.13 1260.40,256.40,14.13 1260.40,243.60,14.13 1258.18,243.16,14.13 1257.40,242.60,14.13 1256.84,241.82,14.13 1256.51,240.82,14.13 1256.40,239.60,14.13 1243.60,239.60,14.13 1243.16,241.82,14.13 1242.60,242.60,14.13 1241.82,243.16,14.13 1240.82,243.49,14.13 1239.60,243.60,14.13 1239.60,256.40,14.13 1241.82,256.84,14.13 1242.60,257.40,14.13 1243.16,258.18,14.13 1243.49,259.18,14.13">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="F2" type="traffic_light" x="1250.00" y="500.00" z="22.06" incLanes="F3F2_0 F3F2_1 G2F2_0 G2F2_1 F1F2_0 F1F2_1 E2F2_0 E2F2_1" intLanes=":F2_0_0 :F2_1_0 :F2_1_1 :F2_16_0 :F2_4_0 :F2_5_0 :F2_5_1 :F2_17_0 :F2_8_0 :F2_9_0 :F2_9_1 :F2_18_0 :F2_12_0 :F2_13_0 :F2_13_1 :F2_19_0" shape="1243.60,510.40,22.06 1256.40,510.40,22.06 1256.84,508.18,22.06 1257.40,507.40,22.06 1258.18,506.84,22.06 1259.18,506.51,22.06 1260.40,506.40,22.06 1260.40,493.60,22.06 1258.18,493.16,22.06 1257.40,492.60,22.06 1256.84,491.82,22.06 1256.51,490.82,22.06 1256.40,489.60,22.06 1243.60,489.60,22.06 1243.16,491.82,22.06 1242.60,492.60,22.06 1241.82,493.16,22.06 1240.82,493.49,22.06 1239.60,493.60,22.06 1239.60,506.40,22.06 1241.82,506.84,22.06 1242.60,507.40,22.06 1243.16,508.18,22.06 1243.49,509.18,22.06">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="F3" type="traffic_light" x="1250.00" y="750.00" z="27.20" incLanes="F4F3_0 F4F3_1 G3F3_0 G3F3_1 F2F3_0 F2F3_1 E3F3_0 E3F3_1" intLanes=":F3_0_0 :F3_1_0 :F3_1_1 :F3_16_0 :F3_4_0 :F3_5_0 :F3_5_1 :F3_17_0 :F3_8_0 :F3_9_0 :F3_9_1 :F3_18_0 :F3_12_0 :F3_13_0 :F3_13_1 :F3_19_0" shape="1243.60,760.40,27.20 1256.40,760.40,27.20 1256.84,758.18,27.20 1257.40,757.40,27.20 1258.18,756.84,27.20 1259.18,756.51,27.20 1260.40,756.40,27.20 1260.40,743.60,27.20 1258.18,743.16,27.20 1257.40,742.60,27.20 1256.84,741.82,27.20 1256.51,740.82,27.20 1256.40,739.60,27.20 1243.60,739.60,27.20 1243.16,741.82,27.20 1242.60,742.60,27.20 1241.82,743.16,27.20 1240.82,743.49,27.20 1239.60,743.60,27.20 1239.60,756.40,27.20 1241.82,756.84,27.20 1242.60,757.40,27.20 1243.16,758.18,27.20 1243.49,759.18,27.20">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="F4" type="traffic_light" x="1250.00" y="1000.00" z="27.20" incLanes="F5F4_0 F5F4_1 G4F4_0 G4F4_1 F3F4_0 F3F4_1 E4F4_0 E4F4_1" intLanes=":F4_0_0 :F4_1_0 :F4_1_1 :F4_16_0 :F4_4_0 :F4_5_0 :F4_5_1 :F4_17_0 :F4_8_0 :F4_9_0 :F4_9_1 :F4_18_0 :F4_12_0 :F4_13_0 :F4_13_1 :F4_19_0" shape="1243.60,1010.40,27.20 1256.40,1010.40,27.20 1256.84,1008.18,27.20 1257.40,1007.40,27.20 1258.18,1006.84,27.20 1259.18,1006.51,27.20 1260.40,1006.40,27.20 1260.40,993.60,27.20 1258.18,993.16,27.20 1257.40,992.60,27.20 1256.84,991.82,27.20 1256.51,990.82,27.20 1256.40,989.60,27.20 1243.60,989.60,27.20 1243.16,991.82,27.20 1242.60,992.60,27.20 1241.82,993.16,27.20 1240.82,993.49,27.20 1239.60,993.60,27.20 1239.60,1006.40,27.20 1241.82,1006.84,27.20 1242.60,1007.40,27.20 1243.16,1008.18,27.20 1243.49,1009.18,27.20">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="F5" type="traffic_light" x="1250.00" y="1250.00" z="22.06" incLanes="F6F5_0 F6F5_1 G5F5_0 G5F5_1 F4F5_0 F4F5_1 E5F5_0 E5F5_1" intLanes=":F5_0_0 :F5_1_0 :F5_1_1 :F5_16_0 :F5_4_0 :F5_5_0 :F5_5_1 :F5_17_0 :F5_8_0 :F5_9_0 :F5_9_1 :F5_18_0 :F5_12_0 :F5_13_0 :F5_13_1 :F5_19_0" shape="1243.60,1260.40,22.06 1256.40,1260.40,22.06 1256.84,1258.18,22.06 1257.40,1257.40,22.06 1258.18,1256.84,22.06 1259.18,1256.51,22.06 1260.40,1256.40,22.06 1260.40,1243.60,22.06 1258.18,1243.16,22.06 1257.40,1242.60,22.06 1256.84,1241.82,22.06 1256.51,1240.82,22.06 1256.40,1239.60,22.06 1243.60,1239.60,22.06 1243.16,1241.82,22.06 1242.60,1242.60,22.06 1241.82,1243.16,22.06 1240.82,1243.49,22.06 1239.60,1243.60,22.06 1239.60,1256.40,22.06 1241.82,1256.84,22.06 1242.60,1257.40,22.06 1243.16,1258.18,22.06 1243.49,1259.18,22.06">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="F6" type="traffic_light" x="1250.00" y="1500.00" z="14.13" incLanes="F7F6_0 F7F6_1 G6F6_0 G6F6_1 F5F6_0 F5F6_1 E6F6_0 E6F6_1" intLanes=":F6_0_0 :F6_1_0 :F6_1_1 :F6_16_0 :F6_4_0 :F6_5_0 :F6_5_1 :F6_17_0 :F6_8_0 :F6_9_0 :F6_9_1 :F6_18_0 :F6_12_0 :F6_13_0 :F6_13_1 :F6_19_0" shape="1243.60,1510.40,14.13 1256.40,1510.40,14.13 1256.84,1508.18,14.13 1257.40,1507.40,14.13 1258.18,1506.84,14.13 1259.18,1506.51,14.13 1260.40,1506.40,14.13 1260.40,1493.60,14.13 1258.18,1493.16,14.13 1257.40,1492.60,14.13 1256.84,1491.82,14.13 1256.51,1490.82,14.13 1256.40,1489.60,14.13 1243.60,1489.60,14.13 1243.16,1491.82,14.13 1242.60,1492.60,14.13 1241.82,1493.16,14.13 1240.82,1493.49,14.13 1239.60,1493.60,14.13 1239.60,1506.40,14.13 1241.82,1506.84,14.13 1242.60,1507.40,14.13 1243.16,1508.18,14.13 1243.49,1509.18,14.13">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="F7" type="traffic_light" x="1250.00" y="1750.00" z="6.36" incLanes="G7F7_0 G7F7_1 F6F7_0 F6F7_1 E7F7_0 E7F7_1" intLanes=":F7_0_0 :F7_0_1 :F7_9_0 :F7_3_0 :F7_3_1 :F7_5_0 :F7_6_0 :F7_7_0 :F7_7_1" shape="1260.40,1756.40,6.36 1260.40,1743.60,6.36 1258.18,1743.16,6.36 1257.40,1742.60,6.36 1256.84,1741.82,6.36 1256.51,1740.82,6.36 1256.40,1739.60,6.36 1243.60,1739.60,6.36 1243.16,1741.82,6.36 1242.60,1742.60,6.36 1241.82,1743.16,6.36 1240.82,1743.49,6.36 1239.60,1743.60,6.36 1239.60,1756.40,6.36">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="G0" type="traffic_light" x="1500.00" y="0.00" z="-2.90" incLanes="G1G0_0 G1G0_1 H0G0_0 H0G0_1 F0G0_0 F0G0_1" intLanes=":G0_0_0 :G0_0_1 :G0_2_0 :G0_3_0 :G0_4_0 :G0_4_1 :G0_6_0 :G0_6_1 :G0_9_0" shape="1493.60,10.40,-2.90 1506.40,10.40,-2.90 1506.84,8.18,-2.90 1507.40,7.40,-2.90 1508.18,6.84,-2.90 1509.18,6.51,-2.90 1510.40,6.40,-2.90 1510.40,-6.40,-2.90 1489.60,-6.40,-2.90 1489.60,6.40,-2.90 1491.82,6.84,-2.90 1492.60,7.40,-2.90 1493.16,8.18,-2.90 1493.49,9.18,-2.90">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="G1" type="traffic_light" x="1500.00" y="250.00" z="2.59" incLanes="G2G1_0 G2G1_1 H1G1_0 H1G1_1 G0G1_0 G0G1_1 F1G1_0 F1G1_1" intLanes=":G1_0_0 :G1_1_0 :G1_1_1 :G1_16_0 :G1_4_0 :G1_5_0 :G1_5_1 :G1_17_0 :G1_8_0 :G1_9_0 :G1_9_1 :G1_18_0 :G1_12_0 :G1_13_0 :G1_13_1 :G1_19_0" shape="1493.60,260.40,2.59 1506.40,260.40,2.59 1506.84,258.18,2.59 1507.40,257.40,2.59 1508.18,256.84,2.59 1509.18,256.51,2.59 1510.40,256.40,2.59 1510.40,243.60,2.59 1508.18,243.16,2.59 1507.40,242.60,2.59 1506.84,241.82,2.59 1506.51,240.82,2.59 1506.40,239.60,2.59 1493.60,239.60,2.59 1493.16,241.82,2.59 1492.60,242.60,2.59 1491.82,243.16,2.59 1490.82,243.49,2.59 1489.60,243.60,2.59 1489.60,256.40,2.59 1491.82,256.84,2.59 1492.60,257.40,2.59 1493.16,258.18,2.59 1493.49,259.18,2.59">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="G2" type="traffic_light" x="1500.00" y="500.00" z="8.20" incLanes="G3G2_0 G3G2_1 H2G2_0 H2G2_1 G1G2_0 G1G2_1 F2G2_0 F2G2_1" intLanes=":G2_0_0 :G2_1_0 :G2_1_1 :G2_16_0 :G2_4_0 :G2_5_0 :G2_5_1 :G2_17_0 :G2_8_0 :G2_9_0 :G2_9_1 :G2_18_0 :G2_12_0 :G2_13_0 :G2_13_1 :G2_19_0" shape="1493.60,510.40,8.20 1506.40,510.40,8.20 1506.84,508.18,8.20 1507.40,507.40,8.20 1508.18,506.84,8.20 1509.18,506.51,8.20 1510.40,506.40,8.20 1510.40,493.60,8.20 1508.18,493.16,8.20 1507.40,492.60,8.20 1506.84,491.82,8.20 1506.51,490.82,8.20 1506.40,489.60,8.20 1493.60,489.60,8.20 1493.16,491.82,8.20 1492.60,492.60,8.20 1491.82,493.16,8.20 1490.82,493.49,8.20 1489.60,493.60,8.20 1489.60,506.40,8.20 1491.82,506.84,8.20 1492.60,507.40,8.20 1493.16,508.18,8.20 1493.49,509.18,8.20">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="G3" type="traffic_light" x="1500.00" y="750.00" z="11.83" incLanes="G4G3_0 G4G3_1 H3G3_0 H3G3_1 G2G3_0 G2G3_1 F3G3_0 F3G3_1" intLanes=":G3_0_0 :G3_1_0 :G3_1_1 :G3_16_0 :G3_4_0 :G3_5_0 :G3_5_1 :G3_17_0 :G3_8_0 :G3_9_0 :G3_9_1 :G3_18_0 :G3_12_0 :G3_13_0 :G3_13_1 :G3_19_0" shape="1493.60,760.40,11.83 1506.40,760.40,11.83 1506.84,758.18,11.83 1507.40,757.40,11.83 1508.18,756.84,11.83 1509.18,756.51,11.83 1510.40,756.40,11.83 1510.40,743.60,11.83 1508.18,743.16,11.83 1507.40,742.60,11.83 1506.84,741.82,11.83 1506.51,740.82,11.83 1506.40,739.60,11.83 1493.60,739.60,11.83 1493.16,741.82,11.83 1492.60,742.60,11.83 1491.82,743.16,11.83 1490.82,743.49,11.83 1489.60,743.60,11.83 1489.60,756.40,11.83 1491.82,756.84,11.83 1492.60,757.40,11.83 1493.16,758.18,11.83 1493.49,759.18,11.83">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="G4" type="traffic_light" x="1500.00" y="1000.00" z="11.83" incLanes="G5G4_0 G5G4_1 H4G4_0 H4G4_1 G3G4_0 G3G4_1 F4G4_0 F4G4_1" intLanes=":G4_0_0 :G4_1_0 :G4_1_1 :G4_16_0 :G4_4_0 :G4_5_0 :G4_5_1 :G4_17_0 :G4_8_0 :G4_9_0 :G4_9_1 :G4_18_0 :G4_12_0 :G4_13_0 :G4_13_1 :G4_19_0" shape="1493.60,1010.40,11.83 1506.40,1010.40,11.83 1506.84,1008.18,11.83 1507.40,1007.40,11.83 1508.18,1006.84,11.83 1509.18,1006.51,11.83 1510.40,1006.40,11.83 1510.40,993.60,11.83 1508.18,993.16,11.83 1507.40,992.60,11.83 1506.84,991.82,11.83 1506.51,990.82,11.83 1506.40,989.60,11.83 1493.60,989.60,11.83 1493.16,991.82,11.83 1492.60,992.60,11.83 1491.82,993.16,11.83 1490.82,993.49,11.83 1489.60,993.60,11.83 1489.60,1006.40,11.83 1491.82,1006.84,11.83 1492.60,1007.40,11.83 1493.16,1008.18,11.83 1493.49,1009.18,11.83">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="G5" type="traffic_light" x="1500.00" y="1250.00" z="8.20" incLanes="G6G5_0 G6G5_1 H5G5_0 H5G5_1 G4G5_0 G4G5_1 F5G5_0 F5G5_1" intLanes=":G5_0_0 :G5_1_0 :G5_1_1 :G5_16_0 :G5_4_0 :G5_5_0 :G5_5_1 :G5_17_0 :G5_8_0 :G5_9_0 :G5_9_1 :G5_18_0 :G5_12_0 :G5_13_0 :G5_13_1 :G5_19_0" shape="1493.60,1260.40,8.20 1506.40,1260.40,8.20 1506.84,1258.18,8.20 1507.40,1257.40,8.20 1508.18,1256.84,8.20 1509.18,1256.51,8.20 1510.40,1256.40,8.20 1510.40,1243.60,8.20 1508.18,1243.16,8.20 1507.40,1242.60,8.20 1506.84,1241.82,8.20 1506.51,1240.82,8.20 1506.40,1239.60,8.20 1493.60,1239.60,8.20 1493.16,1241.82,8.20 1492.60,1242.60,8.20 1491.82,1243.16,8.20 1490.82,1243.49,8.20 1489.60,1243.60,8.20 1489.60,1256.40,8.20 1491.82,1256.84,8.20 1492.60,1257.40,8.20 1493.16,1258.18,8.20 1493.49,1259.18,8.20">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="G6" type="traffic_light" x="1500.00" y="1500.00" z="2.59" incLanes="G7G6_0 G7G6_1 H6G6_0 H6G6_1 G5G6_0 G5G6_1 F6G6_0 F6G6_1" intLanes=":G6_0_0 :G6_1_0 :G6_1_1 :G6_16_0 :G6_4_0 :G6_5_0 :G6_5_1 :G6_17_0 :G6_8_0 :G6_9_0 :G6_9_1 :G6_18_0 :G6_12_0 :G6_13_0 :G6_13_1 :G6_19_0" shape="1493.60,1510.40,2.59 1506.40,1510.40,2.59 1506.84,1508.18,2.59 1507.40,1507.40,2.59 1508.18,1506.84,2.59 1509.18,1506.51,2.59 1510.40,1506.40,2.59 1510.40,1493.60,2.59 1508.18,1493.16,2.59 1507.40,1492.60,2.59 1506.84,1491.82,2.59 1506.51,1490.82,2.59 1506.40,1489.60,2.59 1493.60,1489.60,2.59 1493.16,1491.82,2.59 1492.60,1492.60,2.59 1491.82,1493.16,2.59 1490.82,1493.49,2.59 1489.60,1493.60,2.59 1489.60,1506.40,2.59 1491.82,1506.84,2.59 1492.60,1507.40,2.59 1493.16,1508.18,2.59 1493.49,1509.18,2.59">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="G7" type="traffic_light" x="1500.00" y="1750.00" z="-2.90" incLanes="H7G7_0 H7G7_1 G6G7_0 G6G7_1 F7G7_0 F7G7_1" intLanes=":G7_0_0 :G7_0_1 :G7_9_0 :G7_3_0 :G7_3_1 :G7_5_0 :G7_6_0 :G7_7_0 :G7_7_1" shape="1510.40,1756.40,-2.90 1510.40,1743.60,-2.90 1508.18,1743.16,-2.90 1507.40,1742.60,-2.90 1506.84,1741.82,-2.90 1506.51,1740.82,-2.90 1506.40,1739.60,-2.90 1493.60,1739.60,-2.90 1493.16,1741.82,-2.90 1492.60,1742.60,-2.90 1491.82,1743.16,-2.90 1490.82,1743.49,-2.90 1489.60,1743.60,-2.90 1489.60,1756.40,-2.90">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="H0" type="traffic_light" x="1750.00" y="0.00" z="-6.74" incLanes="H1H0_0 H1H0_1 G0H0_0 G0H0_1" intLanes=":H0_0_0 :H0_0_1 :H0_2_0 :H0_2_1" shape="1743.60,6.40,-6.74 1756.40,6.40,-6.74 1756.04,2.49,-6.74 1754.98,-0.71,-6.74 1753.20,-3.20,-6.74 1750.71,-4.98,-6.74 1747.51,-6.04,-6.74 1743.60,-6.40,-6.74">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="H1" type="traffic_light" x="1750.00" y="250.00" z="-3.48" incLanes="H2H1_0 H2H1_1 H0H1_0 H0H1_1 G1H1_0 G1H1_1" intLanes=":H1_0_0 :H1_1_0 :H1_1_1 :H1_3_0 :H1_3_1 :H1_9_0 :H1_6_0 :H1_6_1 :H1_8_0" shape="1743.60,260.40,-3.48 1756.40,260.40,-3.48 1756.40,239.60,-3.48 1743.60,239.60,-3.48 1743.16,241.82,-3.48 1742.60,242.60,-3.48 1741.82,243.16,-3.48 1740.82,243.49,-3.48 1739.60,243.60,-3.48 1739.60,256.40,-3.48 1741.82,256.84,-3.48 1742.60,257.40,-3.48 1743.16,258.18,-3.48 1743.49,259.18,-3.48">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="H2" type="traffic_light" x="1750.00" y="500.00" z="-0.15" incLanes="H3H2_0 H3H2_1 H1H2_0 H1H2_1 G2H2_0 G2H2_1" intLanes=":H2_0_0 :H2_1_0 :H2_1_1 :H2_3_0 :H2_3_1 :H2_9_0 :H2_6_0 :H2_6_1 :H2_8_0" shape="1743.60,510.40,-0.15 1756.40,510.40,-0.15 1756.40,489.60,-0.15 1743.60,489.60,-0.15 1743.16,491.82,-0.15 1742.60,492.60,-0.15 1741.82,493.16,-0.15 1740.82,493.49,-0.15 1739.60,493.60,-0.15 1739.60,506.40,-0.15 1741.82,506.84,-0.15 1742.60,507.40,-0.15 1743.16,508.18,-0.15 1743.49,509.18,-0.15">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="H3" type="traffic_light" x="1750.00" y="750.00" z="2.01" incLanes="H4H3_0 H4H3_1 H2H3_0 H2H3_1 G3H3_0 G3H3_1" intLanes=":H3_0_0 :H3_1_0 :H3_1_1 :H3_3_0 :H3_3_1 :H3_9_0 :H3_6_0 :H3_6_1 :H3_8_0" shape="1743.60,760.40,2.01 1756.40,760.40,2.01 1756.40,739.60,2.01 1743.60,739.60,2.01 1743.16,741.82,2.01 1742.60,742.60,2.01 1741.82,743.16,2.01 1740.82,743.49,2.01 1739.60,743.60,2.01 1739.60,756.40,2.01 1741.82,756.84,2.01 1742.60,757.40,2.01 1743.16,758.18,2.01 1743.49,759.18,2.01">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="H4" type="traffic_light" x="1750.00" y="1000.00" z="2.01" incLanes="H5H4_0 H5H4_1 H3H4_0 H3H4_1 G4H4_0 G4H4_1" intLanes=":H4_0_0 :H4_1_0 :H4_1_1 :H4_3_0 :H4_3_1 :H4_9_0 :H4_6_0 :H4_6_1 :H4_8_0" shape="1743.60,1010.40,2.01 1756.40,1010.40,2.01 1756.40,989.60,2.01 1743.60,989.60,2.01 1743.16,991.82,2.01 1742.60,992.60,2.01 1741.82,993.16,2.01 1740.82,993.49,2.01 1739.60,993.60,2.01 1739.60,1006.40,2.01 1741.82,1006.84,2.01 1742.60,1007.40,2.01 1743.16,1008.18,2.01 1743.49,1009.18,2.01">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="H5" type="traffic_light" x="1750.00" y="1250.00" z="-0.15" incLanes="H6H5_0 H6H5_1 H4H5_0 H4H5_1 G5H5_0 G5H5_1" intLanes=":H5_0_0 :H5_1_0 :H5_1_1 :H5_3_0 :H5_3_1 :H5_9_0 :H5_6_0 :H5_6_1 :H5_8_0" shape="1743.60,1260.40,-0.15 1756.40,1260.40,-0.15 1756.40,1239.60,-0.15 1743.60,1239.60,-0.15 1743.16,1241.82,-0.15 1742.60,1242.60,-0.15 1741.82,1243.16,-0.15 1740.82,1243.49,-0.15 1739.60,1243.60,-0.15 1739.60,1256.40,-0.15 1741.82,1256.84,-0.15 1742.60,1257.40,-0.15 1743.16,1258.18,-0.15 1743.49,1259.18,-0.15">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="H6" type="traffic_light" x="1750.00" y="1500.00" z="-3.48" incLanes="H7H6_0 H7H6_1 H5H6_0 H5H6_1 G6H6_0 G6H6_1" intLanes=":H6_0_0 :H6_1_0 :H6_1_1 :H6_3_0 :H6_3_1 :H6_9_0 :H6_6_0 :H6_6_1 :H6_8_0" shape="1743.60,1510.40,-3.48 1756.40,1510.40,-3.48 1756.40,1489.60,-3.48 1743.60,1489.60,-3.48 1743.16,1491.82,-3.48 1742.60,1492.60,-3.48 1741.82,1493.16,-3.48 1740.82,1493.49,-3.48 1739.60,1493.60,-3.48 1739.60,1506.40,-3.48 1741.82,1506.84,-3.48 1742.60,1507.40,-3.48 1743.16,1508.18,-3.48 1743.49,1509.18,-3.48">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="H7" type="traffic_light" x="1750.00" y="1750.00" z="-6.74" incLanes="H6H7_0 H6H7_1 G7H7_0 G7H7_1" intLanes=":H7_0_0 :H7_0_1 :H7_2_0 :H7_2_1" shape="1756.40,1743.60,-6.74 1743.60,1743.60,-6.74 1743.60,1756.40,-6.74 1747.51,1756.04,-6.74 1750.71,1754.98,-6.74 1753.20,1753.20,-6.74 1754.98,1750.71,-6.74 1756.04,1747.51,-6.74">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_9_0" type="internal" x="-0.89" y="255.44" z="8.13" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_7_0 :A1_7_1"/>
    <junction id=":A2_9_0" type="internal" x="-0.89" y="505.44" z="11.43" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_7_0 :A2_7_1"/>
    <junction id=":A3_9_0" type="internal" x="-0.89" y="755.44" z="13.52" incLanes=":A3_2_0 A2A3_0 A2A3_1" intLanes=":A3_5_0 :A3_7_0 :A3_7_1"/>
    <junction id=":A4_9_0" type="internal" x="-0.89" y="1005.44" z="13.45" incLanes=":A4_2_0 A3A4_0 A3A4_1" intLanes=":A4_5_0 :A4_7_0 :A4_7_1"/>
    <junction id=":A5_9_0" type="internal" x="-0.89" y="1255.44" z="11.26" incLanes=":A5_2_0 A4A5_0 A4A5_1" intLanes=":A5_5_0 :A5_7_0 :A5_7_1"/>
    <junction id=":A6_9_0" type="internal" x="-0.89" y="1505.44" z="7.93" incLanes=":A6_2_0 A5A6_0 A5A6_1" intLanes=":A6_5_0 :A6_7_0 :A6_7_1"/>
    <junction id=":B0_9_0" type="internal" x="244.56" y="-0.89" z="15.89" incLanes=":B0_8_0 C0B0_0 C0B0_1" intLanes=":B0_2_0 :B0_4_0 :B0_4_1"/>
    <junction id=":B1_16_0" type="internal" x="249.11" y="255.44" z="21.38" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="255.44" y="250.89" z="21.38" incLanes=":B1_7_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="250.89" y="244.56" z="21.38" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="244.56" y="249.11" z="21.38" incLanes=":B1_15_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="249.11" y="505.44" z="27.10" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="255.44" y="500.89" z="26.99" incLanes=":B2_7_0 A2B2_0 A2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="250.89" y="494.56" z="26.99" incLanes=":B2_11_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="244.56" y="499.11" z="27.03" incLanes=":B2_15_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B3_16_0" type="internal" x="249.11" y="755.44" z="30.61" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="255.44" y="750.89" z="30.57" incLanes=":B3_7_0 A3B3_0 A3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1"/>
    <junction id=":B3_18_0" type="internal" x="250.89" y="744.56" z="30.50" incLanes=":B3_11_0 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_19_0" type="internal" x="244.56" y="749.11" z="30.61" incLanes=":B3_15_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0"/>
    <junction id=":B4_16_0" type="internal" x="249.11" y="1005.44" z="30.50" incLanes=":B4_3_0 B3B4_0 B3B4_1" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_17_0" type="internal" x="255.44" y="1000.89" z="30.61" incLanes=":B4_7_0 A4B4_0 A4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_9_0 :B4_9_1 :B4_11_0 :B4_12_0 :B4_13_0 :B4_13_1"/>
    <junction id=":B4_18_0" type="internal" x="250.89" y="994.56" z="30.61" incLanes=":B4_11_0 B5B4_0 B5B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_5_0 :B4_5_1 :B4_7_0 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_19_0" type="internal" x="244.56" y="999.11" z="30.57" incLanes=":B4_15_0 C4B4_0 C4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_9_0 :B4_9_1 :B4_11_0"/>
    <junction id=":B5_16_0" type="internal" x="249.11" y="1255.44" z="26.99" incLanes=":B5_3_0 B4B5_0 B4B5_1" intLanes=":B5_5_0 :B5_5_1 :B5_7_0 :B5_8_0 :B5_9_0 :B5_9_1 :B5_13_0 :B5_13_1 :B5_15_0"/>
    <junction id=":B5_17_0" type="internal" x="255.44" y="1250.89" z="27.03" incLanes=":B5_7_0 A5B5_0 A5B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_9_0 :B5_9_1 :B5_11_0 :B5_12_0 :B5_13_0 :B5_13_1"/>
    <junction id=":B5_18_0" type="internal" x="250.89" y="1244.56" z="27.10" incLanes=":B5_11_0 B6B5_0 B6B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_5_0 :B5_5_1 :B5_7_0 :B5_13_0 :B5_13_1 :B5_15_0"/>
    <junction id=":B5_19_0" type="internal" x="244.56" y="1249.11" z="26.99" incLanes=":B5_15_0 C5B5_0 C5B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_4_0 :B5_5_0 :B5_5_1 :B5_9_0 :B5_9_1 :B5_11_0"/>
    <junction id=":B6_16_0" type="internal" x="249.11" y="1505.44" z="21.38" incLanes=":B6_3_0 B5B6_0 B5B6_1" intLanes=":B6_5_0 :B6_5_1 :B6_7_0 :B6_8_0 :B6_9_0 :B6_9_1 :B6_13_0 :B6_13_1 :B6_15_0"/>
    <junction id=":B6_17_0" type="internal" x="255.44" y="1500.89" z="21.38" incLanes=":B6_7_0 A6B6_0 A6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_9_0 :B6_9_1 :B6_11_0 :B6_12_0 :B6_13_0 :B6_13_1"/>
    <junction id=":B6_18_0" type="internal" x="250.89" y="1494.56" z="21.38" incLanes=":B6_11_0 B7B6_0 B7B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_5_0 :B6_5_1 :B6_7_0 :B6_13_0 :B6_13_1 :B6_15_0"/>
    <junction id=":B6_19_0" type="internal" x="244.56" y="1499.11" z="21.38" incLanes=":B6_15_0 C6B6_0 C6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_4_0 :B6_5_0 :B6_5_1 :B6_9_0 :B6_9_1 :B6_11_0"/>
    <junction id=":B7_9_0" type="internal" x="255.44" y="1750.89" z="15.89" incLanes=":B7_2_0 A7B7_0 A7B7_1" intLanes=":B7_5_0 :B7_7_0 :B7_7_1"/>
    <junction id=":C0_9_0" type="internal" x="494.56" y="-0.89" z="23.24" incLanes=":C0_8_0 D0C0_0 D0C0_1" intLanes=":C0_2_0 :C0_4_0 :C0_4_1"/>
    <junction id=":C1_16_0" type="internal" x="499.11" y="255.44" z="31.02" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="505.44" y="250.89" z="31.06" incLanes=":C1_7_0 B1C1_0 B1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="500.89" y="244.56" z="31.00" incLanes=":C1_11_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="494.56" y="249.11" z="31.00" incLanes=":C1_15_0 D1C1_0 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="499.11" y="505.44" z="38.98" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="505.44" y="500.89" z="39.04" incLanes=":C2_7_0 B2C2_0 B2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="500.89" y="494.56" z="38.94" incLanes=":C2_11_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="494.56" y="499.11" z="38.94" incLanes=":C2_15_0 D2C2_0 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C3_16_0" type="internal" x="499.11" y="755.44" z="44.13" incLanes=":C3_3_0 C2C3_0 C2C3_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="505.44" y="750.89" z="44.21" incLanes=":C3_7_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1"/>
    <junction id=":C3_18_0" type="internal" x="500.89" y="744.56" z="44.08" incLanes=":C3_11_0 C4C3_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_19_0" type="internal" x="494.56" y="749.11" z="44.08" incLanes=":C3_15_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0"/>
    <junction id=":C4_16_0" type="internal" x="499.11" y="1005.44" z="44.13" incLanes=":C4_3_0 C3C4_0 C3C4_1" intLanes=":C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_17_0" type="internal" x="505.44" y="1000.89" z="44.21" incLanes=":C4_7_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_9_0 :C4_9_1 :C4_11_0 :C4_12_0 :C4_13_0 :C4_13_1"/>
    <junction id=":C4_18_0" type="internal" x="500.89" y="994.56" z="44.08" incLanes=":C4_11_0 C5C4_0 C5C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_5_0 :C4_5_1 :C4_7_0 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_19_0" type="internal" x="494.56" y="999.11" z="44.08" incLanes=":C4_15_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_9_0 :C4_9_1 :C4_11_0"/>
    <junction id=":C5_16_0" type="internal" x="499.11" y="1255.44" z="38.98" incLanes=":C5_3_0 C4C5_0 C4C5_1" intLanes=":C5_5_0 :C5_5_1 :C5_7_0 :C5_8_0 :C5_9_0 :C5_9_1 :C5_13_0 :C5_13_1 :C5_15_0"/>
    <junction id=":C5_17_0" type="internal" x="505.44" y="1250.89" z="39.04" incLanes=":C5_7_0 B5C5_0 B5C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_9_0 :C5_9_1 :C5_11_0 :C5_12_0 :C5_13_0 :C5_13_1"/>
    <junction id=":C5_18_0" type="internal" x="500.89" y="1244.56" z="38.94" incLanes=":C5_11_0 C6C5_0 C6C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_5_0 :C5_5_1 :C5_7_0 :C5_13_0 :C5_13_1 :C5_15_0"/>
    <junction id=":C5_19_0" type="internal" x="494.56" y="1249.11" z="38.94" incLanes=":C5_15_0 D5C5_0 D5C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_4_0 :C5_5_0 :C5_5_1 :C5_9_0 :C5_9_1 :C5_11_0"/>
    <junction id=":C6_16_0" type="internal" x="499.11" y="1505.44" z="31.02" incLanes=":C6_3_0 C5C6_0 C5C6_1" intLanes=":C6_5_0 :C6_5_1 :C6_7_0 :C6_8_0 :C6_9_0 :C6_9_1 :C6_13_0 :C6_13_1 :C6_15_0"/>
    <junction id=":C6_17_0" type="internal" x="505.44" y="1500.89" z="31.06" incLanes=":C6_7_0 B6C6_0 B6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_9_0 :C6_9_1 :C6_11_0 :C6_12_0 :C6_13_0 :C6_13_1"/>
    <junction id=":C6_18_0" type="internal" x="500.89" y="1494.56" z="31.00" incLanes=":C6_11_0 C7C6_0 C7C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_5_0 :C6_5_1 :C6_7_0 :C6_13_0 :C6_13_1 :C6_15_0"/>
    <junction id=":C6_19_0" type="internal" x="494.56" y="1499.11" z="31.00" incLanes=":C6_15_0 D6C6_0 D6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_4_0 :C6_5_0 :C6_5_1 :C6_9_0 :C6_9_1 :C6_11_0"/>
    <junction id=":C7_9_0" type="internal" x="505.44" y="1750.89" z="23.25" incLanes=":C7_2_0 B7C7_0 B7C7_1" intLanes=":C7_5_0 :C7_7_0 :C7_7_1"/>
    <junction id=":D0_9_0" type="internal" x="744.56" y="-0.89" z="23.59" incLanes=":D0_8_0 E0D0_0 E0D0_1" intLanes=":D0_2_0 :D0_4_0 :D0_4_1"/>
    <junction id=":D1_16_0" type="internal" x="749.11" y="255.44" z="32.84" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="755.44" y="250.89" z="32.84" incLanes=":D1_7_0 C1D1_0 C1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1"/>
    <junction id=":D1_18_0" type="internal" x="750.89" y="244.56" z="32.82" incLanes=":D1_11_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_19_0" type="internal" x="744.56" y="249.11" z="32.78" incLanes=":D1_15_0 E1D1_0 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0"/>
    <junction id=":D2_16_0" type="internal" x="749.11" y="505.44" z="42.29" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="755.44" y="500.89" z="42.29" incLanes=":D2_7_0 C2D2_0 C2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_9_0 :D2_9_1 :D2_11_0 :D2_12_0 :D2_13_0 :D2_13_1"/>
    <junction id=":D2_18_0" type="internal" x="750.89" y="494.56" z="42.25" incLanes=":D2_11_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_19_0" type="internal" x="744.56" y="499.11" z="42.19" incLanes=":D2_15_0 E2D2_0 E2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_9_0 :D2_9_1 :D2_11_0"/>
    <junction id=":D3_16_0" type="internal" x="749.11" y="755.44" z="48.39" incLanes=":D3_3_0 D2D3_0 D2D3_1" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_17_0" type="internal" x="755.44" y="750.89" z="48.39" incLanes=":D3_7_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_12_0 :D3_13_0 :D3_13_1"/>
    <junction id=":D3_18_0" type="internal" x="750.89" y="744.56" z="48.34" incLanes=":D3_11_0 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_19_0" type="internal" x="744.56" y="749.11" z="48.26" incLanes=":D3_15_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_9_0 :D3_9_1 :D3_11_0"/>
    <junction id=":D4_16_0" type="internal" x="749.11" y="1005.44" z="48.39" incLanes=":D4_3_0 D3D4_0 D3D4_1" intLanes=":D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":D4_17_0" type="internal" x="755.44" y="1000.89" z="48.39" incLanes=":D4_7_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_9_0 :D4_9_1 :D4_11_0 :D4_12_0 :D4_13_0 :D4_13_1"/>
    <junction id=":D4_18_0" type="internal" x="750.89" y="994.56" z="48.34" incLanes=":D4_11_0 D5D4_0 D5D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_5_0 :D4_5_1 :D4_7_0 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":D4_19_0" type="internal" x="744.56" y="999.11" z="48.26" incLanes=":D4_15_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_9_0 :D4_9_1 :D4_11_0"/>
    <junction id=":D5_16_0" type="internal" x="749.11" y="1255.44" z="42.29" incLanes=":D5_3_0 D4D5_0 D4D5_1" intLanes=":D5_5_0 :D5_5_1 :D5_7_0 :D5_8_0 :D5_9_0 :D5_9_1 :D5_13_0 :D5_13_1 :D5_15_0"/>
    <junction id=":D5_17_0" type="internal" x="755.44" y="1250.89" z="42.29" incLanes=":D5_7_0 C5D5_0 C5D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_9_0 :D5_9_1 :D5_11_0 :D5_12_0 :D5_13_0 :D5_13_1"/>
    <junction id=":D5_18_0" type="internal" x="750.89" y="1244.56" z="42.25" incLanes=":D5_11_0 D6D5_0 D6D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_5_0 :D5_5_1 :D5_7_0 :D5_13_0 :D5_13_1 :D5_15_0"/>
    <junction id=":D5_19_0" type="internal" x="744.56" y="1249.11" z="42.19" incLanes=":D5_15_0 E5D5_0 E5D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_4_0 :D5_5_0 :D5_5_1 :D5_9_0 :D5_9_1 :D5_11_0"/>
    <junction id=":D6_16_0" type="internal" x="749.11" y="1505.44" z="32.84" incLanes=":D6_3_0 D5D6_0 D5D6_1" intLanes=":D6_5_0 :D6_5_1 :D6_7_0 :D6_8_0 :D6_9_0 :D6_9_1 :D6_13_0 :D6_13_1 :D6_15_0"/>
    <junction id=":D6_17_0" type="internal" x="755.44" y="1500.89" z="32.84" incLanes=":D6_7_0 C6D6_0 C6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_9_0 :D6_9_1 :D6_11_0 :D6_12_0 :D6_13_0 :D6_13_1"/>
    <junction id=":D6_18_0" type="internal" x="750.89" y="1494.56" z="32.82" incLanes=":D6_11_0 D7D6_0 D7D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_5_0 :D6_5_1 :D6_7_0 :D6_13_0 :D6_13_1 :D6_15_0"/>
    <junction id=":D6_19_0" type="internal" x="744.56" y="1499.11" z="32.78" incLanes=":D6_15_0 E6D6_0 E6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_4_0 :D6_5_0 :D6_5_1 :D6_9_0 :D6_9_1 :D6_11_0"/>
    <junction id=":D7_9_0" type="internal" x="755.44" y="1750.89" z="23.60" incLanes=":D7_2_0 C7D7_0 C7D7_1" intLanes=":D7_5_0 :D7_7_0 :D7_7_1"/>
    <junction id=":E0_9_0" type="internal" x="994.56" y="-0.89" z="16.88" incLanes=":E0_8_0 F0E0_0 F0E0_1" intLanes=":E0_2_0 :E0_4_0 :E0_4_1"/>
    <junction id=":E1_16_0" type="internal" x="999.11" y="255.44" z="26.12" incLanes=":E1_3_0 E0E1_0 E0E1_1" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_17_0" type="internal" x="1005.44" y="250.89" z="26.12" incLanes=":E1_7_0 D1E1_0 D1E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_9_0 :E1_9_1 :E1_11_0 :E1_12_0 :E1_13_0 :E1_13_1"/>
    <junction id=":E1_18_0" type="internal" x="1000.89" y="244.56" z="26.12" incLanes=":E1_11_0 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_19_0" type="internal" x="994.56" y="249.11" z="26.12" incLanes=":E1_15_0 F1E1_0 F1E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_9_0 :E1_9_1 :E1_11_0"/>
    <junction id=":E2_16_0" type="internal" x="999.11" y="505.44" z="35.56" incLanes=":E2_3_0 E1E2_0 E1E2_1" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_17_0" type="internal" x="1005.44" y="500.89" z="35.56" incLanes=":E2_7_0 D2E2_0 D2E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_9_0 :E2_9_1 :E2_11_0 :E2_12_0 :E2_13_0 :E2_13_1"/>
    <junction id=":E2_18_0" type="internal" x="1000.89" y="494.56" z="35.56" incLanes=":E2_11_0 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_19_0" type="internal" x="994.56" y="499.11" z="35.56" incLanes=":E2_15_0 F2E2_0 F2E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_9_0 :E2_9_1 :E2_11_0"/>
    <junction id=":E3_16_0" type="internal" x="999.11" y="755.44" z="41.67" incLanes=":E3_3_0 E2E3_0 E2E3_1" intLanes=":E3_5_0 :E3_5_1 :E3_7_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E3_17_0" type="internal" x="1005.44" y="750.89" z="41.67" incLanes=":E3_7_0 D3E3_0 D3E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_9_0 :E3_9_1 :E3_11_0 :E3_12_0 :E3_13_0 :E3_13_1"/>
    <junction id=":E3_18_0" type="internal" x="1000.89" y="744.56" z="41.67" incLanes=":E3_11_0 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_5_0 :E3_5_1 :E3_7_0 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E3_19_0" type="internal" x="994.56" y="749.11" z="41.67" incLanes=":E3_15_0 F3E3_0 F3E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_9_0 :E3_9_1 :E3_11_0"/>
    <junction id=":E4_16_0" type="internal" x="999.11" y="1005.44" z="41.67" incLanes=":E4_3_0 E3E4_0 E3E4_1" intLanes=":E4_5_0 :E4_5_1 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_13_0 :E4_13_1 :E4_15_0"/>
    <junction id=":E4_17_0" type="internal" x="1005.44" y="1000.89" z="41.67" incLanes=":E4_7_0 D4E4_0 D4E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_9_0 :E4_9_1 :E4_11_0 :E4_12_0 :E4_13_0 :E4_13_1"/>
    <junction id=":E4_18_0" type="internal" x="1000.89" y="994.56" z="41.67" incLanes=":E4_11_0 E5E4_0 E5E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_5_0 :E4_5_1 :E4_7_0 :E4_13_0 :E4_13_1 :E4_15_0"/>
    <junction id=":E4_19_0" type="internal" x="994.56" y="999.11" z="41.67" incLanes=":E4_15_0 F4E4_0 F4E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_9_0 :E4_9_1 :E4_11_0"/>
    <junction id=":E5_16_0" type="internal" x="999.11" y="1255.44" z="35.56" incLanes=":E5_3_0 E4E5_0 E4E5_1" intLanes=":E5_5_0 :E5_5_1 :E5_7_0 :E5_8_0 :E5_9_0 :E5_9_1 :E5_13_0 :E5_13_1 :E5_15_0"/>
    <junction id=":E5_17_0" type="internal" x="1005.44" y="1250.89" z="35.56" incLanes=":E5_7_0 D5E5_0 D5E5_1" intLanes=":E5_1_0 :E5_1_1 :E5_3_0 :E5_9_0 :E5_9_1 :E5_11_0 :E5_12_0 :E5_13_0 :E5_13_1"/>
    <junction id=":E5_18_0" type="internal" x="1000.89" y="1244.56" z="35.56" incLanes=":E5_11_0 E6E5_0 E6E5_1" intLanes=":E5_0_0 :E5_1_0 :E5_1_1 :E5_5_0 :E5_5_1 :E5_7_0 :E5_13_0 :E5_13_1 :E5_15_0"/>
    <junction id=":E5_19_0" type="internal" x="994.56" y="1249.11" z="35.56" incLanes=":E5_15_0 F5E5_0 F5E5_1" intLanes=":E5_1_0 :E5_1_1 :E5_3_0 :E5_4_0 :E5_5_0 :E5_5_1 :E5_9_0 :E5_9_1 :E5_11_0"/>
    <junction id=":E6_16_0" type="internal" x="999.11" y="1505.44" z="26.12" incLanes=":E6_3_0 E5E6_0 E5E6_1" intLanes=":E6_5_0 :E6_5_1 :E6_7_0 :E6_8_0 :E6_9_0 :E6_9_1 :E6_13_0 :E6_13_1 :E6_15_0"/>
    <junction id=":E6_17_0" type="internal" x="1005.44" y="1500.89" z="26.12" incLanes=":E6_7_0 D6E6_0 D6E6_1" intLanes=":E6_1_0 :E6_1_1 :E6_3_0 :E6_9_0 :E6_9_1 :E6_11_0 :E6_12_0 :E6_13_0 :E6_13_1"/>
    <junction id=":E6_18_0" type="internal" x="1000.89" y="1494.56" z="26.12" incLanes=":E6_11_0 E7E6_0 E7E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_1_1 :E6_5_0 :E6_5_1 :E6_7_0 :E6_13_0 :E6_13_1 :E6_15_0"/>
    <junction id=":E6_19_0" type="internal" x="994.56" y="1499.11" z="26.12" incLanes=":E6_15_0 F6E6_0 F6E6_1" intLanes=":E6_1_0 :E6_1_1 :E6_3_0 :E6_4_0 :E6_5_0 :E6_5_1 :E6_9_0 :E6_9_1 :E6_11_0"/>
    <junction id=":E7_9_0" type="internal" x="1005.44" y="1750.89" z="16.88" incLanes=":E7_2_0 D7E7_0 D7E7_1" intLanes=":E7_5_0 :E7_7_0 :E7_7_1"/>
    <junction id=":F0_9_0" type="internal" x="1244.56" y="-0.89" z="6.36" incLanes=":F0_8_0 G0F0_0 G0F0_1" intLanes=":F0_2_0 :F0_4_0 :F0_4_1"/>
    <junction id=":F1_16_0" type="internal" x="1249.11" y="255.44" z="14.13" incLanes=":F1_3_0 F0F1_0 F0F1_1" intLanes=":F1_5_0 :F1_5_1 :F1_7_0 :F1_8_0 :F1_9_0 :F1_9_1 :F1_13_0 :F1_13_1 :F1_15_0"/>
    <junction id=":F1_17_0" type="internal" x="1255.44" y="250.89" z="14.13" incLanes=":F1_7_0 E1F1_0 E1F1_1" intLanes=":F1_1_0 :F1_1_1 :F1_3_0 :F1_9_0 :F1_9_1 :F1_11_0 :F1_12_0 :F1_13_0 :F1_13_1"/>
    <junction id=":F1_18_0" type="internal" x="1250.89" y="244.56" z="14.13" incLanes=":F1_11_0 F2F1_0 F2F1_1" intLanes=":F1_0_0 :F1_1_0 :F1_1_1 :F1_5_0 :F1_5_1 :F1_7_0 :F1_13_0 :F1_13_1 :F1_15_0"/>
    <junction id=":F1_19_0" type="internal" x="1244.56" y="249.11" z="14.13" incLanes=":F1_15_0 G1F1_0 G1F1_1" intLanes=":F1_1_0 :F1_1_1 :F1_3_0 :F1_4_0 :F1_5_0 :F1_5_1 :F1_9_0 :F1_9_1 :F1_11_0"/>
    <junction id=":F2_16_0" type="internal" x="1249.11" y="505.44" z="22.06" incLanes=":F2_3_0 F1F2_0 F1F2_1" intLanes=":F2_5_0 :F2_5_1 :F2_7_0 :F2_8_0 :F2_9_0 :F2_9_1 :F2_13_0 :F2_13_1 :F2_15_0"/>
    <junction id=":F2_17_0" type="internal" x="1255.44" y="500.89" z="22.06" incLanes=":F2_7_0 E2F2_0 E2F2_1" intLanes=":F2_1_0 :F2_1_1 :F2_3_0 :F2_9_0 :F2_9_1 :F2_11_0 :F2_12_0 :F2_13_0 :F2_13_1"/>
    <junction id=":F2_18_0" type="internal" x="1250.89" y="494.56" z="22.06" incLanes=":F2_11_0 F3F2_0 F3F2_1" intLanes=":F2_0_0 :F2_1_0 :F2_1_1 :F2_5_0 :F2_5_1 :F2_7_0 :F2_13_0 :F2_13_1 :F2_15_0"/>
    <junction id=":F2_19_0" type="internal" x="1244.56" y="499.11" z="22.06" incLanes=":F2_15_0 G2F2_0 G2F2_1" intLanes=":F2_1_0 :F2_1_1 :F2_3_0 :F2_4_0 :F2_5_0 :F2_5_1 :F2_9_0 :F2_9_1 :F2_11_0"/>
    <junction id=":F3_16_0" type="internal" x="1249.11" y="755.44" z="27.20" incLanes=":F3_3_0 F2F3_0 F2F3_1" intLanes=":F3_5_0 :F3_5_1 :F3_7_0 :F3_8_0 :F3_9_0 :F3_9_1 :F3_13_0 :F3_13_1 :F3_15_0"/>
    <junction id=":F3_17_0" type="internal" x="1255.44" y="750.89" z="27.20" incLanes=":F3_7_0 E3F3_0 E3F3_1" intLanes=":F3_1_0 :F3_1_1 :F3_3_0 :F3_9_0 :F3_9_1 :F3_11_0 :F3_12_0 :F3_13_0 :F3_13_1"/>
    <junction id=":F3_18_0" type="internal" x="1250.89" y="744.56" z="27.20" incLanes=":F3_11_0 F4F3_0 F4F3_1" intLanes=":F3_0_0 :F3_1_0 :F3_1_1 :F3_5_0 :F3_5_1 :F3_7_0 :F3_13_0 :F3_13_1 :F3_15_0"/>
    <junction id=":F3_19_0" type="internal" x="1244.56" y="749.11" z="27.20" incLanes=":F3_15_0 G3F3_0 G3F3_1" intLanes=":F3_1_0 :F3_1_1 :F3_3_0 :F3_4_0 :F3_5_0 :F3_5_1 :F3_9_0 :F3_9_1 :F3_11_0"/>
    <junction id=":F4_16_0" type="internal" x="1249.11" y="1005.44" z="27.20" incLanes=":F4_3_0 F3F4_0 F3F4_1" intLanes=":F4_5_0 :F4_5_1 :F4_7_0 :F4_8_0 :F4_9_0 :F4_9_1 :F4_13_0 :F4_13_1 :F4_15_0"/>
    <junction id=":F4_17_0" type="internal" x="1255.44" y="1000.89" z="27.20" incLanes=":F4_7_0 E4F4_0 E4F4_1" intLanes=":F4_1_0 :F4_1_1 :F4_3_0 :F4_9_0 :F4_9_1 :F4_11_0 :F4_12_0 :F4_13_0 :F4_13_1"/>
    <junction id=":F4_18_0" type="internal" x="1250.89" y="994.56" z="27.20" incLanes=":F4_11_0 F5F4_0 F5F4_1" intLanes=":F4_0_0 :F4_1_0 :F4_1_1 :F4_5_0 :F4_5_1 :F4_7_0 :F4_13_0 :F4_13_1 :F4_15_0"/>
    <junction id=":F4_19_0" type="internal" x="1244.56" y="999.11" z="27.20" incLanes=":F4_15_0 G4F4_0 G4F4_1" intLanes=":F4_1_0 :F4_1_1 :F4_3_0 :F4_4_0 :F4_5_0 :F4_5_1 :F4_9_0 :F4_9_1 :F4_11_0"/>
    <junction id=":F5_16_0" type="internal" x="1249.11" y="1255.44" z="22.06" incLanes=":F5_3_0 F4F5_0 F4F5_1" intLanes=":F5_5_0 :F5_5_1 :F5_7_0 :F5_8_0 :F5_9_0 :F5_9_1 :F5_13_0 :F5_13_1 :F5_15_0"/>
    <junction id=":F5_17_0" type="internal" x="1255.44" y="1250.89" z="22.06" incLanes=":F5_7_0 E5F5_0 E5F5_1" intLanes=":F5_1_0 :F5_1_1 :F5_3_0 :F5_9_0 :F5_9_1 :F5_11_0 :F5_12_0 :F5_13_0 :F5_13_1"/>
    <junction id=":F5_18_0" type="internal" x="1250.89" y="1244.56" z="22.06" incLanes=":F5_11_0 F6F5_0 F6F5_1" intLanes=":F5_0_0 :F5_1_0 :F5_1_1 :F5_5_0 :F5_5_1 :F5_7_0 :F5_13_0 :F5_13_1 :F5_15_0"/>
    <junction id=":F5_19_0" type="internal" x="1244.56" y="1249.11" z="22.06" incLanes=":F5_15_0 G5F5_0 G5F5_1" intLanes=":F5_1_0 :F5_1_1 :F5_3_0 :F5_4_0 :F5_5_0 :F5_5_1 :F5_9_0 :F5_9_1 :F5_11_0"/>
    <junction id=":F6_16_0" type="internal" x="1249.11" y="1505.44" z="14.13" incLanes=":F6_3_0 F5F6_0 F5F6_1" intLanes=":F6_5_0 :F6_5_1 :F6_7_0 :F6_8_0 :F6_9_0 :F6_9_1 :F6_13_0 :F6_13_1 :F6_15_0"/>
    <junction id=":F6_17_0" type="internal" x="1255.44" y="1500.89" z="14.13" incLanes=":F6_7_0 E6F6_0 E6F6_1" intLanes=":F6_1_0 :F6_1_1 :F6_3_0 :F6_9_0 :F6_9_1 :F6_11_0 :F6_12_0 :F6_13_0 :F6_13_1"/>
    <junction id=":F6_18_0" type="internal" x="1250.89" y="1494.56" z="14.13" incLanes=":F6_11_0 F7F6_0 F7F6_1" intLanes=":F6_0_0 :F6_1_0 :F6_1_1 :F6_5_0 :F6_5_1 :F6_7_0 :F6_13_0 :F6_13_1 :F6_15_0"/>
    <junction id=":F6_19_0" type="internal" x="1244.56" y="1499.11" z="14.13" incLanes=":F6_15_0 G6F6_0 G6F6_1" intLanes=":F6_1_0 :F6_1_1 :F6_3_0 :F6_4_0 :F6_5_0 :F6_5_1 :F6_9_0 :F6_9_1 :F6_11_0"/>
    <junction id=":F7_9_0" type="internal" x="1255.44" y="1750.89" z="6.36" incLanes=":F7_2_0 E7F7_0 E7F7_1" intLanes=":F7_5_0 :F7_7_0 :F7_7_1"/>
    <junction id=":G0_9_0" type="internal" x="1494.56" y="-0.89" z="-2.90" incLanes=":G0_8_0 H0G0_0 H0G0_1" intLanes=":G0_2_0 :G0_4_0 :G0_4_1"/>
    <junction id=":G1_16_0" type="internal" x="1499.11" y="255.44" z="2.59" incLanes=":G1_3_0 G0G1_0 G0G1_1" intLanes=":G1_5_0 :G1_5_1 :G1_7_0 :G1_8_0 :G1_9_0 :G1_9_1 :G1_13_0 :G1_13_1 :G1_15_0"/>
    <junction id=":G1_17_0" type="internal" x="1505.44" y="250.89" z="2.59" incLanes=":G1_7_0 F1G1_0 F1G1_1" intLanes=":G1_1_0 :G1_1_1 :G1_3_0 :G1_9_0 :G1_9_1 :G1_11_0 :G1_12_0 :G1_13_0 :G1_13_1"/>
    <junction id=":G1_18_0" type="internal" x="1500.89" y="244.56" z="2.59" incLanes=":G1_11_0 G2G1_0 G2G1_1" intLanes=":G1_0_0 :G1_1_0 :G1_1_1 :G1_5_0 :G1_5_1 :G1_7_0 :G1_13_0 :G1_13_1 :G1_15_0"/>
    <junction id=":G1_19_0" type="internal" x="1494.56" y="249.11" z="2.59" incLanes=":G1_15_0 H1G1_0 H1G1_1" intLanes=":G1_1_0 :G1_1_1 :G1_3_0 :G1_4_0 :G1_5_0 :G1_5_1 :G1_9_0 :G1_9_1 :G1_11_0"/>
    <junction id=":G2_16_0" type="internal" x="1499.11" y="505.44" z="8.31" incLanes=":G2_3_0 G1G2_0 G1G2_1" intLanes=":G2_5_0 :G2_5_1 :G2_7_0 :G2_8_0 :G2_9_0 :G2_9_1 :G2_13_0 :G2_13_1 :G2_15_0"/>
    <junction id=":G2_17_0" type="internal" x="1505.44" y="500.89" z="8.20" incLanes=":G2_7_0 F2G2_0 F2G2_1" intLanes=":G2_1_0 :G2_1_1 :G2_3_0 :G2_9_0 :G2_9_1 :G2_11_0 :G2_12_0 :G2_13_0 :G2_13_1"/>
    <junction id=":G2_18_0" type="internal" x="1500.89" y="494.56" z="8.20" incLanes=":G2_11_0 G3G2_0 G3G2_1" intLanes=":G2_0_0 :G2_1_0 :G2_1_1 :G2_5_0 :G2_5_1 :G2_7_0 :G2_13_0 :G2_13_1 :G2_15_0"/>
    <junction id=":G2_19_0" type="internal" x="1494.56" y="499.11" z="8.24" incLanes=":G2_15_0 H2G2_0 H2G2_1" intLanes=":G2_1_0 :G2_1_1 :G2_3_0 :G2_4_0 :G2_5_0 :G2_5_1 :G2_9_0 :G2_9_1 :G2_11_0"/>
    <junction id=":G3_16_0" type="internal" x="1499.11" y="755.44" z="11.83" incLanes=":G3_3_0 G2G3_0 G2G3_1" intLanes=":G3_5_0 :G3_5_1 :G3_7_0 :G3_8_0 :G3_9_0 :G3_9_1 :G3_13_0 :G3_13_1 :G3_15_0"/>
    <junction id=":G3_17_0" type="internal" x="1505.44" y="750.89" z="11.79" incLanes=":G3_7_0 F3G3_0 F3G3_1" intLanes=":G3_1_0 :G3_1_1 :G3_3_0 :G3_9_0 :G3_9_1 :G3_11_0 :G3_12_0 :G3_13_0 :G3_13_1"/>
    <junction id=":G3_18_0" type="internal" x="1500.89" y="744.56" z="11.72" incLanes=":G3_11_0 G4G3_0 G4G3_1" intLanes=":G3_0_0 :G3_1_0 :G3_1_1 :G3_5_0 :G3_5_1 :G3_7_0 :G3_13_0 :G3_13_1 :G3_15_0"/>
    <junction id=":G3_19_0" type="internal" x="1494.56" y="749.11" z="11.83" incLanes=":G3_15_0 H3G3_0 H3G3_1" intLanes=":G3_1_0 :G3_1_1 :G3_3_0 :G3_4_0 :G3_5_0 :G3_5_1 :G3_9_0 :G3_9_1 :G3_11_0"/>
    <junction id=":G4_16_0" type="internal" x="1499.11" y="1005.44" z="11.72" incLanes=":G4_3_0 G3G4_0 G3G4_1" intLanes=":G4_5_0 :G4_5_1 :G4_7_0 :G4_8_0 :G4_9_0 :G4_9_1 :G4_13_0 :G4_13_1 :G4_15_0"/>
    <junction id=":G4_17_0" type="internal" x="1505.44" y="1000.89" z="11.83" incLanes=":G4_7_0 F4G4_0 F4G4_1" intLanes=":G4_1_0 :G4_1_1 :G4_3_0 :G4_9_0 :G4_9_1 :G4_11_0 :G4_12_0 :G4_13_0 :G4_13_1"/>
    <junction id=":G4_18_0" type="internal" x="1500.89" y="994.56" z="11.83" incLanes=":G4_11_0 G5G4_0 G5G4_1" intLanes=":G4_0_0 :G4_1_0 :G4_1_1 :G4_5_0 :G4_5_1 :G4_7_0 :G4_13_0 :G4_13_1 :G4_15_0"/>
    <junction id=":G4_19_0" type="internal" x="1494.56" y="999.11" z="11.79" incLanes=":G4_15_0 H4G4_0 H4G4_1" intLanes=":G4_1_0 :G4_1_1 :G4_3_0 :G4_4_0 :G4_5_0 :G4_5_1 :G4_9_0 :G4_9_1 :G4_11_0"/>
    <junction id=":G5_16_0" type="internal" x="1499.11" y="1255.44" z="8.20" incLanes=":G5_3_0 G4G5_0 G4G5_1" intLanes=":G5_5_0 :G5_5_1 :G5_7_0 :G5_8_0 :G5_9_0 :G5_9_1 :G5_13_0 :G5_13_1 :G5_15_0"/>
    <junction id=":G5_17_0" type="internal" x="1505.44" y="1250.89" z="8.24" incLanes=":G5_7_0 F5G5_0 F5G5_1" intLanes=":G5_1_0 :G5_1_1 :G5_3_0 :G5_9_0 :G5_9_1 :G5_11_0 :G5_12_0 :G5_13_0 :G5_13_1"/>
    <junction id=":G5_18_0" type="internal" x="1500.89" y="1244.56" z="8.31" incLanes=":G5_11_0 G6G5_0 G6G5_1" intLanes=":G5_0_0 :G5_1_0 :G5_1_1 :G5_5_0 :G5_5_1 :G5_7_0 :G5_13_0 :G5_13_1 :G5_15_0"/>
    <junction id=":G5_19_0" type="internal" x="1494.56" y="1249.11" z="8.20" incLanes=":G5_15_0 H5G5_0 H5G5_1" intLanes=":G5_1_0 :G5_1_1 :G5_3_0 :G5_4_0 :G5_5_0 :G5_5_1 :G5_9_0 :G5_9_1 :G5_11_0"/>
    <junction id=":G6_16_0" type="internal" x="1499.11" y="1505.44" z="2.59" incLanes=":G6_3_0 G5G6_0 G5G6_1" intLanes=":G6_5_0 :G6_5_1 :G6_7_0 :G6_8_0 :G6_9_0 :G6_9_1 :G6_13_0 :G6_13_1 :G6_15_0"/>
    <junction id=":G6_17_0" type="internal" x="1505.44" y="1500.89" z="2.59" incLanes=":G6_7_0 F6G6_0 F6G6_1" intLanes=":G6_1_0 :G6_1_1 :G6_3_0 :G6_9_0 :G6_9_1 :G6_11_0 :G6_12_0 :G6_13_0 :G6_13_1"/>
    <junction id=":G6_18_0" type="internal" x="1500.89" y="1494.56" z="2.59" incLanes=":G6_11_0 G7G6_0 G7G6_1" intLanes=":G6_0_0 :G6_1_0 :G6_1_1 :G6_5_0 :G6_5_1 :G6_7_0 :G6_13_0 :G6_13_1 :G6_15_0"/>
    <junction id=":G6_19_0" type="internal" x="1494.56" y="1499.11" z="2.59" incLanes=":G6_15_0 H6G6_0 H6G6_1" intLanes=":G6_1_0 :G6_1_1 :G6_3_0 :G6_4_0 :G6_5_0 :G6_5_1 :G6_9_0 :G6_9_1 :G6_11_0"/>
    <junction id=":G7_9_0" type="internal" x="1505.44" y="1750.89" z="-3.02" incLanes=":G7_2_0 F7G7_0 F7G7_1" intLanes=":G7_5_0 :G7_7_0 :G7_7_1"/>
    <junction id=":H1_9_0" type="internal" x="1750.89" y="244.56" z="-3.58" incLanes=":H1_5_0 H2H1_0 H2H1_1" intLanes=":H1_1_0 :H1_1_1 :H1_8_0"/>
    <junction id=":H2_9_0" type="internal" x="1750.89" y="494.56" z="-0.25" incLanes=":H2_5_0 H3H2_0 H3H2_1" intLanes=":H2_1_0 :H2_1_1 :H2_8_0"/>
    <junction id=":H3_9_0" type="internal" x="1750.89" y="744.56" z="1.94" incLanes=":H3_5_0 H4H3_0 H4H3_1" intLanes=":H3_1_0 :H3_1_1 :H3_8_0"/>
    <junction id=":H4_9_0" type="internal" x="1750.89" y="994.56" z="2.01" incLanes=":H4_5_0 H5H4_0 H5H4_1" intLanes=":H4_1_0 :H4_1_1 :H4_8_0"/>
    <junction id=":H5_9_0" type="internal" x="1750.89" y="1244.56" z="-0.08" incLanes=":H5_5_0 H6H5_0 H6H5_1" intLanes=":H5_1_0 :H5_1_1 :H5_8_0"/>
    <junction id=":H6_9_0" type="internal" x="1750.89" y="1494.56" z="-3.38" incLanes=":H6_5_0 H7H6_0 H7H6_1" intLanes=":H6_1_0 :H6_1_1 :H6_8_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_7_1" tl="A1" linkIndex="8" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_6_1" tl="B0" linkIndex="7" dir="s" state="O"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="l" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" tl="A0" linkIndex="1" dir="l" state="O"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_7_1" tl="A2" linkIndex="8" dir="s" state="O"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_6_0" tl="A3" linkIndex="6" dir="r" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_7_0" tl="A3" linkIndex="7" dir="s" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_7_1" tl="A3" linkIndex="8" dir="s" state="O"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_6_0" tl="A4" linkIndex="6" dir="r" state="O"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0" via=":A4_7_0" tl="A4" linkIndex="7" dir="s" state="O"/>
    <connection from="A3A4" to="A4A5" fromLane="1" toLane="1" via=":A4_7_1" tl="A4" linkIndex="8" dir="s" state="O"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="s" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_0" tl="A3" linkIndex="2" dir="l" state="o"/>
    <connection from="A4A5" to="A5B5" fromLane="0" toLane="0" via=":A5_6_0" tl="A5" linkIndex="6" dir="r" state="O"/>
    <connection from="A4A5" to="A5A6" fromLane="0" toLane="0" via=":A5_7_0" tl="A5" linkIndex="7" dir="s" state="O"/>
    <connection from="A4A5" to="A5A6" fromLane="1" toLane="1" via=":A5_7_1" tl="A5" linkIndex="8" dir="s" state="O"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_12_0" tl="B4" linkIndex="12" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_13_0" tl="B4" linkIndex="13" dir="s" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_13_1" tl="B4" linkIndex="14" dir="s" state="o"/>
    <connection from="A4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_15_0" tl="B4" linkIndex="15" dir="l" state="o"/>
    <connection from="A5A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="s" state="O"/>
    <connection from="A5A4" to="A4A3" fromLane="1" toLane="1" via=":A4_0_1" tl="A4" linkIndex="1" dir="s" state="O"/>
    <connection from="A5A4" to="A4B4" fromLane="1" toLane="1" via=":A4_2_0" tl="A4" linkIndex="2" dir="l" state="o"/>
    <connection from="A5A6" to="A6B6" fromLane="0" toLane="0" via=":A6_6_0" tl="A6" linkIndex="6" dir="r" state="O"/>
    <connection from="A5A6" to="A6A7" fromLane="0" toLane="0" via=":A6_7_0" tl="A6" linkIndex="7" dir="s" state="O"/>
    <connection from="A5A6" to="A6A7" fromLane="1" toLane="1" via=":A6_7_1" tl="A6" linkIndex="8" dir="s" state="O"/>
    <connection from="A5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_12_0" tl="B5" linkIndex="12" dir="r" state="o"/>
    <connection from="A5B5" to="B5C5" fromLane="0" toLane="0" via=":B5_13_0" tl="B5" linkIndex="13" dir="s" state="o"/>
    <connection from="A5B5" to="B5C5" fromLane="1" toLane="1" via=":B5_13_1" tl="B5" linkIndex="14" dir="s" state="o"/>
    <connection from="A5B5" to="B5B6" fromLane="1" toLane="1" via=":B5_15_0" tl="B5" linkIndex="15" dir="l" state="o"/>
    <connection from="A6A5" to="A5A4" fromLane="0" toLane="0" via=":A5_0_0" tl="A5" linkIndex="0" dir="s" state="O"/>
    <connection from="A6A5" to="A5A4" fromLane="1" toLane="1" via=":A5_0_1" tl="A5" linkIndex="1" dir="s" state="O"/>
    <connection from="A6A5" to="A5B5" fromLane="1" toLane="1" via=":A5_2_0" tl="A5" linkIndex="2" dir="l" state="o"/>
    <connection from="A6A7" to="A7B7" fromLane="0" toLane="0" via=":A7_2_0" tl="A7" linkIndex="2" dir="r" state="O"/>
    <connection from="A6A7" to="A7B7" fromLane="1" toLane="1" via=":A7_2_1" tl="A7" linkIndex="3" dir="r" state="O"/>
    <connection from="A6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_12_0" tl="B6" linkIndex="12" dir="r" state="o"/>
    <connection from="A6B6" to="B6C6" fromLane="0" toLane="0" via=":B6_13_0" tl="B6" linkIndex="13" dir="s" state="o"/>
    <connection from="A6B6" to="B6C6" fromLane="1" toLane="1" via=":B6_13_1" tl="B6" linkIndex="14" dir="s" state="o"/>
    <connection from="A6B6" to="B6B7" fromLane="1" toLane="1" via=":B6_15_0" tl="B6" linkIndex="15" dir="l" state="o"/>
    <connection from="A7A6" to="A6A5" fromLane="0" toLane="0" via=":A6_0_0" tl="A6" linkIndex="0" dir="s" state="O"/>
    <connection from="A7A6" to="A6A5" fromLane="1" toLane="1" via=":A6_0_1" tl="A6" linkIndex="1" dir="s" state="O"/>
    <connection from="A7A6" to="A6B6" fromLane="1" toLane="1" via=":A6_2_0" tl="A6" linkIndex="2" dir="l" state="o"/>
    <connection from="A7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_6_0" tl="B7" linkIndex="6" dir="r" state="O"/>
    <connection from="A7B7" to="B7C7" fromLane="0" toLane="0" via=":B7_7_0" tl="B7" linkIndex="7" dir="s" state="O"/>
    <connection from="A7B7" to="B7C7" fromLane="1" toLane="1" via=":B7_7_1" tl="B7" linkIndex="8" dir="s" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" tl="A0" linkIndex="2" dir="r" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" tl="A0" linkIndex="3" dir="r" state="O"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="s" state="O"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_6_1" tl="C0" linkIndex="7" dir="s" state="O"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_1" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_1" tl="B0" linkIndex="1" dir="r" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_1" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="s" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_1" tl="B3" linkIndex="10" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_3_0" tl="A3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_3_1" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_5_0" tl="A3" linkIndex="5" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" tl="B4" linkIndex="8" dir="r" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_9_0" tl="B4" linkIndex="9" dir="s" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_9_1" tl="B4" linkIndex="10" dir="s" state="O"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_11_0" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="B4A4" to="A4A5" fromLane="0" toLane="0" via=":A4_3_0" tl="A4" linkIndex="3" dir="r" state="o"/>
    <connection from="B4A4" to="A4A5" fromLane="1" toLane="1" via=":A4_3_1" tl="A4" linkIndex="4" dir="r" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_5_0" tl="A4" linkIndex="5" dir="l" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="O"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_8_0" tl="B5" linkIndex="8" dir="r" state="O"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_9_0" tl="B5" linkIndex="9" dir="s" state="O"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_9_1" tl="B5" linkIndex="10" dir="s" state="O"/>
    <connection from="B4B5" to="B5A5" fromLane="1" toLane="1" via=":B5_11_0" tl="B5" linkIndex="11" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_12_0" tl="C4" linkIndex="12" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_13_0" tl="C4" linkIndex="13" dir="s" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_13_1" tl="C4" linkIndex="14" dir="s" state="o"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_15_0" tl="C4" linkIndex="15" dir="l" state="o"/>
    <connection from="B5A5" to="A5A6" fromLane="0" toLane="0" via=":A5_3_0" tl="A5" linkIndex="3" dir="r" state="o"/>
    <connection from="B5A5" to="A5A6" fromLane="1" toLane="1" via=":A5_3_1" tl="A5" linkIndex="4" dir="r" state="o"/>
    <connection from="B5A5" to="A5A4" fromLane="1" toLane="1" via=":A5_5_0" tl="A5" linkIndex="5" dir="l" state="o"/>
    <connection from="B5B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="O"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_8_0" tl="B6" linkIndex="8" dir="r" state="O"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0" via=":B6_9_0" tl="B6" linkIndex="9" dir="s" state="O"/>
    <connection from="B5B6" to="B6B7" fromLane="1" toLane="1" via=":B6_9_1" tl="B6" linkIndex="10" dir="s" state="O"/>
    <connection from="B5B6" to="B6A6" fromLane="1" toLane="1" via=":B6_11_0" tl="B6" linkIndex="11" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_12_0" tl="C5" linkIndex="12" dir="r" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_13_0" tl="C5" linkIndex="13" dir="s" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_13_1" tl="C5" linkIndex="14" dir="s" state="o"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_15_0" tl="C5" linkIndex="15" dir="l" state="o"/>
    <connection from="B6A6" to="A6A7" fromLane="0" toLane="0" via=":A6_3_0" tl="A6" linkIndex="3" dir="r" state="o"/>
    <connection from="B6A6" to="A6A7" fromLane="1" toLane="1" via=":A6_3_1" tl="A6" linkIndex="4" dir="r" state="o"/>
    <connection from="B6A6" to="A6A5" fromLane="1" toLane="1" via=":A6_5_0" tl="A6" linkIndex="5" dir="l" state="o"/>
    <connection from="B6B5" to="B5A5" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="O"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" tl="B5" linkIndex="1" dir="s" state="O"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_1_1" tl="B5" linkIndex="2" dir="s" state="O"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1" via=":B5_3_0" tl="B5" linkIndex="3" dir="l" state="o"/>
    <connection from="B6B7" to="B7C7" fromLane="0" toLane="0" via=":B7_3_0" tl="B7" linkIndex="3" dir="r" state="o"/>
    <connection from="B6B7" to="B7C7" fromLane="1" toLane="1" via=":B7_3_1" tl="B7" linkIndex="4" dir="r" state="o"/>
    <connection from="B6B7" to="B7A7" fromLane="1" toLane="1" via=":B7_5_0" tl="B7" linkIndex="5" dir="l" state="o"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_12_0" tl="C6" linkIndex="12" dir="r" state="o"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_13_0" tl="C6" linkIndex="13" dir="s" state="o"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_13_1" tl="C6" linkIndex="14" dir="s" state="o"/>
    <connection from="B6C6" to="C6C7" fromLane="1" toLane="1" via=":C6_15_0" tl="C6" linkIndex="15" dir="l" state="o"/>
    <connection from="B7A7" to="A7A6" fromLane="0" toLane="0" via=":A7_0_0" tl="A7" linkIndex="0" dir="l" state="O"/>
    <connection from="B7A7" to="A7A6" fromLane="1" toLane="1" via=":A7_0_1" tl="A7" linkIndex="1" dir="l" state="O"/>
    <connection from="B7B6" to="B6A6" fromLane="0" toLane="0" via=":B6_0_0" tl="B6" linkIndex="0" dir="r" state="O"/>
    <connection from="B7B6" to="B6B5" fromLane="0" toLane="0" via=":B6_1_0" tl="B6" linkIndex="1" dir="s" state="O"/>
    <connection from="B7B6" to="B6B5" fromLane="1" toLane="1" via=":B6_1_1" tl="B6" linkIndex="2" dir="s" state="O"/>
    <connection from="B7B6" to="B6C6" fromLane="1" toLane="1" via=":B6_3_0" tl="B6" linkIndex="3" dir="l" state="o"/>
    <connection from="B7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_6_0" tl="C7" linkIndex="6" dir="r" state="O"/>
    <connection from="B7C7" to="C7D7" fromLane="0" toLane="0" via=":C7_7_0" tl="C7" linkIndex="7" dir="s" state="O"/>
    <connection from="B7C7" to="C7D7" fromLane="1" toLane="1" via=":C7_7_1" tl="C7" linkIndex="8" dir="s" state="O"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_4_1" tl="B0" linkIndex="5" dir="s" state="O"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_6_0" tl="D0" linkIndex="6" dir="s" state="O"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_6_1" tl="D0" linkIndex="7" dir="s" state="O"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" tl="C0" linkIndex="1" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" tl="D2" linkIndex="12" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_13_0" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_13_1" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="r" state="O"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_9_0" tl="C4" linkIndex="9" dir="s" state="O"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_9_1" tl="C4" linkIndex="10" dir="s" state="O"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_11_0" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_12_0" tl="D3" linkIndex="12" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_13_0" tl="D3" linkIndex="13" dir="s" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_13_1" tl="D3" linkIndex="14" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_15_0" tl="D3" linkIndex="15" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="r" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="s" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_5_1" tl="B4" linkIndex="6" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_7_0" tl="B4" linkIndex="7" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="O"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_8_0" tl="C5" linkIndex="8" dir="r" state="O"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_9_0" tl="C5" linkIndex="9" dir="s" state="O"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_9_1" tl="C5" linkIndex="10" dir="s" state="O"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_11_0" tl="C5" linkIndex="11" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_12_0" tl="D4" linkIndex="12" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_13_0" tl="D4" linkIndex="13" dir="s" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_13_1" tl="D4" linkIndex="14" dir="s" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_15_0" tl="D4" linkIndex="15" dir="l" state="o"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_4_0" tl="B5" linkIndex="4" dir="r" state="o"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0" via=":B5_5_0" tl="B5" linkIndex="5" dir="s" state="o"/>
    <connection from="C5B5" to="B5A5" fromLane="1" toLane="1" via=":B5_5_1" tl="B5" linkIndex="6" dir="s" state="o"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_7_0" tl="B5" linkIndex="7" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="O"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_1" tl="C4" linkIndex="2" dir="s" state="O"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_8_0" tl="C6" linkIndex="8" dir="r" state="O"/>
    <connection from="C5C6" to="C6C7" fromLane="0" toLane="0" via=":C6_9_0" tl="C6" linkIndex="9" dir="s" state="O"/>
    <connection from="C5C6" to="C6C7" fromLane="1" toLane="1" via=":C6_9_1" tl="C6" linkIndex="10" dir="s" state="O"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1" via=":C6_11_0" tl="C6" linkIndex="11" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_12_0" tl="D5" linkIndex="12" dir="r" state="o"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_13_0" tl="D5" linkIndex="13" dir="s" state="o"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_13_1" tl="D5" linkIndex="14" dir="s" state="o"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_15_0" tl="D5" linkIndex="15" dir="l" state="o"/>
    <connection from="C6B6" to="B6B7" fromLane="0" toLane="0" via=":B6_4_0" tl="B6" linkIndex="4" dir="r" state="o"/>
    <connection from="C6B6" to="B6A6" fromLane="0" toLane="0" via=":B6_5_0" tl="B6" linkIndex="5" dir="s" state="o"/>
    <connection from="C6B6" to="B6A6" fromLane="1" toLane="1" via=":B6_5_1" tl="B6" linkIndex="6" dir="s" state="o"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1" via=":B6_7_0" tl="B6" linkIndex="7" dir="l" state="o"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="O"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_1_0" tl="C5" linkIndex="1" dir="s" state="O"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_1_1" tl="C5" linkIndex="2" dir="s" state="O"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1" via=":C5_3_0" tl="C5" linkIndex="3" dir="l" state="o"/>
    <connection from="C6C7" to="C7D7" fromLane="0" toLane="0" via=":C7_3_0" tl="C7" linkIndex="3" dir="r" state="o"/>
    <connection from="C6C7" to="C7D7" fromLane="1" toLane="1" via=":C7_3_1" tl="C7" linkIndex="4" dir="r" state="o"/>
    <connection from="C6C7" to="C7B7" fromLane="1" toLane="1" via=":C7_5_0" tl="C7" linkIndex="5" dir="l" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_12_0" tl="D6" linkIndex="12" dir="r" state="o"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_13_0" tl="D6" linkIndex="13" dir="s" state="o"/>
    <connection from="C6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_13_1" tl="D6" linkIndex="14" dir="s" state="o"/>
    <connection from="C6D6" to="D6D7" fromLane="1" toLane="1" via=":D6_15_0" tl="D6" linkIndex="15" dir="l" state="o"/>
    <connection from="C7B7" to="B7A7" fromLane="0" toLane="0" via=":B7_0_0" tl="B7" linkIndex="0" dir="s" state="O"/>
    <connection from="C7B7" to="B7A7" fromLane="1" toLane="1" via=":B7_0_1" tl="B7" linkIndex="1" dir="s" state="O"/>
    <connection from="C7B7" to="B7B6" fromLane="1" toLane="1" via=":B7_2_0" tl="B7" linkIndex="2" dir="l" state="o"/>
    <connection from="C7C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" tl="C6" linkIndex="0" dir="r" state="O"/>
    <connection from="C7C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" tl="C6" linkIndex="1" dir="s" state="O"/>
    <connection from="C7C6" to="C6C5" fromLane="1" toLane="1" via=":C6_1_1" tl="C6" linkIndex="2" dir="s" state="O"/>
    <connection from="C7C6" to="C6D6" fromLane="1" toLane="1" via=":C6_3_0" tl="C6" linkIndex="3" dir="l" state="o"/>
    <connection from="C7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_6_0" tl="D7" linkIndex="6" dir="r" state="O"/>
    <connection from="C7D7" to="D7E7" fromLane="0" toLane="0" via=":D7_7_0" tl="D7" linkIndex="7" dir="s" state="O"/>
    <connection from="C7D7" to="D7E7" fromLane="1" toLane="1" via=":D7_7_1" tl="D7" linkIndex="8" dir="s" state="O"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_4_1" tl="C0" linkIndex="5" dir="s" state="O"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D0E0" to="E0F0" fromLane="0" toLane="0" via=":E0_6_0" tl="E0" linkIndex="6" dir="s" state="O"/>
    <connection from="D0E0" to="E0F0" fromLane="1" toLane="1" via=":E0_6_1" tl="E0" linkIndex="7" dir="s" state="O"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_8_0" tl="E0" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_1" tl="D0" linkIndex="1" dir="r" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_2_0" tl="D0" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_1" tl="D2" linkIndex="10" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_12_0" tl="E1" linkIndex="12" dir="r" state="o"/>
    <connection from="D1E1" to="E1F1" fromLane="0" toLane="0" via=":E1_13_0" tl="E1" linkIndex="13" dir="s" state="o"/>
    <connection from="D1E1" to="E1F1" fromLane="1" toLane="1" via=":E1_13_1" tl="E1" linkIndex="14" dir="s" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_15_0" tl="E1" linkIndex="15" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="r" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="s" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_9_1" tl="D3" linkIndex="10" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_12_0" tl="E2" linkIndex="12" dir="r" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="0" toLane="0" via=":E2_13_0" tl="E2" linkIndex="13" dir="s" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="1" toLane="1" via=":E2_13_1" tl="E2" linkIndex="14" dir="s" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_15_0" tl="E2" linkIndex="15" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_8_0" tl="D4" linkIndex="8" dir="r" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_9_0" tl="D4" linkIndex="9" dir="s" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_9_1" tl="D4" linkIndex="10" dir="s" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_11_0" tl="D4" linkIndex="11" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_12_0" tl="E3" linkIndex="12" dir="r" state="o"/>
    <connection from="D3E3" to="E3F3" fromLane="0" toLane="0" via=":E3_13_0" tl="E3" linkIndex="13" dir="s" state="o"/>
    <connection from="D3E3" to="E3F3" fromLane="1" toLane="1" via=":E3_13_1" tl="E3" linkIndex="14" dir="s" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_15_0" tl="E3" linkIndex="15" dir="l" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_1" tl="C4" linkIndex="6" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_7_0" tl="C4" linkIndex="7" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="O"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_8_0" tl="D5" linkIndex="8" dir="r" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_9_0" tl="D5" linkIndex="9" dir="s" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_9_1" tl="D5" linkIndex="10" dir="s" state="O"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_11_0" tl="D5" linkIndex="11" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_12_0" tl="E4" linkIndex="12" dir="r" state="o"/>
    <connection from="D4E4" to="E4F4" fromLane="0" toLane="0" via=":E4_13_0" tl="E4" linkIndex="13" dir="s" state="o"/>
    <connection from="D4E4" to="E4F4" fromLane="1" toLane="1" via=":E4_13_1" tl="E4" linkIndex="14" dir="s" state="o"/>
    <connection from="D4E4" to="E4E5" fromLane="1" toLane="1" via=":E4_15_0" tl="E4" linkIndex="15" dir="l" state="o"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_4_0" tl="C5" linkIndex="4" dir="r" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_5_0" tl="C5" linkIndex="5" dir="s" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_5_1" tl="C5" linkIndex="6" dir="s" state="o"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_7_0" tl="C5" linkIndex="7" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_1" tl="D4" linkIndex="2" dir="s" state="O"/>
    <connection from="D5D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_8_0" tl="D6" linkIndex="8" dir="r" state="O"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="0" via=":D6_9_0" tl="D6" linkIndex="9" dir="s" state="O"/>
    <connection from="D5D6" to="D6D7" fromLane="1" toLane="1" via=":D6_9_1" tl="D6" linkIndex="10" dir="s" state="O"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1" via=":D6_11_0" tl="D6" linkIndex="11" dir="l" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_12_0" tl="E5" linkIndex="12" dir="r" state="o"/>
    <connection from="D5E5" to="E5F5" fromLane="0" toLane="0" via=":E5_13_0" tl="E5" linkIndex="13" dir="s" state="o"/>
    <connection from="D5E5" to="E5F5" fromLane="1" toLane="1" via=":E5_13_1" tl="E5" linkIndex="14" dir="s" state="o"/>
    <connection from="D5E5" to="E5E6" fromLane="1" toLane="1" via=":E5_15_0" tl="E5" linkIndex="15" dir="l" state="o"/>
    <connection from="D6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_4_0" tl="C6" linkIndex="4" dir="r" state="o"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_5_0" tl="C6" linkIndex="5" dir="s" state="o"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_5_1" tl="C6" linkIndex="6" dir="s" state="o"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_7_0" tl="C6" linkIndex="7" dir="l" state="o"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="O"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_1_0" tl="D5" linkIndex="1" dir="s" state="O"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_1_1" tl="D5" linkIndex="2" dir="s" state="O"/>
    <connection from="D6D5" to="D5E5" fromLane="1" toLane="1" via=":D5_3_0" tl="D5" linkIndex="3" dir="l" state="o"/>
    <connection from="D6D7" to="D7E7" fromLane="0" toLane="0" via=":D7_3_0" tl="D7" linkIndex="3" dir="r" state="o"/>
    <connection from="D6D7" to="D7E7" fromLane="1" toLane="1" via=":D7_3_1" tl="D7" linkIndex="4" dir="r" state="o"/>
    <connection from="D6D7" to="D7C7" fromLane="1" toLane="1" via=":D7_5_0" tl="D7" linkIndex="5" dir="l" state="o"/>
    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_12_0" tl="E6" linkIndex="12" dir="r" state="o"/>
    <connection from="D6E6" to="E6F6" fromLane="0" toLane="0" via=":E6_13_0" tl="E6" linkIndex="13" dir="s" state="o"/>
    <connection from="D6E6" to="E6F6" fromLane="1" toLane="1" via=":E6_13_1" tl="E6" linkIndex="14" dir="s" state="o"/>
    <connection from="D6E6" to="E6E7" fromLane="1" toLane="1" via=":E6_15_0" tl="E6" linkIndex="15" dir="l" state="o"/>
    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0" via=":C7_0_0" tl="C7" linkIndex="0" dir="s" state="O"/>
    <connection from="D7C7" to="C7B7" fromLane="1" toLane="1" via=":C7_0_1" tl="C7" linkIndex="1" dir="s" state="O"/>
    <connection from="D7C7" to="C7C6" fromLane="1" toLane="1" via=":C7_2_0" tl="C7" linkIndex="2" dir="l" state="o"/>
    <connection from="D7D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" tl="D6" linkIndex="0" dir="r" state="O"/>
    <connection from="D7D6" to="D6D5" fromLane="0" toLane="0" via=":D6_1_0" tl="D6" linkIndex="1" dir="s" state="O"/>
    <connection from="D7D6" to="D6D5" fromLane="1" toLane="1" via=":D6_1_1" tl="D6" linkIndex="2" dir="s" state="O"/>
    <connection from="D7D6" to="D6E6" fromLane="1" toLane="1" via=":D6_3_0" tl="D6" linkIndex="3" dir="l" state="o"/>
    <connection from="D7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_6_0" tl="E7" linkIndex="6" dir="r" state="O"/>
    <connection from="D7E7" to="E7F7" fromLane="0" toLane="0" via=":E7_7_0" tl="E7" linkIndex="7" dir="s" state="O"/>
    <connection from="D7E7" to="E7F7" fromLane="1" toLane="1" via=":E7_7_1" tl="E7" linkIndex="8" dir="s" state="O"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_3_0" tl="D0" linkIndex="3" dir="r" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_4_1" tl="D0" linkIndex="5" dir="s" state="O"/>
    <connection from="E0E1" to="E1F1" fromLane="0" toLane="0" via=":E1_8_0" tl="E1" linkIndex="8" dir="r" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_9_0" tl="E1" linkIndex="9" dir="s" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_9_1" tl="E1" linkIndex="10" dir="s" state="O"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_11_0" tl="E1" linkIndex="11" dir="l" state="o"/>
    <connection from="E0F0" to="F0G0" fromLane="0" toLane="0" via=":F0_6_0" tl="F0" linkIndex="6" dir="s" state="O"/>
    <connection from="E0F0" to="F0G0" fromLane="1" toLane="1" via=":F0_6_1" tl="F0" linkIndex="7" dir="s" state="O"/>
    <connection from="E0F0" to="F0F1" fromLane="1" toLane="1" via=":F0_8_0" tl="F0" linkIndex="8" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_1" tl="E0" linkIndex="1" dir="r" state="o"/>
    <connection from="E1E0" to="E0F0" fromLane="1" toLane="1" via=":E0_2_0" tl="E0" linkIndex="2" dir="l" state="o"/>
    <connection from="E1E2" to="E2F2" fromLane="0" toLane="0" via=":E2_8_0" tl="E2" linkIndex="8" dir="r" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_9_0" tl="E2" linkIndex="9" dir="s" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_9_1" tl="E2" linkIndex="10" dir="s" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_11_0" tl="E2" linkIndex="11" dir="l" state="o"/>
    <connection from="E1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_12_0" tl="F1" linkIndex="12" dir="r" state="o"/>
    <connection from="E1F1" to="F1G1" fromLane="0" toLane="0" via=":F1_13_0" tl="F1" linkIndex="13" dir="s" state="o"/>
    <connection from="E1F1" to="F1G1" fromLane="1" toLane="1" via=":F1_13_1" tl="F1" linkIndex="14" dir="s" state="o"/>
    <connection from="E1F1" to="F1F2" fromLane="1" toLane="1" via=":F1_15_0" tl="F1" linkIndex="15" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_1" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="E2E1" to="E1F1" fromLane="1" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="E2E3" to="E3F3" fromLane="0" toLane="0" via=":E3_8_0" tl="E3" linkIndex="8" dir="r" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_9_0" tl="E3" linkIndex="9" dir="s" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_9_1" tl="E3" linkIndex="10" dir="s" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_11_0" tl="E3" linkIndex="11" dir="l" state="o"/>
    <connection from="E2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_12_0" tl="F2" linkIndex="12" dir="r" state="o"/>
    <connection from="E2F2" to="F2G2" fromLane="0" toLane="0" via=":F2_13_0" tl="F2" linkIndex="13" dir="s" state="o"/>
    <connection from="E2F2" to="F2G2" fromLane="1" toLane="1" via=":F2_13_1" tl="F2" linkIndex="14" dir="s" state="o"/>
    <connection from="E2F2" to="F2F3" fromLane="1" toLane="1" via=":F2_15_0" tl="F2" linkIndex="15" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="s" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_1" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_0" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="O"/>
    <connection from="E3E2" to="E2F2" fromLane="1" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="l" state="o"/>
    <connection from="E3E4" to="E4F4" fromLane="0" toLane="0" via=":E4_8_0" tl="E4" linkIndex="8" dir="r" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_9_0" tl="E4" linkIndex="9" dir="s" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_9_1" tl="E4" linkIndex="10" dir="s" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_11_0" tl="E4" linkIndex="11" dir="l" state="o"/>
    <connection from="E3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_12_0" tl="F3" linkIndex="12" dir="r" state="o"/>
    <connection from="E3F3" to="F3G3" fromLane="0" toLane="0" via=":F3_13_0" tl="F3" linkIndex="13" dir="s" state="o"/>
    <connection from="E3F3" to="F3G3" fromLane="1" toLane="1" via=":F3_13_1" tl="F3" linkIndex="14" dir="s" state="o"/>
    <connection from="E3F3" to="F3F4" fromLane="1" toLane="1" via=":F3_15_0" tl="F3" linkIndex="15" dir="l" state="o"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_4_0" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="s" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_1" tl="D4" linkIndex="6" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_7_0" tl="D4" linkIndex="7" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="O"/>
    <connection from="E4E3" to="E3F3" fromLane="1" toLane="1" via=":E3_3_0" tl="E3" linkIndex="3" dir="l" state="o"/>
    <connection from="E4E5" to="E5F5" fromLane="0" toLane="0" via=":E5_8_0" tl="E5" linkIndex="8" dir="r" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_9_0" tl="E5" linkIndex="9" dir="s" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1" via=":E5_9_1" tl="E5" linkIndex="10" dir="s" state="O"/>
    <connection from="E4E5" to="E5D5" fromLane="1" toLane="1" via=":E5_11_0" tl="E5" linkIndex="11" dir="l" state="o"/>
    <connection from="E4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_12_0" tl="F4" linkIndex="12" dir="r" state="o"/>
    <connection from="E4F4" to="F4G4" fromLane="0" toLane="0" via=":F4_13_0" tl="F4" linkIndex="13" dir="s" state="o"/>
    <connection from="E4F4" to="F4G4" fromLane="1" toLane="1" via=":F4_13_1" tl="F4" linkIndex="14" dir="s" state="o"/>
    <connection from="E4F4" to="F4F5" fromLane="1" toLane="1" via=":F4_15_0" tl="F4" linkIndex="15" dir="l" state="o"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_4_0" tl="D5" linkIndex="4" dir="r" state="o"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_5_0" tl="D5" linkIndex="5" dir="s" state="o"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_5_1" tl="D5" linkIndex="6" dir="s" state="o"/>
    <connection from="E5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_7_0" tl="D5" linkIndex="7" dir="l" state="o"/>
    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_1" tl="E4" linkIndex="2" dir="s" state="O"/>
    <connection from="E5E4" to="E4F4" fromLane="1" toLane="1" via=":E4_3_0" tl="E4" linkIndex="3" dir="l" state="o"/>
    <connection from="E5E6" to="E6F6" fromLane="0" toLane="0" via=":E6_8_0" tl="E6" linkIndex="8" dir="r" state="O"/>
    <connection from="E5E6" to="E6E7" fromLane="0" toLane="0" via=":E6_9_0" tl="E6" linkIndex="9" dir="s" state="O"/>
    <connection from="E5E6" to="E6E7" fromLane="1" toLane="1" via=":E6_9_1" tl="E6" linkIndex="10" dir="s" state="O"/>
    <connection from="E5E6" to="E6D6" fromLane="1" toLane="1" via=":E6_11_0" tl="E6" linkIndex="11" dir="l" state="o"/>
    <connection from="E5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_12_0" tl="F5" linkIndex="12" dir="r" state="o"/>
    <connection from="E5F5" to="F5G5" fromLane="0" toLane="0" via=":F5_13_0" tl="F5" linkIndex="13" dir="s" state="o"/>
    <connection from="E5F5" to="F5G5" fromLane="1" toLane="1" via=":F5_13_1" tl="F5" linkIndex="14" dir="s" state="o"/>
    <connection from="E5F5" to="F5F6" fromLane="1" toLane="1" via=":F5_15_0" tl="F5" linkIndex="15" dir="l" state="o"/>
    <connection from="E6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_4_0" tl="D6" linkIndex="4" dir="r" state="o"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_5_0" tl="D6" linkIndex="5" dir="s" state="o"/>
    <connection from="E6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_5_1" tl="D6" linkIndex="6" dir="s" state="o"/>
    <connection from="E6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_7_0" tl="D6" linkIndex="7" dir="l" state="o"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0" via=":E5_0_0" tl="E5" linkIndex="0" dir="r" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_1_0" tl="E5" linkIndex="1" dir="s" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="1" toLane="1" via=":E5_1_1" tl="E5" linkIndex="2" dir="s" state="O"/>
    <connection from="E6E5" to="E5F5" fromLane="1" toLane="1" via=":E5_3_0" tl="E5" linkIndex="3" dir="l" state="o"/>
    <connection from="E6E7" to="E7F7" fromLane="0" toLane="0" via=":E7_3_0" tl="E7" linkIndex="3" dir="r" state="o"/>
    <connection from="E6E7" to="E7F7" fromLane="1" toLane="1" via=":E7_3_1" tl="E7" linkIndex="4" dir="r" state="o"/>
    <connection from="E6E7" to="E7D7" fromLane="1" toLane="1" via=":E7_5_0" tl="E7" linkIndex="5" dir="l" state="o"/>
    <connection from="E6F6" to="F6F5" fromLane="0" toLane="0" via=":F6_12_0" tl="F6" linkIndex="12" dir="r" state="o"/>
    <connection from="E6F6" to="F6G6" fromLane="0" toLane="0" via=":F6_13_0" tl="F6" linkIndex="13" dir="s" state="o"/>
    <connection from="E6F6" to="F6G6" fromLane="1" toLane="1" via=":F6_13_1" tl="F6" linkIndex="14" dir="s" state="o"/>
    <connection from="E6F6" to="F6F7" fromLane="1" toLane="1" via=":F6_15_0" tl="F6" linkIndex="15" dir="l" state="o"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0" via=":D7_0_0" tl="D7" linkIndex="0" dir="s" state="O"/>
    <connection from="E7D7" to="D7C7" fromLane="1" toLane="1" via=":D7_0_1" tl="D7" linkIndex="1" dir="s" state="O"/>
    <connection from="E7D7" to="D7D6" fromLane="1" toLane="1" via=":D7_2_0" tl="D7" linkIndex="2" dir="l" state="o"/>
    <connection from="E7E6" to="E6D6" fromLane="0" toLane="0" via=":E6_0_0" tl="E6" linkIndex="0" dir="r" state="O"/>
    <connection from="E7E6" to="E6E5" fromLane="0" toLane="0" via=":E6_1_0" tl="E6" linkIndex="1" dir="s" state="O"/>
    <connection from="E7E6" to="E6E5" fromLane="1" toLane="1" via=":E6_1_1" tl="E6" linkIndex="2" dir="s" state="O"/>
    <connection from="E7E6" to="E6F6" fromLane="1" toLane="1" via=":E6_3_0" tl="E6" linkIndex="3" dir="l" state="o"/>
    <connection from="E7F7" to="F7F6" fromLane="0" toLane="0" via=":F7_6_0" tl="F7" linkIndex="6" dir="r" state="O"/>
    <connection from="E7F7" to="F7G7" fromLane="0" toLane="0" via=":F7_7_0" tl="F7" linkIndex="7" dir="s" state="O"/>
    <connection from="E7F7" to="F7G7" fromLane="1" toLane="1" via=":F7_7_1" tl="F7" linkIndex="8" dir="s" state="O"/>
    <connection from="F0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_3_0" tl="E0" linkIndex="3" dir="r" state="O"/>
    <connection from="F0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_4_0" tl="E0" linkIndex="4" dir="s" state="O"/>
    <connection from="F0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_4_1" tl="E0" linkIndex="5" dir="s" state="O"/>
    <connection from="F0F1" to="F1G1" fromLane="0" toLane="0" via=":F1_8_0" tl="F1" linkIndex="8" dir="r" state="O"/>
    <connection from="F0F1" to="F1F2" fromLane="0" toLane="0" via=":F1_9_0" tl="F1" linkIndex="9" dir="s" state="O"/>
    <connection from="F0F1" to="F1F2" fromLane="1" toLane="1" via=":F1_9_1" tl="F1" linkIndex="10" dir="s" state="O"/>
    <connection from="F0F1" to="F1E1" fromLane="1" toLane="1" via=":F1_11_0" tl="F1" linkIndex="11" dir="l" state="o"/>
    <connection from="F0G0" to="G0H0" fromLane="0" toLane="0" via=":G0_6_0" tl="G0" linkIndex="6" dir="s" state="O"/>
    <connection from="F0G0" to="G0H0" fromLane="1" toLane="1" via=":G0_6_1" tl="G0" linkIndex="7" dir="s" state="O"/>
    <connection from="F0G0" to="G0G1" fromLane="1" toLane="1" via=":G0_8_0" tl="G0" linkIndex="8" dir="l" state="o"/>
    <connection from="F1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" tl="E1" linkIndex="5" dir="s" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_1" tl="E1" linkIndex="6" dir="s" state="o"/>
    <connection from="F1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_7_0" tl="E1" linkIndex="7" dir="l" state="o"/>
    <connection from="F1F0" to="F0E0" fromLane="0" toLane="0" via=":F0_0_0" tl="F0" linkIndex="0" dir="r" state="o"/>
    <connection from="F1F0" to="F0E0" fromLane="1" toLane="1" via=":F0_0_1" tl="F0" linkIndex="1" dir="r" state="o"/>
    <connection from="F1F0" to="F0G0" fromLane="1" toLane="1" via=":F0_2_0" tl="F0" linkIndex="2" dir="l" state="o"/>
    <connection from="F1F2" to="F2G2" fromLane="0" toLane="0" via=":F2_8_0" tl="F2" linkIndex="8" dir="r" state="O"/>
    <connection from="F1F2" to="F2F3" fromLane="0" toLane="0" via=":F2_9_0" tl="F2" linkIndex="9" dir="s" state="O"/>
    <connection from="F1F2" to="F2F3" fromLane="1" toLane="1" via=":F2_9_1" tl="F2" linkIndex="10" dir="s" state="O"/>
    <connection from="F1F2" to="F2E2" fromLane="1" toLane="1" via=":F2_11_0" tl="F2" linkIndex="11" dir="l" state="o"/>
    <connection from="F1G1" to="G1G0" fromLane="0" toLane="0" via=":G1_12_0" tl="G1" linkIndex="12" dir="r" state="o"/>
    <connection from="F1G1" to="G1H1" fromLane="0" toLane="0" via=":G1_13_0" tl="G1" linkIndex="13" dir="s" state="o"/>
    <connection from="F1G1" to="G1H1" fromLane="1" toLane="1" via=":G1_13_1" tl="G1" linkIndex="14" dir="s" state="o"/>
    <connection from="F1G1" to="G1G2" fromLane="1" toLane="1" via=":G1_15_0" tl="G1" linkIndex="15" dir="l" state="o"/>
    <connection from="F2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_4_0" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_5_0" tl="E2" linkIndex="5" dir="s" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_1" tl="E2" linkIndex="6" dir="s" state="o"/>
    <connection from="F2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_7_0" tl="E2" linkIndex="7" dir="l" state="o"/>
    <connection from="F2F1" to="F1E1" fromLane="0" toLane="0" via=":F1_0_0" tl="F1" linkIndex="0" dir="r" state="O"/>
    <connection from="F2F1" to="F1F0" fromLane="0" toLane="0" via=":F1_1_0" tl="F1" linkIndex="1" dir="s" state="O"/>
    <connection from="F2F1" to="F1F0" fromLane="1" toLane="1" via=":F1_1_1" tl="F1" linkIndex="2" dir="s" state="O"/>
    <connection from="F2F1" to="F1G1" fromLane="1" toLane="1" via=":F1_3_0" tl="F1" linkIndex="3" dir="l" state="o"/>
    <connection from="F2F3" to="F3G3" fromLane="0" toLane="0" via=":F3_8_0" tl="F3" linkIndex="8" dir="r" state="O"/>
    <connection from="F2F3" to="F3F4" fromLane="0" toLane="0" via=":F3_9_0" tl="F3" linkIndex="9" dir="s" state="O"/>
    <connection from="F2F3" to="F3F4" fromLane="1" toLane="1" via=":F3_9_1" tl="F3" linkIndex="10" dir="s" state="O"/>
    <connection from="F2F3" to="F3E3" fromLane="1" toLane="1" via=":F3_11_0" tl="F3" linkIndex="11" dir="l" state="o"/>
    <connection from="F2G2" to="G2G1" fromLane="0" toLane="0" via=":G2_12_0" tl="G2" linkIndex="12" dir="r" state="o"/>
    <connection from="F2G2" to="G2H2" fromLane="0" toLane="0" via=":G2_13_0" tl="G2" linkIndex="13" dir="s" state="o"/>
    <connection from="F2G2" to="G2H2" fromLane="1" toLane="1" via=":G2_13_1" tl="G2" linkIndex="14" dir="s" state="o"/>
    <connection from="F2G2" to="G2G3" fromLane="1" toLane="1" via=":G2_15_0" tl="G2" linkIndex="15" dir="l" state="o"/>
    <connection from="F3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_4_0" tl="E3" linkIndex="4" dir="r" state="o"/>
    <connection from="F3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_5_0" tl="E3" linkIndex="5" dir="s" state="o"/>
    <connection from="F3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_1" tl="E3" linkIndex="6" dir="s" state="o"/>
    <connection from="F3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_7_0" tl="E3" linkIndex="7" dir="l" state="o"/>
    <connection from="F3F2" to="F2E2" fromLane="0" toLane="0" via=":F2_0_0" tl="F2" linkIndex="0" dir="r" state="O"/>
    <connection from="F3F2" to="F2F1" fromLane="0" toLane="0" via=":F2_1_0" tl="F2" linkIndex="1" dir="s" state="O"/>
    <connection from="F3F2" to="F2F1" fromLane="1" toLane="1" via=":F2_1_1" tl="F2" linkIndex="2" dir="s" state="O"/>
    <connection from="F3F2" to="F2G2" fromLane="1" toLane="1" via=":F2_3_0" tl="F2" linkIndex="3" dir="l" state="o"/>
    <connection from="F3F4" to="F4G4" fromLane="0" toLane="0" via=":F4_8_0" tl="F4" linkIndex="8" dir="r" state="O"/>
    <connection from="F3F4" to="F4F5" fromLane="0" toLane="0" via=":F4_9_0" tl="F4" linkIndex="9" dir="s" state="O"/>
    <connection from="F3F4" to="F4F5" fromLane="1" toLane="1" via=":F4_9_1" tl="F4" linkIndex="10" dir="s" state="O"/>
    <connection from="F3F4" to="F4E4" fromLane="1" toLane="1" via=":F4_11_0" tl="F4" linkIndex="11" dir="l" state="o"/>
    <connection from="F3G3" to="G3G2" fromLane="0" toLane="0" via=":G3_12_0" tl="G3" linkIndex="12" dir="r" state="o"/>
    <connection from="F3G3" to="G3H3" fromLane="0" toLane="0" via=":G3_13_0" tl="G3" linkIndex="13" dir="s" state="o"/>
    <connection from="F3G3" to="G3H3" fromLane="1" toLane="1" via=":G3_13_1" tl="G3" linkIndex="14" dir="s" state="o"/>
    <connection from="F3G3" to="G3G4" fromLane="1" toLane="1" via=":G3_15_0" tl="G3" linkIndex="15" dir="l" state="o"/>
    <connection from="F4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_4_0" tl="E4" linkIndex="4" dir="r" state="o"/>
    <connection from="F4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_5_0" tl="E4" linkIndex="5" dir="s" state="o"/>
    <connection from="F4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_5_1" tl="E4" linkIndex="6" dir="s" state="o"/>
    <connection from="F4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_7_0" tl="E4" linkIndex="7" dir="l" state="o"/>
    <connection from="F4F3" to="F3E3" fromLane="0" toLane="0" via=":F3_0_0" tl="F3" linkIndex="0" dir="r" state="O"/>
    <connection from="F4F3" to="F3F2" fromLane="0" toLane="0" via=":F3_1_0" tl="F3" linkIndex="1" dir="s" state="O"/>
    <connection from="F4F3" to="F3F2" fromLane="1" toLane="1" via=":F3_1_1" tl="F3" linkIndex="2" dir="s" state="O"/>
    <connection from="F4F3" to="F3G3" fromLane="1" toLane="1" via=":F3_3_0" tl="F3" linkIndex="3" dir="l" state="o"/>
    <connection from="F4F5" to="F5G5" fromLane="0" toLane="0" via=":F5_8_0" tl="F5" linkIndex="8" dir="r" state="O"/>
    <connection from="F4F5" to="F5F6" fromLane="0" toLane="0" via=":F5_9_0" tl="F5" linkIndex="9" dir="s" state="O"/>
    <connection from="F4F5" to="F5F6" fromLane="1" toLane="1" via=":F5_9_1" tl="F5" linkIndex="10" dir="s" state="O"/>
    <connection from="F4F5" to="F5E5" fromLane="1" toLane="1" via=":F5_11_0" tl="F5" linkIndex="11" dir="l" state="o"/>
    <connection from="F4G4" to="G4G3" fromLane="0" toLane="0" via=":G4_12_0" tl="G4" linkIndex="12" dir="r" state="o"/>
    <connection from="F4G4" to="G4H4" fromLane="0" toLane="0" via=":G4_13_0" tl="G4" linkIndex="13" dir="s" state="o"/>
    <connection from="F4G4" to="G4H4" fromLane="1" toLane="1" via=":G4_13_1" tl="G4" linkIndex="14" dir="s" state="o"/>
    <connection from="F4G4" to="G4G5" fromLane="1" toLane="1" via=":G4_15_0" tl="G4" linkIndex="15" dir="l" state="o"/>
    <connection from="F5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_4_0" tl="E5" linkIndex="4" dir="r" state="o"/>
    <connection from="F5E5" to="E5D5" fromLane="0" toLane="0" via=":E5_5_0" tl="E5" linkIndex="5" dir="s" state="o"/>
    <connection from="F5E5" to="E5D5" fromLane="1" toLane="1" via=":E5_5_1" tl="E5" linkIndex="6" dir="s" state="o"/>
    <connection from="F5E5" to="E5E4" fromLane="1" toLane="1" via=":E5_7_0" tl="E5" linkIndex="7" dir="l" state="o"/>
    <connection from="F5F4" to="F4E4" fromLane="0" toLane="0" via=":F4_0_0" tl="F4" linkIndex="0" dir="r" state="O"/>
    <connection from="F5F4" to="F4F3" fromLane="0" toLane="0" via=":F4_1_0" tl="F4" linkIndex="1" dir="s" state="O"/>
    <connection from="F5F4" to="F4F3" fromLane="1" toLane="1" via=":F4_1_1" tl="F4" linkIndex="2" dir="s" state="O"/>
    <connection from="F5F4" to="F4G4" fromLane="1" toLane="1" via=":F4_3_0" tl="F4" linkIndex="3" dir="l" state="o"/>
    <connection from="F5F6" to="F6G6" fromLane="0" toLane="0" via=":F6_8_0" tl="F6" linkIndex="8" dir="r" state="O"/>
    <connection from="F5F6" to="F6F7" fromLane="0" toLane="0" via=":F6_9_0" tl="F6" linkIndex="9" dir="s" state="O"/>
    <connection from="F5F6" to="F6F7" fromLane="1" toLane="1" via=":F6_9_1" tl="F6" linkIndex="10" dir="s" state="O"/>
    <connection from="F5F6" to="F6E6" fromLane="1" toLane="1" via=":F6_11_0" tl="F6" linkIndex="11" dir="l" state="o"/>
    <connection from="F5G5" to="G5G4" fromLane="0" toLane="0" via=":G5_12_0" tl="G5" linkIndex="12" dir="r" state="o"/>
    <connection from="F5G5" to="G5H5" fromLane="0" toLane="0" via=":G5_13_0" tl="G5" linkIndex="13" dir="s" state="o"/>
    <connection from="F5G5" to="G5H5" fromLane="1" toLane="1" via=":G5_13_1" tl="G5" linkIndex="14" dir="s" state="o"/>
    <connection from="F5G5" to="G5G6" fromLane="1" toLane="1" via=":G5_15_0" tl="G5" linkIndex="15" dir="l" state="o"/>
    <connection from="F6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_4_0" tl="E6" linkIndex="4" dir="r" state="o"/>
    <connection from="F6E6" to="E6D6" fromLane="0" toLane="0" via=":E6_5_0" tl="E6" linkIndex="5" dir="s" state="o"/>
    <connection from="F6E6" to="E6D6" fromLane="1" toLane="1" via=":E6_5_1" tl="E6" linkIndex="6" dir="s" state="o"/>
    <connection from="F6E6" to="E6E5" fromLane="1" toLane="1" via=":E6_7_0" tl="E6" linkIndex="7" dir="l" state="o"/>
    <connection from="F6F5" to="F5E5" fromLane="0" toLane="0" via=":F5_0_0" tl="F5" linkIndex="0" dir="r" state="O"/>
    <connection from="F6F5" to="F5F4" fromLane="0" toLane="0" via=":F5_1_0" tl="F5" linkIndex="1" dir="s" state="O"/>
    <connection from="F6F5" to="F5F4" fromLane="1" toLane="1" via=":F5_1_1" tl="F5" linkIndex="2" dir="s" state="O"/>
    <connection from="F6F5" to="F5G5" fromLane="1" toLane="1" via=":F5_3_0" tl="F5" linkIndex="3" dir="l" state="o"/>
    <connection from="F6F7" to="F7G7" fromLane="0" toLane="0" via=":F7_3_0" tl="F7" linkIndex="3" dir="r" state="o"/>
    <connection from="F6F7" to="F7G7" fromLane="1" toLane="1" via=":F7_3_1" tl="F7" linkIndex="4" dir="r" state="o"/>
    <connection from="F6F7" to="F7E7" fromLane="1" toLane="1" via=":F7_5_0" tl="F7" linkIndex="5" dir="l" state="o"/>
    <connection from="F6G6" to="G6G5" fromLane="0" toLane="0" via=":G6_12_0" tl="G6" linkIndex="12" dir="r" state="o"/>
    <connection from="F6G6" to="G6H6" fromLane="0" toLane="0" via=":G6_13_0" tl="G6" linkIndex="13" dir="s" state="o"/>
    <connection from="F6G6" to="G6H6" fromLane="1" toLane="1" via=":G6_13_1" tl="G6" linkIndex="14" dir="s" state="o"/>
    <connection from="F6G6" to="G6G7" fromLane="1" toLane="1" via=":G6_15_0" tl="G6" linkIndex="15" dir="l" state="o"/>
    <connection from="F7E7" to="E7D7" fromLane="0" toLane="0" via=":E7_0_0" tl="E7" linkIndex="0" dir="s" state="O"/>
    <connection from="F7E7" to="E7D7" fromLane="1" toLane="1" via=":E7_0_1" tl="E7" linkIndex="1" dir="s" state="O"/>
    <connection from="F7E7" to="E7E6" fromLane="1" toLane="1" via=":E7_2_0" tl="E7" linkIndex="2" dir="l" state="o"/>
    <connection from="F7F6" to="F6E6" fromLane="0" toLane="0" via=":F6_0_0" tl="F6" linkIndex="0" dir="r" state="O"/>
    <connection from="F7F6" to="F6F5" fromLane="0" toLane="0" via=":F6_1_0" tl="F6" linkIndex="1" dir="s" state="O"/>
    <connection from="F7F6" to="F6F5" fromLane="1" toLane="1" via=":F6_1_1" tl="F6" linkIndex="2" dir="s" state="O"/>
    <connection from="F7F6" to="F6G6" fromLane="1" toLane="1" via=":F6_3_0" tl="F6" linkIndex="3" dir="l" state="o"/>
    <connection from="F7G7" to="G7G6" fromLane="0" toLane="0" via=":G7_6_0" tl="G7" linkIndex="6" dir="r" state="O"/>
    <connection from="F7G7" to="G7H7" fromLane="0" toLane="0" via=":G7_7_0" tl="G7" linkIndex="7" dir="s" state="O"/>
    <connection from="F7G7" to="G7H7" fromLane="1" toLane="1" via=":G7_7_1" tl="G7" linkIndex="8" dir="s" state="O"/>
    <connection from="G0F0" to="F0F1" fromLane="0" toLane="0" via=":F0_3_0" tl="F0" linkIndex="3" dir="r" state="O"/>
    <connection from="G0F0" to="F0E0" fromLane="0" toLane="0" via=":F0_4_0" tl="F0" linkIndex="4" dir="s" state="O"/>
    <connection from="G0F0" to="F0E0" fromLane="1" toLane="1" via=":F0_4_1" tl="F0" linkIndex="5" dir="s" state="O"/>
    <connection from="G0G1" to="G1H1" fromLane="0" toLane="0" via=":G1_8_0" tl="G1" linkIndex="8" dir="r" state="O"/>
    <connection from="G0G1" to="G1G2" fromLane="0" toLane="0" via=":G1_9_0" tl="G1" linkIndex="9" dir="s" state="O"/>
    <connection from="G0G1" to="G1G2" fromLane="1" toLane="1" via=":G1_9_1" tl="G1" linkIndex="10" dir="s" state="O"/>
    <connection from="G0G1" to="G1F1" fromLane="1" toLane="1" via=":G1_11_0" tl="G1" linkIndex="11" dir="l" state="o"/>
    <connection from="G0H0" to="H0H1" fromLane="0" toLane="0" via=":H0_2_0" tl="H0" linkIndex="2" dir="l" state="O"/>
    <connection from="G0H0" to="H0H1" fromLane="1" toLane="1" via=":H0_2_1" tl="H0" linkIndex="3" dir="l" state="O"/>
    <connection from="G1F1" to="F1F2" fromLane="0" toLane="0" via=":F1_4_0" tl="F1" linkIndex="4" dir="r" state="o"/>
    <connection from="G1F1" to="F1E1" fromLane="0" toLane="0" via=":F1_5_0" tl="F1" linkIndex="5" dir="s" state="o"/>
    <connection from="G1F1" to="F1E1" fromLane="1" toLane="1" via=":F1_5_1" tl="F1" linkIndex="6" dir="s" state="o"/>
    <connection from="G1F1" to="F1F0" fromLane="1" toLane="1" via=":F1_7_0" tl="F1" linkIndex="7" dir="l" state="o"/>
    <connection from="G1G0" to="G0F0" fromLane="0" toLane="0" via=":G0_0_0" tl="G0" linkIndex="0" dir="r" state="o"/>
    <connection from="G1G0" to="G0F0" fromLane="1" toLane="1" via=":G0_0_1" tl="G0" linkIndex="1" dir="r" state="o"/>
    <connection from="G1G0" to="G0H0" fromLane="1" toLane="1" via=":G0_2_0" tl="G0" linkIndex="2" dir="l" state="o"/>
    <connection from="G1G2" to="G2H2" fromLane="0" toLane="0" via=":G2_8_0" tl="G2" linkIndex="8" dir="r" state="O"/>
    <connection from="G1G2" to="G2G3" fromLane="0" toLane="0" via=":G2_9_0" tl="G2" linkIndex="9" dir="s" state="O"/>
    <connection from="G1G2" to="G2G3" fromLane="1" toLane="1" via=":G2_9_1" tl="G2" linkIndex="10" dir="s" state="O"/>
    <connection from="G1G2" to="G2F2" fromLane="1" toLane="1" via=":G2_11_0" tl="G2" linkIndex="11" dir="l" state="o"/>
    <connection from="G1H1" to="H1H0" fromLane="0" toLane="0" via=":H1_6_0" tl="H1" linkIndex="6" dir="r" state="o"/>
    <connection from="G1H1" to="H1H0" fromLane="1" toLane="1" via=":H1_6_1" tl="H1" linkIndex="7" dir="r" state="o"/>
    <connection from="G1H1" to="H1H2" fromLane="1" toLane="1" via=":H1_8_0" tl="H1" linkIndex="8" dir="l" state="o"/>
    <connection from="G2F2" to="F2F3" fromLane="0" toLane="0" via=":F2_4_0" tl="F2" linkIndex="4" dir="r" state="o"/>
    <connection from="G2F2" to="F2E2" fromLane="0" toLane="0" via=":F2_5_0" tl="F2" linkIndex="5" dir="s" state="o"/>
    <connection from="G2F2" to="F2E2" fromLane="1" toLane="1" via=":F2_5_1" tl="F2" linkIndex="6" dir="s" state="o"/>
    <connection from="G2F2" to="F2F1" fromLane="1" toLane="1" via=":F2_7_0" tl="F2" linkIndex="7" dir="l" state="o"/>
    <connection from="G2G1" to="G1F1" fromLane="0" toLane="0" via=":G1_0_0" tl="G1" linkIndex="0" dir="r" state="O"/>
    <connection from="G2G1" to="G1G0" fromLane="0" toLane="0" via=":G1_1_0" tl="G1" linkIndex="1" dir="s" state="O"/>
    <connection from="G2G1" to="G1G0" fromLane="1" toLane="1" via=":G1_1_1" tl="G1" linkIndex="2" dir="s" state="O"/>
    <connection from="G2G1" to="G1H1" fromLane="1" toLane="1" via=":G1_3_0" tl="G1" linkIndex="3" dir="l" state="o"/>
    <connection from="G2G3" to="G3H3" fromLane="0" toLane="0" via=":G3_8_0" tl="G3" linkIndex="8" dir="r" state="O"/>
    <connection from="G2G3" to="G3G4" fromLane="0" toLane="0" via=":G3_9_0" tl="G3" linkIndex="9" dir="s" state="O"/>
    <connection from="G2G3" to="G3G4" fromLane="1" toLane="1" via=":G3_9_1" tl="G3" linkIndex="10" dir="s" state="O"/>
    <connection from="G2G3" to="G3F3" fromLane="1" toLane="1" via=":G3_11_0" tl="G3" linkIndex="11" dir="l" state="o"/>
    <connection from="G2H2" to="H2H1" fromLane="0" toLane="0" via=":H2_6_0" tl="H2" linkIndex="6" dir="r" state="o"/>
    <connection from="G2H2" to="H2H1" fromLane="1" toLane="1" via=":H2_6_1" tl="H2" linkIndex="7" dir="r" state="o"/>
    <connection from="G2H2" to="H2H3" fromLane="1" toLane="1" via=":H2_8_0" tl="H2" linkIndex="8" dir="l" state="o"/>
    <connection from="G3F3" to="F3F4" fromLane="0" toLane="0" via=":F3_4_0" tl="F3" linkIndex="4" dir="r" state="o"/>
    <connection from="G3F3" to="F3E3" fromLane="0" toLane="0" via=":F3_5_0" tl="F3" linkIndex="5" dir="s" state="o"/>
    <connection from="G3F3" to="F3E3" fromLane="1" toLane="1" via=":F3_5_1" tl="F3" linkIndex="6" dir="s" state="o"/>
    <connection from="G3F3" to="F3F2" fromLane="1" toLane="1" via=":F3_7_0" tl="F3" linkIndex="7" dir="l" state="o"/>
    <connection from="G3G2" to="G2F2" fromLane="0" toLane="0" via=":G2_0_0" tl="G2" linkIndex="0" dir="r" state="O"/>
    <connection from="G3G2" to="G2G1" fromLane="0" toLane="0" via=":G2_1_0" tl="G2" linkIndex="1" dir="s" state="O"/>
    <connection from="G3G2" to="G2G1" fromLane="1" toLane="1" via=":G2_1_1" tl="G2" linkIndex="2" dir="s" state="O"/>
    <connection from="G3G2" to="G2H2" fromLane="1" toLane="1" via=":G2_3_0" tl="G2" linkIndex="3" dir="l" state="o"/>
    <connection from="G3G4" to="G4H4" fromLane="0" toLane="0" via=":G4_8_0" tl="G4" linkIndex="8" dir="r" state="O"/>
    <connection from="G3G4" to="G4G5" fromLane="0" toLane="0" via=":G4_9_0" tl="G4" linkIndex="9" dir="s" state="O"/>
    <connection from="G3G4" to="G4G5" fromLane="1" toLane="1" via=":G4_9_1" tl="G4" linkIndex="10" dir="s" state="O"/>
    <connection from="G3G4" to="G4F4" fromLane="1" toLane="1" via=":G4_11_0" tl="G4" linkIndex="11" dir="l" state="o"/>
    <connection from="G3H3" to="H3H2" fromLane="0" toLane="0" via=":H3_6_0" tl="H3" linkIndex="6" dir="r" state="o"/>
    <connection from="G3H3" to="H3H2" fromLane="1" toLane="1" via=":H3_6_1" tl="H3" linkIndex="7" dir="r" state="o"/>
    <connection from="G3H3" to="H3H4" fromLane="1" toLane="1" via=":H3_8_0" tl="H3" linkIndex="8" dir="l" state="o"/>
    <connection from="G4F4" to="F4F5" fromLane="0" toLane="0" via=":F4_4_0" tl="F4" linkIndex="4" dir="r" state="o"/>
    <connection from="G4F4" to="F4E4" fromLane="0" toLane="0" via=":F4_5_0" tl="F4" linkIndex="5" dir="s" state="o"/>
    <connection from="G4F4" to="F4E4" fromLane="1" toLane="1" via=":F4_5_1" tl="F4" linkIndex="6" dir="s" state="o"/>
    <connection from="G4F4" to="F4F3" fromLane="1" toLane="1" via=":F4_7_0" tl="F4" linkIndex="7" dir="l" state="o"/>
    <connection from="G4G3" to="G3F3" fromLane="0" toLane="0" via=":G3_0_0" tl="G3" linkIndex="0" dir="r" state="O"/>
    <connection from="G4G3" to="G3G2" fromLane="0" toLane="0" via=":G3_1_0" tl="G3" linkIndex="1" dir="s" state="O"/>
    <connection from="G4G3" to="G3G2" fromLane="1" toLane="1" via=":G3_1_1" tl="G3" linkIndex="2" dir="s" state="O"/>
    <connection from="G4G3" to="G3H3" fromLane="1" toLane="1" via=":G3_3_0" tl="G3" linkIndex="3" dir="l" state="o"/>
    <connection from="G4G5" to="G5H5" fromLane="0" toLane="0" via=":G5_8_0" tl="G5" linkIndex="8" dir="r" state="O"/>
    <connection from="G4G5" to="G5G6" fromLane="0" toLane="0" via=":G5_9_0" tl="G5" linkIndex="9" dir="s" state="O"/>
    <connection from="G4G5" to="G5G6" fromLane="1" toLane="1" via=":G5_9_1" tl="G5" linkIndex="10" dir="s" state="O"/>
    <connection from="G4G5" to="G5F5" fromLane="1" toLane="1" via=":G5_11_0" tl="G5" linkIndex="11" dir="l" state="o"/>
    <connection from="G4H4" to="H4H3" fromLane="0" toLane="0" via=":H4_6_0" tl="H4" linkIndex="6" dir="r" state="o"/>
    <connection from="G4H4" to="H4H3" fromLane="1" toLane="1" via=":H4_6_1" tl="H4" linkIndex="7" dir="r" state="o"/>
    <connection from="G4H4" to="H4H5" fromLane="1" toLane="1" via=":H4_8_0" tl="H4" linkIndex="8" dir="l" state="o"/>
    <connection from="G5F5" to="F5F6" fromLane="0" toLane="0" via=":F5_4_0" tl="F5" linkIndex="4" dir="r" state="o"/>
    <connection from="G5F5" to="F5E5" fromLane="0" toLane="0" via=":F5_5_0" tl="F5" linkIndex="5" dir="s" state="o"/>
    <connection from="G5F5" to="F5E5" fromLane="1" toLane="1" via=":F5_5_1" tl="F5" linkIndex="6" dir="s" state="o"/>
    <connection from="G5F5" to="F5F4" fromLane="1" toLane="1" via=":F5_7_0" tl="F5" linkIndex="7" dir="l" state="o"/>
    <connection from="G5G4" to="G4F4" fromLane="0" toLane="0" via=":G4_0_0" tl="G4" linkIndex="0" dir="r" state="O"/>
    <connection from="G5G4" to="G4G3" fromLane="0" toLane="0" via=":G4_1_0" tl="G4" linkIndex="1" dir="s" state="O"/>
    <connection from="G5G4" to="G4G3" fromLane="1" toLane="1" via=":G4_1_1" tl="G4" linkIndex="2" dir="s" state="O"/>
    <connection from="G5G4" to="G4H4" fromLane="1" toLane="1" via=":G4_3_0" tl="G4" linkIndex="3" dir="l" state="o"/>
    <connection from="G5G6" to="G6H6" fromLane="0" toLane="0" via=":G6_8_0" tl="G6" linkIndex="8" dir="r" state="O"/>
    <connection from="G5G6" to="G6G7" fromLane="0" toLane="0" via=":G6_9_0" tl="G6" linkIndex="9" dir="s" state="O"/>
    <connection from="G5G6" to="G6G7" fromLane="1" toLane="1" via=":G6_9_1" tl="G6" linkIndex="10" dir="s" state="O"/>
    <connection from="G5G6" to="G6F6" fromLane="1" toLane="1" via=":G6_11_0" tl="G6" linkIndex="11" dir="l" state="o"/>
    <connection from="G5H5" to="H5H4" fromLane="0" toLane="0" via=":H5_6_0" tl="H5" linkIndex="6" dir="r" state="o"/>
    <connection from="G5H5" to="H5H4" fromLane="1" toLane="1" via=":H5_6_1" tl="H5" linkIndex="7" dir="r" state="o"/>
    <connection from="G5H5" to="H5H6" fromLane="1" toLane="1" via=":H5_8_0" tl="H5" linkIndex="8" dir="l" state="o"/>
    <connection from="G6F6" to="F6F7" fromLane="0" toLane="0" via=":F6_4_0" tl="F6" linkIndex="4" dir="r" state="o"/>
    <connection from="G6F6" to="F6E6" fromLane="0" toLane="0" via=":F6_5_0" tl="F6" linkIndex="5" dir="s" state="o"/>
    <connection from="G6F6" to="F6E6" fromLane="1" toLane="1" via=":F6_5_1" tl="F6" linkIndex="6" dir="s" state="o"/>
    <connection from="G6F6" to="F6F5" fromLane="1" toLane="1" via=":F6_7_0" tl="F6" linkIndex="7" dir="l" state="o"/>
    <connection from="G6G5" to="G5F5" fromLane="0" toLane="0" via=":G5_0_0" tl="G5" linkIndex="0" dir="r" state="O"/>
    <connection from="G6G5" to="G5G4" fromLane="0" toLane="0" via=":G5_1_0" tl="G5" linkIndex="1" dir="s" state="O"/>
    <connection from="G6G5" to="G5G4" fromLane="1" toLane="1" via=":G5_1_1" tl="G5" linkIndex="2" dir="s" state="O"/>
    <connection from="G6G5" to="G5H5" fromLane="1" toLane="1" via=":G5_3_0" tl="G5" linkIndex="3" dir="l" state="o"/>
    <connection from="G6G7" to="G7H7" fromLane="0" toLane="0" via=":G7_3_0" tl="G7" linkIndex="3" dir="r" state="o"/>
    <connection from="G6G7" to="G7H7" fromLane="1" toLane="1" via=":G7_3_1" tl="G7" linkIndex="4" dir="r" state="o"/>
    <connection from="G6G7" to="G7F7" fromLane="1" toLane="1" via=":G7_5_0" tl="G7" linkIndex="5" dir="l" state="o"/>
    <connection from="G6H6" to="H6H5" fromLane="0" toLane="0" via=":H6_6_0" tl="H6" linkIndex="6" dir="r" state="o"/>
    <connection from="G6H6" to="H6H5" fromLane="1" toLane="1" via=":H6_6_1" tl="H6" linkIndex="7" dir="r" state="o"/>
    <connection from="G6H6" to="H6H7" fromLane="1" toLane="1" via=":H6_8_0" tl="H6" linkIndex="8" dir="l" state="o"/>
    <connection from="G7F7" to="F7E7" fromLane="0" toLane="0" via=":F7_0_0" tl="F7" linkIndex="0" dir="s" state="O"/>
    <connection from="G7F7" to="F7E7" fromLane="1" toLane="1" via=":F7_0_1" tl="F7" linkIndex="1" dir="s" state="O"/>
    <connection from="G7F7" to="F7F6" fromLane="1" toLane="1" via=":F7_2_0" tl="F7" linkIndex="2" dir="l" state="o"/>
    <connection from="G7G6" to="G6F6" fromLane="0" toLane="0" via=":G6_0_0" tl="G6" linkIndex="0" dir="r" state="O"/>
    <connection from="G7G6" to="G6G5" fromLane="0" toLane="0" via=":G6_1_0" tl="G6" linkIndex="1" dir="s" state="O"/>
    <connection from="G7G6" to="G6G5" fromLane="1" toLane="1" via=":G6_1_1" tl="G6" linkIndex="2" dir="s" state="O"/>
    <connection from="G7G6" to="G6H6" fromLane="1" toLane="1" via=":G6_3_0" tl="G6" linkIndex="3" dir="l" state="o"/>
    <connection from="G7H7" to="H7H6" fromLane="0" toLane="0" via=":H7_2_0" tl="H7" linkIndex="2" dir="r" state="O"/>
    <connection from="G7H7" to="H7H6" fromLane="1" toLane="1" via=":H7_2_1" tl="H7" linkIndex="3" dir="r" state="O"/>
    <connection from="H0G0" to="G0G1" fromLane="0" toLane="0" via=":G0_3_0" tl="G0" linkIndex="3" dir="r" state="O"/>
    <connection from="H0G0" to="G0F0" fromLane="0" toLane="0" via=":G0_4_0" tl="G0" linkIndex="4" dir="s" state="O"/>
    <connection from="H0G0" to="G0F0" fromLane="1" toLane="1" via=":G0_4_1" tl="G0" linkIndex="5" dir="s" state="O"/>
    <connection from="H0H1" to="H1H2" fromLane="0" toLane="0" via=":H1_3_0" tl="H1" linkIndex="3" dir="s" state="O"/>
    <connection from="H0H1" to="H1H2" fromLane="1" toLane="1" via=":H1_3_1" tl="H1" linkIndex="4" dir="s" state="O"/>
    <connection from="H0H1" to="H1G1" fromLane="1" toLane="1" via=":H1_5_0" tl="H1" linkIndex="5" dir="l" state="o"/>
    <connection from="H1G1" to="G1G2" fromLane="0" toLane="0" via=":G1_4_0" tl="G1" linkIndex="4" dir="r" state="o"/>
    <connection from="H1G1" to="G1F1" fromLane="0" toLane="0" via=":G1_5_0" tl="G1" linkIndex="5" dir="s" state="o"/>
    <connection from="H1G1" to="G1F1" fromLane="1" toLane="1" via=":G1_5_1" tl="G1" linkIndex="6" dir="s" state="o"/>
    <connection from="H1G1" to="G1G0" fromLane="1" toLane="1" via=":G1_7_0" tl="G1" linkIndex="7" dir="l" state="o"/>
    <connection from="H1H0" to="H0G0" fromLane="0" toLane="0" via=":H0_0_0" tl="H0" linkIndex="0" dir="r" state="O"/>
    <connection from="H1H0" to="H0G0" fromLane="1" toLane="1" via=":H0_0_1" tl="H0" linkIndex="1" dir="r" state="O"/>
    <connection from="H1H2" to="H2H3" fromLane="0" toLane="0" via=":H2_3_0" tl="H2" linkIndex="3" dir="s" state="O"/>
    <connection from="H1H2" to="H2H3" fromLane="1" toLane="1" via=":H2_3_1" tl="H2" linkIndex="4" dir="s" state="O"/>
    <connection from="H1H2" to="H2G2" fromLane="1" toLane="1" via=":H2_5_0" tl="H2" linkIndex="5" dir="l" state="o"/>
    <connection from="H2G2" to="G2G3" fromLane="0" toLane="0" via=":G2_4_0" tl="G2" linkIndex="4" dir="r" state="o"/>
    <connection from="H2G2" to="G2F2" fromLane="0" toLane="0" via=":G2_5_0" tl="G2" linkIndex="5" dir="s" state="o"/>
    <connection from="H2G2" to="G2F2" fromLane="1" toLane="1" via=":G2_5_1" tl="G2" linkIndex="6" dir="s" state="o"/>
    <connection from="H2G2" to="G2G1" fromLane="1" toLane="1" via=":G2_7_0" tl="G2" linkIndex="7" dir="l" state="o"/>
    <connection from="H2H1" to="H1G1" fromLane="0" toLane="0" via=":H1_0_0" tl="H1" linkIndex="0" dir="r" state="O"/>
    <connection from="H2H1" to="H1H0" fromLane="0" toLane="0" via=":H1_1_0" tl="H1" linkIndex="1" dir="s" state="O"/>
    <connection from="H2H1" to="H1H0" fromLane="1" toLane="1" via=":H1_1_1" tl="H1" linkIndex="2" dir="s" state="O"/>
    <connection from="H2H3" to="H3H4" fromLane="0" toLane="0" via=":H3_3_0" tl="H3" linkIndex="3" dir="s" state="O"/>
    <connection from="H2H3" to="H3H4" fromLane="1" toLane="1" via=":H3_3_1" tl="H3" linkIndex="4" dir="s" state="O"/>
    <connection from="H2H3" to="H3G3" fromLane="1" toLane="1" via=":H3_5_0" tl="H3" linkIndex="5" dir="l" state="o"/>
    <connection from="H3G3" to="G3G4" fromLane="0" toLane="0" via=":G3_4_0" tl="G3" linkIndex="4" dir="r" state="o"/>
    <connection from="H3G3" to="G3F3" fromLane="0" toLane="0" via=":G3_5_0" tl="G3" linkIndex="5" dir="s" state="o"/>
    <connection from="H3G3" to="G3F3" fromLane="1" toLane="1" via=":G3_5_1" tl="G3" linkIndex="6" dir="s" state="o"/>
    <connection from="H3G3" to="G3G2" fromLane="1" toLane="1" via=":G3_7_0" tl="G3" linkIndex="7" dir="l" state="o"/>
    <connection from="H3H2" to="H2G2" fromLane="0" toLane="0" via=":H2_0_0" tl="H2" linkIndex="0" dir="r" state="O"/>
    <connection from="H3H2" to="H2H1" fromLane="0" toLane="0" via=":H2_1_0" tl="H2" linkIndex="1" dir="s" state="O"/>
    <connection from="H3H2" to="H2H1" fromLane="1" toLane="1" via=":H2_1_1" tl="H2" linkIndex="2" dir="s" state="O"/>
    <connection from="H3H4" to="H4H5" fromLane="0" toLane="0" via=":H4_3_0" tl="H4" linkIndex="3" dir="s" state="O"/>
    <connection from="H3H4" to="H4H5" fromLane="1" toLane="1" via=":H4_3_1" tl="H4" linkIndex="4" dir="s" state="O"/>
    <connection from="H3H4" to="H4G4" fromLane="1" toLane="1" via=":H4_5_0" tl="H4" linkIndex="5" dir="l" state="o"/>
    <connection from="H4G4" to="G4G5" fromLane="0" toLane="0" via=":G4_4_0" tl="G4" linkIndex="4" dir="r" state="o"/>
    <connection from="H4G4" to="G4F4" fromLane="0" toLane="0" via=":G4_5_0" tl="G4" linkIndex="5" dir="s" state="o"/>
    <connection from="H4G4" to="G4F4" fromLane="1" toLane="1" via=":G4_5_1" tl="G4" linkIndex="6" dir="s" state="o"/>
    <connection from="H4G4" to="G4G3" fromLane="1" toLane="1" via=":G4_7_0" tl="G4" linkIndex="7" dir="l" state="o"/>
    <connection from="H4H3" to="H3G3" fromLane="0" toLane="0" via=":H3_0_0" tl="H3" linkIndex="0" dir="r" state="O"/>
    <connection from="H4H3" to="H3H2" fromLane="0" toLane="0" via=":H3_1_0" tl="H3" linkIndex="1" dir="s" state="O"/>
    <connection from="H4H3" to="H3H2" fromLane="1" toLane="1" via=":H3_1_1" tl="H3" linkIndex="2" dir="s" state="O"/>
    <connection from="H4H5" to="H5H6" fromLane="0" toLane="0" via=":H5_3_0" tl="H5" linkIndex="3" dir="s" state="O"/>
    <connection from="H4H5" to="H5H6" fromLane="1" toLane="1" via=":H5_3_1" tl="H5" linkIndex="4" dir="s" state="O"/>
    <connection from="H4H5" to="H5G5" fromLane="1" toLane="1" via=":H5_5_0" tl="H5" linkIndex="5" dir="l" state="o"/>
    <connection from="H5G5" to="G5G6" fromLane="0" toLane="0" via=":G5_4_0" tl="G5" linkIndex="4" dir="r" state="o"/>
    <connection from="H5G5" to="G5F5" fromLane="0" toLane="0" via=":G5_5_0" tl="G5" linkIndex="5" dir="s" state="o"/>
    <connection from="H5G5" to="G5F5" fromLane="1" toLane="1" via=":G5_5_1" tl="G5" linkIndex="6" dir="s" state="o"/>
    <connection from="H5G5" to="G5G4" fromLane="1" toLane="1" via=":G5_7_0" tl="G5" linkIndex="7" dir="l" state="o"/>
    <connection from="H5H4" to="H4G4" fromLane="0" toLane="0" via=":H4_0_0" tl="H4" linkIndex="0" dir="r" state="O"/>
    <connection from="H5H4" to="H4H3" fromLane="0" toLane="0" via=":H4_1_0" tl="H4" linkIndex="1" dir="s" state="O"/>
    <connection from="H5H4" to="H4H3" fromLane="1" toLane="1" via=":H4_1_1" tl="H4" linkIndex="2" dir="s" state="O"/>
    <connection from="H5H6" to="H6H7" fromLane="0" toLane="0" via=":H6_3_0" tl="H6" linkIndex="3" dir="s" state="O"/>
    <connection from="H5H6" to="H6H7" fromLane="1" toLane="1" via=":H6_3_1" tl="H6" linkIndex="4" dir="s" state="O"/>
    <connection from="H5H6" to="H6G6" fromLane="1" toLane="1" via=":H6_5_0" tl="H6" linkIndex="5" dir="l" state="o"/>
    <connection from="H6G6" to="G6G7" fromLane="0" toLane="0" via=":G6_4_0" tl="G6" linkIndex="4" dir="r" state="o"/>
    <connection from="H6G6" to="G6F6" fromLane="0" toLane="0" via=":G6_5_0" tl="G6" linkIndex="5" dir="s" state="o"/>
    <connection from="H6G6" to="G6F6" fromLane="1" toLane="1" via=":G6_5_1" tl="G6" linkIndex="6" dir="s" state="o"/>
    <connection from="H6G6" to="G6G5" fromLane="1" toLane="1" via=":G6_7_0" tl="G6" linkIndex="7" dir="l" state="o"/>
    <connection from="H6H5" to="H5G5" fromLane="0" toLane="0" via=":H5_0_0" tl="H5" linkIndex="0" dir="r" state="O"/>
    <connection from="H6H5" to="H5H4" fromLane="0" toLane="0" via=":H5_1_0" tl="H5" linkIndex="1" dir="s" state="O"/>
    <connection from="H6H5" to="H5H4" fromLane="1" toLane="1" via=":H5_1_1" tl="H5" linkIndex="2" dir="s" state="O"/>
    <connection from="H6H7" to="H7G7" fromLane="0" toLane="0" via=":H7_0_0" tl="H7" linkIndex="0" dir="l" state="O"/>
    <connection from="H6H7" to="H7G7" fromLane="1" toLane="1" via=":H7_0_1" tl="H7" linkIndex="1" dir="l" state="O"/>
    <connection from="H7G7" to="G7F7" fromLane="0" toLane="0" via=":G7_0_0" tl="G7" linkIndex="0" dir="s" state="O"/>
    <connection from="H7G7" to="G7F7" fromLane="1" toLane="1" via=":G7_0_1" tl="G7" linkIndex="1" dir="s" state="O"/>
    <connection from="H7G7" to="G7G6" fromLane="1" toLane="1" via=":G7_2_0" tl="G7" linkIndex="2" dir="l" state="o"/>
    <connection from="H7H6" to="H6G6" fromLane="0" toLane="0" via=":H6_0_0" tl="H6" linkIndex="0" dir="r" state="O"/>
    <connection from="H7H6" to="H6H5" fromLane="0" toLane="0" via=":H6_1_0" tl="H6" linkIndex="1" dir="s" state="O"/>
    <connection from="H7H6" to="H6H5" fromLane="1" toLane="1" via=":H6_1_1" tl="H6" linkIndex="2" dir="s" state="O"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_9_0" dir="l" state="m"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_9_0" dir="l" state="m"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="1" via=":A3_9_0" dir="l" state="m"/>
    <connection from=":A3_9" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_5" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_7" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="1" via=":A4_9_0" dir="l" state="m"/>
    <connection from=":A4_9" to="A4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_3" to="A4A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_3" to="A4A5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A4_5" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_6" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_7" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_7" to="A4A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_2" to="A5B5" fromLane="0" toLane="1" via=":A5_9_0" dir="l" state="m"/>
    <connection from=":A5_9" to="A5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A5_3" to="A5A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_3" to="A5A6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A5_5" to="A5A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A5_6" to="A5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_7" to="A5A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_7" to="A5A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_2" to="A6B6" fromLane="0" toLane="1" via=":A6_9_0" dir="l" state="m"/>
    <connection from=":A6_9" to="A6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A6_3" to="A6A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_3" to="A6A7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A6_5" to="A6A5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A6_6" to="A6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_7" to="A6A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_7" to="A6A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A7_2" to="A7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_2" to="A7B7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" via=":B0_9_0" dir="l" state="m"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="1" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="1" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="1" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_11" to="B4A4" fromLane="0" toLane="1" via=":B4_18_0" dir="l" state="m"/>
    <connection from=":B4_18" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_12" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_15" to="B4B5" fromLane="0" toLane="1" via=":B4_19_0" dir="l" state="m"/>
    <connection from=":B4_19" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_3" to="B5C5" fromLane="0" toLane="1" via=":B5_16_0" dir="l" state="m"/>
    <connection from=":B5_16" to="B5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_4" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_5" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_5" to="B5A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_7" to="B5B4" fromLane="0" toLane="1" via=":B5_17_0" dir="l" state="m"/>
    <connection from=":B5_17" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_8" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_9" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_9" to="B5B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_11" to="B5A5" fromLane="0" toLane="1" via=":B5_18_0" dir="l" state="m"/>
    <connection from=":B5_18" to="B5A5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_12" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_13" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_13" to="B5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_15" to="B5B6" fromLane="0" toLane="1" via=":B5_19_0" dir="l" state="m"/>
    <connection from=":B5_19" to="B5B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_0" to="B6A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="1" via=":B6_16_0" dir="l" state="m"/>
    <connection from=":B6_16" to="B6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_4" to="B6B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_5" to="B6A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_5" to="B6A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_7" to="B6B5" fromLane="0" toLane="1" via=":B6_17_0" dir="l" state="m"/>
    <connection from=":B6_17" to="B6B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_8" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_9" to="B6B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_9" to="B6B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_11" to="B6A6" fromLane="0" toLane="1" via=":B6_18_0" dir="l" state="m"/>
    <connection from=":B6_18" to="B6A6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_12" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_13" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_13" to="B6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_15" to="B6B7" fromLane="0" toLane="1" via=":B6_19_0" dir="l" state="m"/>
    <connection from=":B6_19" to="B6B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_2" to="B7B6" fromLane="0" toLane="1" via=":B7_9_0" dir="l" state="m"/>
    <connection from=":B7_9" to="B7B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_3" to="B7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_3" to="B7C7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B7_5" to="B7A7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_6" to="B7B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_7" to="B7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_7" to="B7C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_8" to="C0C1" fromLane="0" toLane="1" via=":C0_9_0" dir="l" state="m"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="1" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_4" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="1" via=":C4_18_0" dir="l" state="m"/>
    <connection from=":C4_18" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_12" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_15" to="C4C5" fromLane="0" toLane="1" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_3" to="C5D5" fromLane="0" toLane="1" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_4" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_5" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_5" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_7" to="C5C4" fromLane="0" toLane="1" via=":C5_17_0" dir="l" state="m"/>
    <connection from=":C5_17" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_8" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_9" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_9" to="C5C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_11" to="C5B5" fromLane="0" toLane="1" via=":C5_18_0" dir="l" state="m"/>
    <connection from=":C5_18" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_12" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_13" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_13" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_15" to="C5C6" fromLane="0" toLane="1" via=":C5_19_0" dir="l" state="m"/>
    <connection from=":C5_19" to="C5C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_3" to="C6D6" fromLane="0" toLane="1" via=":C6_16_0" dir="l" state="m"/>
    <connection from=":C6_16" to="C6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_7" to="C6C5" fromLane="0" toLane="1" via=":C6_17_0" dir="l" state="m"/>
    <connection from=":C6_17" to="C6C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_8" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_9" to="C6C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_9" to="C6C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_11" to="C6B6" fromLane="0" toLane="1" via=":C6_18_0" dir="l" state="m"/>
    <connection from=":C6_18" to="C6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_12" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_13" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_13" to="C6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_15" to="C6C7" fromLane="0" toLane="1" via=":C6_19_0" dir="l" state="m"/>
    <connection from=":C6_19" to="C6C7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_2" to="C7C6" fromLane="0" toLane="1" via=":C7_9_0" dir="l" state="m"/>
    <connection from=":C7_9" to="C7C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_3" to="C7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_3" to="C7D7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C7_5" to="C7B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_6" to="C7C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_7" to="C7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_7" to="C7D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_2" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_8" to="D0D1" fromLane="0" toLane="1" via=":D0_9_0" dir="l" state="m"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_18_0" dir="l" state="m"/>
    <connection from=":D1_18" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" via=":D2_18_0" dir="l" state="m"/>
    <connection from=":D2_18" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="1" via=":D3_18_0" dir="l" state="m"/>
    <connection from=":D3_18" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="1" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" via=":D4_16_0" dir="l" state="m"/>
    <connection from=":D4_16" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_4" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="1" via=":D4_17_0" dir="l" state="m"/>
    <connection from=":D4_17" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_9" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_9" to="D4D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_11" to="D4C4" fromLane="0" toLane="1" via=":D4_18_0" dir="l" state="m"/>
    <connection from=":D4_18" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_12" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_15" to="D4D5" fromLane="0" toLane="1" via=":D4_19_0" dir="l" state="m"/>
    <connection from=":D4_19" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_3" to="D5E5" fromLane="0" toLane="1" via=":D5_16_0" dir="l" state="m"/>
    <connection from=":D5_16" to="D5E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_4" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_5" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_5" to="D5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_7" to="D5D4" fromLane="0" toLane="1" via=":D5_17_0" dir="l" state="m"/>
    <connection from=":D5_17" to="D5D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_8" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_9" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_9" to="D5D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_11" to="D5C5" fromLane="0" toLane="1" via=":D5_18_0" dir="l" state="m"/>
    <connection from=":D5_18" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_12" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_13" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_13" to="D5E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_15" to="D5D6" fromLane="0" toLane="1" via=":D5_19_0" dir="l" state="m"/>
    <connection from=":D5_19" to="D5D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="1" via=":D6_16_0" dir="l" state="m"/>
    <connection from=":D6_16" to="D6E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_4" to="D6D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_7" to="D6D5" fromLane="0" toLane="1" via=":D6_17_0" dir="l" state="m"/>
    <connection from=":D6_17" to="D6D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_8" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_9" to="D6D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_9" to="D6D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_11" to="D6C6" fromLane="0" toLane="1" via=":D6_18_0" dir="l" state="m"/>
    <connection from=":D6_18" to="D6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_12" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_13" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_13" to="D6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_15" to="D6D7" fromLane="0" toLane="1" via=":D6_19_0" dir="l" state="m"/>
    <connection from=":D6_19" to="D6D7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D7_2" to="D7D6" fromLane="0" toLane="1" via=":D7_9_0" dir="l" state="m"/>
    <connection from=":D7_9" to="D7D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_3" to="D7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_3" to="D7E7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D7_5" to="D7C7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_6" to="D7D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_7" to="D7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_7" to="D7E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E0_2" to="E0F0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_3" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_4" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_4" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_6" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_6" to="E0F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_8" to="E0E1" fromLane="0" toLane="1" via=":E0_9_0" dir="l" state="m"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1F1" fromLane="0" toLane="1" via=":E1_16_0" dir="l" state="m"/>
    <connection from=":E1_16" to="E1F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_8" to="E1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="1" via=":E1_18_0" dir="l" state="m"/>
    <connection from=":E1_18" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_13" to="E1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_13" to="E1F1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="1" via=":E1_19_0" dir="l" state="m"/>
    <connection from=":E1_19" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2F2" fromLane="0" toLane="1" via=":E2_16_0" dir="l" state="m"/>
    <connection from=":E2_16" to="E2F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="1" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_8" to="E2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="1" via=":E2_18_0" dir="l" state="m"/>
    <connection from=":E2_18" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_13" to="E2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_13" to="E2F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="1" via=":E2_19_0" dir="l" state="m"/>
    <connection from=":E2_19" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3F3" fromLane="0" toLane="1" via=":E3_16_0" dir="l" state="m"/>
    <connection from=":E3_16" to="E3F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_7" to="E3E2" fromLane="0" toLane="1" via=":E3_17_0" dir="l" state="m"/>
    <connection from=":E3_17" to="E3E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_8" to="E3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_11" to="E3D3" fromLane="0" toLane="1" via=":E3_18_0" dir="l" state="m"/>
    <connection from=":E3_18" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_13" to="E3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_13" to="E3F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_15" to="E3E4" fromLane="0" toLane="1" via=":E3_19_0" dir="l" state="m"/>
    <connection from=":E3_19" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_3" to="E4F4" fromLane="0" toLane="1" via=":E4_16_0" dir="l" state="m"/>
    <connection from=":E4_16" to="E4F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_4" to="E4E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="1" via=":E4_17_0" dir="l" state="m"/>
    <connection from=":E4_17" to="E4E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_8" to="E4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_9" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_9" to="E4E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_11" to="E4D4" fromLane="0" toLane="1" via=":E4_18_0" dir="l" state="m"/>
    <connection from=":E4_18" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_12" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_13" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_13" to="E4F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_15" to="E4E5" fromLane="0" toLane="1" via=":E4_19_0" dir="l" state="m"/>
    <connection from=":E4_19" to="E4E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_0" to="E5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_3" to="E5F5" fromLane="0" toLane="1" via=":E5_16_0" dir="l" state="m"/>
    <connection from=":E5_16" to="E5F5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_4" to="E5E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_5" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_5" to="E5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_7" to="E5E4" fromLane="0" toLane="1" via=":E5_17_0" dir="l" state="m"/>
    <connection from=":E5_17" to="E5E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_8" to="E5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_9" to="E5E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_9" to="E5E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_11" to="E5D5" fromLane="0" toLane="1" via=":E5_18_0" dir="l" state="m"/>
    <connection from=":E5_18" to="E5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_12" to="E5E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_13" to="E5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_13" to="E5F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_15" to="E5E6" fromLane="0" toLane="1" via=":E5_19_0" dir="l" state="m"/>
    <connection from=":E5_19" to="E5E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_0" to="E6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_3" to="E6F6" fromLane="0" toLane="1" via=":E6_16_0" dir="l" state="m"/>
    <connection from=":E6_16" to="E6F6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_4" to="E6E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_5" to="E6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_5" to="E6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_7" to="E6E5" fromLane="0" toLane="1" via=":E6_17_0" dir="l" state="m"/>
    <connection from=":E6_17" to="E6E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_8" to="E6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_9" to="E6E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_9" to="E6E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_11" to="E6D6" fromLane="0" toLane="1" via=":E6_18_0" dir="l" state="m"/>
    <connection from=":E6_18" to="E6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_12" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_13" to="E6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_13" to="E6F6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_15" to="E6E7" fromLane="0" toLane="1" via=":E6_19_0" dir="l" state="m"/>
    <connection from=":E6_19" to="E6E7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E7_0" to="E7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_0" to="E7D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E7_2" to="E7E6" fromLane="0" toLane="1" via=":E7_9_0" dir="l" state="m"/>
    <connection from=":E7_9" to="E7E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E7_3" to="E7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_3" to="E7F7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E7_5" to="E7D7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E7_6" to="E7E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_7" to="E7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_7" to="E7F7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":F0_2" to="F0G0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F0_3" to="F0F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_4" to="F0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_4" to="F0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F0_6" to="F0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_6" to="F0G0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F0_8" to="F0F1" fromLane="0" toLane="1" via=":F0_9_0" dir="l" state="m"/>
    <connection from=":F0_9" to="F0F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_3" to="F1G1" fromLane="0" toLane="1" via=":F1_16_0" dir="l" state="m"/>
    <connection from=":F1_16" to="F1G1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_4" to="F1F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_5" to="F1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_5" to="F1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_7" to="F1F0" fromLane="0" toLane="1" via=":F1_17_0" dir="l" state="m"/>
    <connection from=":F1_17" to="F1F0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_8" to="F1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_9" to="F1F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_9" to="F1F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_11" to="F1E1" fromLane="0" toLane="1" via=":F1_18_0" dir="l" state="m"/>
    <connection from=":F1_18" to="F1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_12" to="F1F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_13" to="F1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_13" to="F1G1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_15" to="F1F2" fromLane="0" toLane="1" via=":F1_19_0" dir="l" state="m"/>
    <connection from=":F1_19" to="F1F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_0" to="F2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_1" to="F2F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_1" to="F2F1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_3" to="F2G2" fromLane="0" toLane="1" via=":F2_16_0" dir="l" state="m"/>
    <connection from=":F2_16" to="F2G2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_4" to="F2F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_5" to="F2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_5" to="F2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_7" to="F2F1" fromLane="0" toLane="1" via=":F2_17_0" dir="l" state="m"/>
    <connection from=":F2_17" to="F2F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_8" to="F2G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_9" to="F2F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_9" to="F2F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_11" to="F2E2" fromLane="0" toLane="1" via=":F2_18_0" dir="l" state="m"/>
    <connection from=":F2_18" to="F2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_12" to="F2F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_13" to="F2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_13" to="F2G2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_15" to="F2F3" fromLane="0" toLane="1" via=":F2_19_0" dir="l" state="m"/>
    <connection from=":F2_19" to="F2F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_0" to="F3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_3" to="F3G3" fromLane="0" toLane="1" via=":F3_16_0" dir="l" state="m"/>
    <connection from=":F3_16" to="F3G3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_4" to="F3F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_5" to="F3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_5" to="F3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_7" to="F3F2" fromLane="0" toLane="1" via=":F3_17_0" dir="l" state="m"/>
    <connection from=":F3_17" to="F3F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_8" to="F3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_9" to="F3F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_9" to="F3F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_11" to="F3E3" fromLane="0" toLane="1" via=":F3_18_0" dir="l" state="m"/>
    <connection from=":F3_18" to="F3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_12" to="F3F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_13" to="F3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_13" to="F3G3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_15" to="F3F4" fromLane="0" toLane="1" via=":F3_19_0" dir="l" state="m"/>
    <connection from=":F3_19" to="F3F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_0" to="F4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_3" to="F4G4" fromLane="0" toLane="1" via=":F4_16_0" dir="l" state="m"/>
    <connection from=":F4_16" to="F4G4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_4" to="F4F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_5" to="F4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_5" to="F4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_7" to="F4F3" fromLane="0" toLane="1" via=":F4_17_0" dir="l" state="m"/>
    <connection from=":F4_17" to="F4F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_8" to="F4G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_9" to="F4F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_9" to="F4F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_11" to="F4E4" fromLane="0" toLane="1" via=":F4_18_0" dir="l" state="m"/>
    <connection from=":F4_18" to="F4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_12" to="F4F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_13" to="F4G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_13" to="F4G4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_15" to="F4F5" fromLane="0" toLane="1" via=":F4_19_0" dir="l" state="m"/>
    <connection from=":F4_19" to="F4F5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_0" to="F5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_1" to="F5F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_1" to="F5F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F5_3" to="F5G5" fromLane="0" toLane="1" via=":F5_16_0" dir="l" state="m"/>
    <connection from=":F5_16" to="F5G5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_4" to="F5F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_5" to="F5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_5" to="F5E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F5_7" to="F5F4" fromLane="0" toLane="1" via=":F5_17_0" dir="l" state="m"/>
    <connection from=":F5_17" to="F5F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_8" to="F5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_9" to="F5F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_9" to="F5F6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F5_11" to="F5E5" fromLane="0" toLane="1" via=":F5_18_0" dir="l" state="m"/>
    <connection from=":F5_18" to="F5E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_12" to="F5F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_13" to="F5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_13" to="F5G5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F5_15" to="F5F6" fromLane="0" toLane="1" via=":F5_19_0" dir="l" state="m"/>
    <connection from=":F5_19" to="F5F6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F6_0" to="F6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_1" to="F6F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_1" to="F6F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_3" to="F6G6" fromLane="0" toLane="1" via=":F6_16_0" dir="l" state="m"/>
    <connection from=":F6_16" to="F6G6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F6_4" to="F6F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_5" to="F6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_5" to="F6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_7" to="F6F5" fromLane="0" toLane="1" via=":F6_17_0" dir="l" state="m"/>
    <connection from=":F6_17" to="F6F5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F6_8" to="F6G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_9" to="F6F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_9" to="F6F7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_11" to="F6E6" fromLane="0" toLane="1" via=":F6_18_0" dir="l" state="m"/>
    <connection from=":F6_18" to="F6E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F6_12" to="F6F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_13" to="F6G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_13" to="F6G6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F6_15" to="F6F7" fromLane="0" toLane="1" via=":F6_19_0" dir="l" state="m"/>
    <connection from=":F6_19" to="F6F7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F7_0" to="F7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_0" to="F7E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F7_2" to="F7F6" fromLane="0" toLane="1" via=":F7_9_0" dir="l" state="m"/>
    <connection from=":F7_9" to="F7F6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F7_3" to="F7G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_3" to="F7G7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":F7_5" to="F7E7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F7_6" to="F7F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_7" to="F7G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_7" to="F7G7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G0_0" to="G0F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_0" to="G0F0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":G0_2" to="G0H0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G0_3" to="G0G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_4" to="G0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_4" to="G0F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G0_6" to="G0H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_6" to="G0H0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G0_8" to="G0G1" fromLane="0" toLane="1" via=":G0_9_0" dir="l" state="m"/>
    <connection from=":G0_9" to="G0G1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_0" to="G1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_1" to="G1G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_1" to="G1G0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G1_3" to="G1H1" fromLane="0" toLane="1" via=":G1_16_0" dir="l" state="m"/>
    <connection from=":G1_16" to="G1H1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_4" to="G1G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_5" to="G1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_5" to="G1F1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G1_7" to="G1G0" fromLane="0" toLane="1" via=":G1_17_0" dir="l" state="m"/>
    <connection from=":G1_17" to="G1G0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_8" to="G1H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_9" to="G1G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_9" to="G1G2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G1_11" to="G1F1" fromLane="0" toLane="1" via=":G1_18_0" dir="l" state="m"/>
    <connection from=":G1_18" to="G1F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_12" to="G1G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_13" to="G1H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_13" to="G1H1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G1_15" to="G1G2" fromLane="0" toLane="1" via=":G1_19_0" dir="l" state="m"/>
    <connection from=":G1_19" to="G1G2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G2_0" to="G2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_1" to="G2G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_1" to="G2G1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G2_3" to="G2H2" fromLane="0" toLane="1" via=":G2_16_0" dir="l" state="m"/>
    <connection from=":G2_16" to="G2H2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G2_4" to="G2G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_5" to="G2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_5" to="G2F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G2_7" to="G2G1" fromLane="0" toLane="1" via=":G2_17_0" dir="l" state="m"/>
    <connection from=":G2_17" to="G2G1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G2_8" to="G2H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_9" to="G2G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_9" to="G2G3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G2_11" to="G2F2" fromLane="0" toLane="1" via=":G2_18_0" dir="l" state="m"/>
    <connection from=":G2_18" to="G2F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G2_12" to="G2G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_13" to="G2H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_13" to="G2H2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G2_15" to="G2G3" fromLane="0" toLane="1" via=":G2_19_0" dir="l" state="m"/>
    <connection from=":G2_19" to="G2G3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G3_0" to="G3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_1" to="G3G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_1" to="G3G2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_3" to="G3H3" fromLane="0" toLane="1" via=":G3_16_0" dir="l" state="m"/>
    <connection from=":G3_16" to="G3H3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G3_4" to="G3G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_5" to="G3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_5" to="G3F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_7" to="G3G2" fromLane="0" toLane="1" via=":G3_17_0" dir="l" state="m"/>
    <connection from=":G3_17" to="G3G2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G3_8" to="G3H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_9" to="G3G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_9" to="G3G4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_11" to="G3F3" fromLane="0" toLane="1" via=":G3_18_0" dir="l" state="m"/>
    <connection from=":G3_18" to="G3F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G3_12" to="G3G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_13" to="G3H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_13" to="G3H3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G3_15" to="G3G4" fromLane="0" toLane="1" via=":G3_19_0" dir="l" state="m"/>
    <connection from=":G3_19" to="G3G4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G4_0" to="G4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_1" to="G4G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_1" to="G4G3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_3" to="G4H4" fromLane="0" toLane="1" via=":G4_16_0" dir="l" state="m"/>
    <connection from=":G4_16" to="G4H4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G4_4" to="G4G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_5" to="G4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_5" to="G4F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_7" to="G4G3" fromLane="0" toLane="1" via=":G4_17_0" dir="l" state="m"/>
    <connection from=":G4_17" to="G4G3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G4_8" to="G4H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_9" to="G4G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_9" to="G4G5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_11" to="G4F4" fromLane="0" toLane="1" via=":G4_18_0" dir="l" state="m"/>
    <connection from=":G4_18" to="G4F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G4_12" to="G4G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_13" to="G4H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_13" to="G4H4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G4_15" to="G4G5" fromLane="0" toLane="1" via=":G4_19_0" dir="l" state="m"/>
    <connection from=":G4_19" to="G4G5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G5_0" to="G5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_1" to="G5G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_1" to="G5G4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G5_3" to="G5H5" fromLane="0" toLane="1" via=":G5_16_0" dir="l" state="m"/>
    <connection from=":G5_16" to="G5H5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G5_4" to="G5G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_5" to="G5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_5" to="G5F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G5_7" to="G5G4" fromLane="0" toLane="1" via=":G5_17_0" dir="l" state="m"/>
    <connection from=":G5_17" to="G5G4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G5_8" to="G5H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_9" to="G5G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_9" to="G5G6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G5_11" to="G5F5" fromLane="0" toLane="1" via=":G5_18_0" dir="l" state="m"/>
    <connection from=":G5_18" to="G5F5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G5_12" to="G5G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_13" to="G5H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_13" to="G5H5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G5_15" to="G5G6" fromLane="0" toLane="1" via=":G5_19_0" dir="l" state="m"/>
    <connection from=":G5_19" to="G5G6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G6_0" to="G6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_1" to="G6G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_1" to="G6G5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G6_3" to="G6H6" fromLane="0" toLane="1" via=":G6_16_0" dir="l" state="m"/>
    <connection from=":G6_16" to="G6H6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G6_4" to="G6G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_5" to="G6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_5" to="G6F6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G6_7" to="G6G5" fromLane="0" toLane="1" via=":G6_17_0" dir="l" state="m"/>
    <connection from=":G6_17" to="G6G5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G6_8" to="G6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_9" to="G6G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_9" to="G6G7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G6_11" to="G6F6" fromLane="0" toLane="1" via=":G6_18_0" dir="l" state="m"/>
    <connection from=":G6_18" to="G6F6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G6_12" to="G6G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_13" to="G6H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_13" to="G6H6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G6_15" to="G6G7" fromLane="0" toLane="1" via=":G6_19_0" dir="l" state="m"/>
    <connection from=":G6_19" to="G6G7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G7_0" to="G7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_0" to="G7F7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G7_2" to="G7G6" fromLane="0" toLane="1" via=":G7_9_0" dir="l" state="m"/>
    <connection from=":G7_9" to="G7G6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G7_3" to="G7H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_3" to="G7H7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":G7_5" to="G7F7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G7_6" to="G7G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_7" to="G7H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_7" to="G7H7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H0_0" to="H0G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H0_0" to="H0G0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":H0_2" to="H0H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H0_2" to="H0H1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":H1_0" to="H1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_1" to="H1H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_1" to="H1H0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H1_3" to="H1H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_3" to="H1H2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H1_5" to="H1G1" fromLane="0" toLane="1" via=":H1_9_0" dir="l" state="m"/>
    <connection from=":H1_9" to="H1G1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H1_6" to="H1H0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_6" to="H1H0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":H1_8" to="H1H2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H2_0" to="H2G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_1" to="H2H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_1" to="H2H1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H2_3" to="H2H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_3" to="H2H3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H2_5" to="H2G2" fromLane="0" toLane="1" via=":H2_9_0" dir="l" state="m"/>
    <connection from=":H2_9" to="H2G2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H2_6" to="H2H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_6" to="H2H1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":H2_8" to="H2H3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H3_0" to="H3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_1" to="H3H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_1" to="H3H2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H3_3" to="H3H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_3" to="H3H4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H3_5" to="H3G3" fromLane="0" toLane="1" via=":H3_9_0" dir="l" state="m"/>
    <connection from=":H3_9" to="H3G3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H3_6" to="H3H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_6" to="H3H2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":H3_8" to="H3H4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H4_0" to="H4G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_1" to="H4H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_1" to="H4H3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H4_3" to="H4H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_3" to="H4H5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H4_5" to="H4G4" fromLane="0" toLane="1" via=":H4_9_0" dir="l" state="m"/>
    <connection from=":H4_9" to="H4G4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H4_6" to="H4H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_6" to="H4H3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":H4_8" to="H4H5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H5_0" to="H5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_1" to="H5H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_1" to="H5H4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H5_3" to="H5H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_3" to="H5H6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H5_5" to="H5G5" fromLane="0" toLane="1" via=":H5_9_0" dir="l" state="m"/>
    <connection from=":H5_9" to="H5G5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H5_6" to="H5H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_6" to="H5H4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":H5_8" to="H5H6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H6_0" to="H6G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_1" to="H6H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_1" to="H6H5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H6_3" to="H6H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_3" to="H6H7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":H6_5" to="H6G6" fromLane="0" toLane="1" via=":H6_9_0" dir="l" state="m"/>
    <connection from=":H6_9" to="H6G6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H6_6" to="H6H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_6" to="H6H5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":H6_8" to="H6H7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":H7_0" to="H7G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_0" to="H7G7" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":H7_2" to="H7H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_2" to="H7H6" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
