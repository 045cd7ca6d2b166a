<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,240.00,240.00" origBoundary="0.00,0.00,240.00,240.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" shape="-4.80,8.40 -3.97,2.63 -1.50,-1.50 2.63,-3.97 8.40,-4.80"/>
        <lane id=":A0_0_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" shape="-1.60,8.40 -0.97,4.03 0.90,0.90 4.03,-0.97 8.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="8.40,4.80 6.83,5.03 5.70,5.70 5.02,6.83 4.80,8.40"/>
        <lane id=":A0_2_1" index="1" disallow="pedestrian" speed="7.10" length="6.77" shape="8.40,1.60 5.42,2.03 3.30,3.30 2.64,4.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian" speed="7.10" length="4.20" shape="2.64,4.40 2.02,5.43 1.60,8.40"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,6.40 -6.40,6.40" outlineShape="6.50,8.40 -6.50,8.40 -8.04,4.40 -8.40,8.40 -6.60,8.40 -6.40,4.40 6.40,4.40 8.40,6.40 7.79,6.46 7.29,6.62 6.90,6.90 6.62,7.29 6.46,7.79"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="8.40,-6.40 8.40,-8.40 3.27,-7.93 -0.93,-6.53 -4.20,-4.20 -6.53,-0.93 -7.93,3.27 -8.40,8.40 -6.40,8.40 -5.99,3.88 -4.76,0.18 -2.70,-2.70 0.18,-4.76 3.88,-5.99"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="6.40,8.40 8.40,8.40 8.40,6.40 7.79,6.46 7.29,6.62 6.90,6.90 6.62,7.29 6.46,7.79"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="-4.80,130.40 -4.80,109.60"/>
        <lane id=":A1_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="-1.60,130.40 -1.60,109.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="-1.60,130.40 -0.89,125.44"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="-0.89,125.44 -0.85,125.15 1.40,121.40 5.15,119.15 10.40,118.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="10.40,124.80 7.95,125.15 6.20,126.20 6.08,126.40"/>
        <lane id=":A1_3_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" shape="10.40,121.60 6.55,122.15 3.80,123.80 2.24,126.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" shape="10.40,121.60 5.15,120.85 1.40,118.60 -0.85,114.85 -1.03,113.60"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="6.08,126.40 5.15,127.95 4.80,130.40"/>
        <lane id=":A1_10_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" shape="2.24,126.40 2.15,126.55 1.60,130.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" shape="-1.03,113.60 -1.60,109.60"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="4.80,109.60 5.15,112.05 6.20,113.80 6.40,113.92"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="4.80,109.60 4.80,130.40"/>
        <lane id=":A1_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="1.60,109.60 1.60,130.40"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="6.40,113.92 7.95,114.85 10.40,115.20"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,128.40 -6.40,128.40" outlineShape="6.50,130.40 -6.50,130.40 -6.40,126.40 10.40,126.40 9.18,126.51 8.18,126.84 7.40,127.40 6.84,128.18 6.51,129.18"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="8.40,113.60 8.40,126.40" outlineShape="10.40,113.50 10.40,126.50 9.18,126.51 8.18,126.84 7.40,127.40 6.84,128.18 6.73,128.51 6.40,126.40 6.40,113.60 6.73,111.49 6.84,111.82 7.40,112.60 8.18,113.16 9.18,113.49"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,111.60 6.40,111.60" outlineShape="-6.50,109.60 6.50,109.60 10.40,113.60 10.40,111.60 8.40,109.60 6.40,109.60 10.40,113.60 -6.40,113.60"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="-6.40,113.60 -6.40,109.60 -8.40,109.60 -8.40,130.40 -6.40,130.40 -6.40,126.40"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="6.40,130.40 8.40,130.40 10.40,128.40 10.40,126.40 9.18,126.51 8.18,126.84 7.40,127.40 6.84,128.18 6.51,129.18"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="10.40,113.60 10.40,111.60 8.40,109.60 6.40,109.60 6.51,110.82 6.84,111.82 7.40,112.60 8.18,113.16 9.18,113.49"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" shape="8.40,244.80 2.62,243.98 -1.50,241.50 -3.98,237.38 -4.80,231.60"/>
        <lane id=":A2_0_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" shape="8.40,241.60 4.03,240.97 0.90,239.10 -0.97,235.97 -1.60,231.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="4.80,231.60 5.03,233.17 5.70,234.30 6.83,234.97 8.40,235.20"/>
        <lane id=":A2_2_1" index="1" disallow="pedestrian" speed="7.10" length="6.77" shape="1.60,231.60 2.03,234.58 3.30,236.70 4.40,237.36"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="7.10" length="4.20" shape="4.40,237.36 5.43,237.97 8.40,238.40"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,233.60 6.40,246.40" outlineShape="8.40,233.50 8.40,246.50 4.40,248.04 8.40,248.40 8.40,246.40 4.40,246.40 4.40,233.60 6.40,231.60 6.46,232.21 6.62,232.71 6.90,233.10 7.29,233.38 7.79,233.54"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="-6.40,231.60 -8.40,231.60 -7.93,236.73 -6.53,240.93 -4.20,244.20 -0.93,246.53 3.27,247.93 8.40,248.40 8.40,246.40 3.88,245.99 0.18,244.76 -2.70,242.70 -4.76,239.82 -5.99,236.12"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="8.40,233.60 8.40,231.60 6.40,231.60 6.46,232.21 6.62,232.71 6.90,233.10 7.29,233.38 7.79,233.54"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="115.20,10.40 114.85,7.95 113.80,6.20 113.60,6.08"/>
        <lane id=":B0_0_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" shape="118.40,10.40 117.85,6.55 116.20,3.80 113.60,2.24"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" shape="118.40,10.40 119.15,5.15 121.40,1.40 125.15,-0.85 126.40,-1.03"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="113.60,6.08 112.05,5.15 109.60,4.80"/>
        <lane id=":B0_9_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" shape="113.60,2.24 113.45,2.15 109.60,1.60"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" shape="126.40,-1.03 130.40,-1.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="130.40,4.80 127.95,5.15 126.20,6.20 126.08,6.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="130.40,4.80 109.60,4.80"/>
        <lane id=":B0_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="130.40,1.60 109.60,1.60"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="126.08,6.40 125.15,7.95 124.80,10.40"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="109.60,-4.80 130.40,-4.80"/>
        <lane id=":B0_6_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="109.60,-1.60 130.40,-1.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="109.60,-1.60 114.56,-0.89"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="114.56,-0.89 114.85,-0.85 118.60,1.40 120.85,5.15 121.60,10.40"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="126.40,8.40 113.60,8.40" outlineShape="126.50,10.40 113.50,10.40 113.49,9.18 113.16,8.18 112.60,7.40 111.82,6.84 111.49,6.73 113.60,6.40 126.40,6.40 128.51,6.73 128.18,6.84 127.40,7.40 126.84,8.18 126.51,9.18"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="128.40,-6.40 128.40,6.40" outlineShape="130.40,-6.50 130.40,6.50 126.40,10.40 128.40,10.40 130.40,8.40 130.40,6.40 126.40,10.40 126.40,-6.40"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="111.60,6.40 111.60,-6.40" outlineShape="109.60,6.50 109.60,-6.50 113.60,-6.40 113.60,10.40 113.49,9.18 113.16,8.18 112.60,7.40 111.82,6.84 110.82,6.51"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="109.60,6.40 109.60,8.40 111.60,10.40 113.60,10.40 113.49,9.18 113.16,8.18 112.60,7.40 111.82,6.84 110.82,6.51"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="126.40,10.40 128.40,10.40 130.40,8.40 130.40,6.40 129.18,6.51 128.18,6.84 127.40,7.40 126.84,8.18 126.51,9.18"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="126.40,-6.40 130.40,-6.40 130.40,-8.40 109.60,-8.40 109.60,-6.40 113.60,-6.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="115.20,130.40 114.85,127.95 113.80,126.20 113.60,126.08"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="115.20,130.40 115.20,109.60"/>
        <lane id=":B1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="118.40,130.40 118.40,109.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="118.40,130.40 119.11,125.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="113.60,126.08 112.05,125.15 109.60,124.80"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="119.11,125.44 119.15,125.15 121.40,121.40 125.15,119.15 130.40,118.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="130.40,124.80 127.95,125.15 126.20,126.20 126.08,126.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="130.40,124.80 109.60,124.80"/>
        <lane id=":B1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="130.40,121.60 109.60,121.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="130.40,121.60 125.44,120.89"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="126.08,126.40 125.15,127.95 124.80,130.40"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="125.44,120.89 125.15,120.85 121.40,118.60 119.15,114.85 118.40,109.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="124.80,109.60 125.15,112.05 126.20,113.80 126.40,113.92"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="124.80,109.60 124.80,130.40"/>
        <lane id=":B1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="121.60,109.60 121.60,130.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="121.60,109.60 120.89,114.56"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="126.40,113.92 127.95,114.85 130.40,115.20"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="120.89,114.56 120.85,114.85 118.60,118.60 114.85,120.85 109.60,121.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="109.60,115.20 112.05,114.85 113.80,113.80 113.92,113.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="109.60,115.20 130.40,115.20"/>
        <lane id=":B1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="109.60,118.40 130.40,118.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="109.60,118.40 114.56,119.11"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="113.92,113.60 114.85,112.05 115.20,109.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="114.56,119.11 114.85,119.15 118.60,121.40 120.85,125.15 121.60,130.40"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="126.40,128.40 113.60,128.40" outlineShape="126.50,130.40 113.50,130.40 113.49,129.18 113.16,128.18 112.60,127.40 111.82,126.84 111.49,126.73 113.60,126.40 126.40,126.40 128.51,126.73 128.18,126.84 127.40,127.40 126.84,128.18 126.51,129.18"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="128.40,113.60 128.40,126.40" outlineShape="130.40,113.50 130.40,126.50 129.18,126.51 128.18,126.84 127.40,127.40 126.84,128.18 126.73,128.51 126.40,126.40 126.40,113.60 126.73,111.49 126.84,111.82 127.40,112.60 128.18,113.16 129.18,113.49"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="113.60,111.60 126.40,111.60" outlineShape="113.50,109.60 126.50,109.60 126.51,110.82 126.84,111.82 127.40,112.60 128.18,113.16 128.51,113.27 126.40,113.60 113.60,113.60 111.49,113.27 111.82,113.16 112.60,112.60 113.16,111.82 113.49,110.82"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="111.60,126.40 111.60,113.60" outlineShape="109.60,126.50 109.60,113.50 110.82,113.49 111.82,113.16 112.60,112.60 113.16,111.82 113.27,111.49 113.60,113.60 113.60,126.40 113.27,128.51 113.16,128.18 112.60,127.40 111.82,126.84 110.82,126.51"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="109.60,126.40 109.60,128.40 111.60,130.40 113.60,130.40 113.49,129.18 113.16,128.18 112.60,127.40 111.82,126.84 110.82,126.51"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="126.40,130.40 128.40,130.40 130.40,128.40 130.40,126.40 129.18,126.51 128.18,126.84 127.40,127.40 126.84,128.18 126.51,129.18"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="130.40,113.60 130.40,111.60 128.40,109.60 126.40,109.60 126.51,110.82 126.84,111.82 127.40,112.60 128.18,113.16 129.18,113.49"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="113.60,109.60 111.60,109.60 109.60,111.60 109.60,113.60 110.82,113.49 111.82,113.16 112.60,112.60 113.16,111.82 113.49,110.82"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="130.40,244.80 109.60,244.80"/>
        <lane id=":B2_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="130.40,241.60 109.60,241.60"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="130.40,241.60 125.44,240.89"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="125.44,240.89 125.15,240.85 121.40,238.60 119.15,234.85 118.40,229.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="124.80,229.60 125.15,232.05 126.20,233.80 126.40,233.92"/>
        <lane id=":B2_3_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" shape="121.60,229.60 122.15,233.45 123.80,236.20 126.40,237.76"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" shape="121.60,229.60 120.85,234.85 118.60,238.60 114.85,240.85 113.60,241.03"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="126.40,233.92 127.95,234.85 130.40,235.20"/>
        <lane id=":B2_10_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" shape="126.40,237.76 126.55,237.85 130.40,238.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" shape="113.60,241.03 109.60,241.60"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="109.60,235.20 112.05,234.85 113.80,233.80 113.92,233.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="109.60,235.20 130.40,235.20"/>
        <lane id=":B2_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="109.60,238.40 130.40,238.40"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="113.92,233.60 114.85,232.05 115.20,229.60"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="128.40,233.60 128.40,246.40" outlineShape="130.40,233.50 130.40,246.50 126.40,246.40 126.40,229.60 126.51,230.82 126.84,231.82 127.40,232.60 128.18,233.16 129.18,233.49"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="113.60,231.60 126.40,231.60" outlineShape="113.50,229.60 126.50,229.60 126.51,230.82 126.84,231.82 127.40,232.60 128.18,233.16 128.51,233.27 126.40,233.60 113.60,233.60 111.49,233.27 111.82,233.16 112.60,232.60 113.16,231.82 113.49,230.82"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="111.60,246.40 111.60,233.60" outlineShape="109.60,246.50 109.60,233.50 113.60,229.60 111.60,229.60 109.60,231.60 109.60,233.60 113.60,229.60 113.60,246.40"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="113.60,246.40 109.60,246.40 109.60,248.40 130.40,248.40 130.40,246.40 126.40,246.40"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="130.40,233.60 130.40,231.60 128.40,229.60 126.40,229.60 126.51,230.82 126.84,231.82 127.40,232.60 128.18,233.16 129.18,233.49"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="113.60,229.60 111.60,229.60 109.60,231.60 109.60,233.60 110.82,233.49 111.82,233.16 112.60,232.60 113.16,231.82 113.49,230.82"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="235.20,8.40 234.97,6.83 234.30,5.70 233.18,5.02 231.60,4.80"/>
        <lane id=":C0_0_1" index="1" disallow="pedestrian" speed="7.10" length="10.97" shape="238.40,8.40 237.97,5.43 236.70,3.30 234.58,2.02 231.60,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" shape="231.60,-4.80 237.38,-3.97 241.50,-1.50 243.98,2.63 244.80,8.40"/>
        <lane id=":C0_2_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" shape="231.60,-1.60 235.97,-0.97 239.10,0.90 240.98,4.03 241.60,8.40"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="246.40,6.40 233.60,6.40" outlineShape="246.50,8.40 233.50,8.40 231.60,6.40 231.60,8.40 233.60,8.40 233.60,4.40 246.40,4.40 248.04,4.40 247.93,3.27 246.53,-0.93 244.20,-4.20 240.93,-6.53 236.73,-7.93 231.60,-8.40 231.60,-6.40 236.12,-5.99 239.82,-4.76 242.70,-2.70 244.76,0.18 245.99,3.88"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="231.60,6.40 231.60,8.40 233.60,8.40 233.54,7.79 233.38,7.29 233.10,6.90 232.71,6.62 232.21,6.46"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="246.40,8.40 248.40,8.40 247.93,3.27 246.53,-0.93 244.20,-4.20 240.93,-6.53 236.73,-7.93 231.60,-8.40 231.60,-6.40 236.12,-5.99 239.82,-4.76 242.70,-2.70 244.76,0.18 245.99,3.88"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="235.20,130.40 234.85,127.95 233.80,126.20 233.60,126.08"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="235.20,130.40 235.20,109.60"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="238.40,130.40 238.40,109.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="233.60,126.08 232.05,125.15 229.60,124.80"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="244.80,109.60 244.80,130.40"/>
        <lane id=":C1_3_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="241.60,109.60 241.60,130.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="241.60,109.60 240.89,114.56"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="240.89,114.56 240.85,114.85 238.60,118.60 234.85,120.85 229.60,121.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="229.60,115.20 232.05,114.85 233.80,113.80 233.92,113.60"/>
        <lane id=":C1_6_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" shape="229.60,118.40 233.45,117.85 236.20,116.20 237.76,113.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" shape="229.60,118.40 234.85,119.15 238.60,121.40 240.85,125.15 241.03,126.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="233.92,113.60 234.85,112.05 235.20,109.60"/>
        <lane id=":C1_11_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" shape="237.76,113.60 237.85,113.45 238.40,109.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" shape="241.03,126.40 241.60,130.40"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="246.40,128.40 233.60,128.40" outlineShape="246.50,130.40 233.50,130.40 229.60,126.40 229.60,128.40 231.60,130.40 233.60,130.40 229.60,126.40 246.40,126.40"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="233.60,111.60 246.40,111.60" outlineShape="233.50,109.60 246.50,109.60 246.40,113.60 229.60,113.60 230.82,113.49 231.82,113.16 232.60,112.60 233.16,111.82 233.49,110.82"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="231.60,126.40 231.60,113.60" outlineShape="229.60,126.50 229.60,113.50 230.82,113.49 231.82,113.16 232.60,112.60 233.16,111.82 233.27,111.49 233.60,113.60 233.60,126.40 233.27,128.51 233.16,128.18 232.60,127.40 231.82,126.84 230.82,126.51"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="229.60,126.40 229.60,128.40 231.60,130.40 233.60,130.40 233.49,129.18 233.16,128.18 232.60,127.40 231.82,126.84 230.82,126.51"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="246.40,126.40 246.40,130.40 248.40,130.40 248.40,109.60 246.40,109.60 246.40,113.60"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="233.60,109.60 231.60,109.60 229.60,111.60 229.60,113.60 230.82,113.49 231.82,113.16 232.60,112.60 233.16,111.82 233.49,110.82"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" shape="244.80,231.60 243.98,237.38 241.50,241.50 237.38,243.98 231.60,244.80"/>
        <lane id=":C2_0_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" shape="241.60,231.60 240.97,235.97 239.10,239.10 235.97,240.98 231.60,241.60"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="231.60,235.20 233.17,234.97 234.30,234.30 234.97,233.18 235.20,231.60"/>
        <lane id=":C2_2_1" index="1" disallow="pedestrian" speed="7.10" length="6.77" shape="231.60,238.40 234.58,237.97 236.70,236.70 237.36,235.60"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="7.10" length="4.20" shape="237.36,235.60 237.97,234.58 238.40,231.60"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="233.60,233.60 246.40,233.60" outlineShape="233.50,231.60 246.50,231.60 248.04,235.60 248.40,231.60 246.40,231.60 246.40,235.60 233.60,235.60 231.60,233.60 232.21,233.54 232.71,233.38 233.10,233.10 233.38,232.71 233.54,232.21"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="231.60,246.40 231.60,248.40 236.73,247.93 240.93,246.53 244.20,244.20 246.53,240.93 247.93,236.73 248.40,231.60 246.40,231.60 245.99,236.12 244.76,239.82 242.70,242.70 239.82,244.76 236.12,245.99"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="233.60,231.60 231.60,231.60 231.60,233.60 232.21,233.54 232.71,233.38 233.10,233.10 233.38,232.71 233.54,232.21"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="7.40,8.40 7.40,109.60"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="4.80,8.40 4.80,109.60"/>
        <lane id="A0A1_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="1.60,8.40 1.60,109.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="8.40,-7.40 109.60,-7.40"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="8.40,-4.80 109.60,-4.80"/>
        <lane id="A0B0_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="8.40,-1.60 109.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="-7.40,109.60 -7.40,8.40"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="-4.80,109.60 -4.80,8.40"/>
        <lane id="A1A0_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="-1.60,109.60 -1.60,8.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="7.40,130.40 7.40,231.60"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="4.80,130.40 4.80,231.60"/>
        <lane id="A1A2_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="1.60,130.40 1.60,231.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="10.40,112.60 109.60,112.60"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="10.40,115.20 109.60,115.20"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.89" length="99.20" shape="10.40,118.40 109.60,118.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="-7.40,231.60 -7.40,130.40"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="-4.80,231.60 -4.80,130.40"/>
        <lane id="A2A1_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="-1.60,231.60 -1.60,130.40"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="8.40,232.60 109.60,232.60"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="8.40,235.20 109.60,235.20"/>
        <lane id="A2B2_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="8.40,238.40 109.60,238.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="109.60,7.40 8.40,7.40"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="109.60,4.80 8.40,4.80"/>
        <lane id="B0A0_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="109.60,1.60 8.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="127.40,10.40 127.40,109.60"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="124.80,10.40 124.80,109.60"/>
        <lane id="B0B1_2" index="2" disallow="pedestrian" speed="13.89" length="99.20" shape="121.60,10.40 121.60,109.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="130.40,-7.40 231.60,-7.40"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="130.40,-4.80 231.60,-4.80"/>
        <lane id="B0C0_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="130.40,-1.60 231.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="109.60,127.40 10.40,127.40"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="109.60,124.80 10.40,124.80"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.89" length="99.20" shape="109.60,121.60 10.40,121.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="112.60,109.60 112.60,10.40"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="115.20,109.60 115.20,10.40"/>
        <lane id="B1B0_2" index="2" disallow="pedestrian" speed="13.89" length="99.20" shape="118.40,109.60 118.40,10.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="127.40,130.40 127.40,229.60"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="124.80,130.40 124.80,229.60"/>
        <lane id="B1B2_2" index="2" disallow="pedestrian" speed="13.89" length="99.20" shape="121.60,130.40 121.60,229.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="130.40,112.60 229.60,112.60"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="130.40,115.20 229.60,115.20"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.89" length="99.20" shape="130.40,118.40 229.60,118.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="109.60,247.40 8.40,247.40"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="109.60,244.80 8.40,244.80"/>
        <lane id="B2A2_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="109.60,241.60 8.40,241.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="112.60,229.60 112.60,130.40"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="115.20,229.60 115.20,130.40"/>
        <lane id="B2B1_2" index="2" disallow="pedestrian" speed="13.89" length="99.20" shape="118.40,229.60 118.40,130.40"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="130.40,232.60 231.60,232.60"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="130.40,235.20 231.60,235.20"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="130.40,238.40 231.60,238.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="231.60,7.40 130.40,7.40"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="231.60,4.80 130.40,4.80"/>
        <lane id="C0B0_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="231.60,1.60 130.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="247.40,8.40 247.40,109.60"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="244.80,8.40 244.80,109.60"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="241.60,8.40 241.60,109.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="99.20" width="2.00" shape="229.60,127.40 130.40,127.40"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="99.20" shape="229.60,124.80 130.40,124.80"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.89" length="99.20" shape="229.60,121.60 130.40,121.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="232.60,109.60 232.60,8.40"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="235.20,109.60 235.20,8.40"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="238.40,109.60 238.40,8.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="247.40,130.40 247.40,231.60"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="244.80,130.40 244.80,231.60"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="241.60,130.40 241.60,231.60"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="231.60,247.40 130.40,247.40"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="231.60,244.80 130.40,244.80"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="231.60,241.60 130.40,241.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="101.20" width="2.00" shape="232.60,231.60 232.60,130.40"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="101.20" shape="235.20,231.60 235.20,130.40"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian" speed="13.89" length="101.20" shape="238.40,231.60 238.40,130.40"/>
    </edge>

    <tlLogic id="A1" type="actuated" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGGrGr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="37" state="rrrgggrrrGrG" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="B0" type="actuated" programID="0" offset="0">
        <phase duration="37" state="rrrgGGGGgGrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrrgGGGGgrrr"/>
        <phase duration="3"  state="rrryyyyyyrrr"/>
        <phase duration="37" state="gggrrrrrrrGG" minDur="5" maxDur="50"/>
        <phase duration="5"  state="gggrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="actuated" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG" minDur="5" maxDur="50"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="actuated" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGGrGr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="37" state="rrrgggrrrGrG" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="actuated" programID="0" offset="0">
        <phase duration="37" state="gGGGGgrrrrrG" minDur="5" maxDur="50"/>
        <phase duration="5"  state="gGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrrgggGGr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrrrrrgggrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2 :A0_w1_0" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_4_0 :A0_c0_0" shape="-8.40,8.40 8.40,8.40 8.40,-8.40 3.27,-7.93 -0.93,-6.53 -4.20,-4.20 -6.53,-0.93 -7.93,3.27">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="0.00" y="120.00" incLanes="A2A1_0 A2A1_1 A2A1_2 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 A0A1_2 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_0_1 :A1_9_0 :A1_10_0 :A1_10_1 :A1_11_0 :A1_12_0 :A1_7_0 :A1_7_1 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-8.40,130.40 8.40,130.40 8.62,129.29 8.90,128.90 9.29,128.62 9.79,128.46 10.40,128.40 10.40,111.60 9.29,111.38 8.90,111.10 8.62,110.71 8.46,110.21 8.40,109.60 -8.40,109.60">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="240.00" incLanes="B2A2_0 B2A2_1 B2A2_2 A1A2_0 A1A2_1 A1A2_2 :A2_w1_0" intLanes=":A2_0_0 :A2_0_1 :A2_2_0 :A2_4_0 :A2_c0_0" shape="8.40,248.40 8.40,231.60 -8.40,231.60 -7.93,236.73 -6.53,240.93 -4.20,244.20 -0.93,246.53 3.27,247.93">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="120.00" y="0.00" incLanes="B1B0_0 B1B0_1 B1B0_2 C0B0_0 C0B0_1 C0B0_2 A0B0_0 A0B0_1 A0B0_2 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_9_0 :B0_9_1 :B0_10_0 :B0_11_0 :B0_4_0 :B0_4_1 :B0_6_0 :B0_6_1 :B0_12_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="111.60,10.40 128.40,10.40 128.62,9.29 128.90,8.90 129.29,8.62 129.79,8.46 130.40,8.40 130.40,-8.40 109.60,-8.40 109.60,8.40 110.71,8.62 111.10,8.90 111.38,9.29 111.54,9.79">
        <request index="0"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="1"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="2"  response="011111110000" foes="011111110000" cont="1"/>
        <request index="3"  response="011000000000" foes="011000000000" cont="1"/>
        <request index="4"  response="110000000111" foes="110100000111" cont="0"/>
        <request index="5"  response="110000000110" foes="110100000111" cont="0"/>
        <request index="6"  response="110000000000" foes="110000000100" cont="0"/>
        <request index="7"  response="110000000100" foes="110000000100" cont="0"/>
        <request index="8"  response="101000110100" foes="101000110100" cont="1"/>
        <request index="9"  response="000000000000" foes="000100001111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111110011" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="120.00" y="120.00" incLanes="B2B1_0 B2B1_1 B2B1_2 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 B0B1_2 A1B1_0 A1B1_1 A1B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_16_0 :B1_1_0 :B1_1_1 :B1_17_0 :B1_18_0 :B1_5_0 :B1_5_1 :B1_19_0 :B1_20_0 :B1_9_0 :B1_9_1 :B1_21_0 :B1_22_0 :B1_13_0 :B1_13_1 :B1_23_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="111.60,130.40 128.40,130.40 128.62,129.29 128.90,128.90 129.29,128.62 129.79,128.46 130.40,128.40 130.40,111.60 129.29,111.38 128.90,111.10 128.62,110.71 128.46,110.21 128.40,109.60 111.60,109.60 111.38,110.71 111.10,111.10 110.71,111.38 110.21,111.54 109.60,111.60 109.60,128.40 110.71,128.62 111.10,128.90 111.38,129.29 111.54,129.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="120.00" y="240.00" incLanes="C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A2B2_0 A2B2_1 A2B2_2 :B2_w1_0 :B2_w2_0 :B2_w0_0" intLanes=":B2_0_0 :B2_0_1 :B2_9_0 :B2_10_0 :B2_10_1 :B2_11_0 :B2_12_0 :B2_7_0 :B2_7_1 :B2_c0_0 :B2_c1_0 :B2_c2_0" shape="130.40,248.40 130.40,231.60 129.29,231.38 128.90,231.10 128.62,230.71 128.46,230.21 128.40,229.60 111.60,229.60 111.38,230.71 111.10,231.10 110.71,231.38 110.21,231.54 109.60,231.60 109.60,248.40">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="240.00" y="0.00" incLanes="C1C0_0 C1C0_1 C1C0_2 B0C0_0 B0C0_1 B0C0_2 :C0_w1_0" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_2_1 :C0_c0_0" shape="231.60,8.40 248.40,8.40 247.93,3.27 246.53,-0.93 244.20,-4.20 240.93,-6.53 236.73,-7.93 231.60,-8.40">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="240.00" y="120.00" incLanes="C2C1_0 C2C1_1 C2C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2 :C1_w1_0 :C1_w2_0 :C1_w0_0" intLanes=":C1_9_0 :C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_10_0 :C1_11_0 :C1_11_1 :C1_12_0 :C1_c0_0 :C1_c1_0 :C1_c2_0" shape="231.60,130.40 248.40,130.40 248.40,109.60 231.60,109.60 231.38,110.71 231.10,111.10 230.71,111.38 230.21,111.54 229.60,111.60 229.60,128.40 230.71,128.62 231.10,128.90 231.38,129.29 231.54,129.79">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011111000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011110000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101000111110" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="240.00" y="240.00" incLanes="C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 :C2_w1_0" intLanes=":C2_0_0 :C2_0_1 :C2_2_0 :C2_4_0 :C2_c0_0" shape="248.40,231.60 231.60,231.60 231.60,248.40 236.73,247.93 240.93,246.53 244.20,244.20 246.53,240.93 247.93,236.73">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>

    <junction id=":A0_4_0" type="internal" x="2.64" y="4.40" incLanes=":A0_2_1" intLanes=":A0_c0_0"/>
    <junction id=":A1_9_0" type="internal" x="-0.89" y="125.44" incLanes=":A1_2_0 A0A1_1 A0A1_2" intLanes=":A1_5_0 :A1_7_0 :A1_7_1 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_10_0" type="internal" x="6.08" y="126.40" incLanes=":A1_3_0" intLanes=":A1_7_0 :A1_7_1 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_10_1" type="internal" x="2.24" y="126.40" incLanes=":A1_3_1" intLanes=":A1_7_0 :A1_7_1 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_11_0" type="internal" x="-1.03" y="113.60" incLanes=":A1_5_0" intLanes=":A1_0_0 :A1_0_1 :A1_2_0 :A1_7_0 :A1_7_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_12_0" type="internal" x="6.40" y="113.92" incLanes=":A1_6_0" intLanes=":A1_c1_0 :A1_c2_0"/>
    <junction id=":A2_4_0" type="internal" x="4.40" y="237.36" incLanes=":A2_2_1" intLanes=":A2_c0_0"/>
    <junction id=":B0_9_0" type="internal" x="113.60" y="6.08" incLanes=":B0_0_0" intLanes=":B0_4_0 :B0_4_1 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B0_9_1" type="internal" x="113.60" y="2.24" incLanes=":B0_0_1" intLanes=":B0_4_0 :B0_4_1 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B0_10_0" type="internal" x="126.40" y="-1.03" incLanes=":B0_2_0" intLanes=":B0_4_0 :B0_4_1 :B0_6_0 :B0_6_1 :B0_8_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_11_0" type="internal" x="126.08" y="6.40" incLanes=":B0_3_0" intLanes=":B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_12_0" type="internal" x="114.56" y="-0.89" incLanes=":B0_8_0 C0B0_1 C0B0_2" intLanes=":B0_2_0 :B0_4_0 :B0_4_1 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_16_0" type="internal" x="113.60" y="126.08" incLanes=":B1_0_0" intLanes=":B1_5_0 :B1_5_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_17_0" type="internal" x="119.11" y="125.44" incLanes=":B1_3_0 B0B1_1 B0B1_2" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_18_0" type="internal" x="126.08" y="126.40" incLanes=":B1_4_0" intLanes=":B1_9_0 :B1_9_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_19_0" type="internal" x="125.44" y="120.89" incLanes=":B1_7_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_20_0" type="internal" x="126.40" y="113.92" incLanes=":B1_8_0" intLanes=":B1_3_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_21_0" type="internal" x="120.89" y="114.56" incLanes=":B1_11_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_22_0" type="internal" x="113.92" y="113.60" incLanes=":B1_12_0" intLanes=":B1_1_0 :B1_1_1 :B1_7_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_23_0" type="internal" x="114.56" y="119.11" incLanes=":B1_15_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_9_0" type="internal" x="125.44" y="240.89" incLanes=":B2_2_0 A2B2_1 A2B2_2" intLanes=":B2_5_0 :B2_7_0 :B2_7_1 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_10_0" type="internal" x="126.40" y="233.92" incLanes=":B2_3_0" intLanes=":B2_7_0 :B2_7_1 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_10_1" type="internal" x="126.40" y="237.76" incLanes=":B2_3_1" intLanes=":B2_7_0 :B2_7_1 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_11_0" type="internal" x="113.60" y="241.03" incLanes=":B2_5_0" intLanes=":B2_0_0 :B2_0_1 :B2_2_0 :B2_7_0 :B2_7_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_12_0" type="internal" x="113.92" y="233.60" incLanes=":B2_6_0" intLanes=":B2_c1_0 :B2_c2_0"/>
    <junction id=":C1_9_0" type="internal" x="233.60" y="126.08" incLanes=":C1_0_0" intLanes=":C1_c0_0 :C1_c2_0"/>
    <junction id=":C1_10_0" type="internal" x="240.89" y="114.56" incLanes=":C1_5_0 C2C1_1 C2C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_8_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_11_0" type="internal" x="233.92" y="113.60" incLanes=":C1_6_0" intLanes=":C1_1_0 :C1_1_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_11_1" type="internal" x="237.76" y="113.60" incLanes=":C1_6_1" intLanes=":C1_1_0 :C1_1_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_12_0" type="internal" x="241.03" y="126.40" incLanes=":C1_8_0" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_5_0 :C1_c0_0 :C1_c2_0"/>
    <junction id=":C2_4_0" type="internal" x="237.36" y="235.60" incLanes=":C2_2_1" intLanes=":C2_c0_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="2" toLane="2" via=":A1_7_1" tl="A1" linkIndex="8" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_6_0" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="2" toLane="2" via=":B0_6_1" tl="B0" linkIndex="7" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" dir="r" state="m"/>
    <connection from="A1A2" to="A2B2" fromLane="2" toLane="2" via=":A2_2_1" dir="r" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="2" toLane="2" via=":A1_0_1" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_7_1" tl="B2" linkIndex="8" dir="s" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_2_1" dir="r" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="2" toLane="2" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_2_1" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="2" toLane="2" via=":A1_3_1" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="2" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="2" toLane="2" via=":B0_0_1" tl="B0" linkIndex="1" dir="r" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="2" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="2" toLane="2" via=":B2_3_1" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_6_1" tl="C1" linkIndex="7" dir="r" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_0" dir="l" state="M"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_0_1" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="2" toLane="2" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_2_1" dir="r" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_4_1" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="s" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_3_1" tl="C1" linkIndex="4" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="2" toLane="2" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" dir="l" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_0_1" dir="l" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_0_1" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="o"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="2" via=":A0_4_0" dir="r" state="m"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="2" via=":A1_9_0" dir="l" state="m"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="1" via=":A1_10_0" dir="r" state="m"/>
    <connection from=":A1_10" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_3" to="A1A2" fromLane="1" toLane="2" via=":A1_10_1" dir="r" state="m"/>
    <connection from=":A1_10" to="A1A2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="2" via=":A1_11_0" dir="l" state="m"/>
    <connection from=":A1_11" to="A1A0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="1" via=":A1_12_0" dir="r" state="m"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="1" toLane="2" via=":A2_4_0" dir="r" state="m"/>
    <connection from=":A2_4" to="A2B2" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" via=":B0_9_0" dir="r" state="m"/>
    <connection from=":B0_9" to="B0A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="2" via=":B0_9_1" dir="r" state="m"/>
    <connection from=":B0_9" to="B0A0" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="2" via=":B0_10_0" dir="l" state="m"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="1" via=":B0_11_0" dir="r" state="m"/>
    <connection from=":B0_11" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="2" via=":B0_12_0" dir="l" state="m"/>
    <connection from=":B0_12" to="B0B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="2" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="r" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="2" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="1" via=":B1_22_0" dir="r" state="m"/>
    <connection from=":B1_22" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="2" via=":B1_23_0" dir="l" state="m"/>
    <connection from=":B1_23" to="B1B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="2" via=":B2_9_0" dir="l" state="m"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_10_0" dir="r" state="m"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_3" to="B2C2" fromLane="1" toLane="2" via=":B2_10_1" dir="r" state="m"/>
    <connection from=":B2_10" to="B2C2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="2" via=":B2_11_0" dir="l" state="m"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="1" via=":B2_12_0" dir="r" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_9_0" dir="r" state="m"/>
    <connection from=":C1_9" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="2" via=":C1_10_0" dir="l" state="m"/>
    <connection from=":C1_10" to="C1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="1" via=":C1_11_0" dir="r" state="m"/>
    <connection from=":C1_11" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_6" to="C1C0" fromLane="1" toLane="2" via=":C1_11_1" dir="r" state="m"/>
    <connection from=":C1_11" to="C1C0" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":C1_8" to="C1C2" fromLane="0" toLane="2" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="1" toLane="2" via=":C2_4_0" dir="r" state="m"/>
    <connection from=":C2_4" to="C2C1" fromLane="0" toLane="2" dir="r" state="m"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="11" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="9" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="10" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w1" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" tl="B0" linkIndex="11" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" tl="B0" linkIndex="9" dir="s" state="M"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" tl="B0" linkIndex="10" dir="s" state="M"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="19" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="16" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="17" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="18" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="11" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="9" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="10" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="11" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="9" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="10" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
