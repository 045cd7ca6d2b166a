<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T08:11:54.159182+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="arterial.nod.xml"/>
        <edge-files value="arterial.edg.xml"/>
    </input>

    <output>
        <output-file value="arterial.net.xml"/>
    </output>

    <processing>
        <geometry.remove value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.join value="false"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-150.00,800.00,150.00" origBoundary="0.00,-150.00,800.00,150.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.51" length="9.03" shape="198.40,13.60 198.05,11.15 197.00,9.40 195.25,8.35 192.80,8.00"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="13.89" length="27.20" shape="198.40,13.60 198.40,-13.60"/>
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" speed="9.32" length="7.05" shape="198.40,13.60 198.95,6.95 199.08,6.59"/>
    </edge>
    <edge id=":J1_16" function="internal">
        <lane id=":J1_16_0" index="0" speed="9.32" length="12.57" shape="199.08,6.59 200.60,2.20 203.35,-0.65 207.20,-1.60"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="6.51" length="9.03" shape="207.20,8.00 204.75,8.35 203.00,9.40 201.95,11.15 201.60,13.60"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="13.89" length="14.40" shape="207.20,8.00 192.80,8.00"/>
        <lane id=":J1_4_1" index="1" speed="13.89" length="14.40" shape="207.20,4.80 192.80,4.80"/>
        <lane id=":J1_4_2" index="2" speed="13.89" length="14.40" shape="207.20,1.60 192.80,1.60"/>
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" speed="9.32" length="3.03" shape="207.20,1.60 204.26,0.87"/>
    </edge>
    <edge id=":J1_17" function="internal">
        <lane id=":J1_17_0" index="0" speed="9.32" length="16.60" shape="204.26,0.87 203.35,0.65 200.60,-2.20 198.95,-6.95 198.40,-13.60"/>
    </edge>
    <edge id=":J1_8" function="internal">
        <lane id=":J1_8_0" index="0" speed="6.51" length="9.03" shape="201.60,-13.60 201.95,-11.15 203.00,-9.40 204.75,-8.35 207.20,-8.00"/>
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="13.89" length="27.20" shape="201.60,-13.60 201.60,13.60"/>
    </edge>
    <edge id=":J1_10" function="internal">
        <lane id=":J1_10_0" index="0" speed="9.32" length="7.05" shape="201.60,-13.60 201.05,-6.95 200.92,-6.59"/>
    </edge>
    <edge id=":J1_18" function="internal">
        <lane id=":J1_18_0" index="0" speed="9.32" length="12.57" shape="200.92,-6.59 199.40,-2.20 196.65,0.65 192.80,1.60"/>
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" speed="6.51" length="9.03" shape="192.80,-8.00 195.25,-8.35 197.00,-9.40 198.05,-11.15 198.40,-13.60"/>
    </edge>
    <edge id=":J1_12" function="internal">
        <lane id=":J1_12_0" index="0" speed="13.89" length="14.40" shape="192.80,-8.00 207.20,-8.00"/>
        <lane id=":J1_12_1" index="1" speed="13.89" length="14.40" shape="192.80,-4.80 207.20,-4.80"/>
        <lane id=":J1_12_2" index="2" speed="13.89" length="14.40" shape="192.80,-1.60 207.20,-1.60"/>
    </edge>
    <edge id=":J1_15" function="internal">
        <lane id=":J1_15_0" index="0" speed="9.32" length="3.03" shape="192.80,-1.60 195.74,-0.87"/>
    </edge>
    <edge id=":J1_19" function="internal">
        <lane id=":J1_19_0" index="0" speed="9.32" length="16.60" shape="195.74,-0.87 196.65,-0.65 199.40,2.20 201.05,6.95 201.60,13.60"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.51" length="9.03" shape="398.40,13.60 398.05,11.15 397.00,9.40 395.25,8.35 392.80,8.00"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="13.89" length="27.20" shape="398.40,13.60 398.40,-13.60"/>
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" speed="9.32" length="7.05" shape="398.40,13.60 398.95,6.95 399.08,6.59"/>
    </edge>
    <edge id=":J2_16" function="internal">
        <lane id=":J2_16_0" index="0" speed="9.32" length="12.57" shape="399.08,6.59 400.60,2.20 403.35,-0.65 407.20,-1.60"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="6.51" length="9.03" shape="407.20,8.00 404.75,8.35 403.00,9.40 401.95,11.15 401.60,13.60"/>
    </edge>
    <edge id=":J2_4" function="internal">
        <lane id=":J2_4_0" index="0" speed="13.89" length="14.40" shape="407.20,8.00 392.80,8.00"/>
        <lane id=":J2_4_1" index="1" speed="13.89" length="14.40" shape="407.20,4.80 392.80,4.80"/>
        <lane id=":J2_4_2" index="2" speed="13.89" length="14.40" shape="407.20,1.60 392.80,1.60"/>
    </edge>
    <edge id=":J2_7" function="internal">
        <lane id=":J2_7_0" index="0" speed="9.32" length="3.03" shape="407.20,1.60 404.26,0.87"/>
    </edge>
    <edge id=":J2_17" function="internal">
        <lane id=":J2_17_0" index="0" speed="9.32" length="16.60" shape="404.26,0.87 403.35,0.65 400.60,-2.20 398.95,-6.95 398.40,-13.60"/>
    </edge>
    <edge id=":J2_8" function="internal">
        <lane id=":J2_8_0" index="0" speed="6.51" length="9.03" shape="401.60,-13.60 401.95,-11.15 403.00,-9.40 404.75,-8.35 407.20,-8.00"/>
    </edge>
    <edge id=":J2_9" function="internal">
        <lane id=":J2_9_0" index="0" speed="13.89" length="27.20" shape="401.60,-13.60 401.60,13.60"/>
    </edge>
    <edge id=":J2_10" function="internal">
        <lane id=":J2_10_0" index="0" speed="9.32" length="7.05" shape="401.60,-13.60 401.05,-6.95 400.92,-6.59"/>
    </edge>
    <edge id=":J2_18" function="internal">
        <lane id=":J2_18_0" index="0" speed="9.32" length="12.57" shape="400.92,-6.59 399.40,-2.20 396.65,0.65 392.80,1.60"/>
    </edge>
    <edge id=":J2_11" function="internal">
        <lane id=":J2_11_0" index="0" speed="6.51" length="9.03" shape="392.80,-8.00 395.25,-8.35 397.00,-9.40 398.05,-11.15 398.40,-13.60"/>
    </edge>
    <edge id=":J2_12" function="internal">
        <lane id=":J2_12_0" index="0" speed="13.89" length="14.40" shape="392.80,-8.00 407.20,-8.00"/>
        <lane id=":J2_12_1" index="1" speed="13.89" length="14.40" shape="392.80,-4.80 407.20,-4.80"/>
        <lane id=":J2_12_2" index="2" speed="13.89" length="14.40" shape="392.80,-1.60 407.20,-1.60"/>
    </edge>
    <edge id=":J2_15" function="internal">
        <lane id=":J2_15_0" index="0" speed="9.32" length="3.03" shape="392.80,-1.60 395.74,-0.87"/>
    </edge>
    <edge id=":J2_19" function="internal">
        <lane id=":J2_19_0" index="0" speed="9.32" length="16.60" shape="395.74,-0.87 396.65,-0.65 399.40,2.20 401.05,6.95 401.60,13.60"/>
    </edge>
    <edge id=":J3_0" function="internal">
        <lane id=":J3_0_0" index="0" speed="6.51" length="9.03" shape="598.40,13.60 598.05,11.15 597.00,9.40 595.25,8.35 592.80,8.00"/>
    </edge>
    <edge id=":J3_1" function="internal">
        <lane id=":J3_1_0" index="0" speed="13.89" length="27.20" shape="598.40,13.60 598.40,-13.60"/>
    </edge>
    <edge id=":J3_2" function="internal">
        <lane id=":J3_2_0" index="0" speed="9.32" length="7.05" shape="598.40,13.60 598.95,6.95 599.08,6.59"/>
    </edge>
    <edge id=":J3_16" function="internal">
        <lane id=":J3_16_0" index="0" speed="9.32" length="12.57" shape="599.08,6.59 600.60,2.20 603.35,-0.65 607.20,-1.60"/>
    </edge>
    <edge id=":J3_3" function="internal">
        <lane id=":J3_3_0" index="0" speed="6.51" length="9.03" shape="607.20,8.00 604.75,8.35 603.00,9.40 601.95,11.15 601.60,13.60"/>
    </edge>
    <edge id=":J3_4" function="internal">
        <lane id=":J3_4_0" index="0" speed="13.89" length="14.40" shape="607.20,8.00 592.80,8.00"/>
        <lane id=":J3_4_1" index="1" speed="13.89" length="14.40" shape="607.20,4.80 592.80,4.80"/>
        <lane id=":J3_4_2" index="2" speed="13.89" length="14.40" shape="607.20,1.60 592.80,1.60"/>
    </edge>
    <edge id=":J3_7" function="internal">
        <lane id=":J3_7_0" index="0" speed="9.32" length="3.03" shape="607.20,1.60 604.26,0.87"/>
    </edge>
    <edge id=":J3_17" function="internal">
        <lane id=":J3_17_0" index="0" speed="9.32" length="16.60" shape="604.26,0.87 603.35,0.65 600.60,-2.20 598.95,-6.95 598.40,-13.60"/>
    </edge>
    <edge id=":J3_8" function="internal">
        <lane id=":J3_8_0" index="0" speed="6.51" length="9.03" shape="601.60,-13.60 601.95,-11.15 603.00,-9.40 604.75,-8.35 607.20,-8.00"/>
    </edge>
    <edge id=":J3_9" function="internal">
        <lane id=":J3_9_0" index="0" speed="13.89" length="27.20" shape="601.60,-13.60 601.60,13.60"/>
    </edge>
    <edge id=":J3_10" function="internal">
        <lane id=":J3_10_0" index="0" speed="9.32" length="7.05" shape="601.60,-13.60 601.05,-6.95 600.92,-6.59"/>
    </edge>
    <edge id=":J3_18" function="internal">
        <lane id=":J3_18_0" index="0" speed="9.32" length="12.57" shape="600.92,-6.59 599.40,-2.20 596.65,0.65 592.80,1.60"/>
    </edge>
    <edge id=":J3_11" function="internal">
        <lane id=":J3_11_0" index="0" speed="6.51" length="9.03" shape="592.80,-8.00 595.25,-8.35 597.00,-9.40 598.05,-11.15 598.40,-13.60"/>
    </edge>
    <edge id=":J3_12" function="internal">
        <lane id=":J3_12_0" index="0" speed="13.89" length="14.40" shape="592.80,-8.00 607.20,-8.00"/>
        <lane id=":J3_12_1" index="1" speed="13.89" length="14.40" shape="592.80,-4.80 607.20,-4.80"/>
        <lane id=":J3_12_2" index="2" speed="13.89" length="14.40" shape="592.80,-1.60 607.20,-1.60"/>
    </edge>
    <edge id=":J3_15" function="internal">
        <lane id=":J3_15_0" index="0" speed="9.32" length="3.03" shape="592.80,-1.60 595.74,-0.87"/>
    </edge>
    <edge id=":J3_19" function="internal">
        <lane id=":J3_19_0" index="0" speed="9.32" length="16.60" shape="595.74,-0.87 596.65,-0.65 599.40,2.20 601.05,6.95 601.60,13.60"/>
    </edge>

    <edge id="E_J3" from="E" to="J3" priority="3">
        <lane id="E_J3_0" index="0" speed="13.89" length="192.80" shape="800.00,8.00 607.20,8.00"/>
        <lane id="E_J3_1" index="1" speed="13.89" length="192.80" shape="800.00,4.80 607.20,4.80"/>
        <lane id="E_J3_2" index="2" speed="13.89" length="192.80" shape="800.00,1.60 607.20,1.60"/>
    </edge>
    <edge id="J1_J2" from="J1" to="J2" priority="3">
        <lane id="J1_J2_0" index="0" speed="13.89" length="185.60" shape="207.20,-8.00 392.80,-8.00"/>
        <lane id="J1_J2_1" index="1" speed="13.89" length="185.60" shape="207.20,-4.80 392.80,-4.80"/>
        <lane id="J1_J2_2" index="2" speed="13.89" length="185.60" shape="207.20,-1.60 392.80,-1.60"/>
    </edge>
    <edge id="J1_N1" from="J1" to="N1" priority="1">
        <lane id="J1_N1_0" index="0" speed="13.89" length="136.40" shape="201.60,13.60 201.60,150.00"/>
    </edge>
    <edge id="J1_S1" from="J1" to="S1" priority="1">
        <lane id="J1_S1_0" index="0" speed="13.89" length="136.40" shape="198.40,-13.60 198.40,-150.00"/>
    </edge>
    <edge id="J1_W" from="J1" to="W" priority="3">
        <lane id="J1_W_0" index="0" speed="13.89" length="192.80" shape="192.80,8.00 0.00,8.00"/>
        <lane id="J1_W_1" index="1" speed="13.89" length="192.80" shape="192.80,4.80 0.00,4.80"/>
        <lane id="J1_W_2" index="2" speed="13.89" length="192.80" shape="192.80,1.60 0.00,1.60"/>
    </edge>
    <edge id="J2_J1" from="J2" to="J1" priority="3">
        <lane id="J2_J1_0" index="0" speed="13.89" length="185.60" shape="392.80,8.00 207.20,8.00"/>
        <lane id="J2_J1_1" index="1" speed="13.89" length="185.60" shape="392.80,4.80 207.20,4.80"/>
        <lane id="J2_J1_2" index="2" speed="13.89" length="185.60" shape="392.80,1.60 207.20,1.60"/>
    </edge>
    <edge id="J2_J3" from="J2" to="J3" priority="3">
        <lane id="J2_J3_0" index="0" speed="13.89" length="185.60" shape="407.20,-8.00 592.80,-8.00"/>
        <lane id="J2_J3_1" index="1" speed="13.89" length="185.60" shape="407.20,-4.80 592.80,-4.80"/>
        <lane id="J2_J3_2" index="2" speed="13.89" length="185.60" shape="407.20,-1.60 592.80,-1.60"/>
    </edge>
    <edge id="J2_N2" from="J2" to="N2" priority="1">
        <lane id="J2_N2_0" index="0" speed="13.89" length="136.40" shape="401.60,13.60 401.60,150.00"/>
    </edge>
    <edge id="J2_S2" from="J2" to="S2" priority="1">
        <lane id="J2_S2_0" index="0" speed="13.89" length="136.40" shape="398.40,-13.60 398.40,-150.00"/>
    </edge>
    <edge id="J3_E" from="J3" to="E" priority="3">
        <lane id="J3_E_0" index="0" speed="13.89" length="192.80" shape="607.20,-8.00 800.00,-8.00"/>
        <lane id="J3_E_1" index="1" speed="13.89" length="192.80" shape="607.20,-4.80 800.00,-4.80"/>
        <lane id="J3_E_2" index="2" speed="13.89" length="192.80" shape="607.20,-1.60 800.00,-1.60"/>
    </edge>
    <edge id="J3_J2" from="J3" to="J2" priority="3">
        <lane id="J3_J2_0" index="0" speed="13.89" length="185.60" shape="592.80,8.00 407.20,8.00"/>
        <lane id="J3_J2_1" index="1" speed="13.89" length="185.60" shape="592.80,4.80 407.20,4.80"/>
        <lane id="J3_J2_2" index="2" speed="13.89" length="185.60" shape="592.80,1.60 407.20,1.60"/>
    </edge>
    <edge id="J3_N3" from="J3" to="N3" priority="1">
        <lane id="J3_N3_0" index="0" speed="13.89" length="136.40" shape="601.60,13.60 601.60,150.00"/>
    </edge>
    <edge id="J3_S3" from="J3" to="S3" priority="1">
        <lane id="J3_S3_0" index="0" speed="13.89" length="136.40" shape="598.40,-13.60 598.40,-150.00"/>
    </edge>
    <edge id="N1_J1" from="N1" to="J1" priority="1">
        <lane id="N1_J1_0" index="0" speed="13.89" length="136.40" shape="198.40,150.00 198.40,13.60"/>
    </edge>
    <edge id="N2_J2" from="N2" to="J2" priority="1">
        <lane id="N2_J2_0" index="0" speed="13.89" length="136.40" shape="398.40,150.00 398.40,13.60"/>
    </edge>
    <edge id="N3_J3" from="N3" to="J3" priority="1">
        <lane id="N3_J3_0" index="0" speed="13.89" length="136.40" shape="598.40,150.00 598.40,13.60"/>
    </edge>
    <edge id="S1_J1" from="S1" to="J1" priority="1">
        <lane id="S1_J1_0" index="0" speed="13.89" length="136.40" shape="201.60,-150.00 201.60,-13.60"/>
    </edge>
    <edge id="S2_J2" from="S2" to="J2" priority="1">
        <lane id="S2_J2_0" index="0" speed="13.89" length="136.40" shape="401.60,-150.00 401.60,-13.60"/>
    </edge>
    <edge id="S3_J3" from="S3" to="J3" priority="1">
        <lane id="S3_J3_0" index="0" speed="13.89" length="136.40" shape="601.60,-150.00 601.60,-13.60"/>
    </edge>
    <edge id="W_J1" from="W" to="J1" priority="3">
        <lane id="W_J1_0" index="0" speed="13.89" length="192.80" shape="0.00,-8.00 192.80,-8.00"/>
        <lane id="W_J1_1" index="1" speed="13.89" length="192.80" shape="0.00,-4.80 192.80,-4.80"/>
        <lane id="W_J1_2" index="2" speed="13.89" length="192.80" shape="0.00,-1.60 192.80,-1.60"/>
    </edge>

    <tlLogic id="J1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGgrrrGGGGg"/>
        <phase duration="3"  state="rrryyyyyrrryyyyy"/>
        <phase duration="42" state="GGgrrrrrGGgrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrr"/>
    </tlLogic>
    <tlLogic id="J2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGgrrrGGGGg"/>
        <phase duration="3"  state="rrryyyyyrrryyyyy"/>
        <phase duration="42" state="GGgrrrrrGGgrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrr"/>
    </tlLogic>
    <tlLogic id="J3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGgrrrGGGGg"/>
        <phase duration="3"  state="rrryyyyyrrryyyyy"/>
        <phase duration="42" state="GGgrrrrrGGgrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrr"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="800.00" y="0.00" incLanes="J3_E_0 J3_E_1 J3_E_2" intLanes="" shape="800.00,0.00 800.00,-9.60 800.00,0.00"/>
    <junction id="J1" type="traffic_light" x="200.00" y="0.00" incLanes="N1_J1_0 J2_J1_0 J2_J1_1 J2_J1_2 S1_J1_0 W_J1_0 W_J1_1 W_J1_2" intLanes=":J1_0_0 :J1_1_0 :J1_16_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_4_2 :J1_17_0 :J1_8_0 :J1_9_0 :J1_18_0 :J1_11_0 :J1_12_0 :J1_12_1 :J1_12_2 :J1_19_0" shape="196.80,13.60 203.20,13.60 203.64,11.38 204.20,10.60 204.98,10.04 205.98,9.71 207.20,9.60 207.20,-9.60 204.98,-10.04 204.20,-10.60 203.64,-11.38 203.31,-12.38 203.20,-13.60 196.80,-13.60 196.36,-11.38 195.80,-10.60 195.02,-10.04 194.02,-9.71 192.80,-9.60 192.80,9.60 195.02,10.04 195.80,10.60 196.36,11.38 196.69,12.38">
        <request index="0"  response="0000000001110000" foes="0000000001110000" cont="0"/>
        <request index="1"  response="1111100011110000" foes="1111110011110000" cont="0"/>
        <request index="2"  response="1111001011110000" foes="1111001011110000" cont="1"/>
        <request index="3"  response="0000000000000000" foes="1000001000000000" cont="0"/>
        <request index="4"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="5"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="6"  response="0000010000000100" foes="1000011000000111" cont="0"/>
        <request index="7"  response="0111110000000100" foes="0111111000000110" cont="1"/>
        <request index="8"  response="0111000000000000" foes="0111000000000000" cont="0"/>
        <request index="9"  response="1111000011111000" foes="1111000011111100" cont="0"/>
        <request index="10" response="1111000011110010" foes="1111000011110010" cont="1"/>
        <request index="11" response="0000000000000000" foes="0000000010000010" cont="0"/>
        <request index="12" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="13" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="14" response="0000010000000100" foes="0000011110000110" cont="0"/>
        <request index="15" response="0000010001111100" foes="0000011001111110" cont="1"/>
    </junction>
    <junction id="J2" type="traffic_light" x="400.00" y="0.00" incLanes="N2_J2_0 J3_J2_0 J3_J2_1 J3_J2_2 S2_J2_0 J1_J2_0 J1_J2_1 J1_J2_2" intLanes=":J2_0_0 :J2_1_0 :J2_16_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_4_2 :J2_17_0 :J2_8_0 :J2_9_0 :J2_18_0 :J2_11_0 :J2_12_0 :J2_12_1 :J2_12_2 :J2_19_0" shape="396.80,13.60 403.20,13.60 403.64,11.38 404.20,10.60 404.98,10.04 405.98,9.71 407.20,9.60 407.20,-9.60 404.98,-10.04 404.20,-10.60 403.64,-11.38 403.31,-12.38 403.20,-13.60 396.80,-13.60 396.36,-11.38 395.80,-10.60 395.02,-10.04 394.02,-9.71 392.80,-9.60 392.80,9.60 395.02,10.04 395.80,10.60 396.36,11.38 396.69,12.38">
        <request index="0"  response="0000000001110000" foes="0000000001110000" cont="0"/>
        <request index="1"  response="1111100011110000" foes="1111110011110000" cont="0"/>
        <request index="2"  response="1111001011110000" foes="1111001011110000" cont="1"/>
        <request index="3"  response="0000000000000000" foes="1000001000000000" cont="0"/>
        <request index="4"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="5"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="6"  response="0000010000000100" foes="1000011000000111" cont="0"/>
        <request index="7"  response="0111110000000100" foes="0111111000000110" cont="1"/>
        <request index="8"  response="0111000000000000" foes="0111000000000000" cont="0"/>
        <request index="9"  response="1111000011111000" foes="1111000011111100" cont="0"/>
        <request index="10" response="1111000011110010" foes="1111000011110010" cont="1"/>
        <request index="11" response="0000000000000000" foes="0000000010000010" cont="0"/>
        <request index="12" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="13" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="14" response="0000010000000100" foes="0000011110000110" cont="0"/>
        <request index="15" response="0000010001111100" foes="0000011001111110" cont="1"/>
    </junction>
    <junction id="J3" type="traffic_light" x="600.00" y="0.00" incLanes="N3_J3_0 E_J3_0 E_J3_1 E_J3_2 S3_J3_0 J2_J3_0 J2_J3_1 J2_J3_2" intLanes=":J3_0_0 :J3_1_0 :J3_16_0 :J3_3_0 :J3_4_0 :J3_4_1 :J3_4_2 :J3_17_0 :J3_8_0 :J3_9_0 :J3_18_0 :J3_11_0 :J3_12_0 :J3_12_1 :J3_12_2 :J3_19_0" shape="596.80,13.60 603.20,13.60 603.64,11.38 604.20,10.60 604.98,10.04 605.98,9.71 607.20,9.60 607.20,-9.60 604.98,-10.04 604.20,-10.60 603.64,-11.38 603.31,-12.38 603.20,-13.60 596.80,-13.60 596.36,-11.38 595.80,-10.60 595.02,-10.04 594.02,-9.71 592.80,-9.60 592.80,9.60 595.02,10.04 595.80,10.60 596.36,11.38 596.69,12.38">
        <request index="0"  response="0000000001110000" foes="0000000001110000" cont="0"/>
        <request index="1"  response="1111100011110000" foes="1111110011110000" cont="0"/>
        <request index="2"  response="1111001011110000" foes="1111001011110000" cont="1"/>
        <request index="3"  response="0000000000000000" foes="1000001000000000" cont="0"/>
        <request index="4"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="5"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="6"  response="0000010000000100" foes="1000011000000111" cont="0"/>
        <request index="7"  response="0111110000000100" foes="0111111000000110" cont="1"/>
        <request index="8"  response="0111000000000000" foes="0111000000000000" cont="0"/>
        <request index="9"  response="1111000011111000" foes="1111000011111100" cont="0"/>
        <request index="10" response="1111000011110010" foes="1111000011110010" cont="1"/>
        <request index="11" response="0000000000000000" foes="0000000010000010" cont="0"/>
        <request index="12" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="13" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="14" response="0000010000000100" foes="0000011110000110" cont="0"/>
        <request index="15" response="0000010001111100" foes="0000011001111110" cont="1"/>
    </junction>
    <junction id="N1" type="dead_end" x="200.00" y="150.00" incLanes="J1_N1_0" intLanes="" shape="200.00,150.00 203.20,150.00 200.00,150.00"/>
    <junction id="N2" type="dead_end" x="400.00" y="150.00" incLanes="J2_N2_0" intLanes="" shape="400.00,150.00 403.20,150.00 400.00,150.00"/>
    <junction id="N3" type="dead_end" x="600.00" y="150.00" incLanes="J3_N3_0" intLanes="" shape="600.00,150.00 603.20,150.00 600.00,150.00"/>
    <junction id="S1" type="dead_end" x="200.00" y="-150.00" incLanes="J1_S1_0" intLanes="" shape="200.00,-150.00 196.80,-150.00 200.00,-150.00"/>
    <junction id="S2" type="dead_end" x="400.00" y="-150.00" incLanes="J2_S2_0" intLanes="" shape="400.00,-150.00 396.80,-150.00 400.00,-150.00"/>
    <junction id="S3" type="dead_end" x="600.00" y="-150.00" incLanes="J3_S3_0" intLanes="" shape="600.00,-150.00 596.80,-150.00 600.00,-150.00"/>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="J1_W_0 J1_W_1 J1_W_2" intLanes="" shape="0.00,0.00 0.00,9.60 0.00,0.00"/>

    <junction id=":J1_16_0" type="internal" x="199.08" y="6.59" incLanes=":J1_2_0 S1_J1_0" intLanes=":J1_4_0 :J1_4_1 :J1_4_2 :J1_7_0 :J1_8_0 :J1_9_0 :J1_12_0 :J1_12_1 :J1_12_2 :J1_15_0"/>
    <junction id=":J1_17_0" type="internal" x="204.26" y="0.87" incLanes=":J1_7_0 W_J1_0 W_J1_1 W_J1_2" intLanes=":J1_1_0 :J1_2_0 :J1_9_0 :J1_10_0 :J1_11_0 :J1_12_0 :J1_12_1 :J1_12_2"/>
    <junction id=":J1_18_0" type="internal" x="200.92" y="-6.59" incLanes=":J1_10_0 N1_J1_0" intLanes=":J1_0_0 :J1_1_0 :J1_4_0 :J1_4_1 :J1_4_2 :J1_7_0 :J1_12_0 :J1_12_1 :J1_12_2 :J1_15_0"/>
    <junction id=":J1_19_0" type="internal" x="195.74" y="-0.87" incLanes=":J1_15_0 J2_J1_0 J2_J1_1 J2_J1_2" intLanes=":J1_1_0 :J1_2_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_4_2 :J1_9_0 :J1_10_0"/>
    <junction id=":J2_16_0" type="internal" x="399.08" y="6.59" incLanes=":J2_2_0 S2_J2_0" intLanes=":J2_4_0 :J2_4_1 :J2_4_2 :J2_7_0 :J2_8_0 :J2_9_0 :J2_12_0 :J2_12_1 :J2_12_2 :J2_15_0"/>
    <junction id=":J2_17_0" type="internal" x="404.26" y="0.87" incLanes=":J2_7_0 J1_J2_0 J1_J2_1 J1_J2_2" intLanes=":J2_1_0 :J2_2_0 :J2_9_0 :J2_10_0 :J2_11_0 :J2_12_0 :J2_12_1 :J2_12_2"/>
    <junction id=":J2_18_0" type="internal" x="400.92" y="-6.59" incLanes=":J2_10_0 N2_J2_0" intLanes=":J2_0_0 :J2_1_0 :J2_4_0 :J2_4_1 :J2_4_2 :J2_7_0 :J2_12_0 :J2_12_1 :J2_12_2 :J2_15_0"/>
    <junction id=":J2_19_0" type="internal" x="395.74" y="-0.87" incLanes=":J2_15_0 J3_J2_0 J3_J2_1 J3_J2_2" intLanes=":J2_1_0 :J2_2_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_4_2 :J2_9_0 :J2_10_0"/>
    <junction id=":J3_16_0" type="internal" x="599.08" y="6.59" incLanes=":J3_2_0 S3_J3_0" intLanes=":J3_4_0 :J3_4_1 :J3_4_2 :J3_7_0 :J3_8_0 :J3_9_0 :J3_12_0 :J3_12_1 :J3_12_2 :J3_15_0"/>
    <junction id=":J3_17_0" type="internal" x="604.26" y="0.87" incLanes=":J3_7_0 J2_J3_0 J2_J3_1 J2_J3_2" intLanes=":J3_1_0 :J3_2_0 :J3_9_0 :J3_10_0 :J3_11_0 :J3_12_0 :J3_12_1 :J3_12_2"/>
    <junction id=":J3_18_0" type="internal" x="600.92" y="-6.59" incLanes=":J3_10_0 N3_J3_0" intLanes=":J3_0_0 :J3_1_0 :J3_4_0 :J3_4_1 :J3_4_2 :J3_7_0 :J3_12_0 :J3_12_1 :J3_12_2 :J3_15_0"/>
    <junction id=":J3_19_0" type="internal" x="595.74" y="-0.87" incLanes=":J3_15_0 E_J3_0 E_J3_1 E_J3_2" intLanes=":J3_1_0 :J3_2_0 :J3_3_0 :J3_4_0 :J3_4_1 :J3_4_2 :J3_9_0 :J3_10_0"/>

    <connection from="E_J3" to="J3_N3" fromLane="0" toLane="0" via=":J3_3_0" tl="J3" linkIndex="3" dir="r" state="O"/>
    <connection from="E_J3" to="J3_J2" fromLane="0" toLane="0" via=":J3_4_0" tl="J3" linkIndex="4" dir="s" state="O"/>
    <connection from="E_J3" to="J3_J2" fromLane="1" toLane="1" via=":J3_4_1" tl="J3" linkIndex="5" dir="s" state="O"/>
    <connection from="E_J3" to="J3_J2" fromLane="2" toLane="2" via=":J3_4_2" tl="J3" linkIndex="6" dir="s" state="O"/>
    <connection from="E_J3" to="J3_S3" fromLane="2" toLane="0" via=":J3_7_0" tl="J3" linkIndex="7" dir="l" state="o"/>
    <connection from="J1_J2" to="J2_S2" fromLane="0" toLane="0" via=":J2_11_0" tl="J2" linkIndex="11" dir="r" state="O"/>
    <connection from="J1_J2" to="J2_J3" fromLane="0" toLane="0" via=":J2_12_0" tl="J2" linkIndex="12" dir="s" state="O"/>
    <connection from="J1_J2" to="J2_J3" fromLane="1" toLane="1" via=":J2_12_1" tl="J2" linkIndex="13" dir="s" state="O"/>
    <connection from="J1_J2" to="J2_J3" fromLane="2" toLane="2" via=":J2_12_2" tl="J2" linkIndex="14" dir="s" state="O"/>
    <connection from="J1_J2" to="J2_N2" fromLane="2" toLane="0" via=":J2_15_0" tl="J2" linkIndex="15" dir="l" state="o"/>
    <connection from="J2_J1" to="J1_N1" fromLane="0" toLane="0" via=":J1_3_0" tl="J1" linkIndex="3" dir="r" state="O"/>
    <connection from="J2_J1" to="J1_W" fromLane="0" toLane="0" via=":J1_4_0" tl="J1" linkIndex="4" dir="s" state="O"/>
    <connection from="J2_J1" to="J1_W" fromLane="1" toLane="1" via=":J1_4_1" tl="J1" linkIndex="5" dir="s" state="O"/>
    <connection from="J2_J1" to="J1_W" fromLane="2" toLane="2" via=":J1_4_2" tl="J1" linkIndex="6" dir="s" state="O"/>
    <connection from="J2_J1" to="J1_S1" fromLane="2" toLane="0" via=":J1_7_0" tl="J1" linkIndex="7" dir="l" state="o"/>
    <connection from="J2_J3" to="J3_S3" fromLane="0" toLane="0" via=":J3_11_0" tl="J3" linkIndex="11" dir="r" state="O"/>
    <connection from="J2_J3" to="J3_E" fromLane="0" toLane="0" via=":J3_12_0" tl="J3" linkIndex="12" dir="s" state="O"/>
    <connection from="J2_J3" to="J3_E" fromLane="1" toLane="1" via=":J3_12_1" tl="J3" linkIndex="13" dir="s" state="O"/>
    <connection from="J2_J3" to="J3_E" fromLane="2" toLane="2" via=":J3_12_2" tl="J3" linkIndex="14" dir="s" state="O"/>
    <connection from="J2_J3" to="J3_N3" fromLane="2" toLane="0" via=":J3_15_0" tl="J3" linkIndex="15" dir="l" state="o"/>
    <connection from="J3_J2" to="J2_N2" fromLane="0" toLane="0" via=":J2_3_0" tl="J2" linkIndex="3" dir="r" state="O"/>
    <connection from="J3_J2" to="J2_J1" fromLane="0" toLane="0" via=":J2_4_0" tl="J2" linkIndex="4" dir="s" state="O"/>
    <connection from="J3_J2" to="J2_J1" fromLane="1" toLane="1" via=":J2_4_1" tl="J2" linkIndex="5" dir="s" state="O"/>
    <connection from="J3_J2" to="J2_J1" fromLane="2" toLane="2" via=":J2_4_2" tl="J2" linkIndex="6" dir="s" state="O"/>
    <connection from="J3_J2" to="J2_S2" fromLane="2" toLane="0" via=":J2_7_0" tl="J2" linkIndex="7" dir="l" state="o"/>
    <connection from="N1_J1" to="J1_W" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="o"/>
    <connection from="N1_J1" to="J1_S1" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="o"/>
    <connection from="N1_J1" to="J1_J2" fromLane="0" toLane="2" via=":J1_2_0" tl="J1" linkIndex="2" dir="l" state="o"/>
    <connection from="N2_J2" to="J2_J1" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="r" state="o"/>
    <connection from="N2_J2" to="J2_S2" fromLane="0" toLane="0" via=":J2_1_0" tl="J2" linkIndex="1" dir="s" state="o"/>
    <connection from="N2_J2" to="J2_J3" fromLane="0" toLane="2" via=":J2_2_0" tl="J2" linkIndex="2" dir="l" state="o"/>
    <connection from="N3_J3" to="J3_J2" fromLane="0" toLane="0" via=":J3_0_0" tl="J3" linkIndex="0" dir="r" state="o"/>
    <connection from="N3_J3" to="J3_S3" fromLane="0" toLane="0" via=":J3_1_0" tl="J3" linkIndex="1" dir="s" state="o"/>
    <connection from="N3_J3" to="J3_E" fromLane="0" toLane="2" via=":J3_2_0" tl="J3" linkIndex="2" dir="l" state="o"/>
    <connection from="S1_J1" to="J1_J2" fromLane="0" toLane="0" via=":J1_8_0" tl="J1" linkIndex="8" dir="r" state="o"/>
    <connection from="S1_J1" to="J1_N1" fromLane="0" toLane="0" via=":J1_9_0" tl="J1" linkIndex="9" dir="s" state="o"/>
    <connection from="S1_J1" to="J1_W" fromLane="0" toLane="2" via=":J1_10_0" tl="J1" linkIndex="10" dir="l" state="o"/>
    <connection from="S2_J2" to="J2_J3" fromLane="0" toLane="0" via=":J2_8_0" tl="J2" linkIndex="8" dir="r" state="o"/>
    <connection from="S2_J2" to="J2_N2" fromLane="0" toLane="0" via=":J2_9_0" tl="J2" linkIndex="9" dir="s" state="o"/>
    <connection from="S2_J2" to="J2_J1" fromLane="0" toLane="2" via=":J2_10_0" tl="J2" linkIndex="10" dir="l" state="o"/>
    <connection from="S3_J3" to="J3_E" fromLane="0" toLane="0" via=":J3_8_0" tl="J3" linkIndex="8" dir="r" state="o"/>
    <connection from="S3_J3" to="J3_N3" fromLane="0" toLane="0" via=":J3_9_0" tl="J3" linkIndex="9" dir="s" state="o"/>
    <connection from="S3_J3" to="J3_J2" fromLane="0" toLane="2" via=":J3_10_0" tl="J3" linkIndex="10" dir="l" state="o"/>
    <connection from="W_J1" to="J1_S1" fromLane="0" toLane="0" via=":J1_11_0" tl="J1" linkIndex="11" dir="r" state="O"/>
    <connection from="W_J1" to="J1_J2" fromLane="0" toLane="0" via=":J1_12_0" tl="J1" linkIndex="12" dir="s" state="O"/>
    <connection from="W_J1" to="J1_J2" fromLane="1" toLane="1" via=":J1_12_1" tl="J1" linkIndex="13" dir="s" state="O"/>
    <connection from="W_J1" to="J1_J2" fromLane="2" toLane="2" via=":J1_12_2" tl="J1" linkIndex="14" dir="s" state="O"/>
    <connection from="W_J1" to="J1_N1" fromLane="2" toLane="0" via=":J1_15_0" tl="J1" linkIndex="15" dir="l" state="o"/>

    <connection from=":J1_0" to="J1_W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_1" to="J1_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2" to="J1_J2" fromLane="0" toLane="2" via=":J1_16_0" dir="l" state="m"/>
    <connection from=":J1_16" to="J1_J2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_3" to="J1_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_4" to="J1_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4" to="J1_W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4" to="J1_W" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J1_7" to="J1_S1" fromLane="0" toLane="0" via=":J1_17_0" dir="l" state="m"/>
    <connection from=":J1_17" to="J1_S1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J1_8" to="J1_J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_9" to="J1_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_10" to="J1_W" fromLane="0" toLane="2" via=":J1_18_0" dir="l" state="m"/>
    <connection from=":J1_18" to="J1_W" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_11" to="J1_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_12" to="J1_J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_12" to="J1_J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_12" to="J1_J2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J1_15" to="J1_N1" fromLane="0" toLane="0" via=":J1_19_0" dir="l" state="m"/>
    <connection from=":J1_19" to="J1_N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_0" to="J2_J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_1" to="J2_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2" to="J2_J3" fromLane="0" toLane="2" via=":J2_16_0" dir="l" state="m"/>
    <connection from=":J2_16" to="J2_J3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J2_3" to="J2_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_4" to="J2_J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4" to="J2_J1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4" to="J2_J1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J2_7" to="J2_S2" fromLane="0" toLane="0" via=":J2_17_0" dir="l" state="m"/>
    <connection from=":J2_17" to="J2_S2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_8" to="J2_J3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_9" to="J2_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_10" to="J2_J1" fromLane="0" toLane="2" via=":J2_18_0" dir="l" state="m"/>
    <connection from=":J2_18" to="J2_J1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J2_11" to="J2_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_12" to="J2_J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_12" to="J2_J3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_12" to="J2_J3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J2_15" to="J2_N2" fromLane="0" toLane="0" via=":J2_19_0" dir="l" state="m"/>
    <connection from=":J2_19" to="J2_N2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J3_0" to="J3_J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_1" to="J3_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2" to="J3_E" fromLane="0" toLane="2" via=":J3_16_0" dir="l" state="m"/>
    <connection from=":J3_16" to="J3_E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J3_3" to="J3_N3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_4" to="J3_J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4" to="J3_J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4" to="J3_J2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J3_7" to="J3_S3" fromLane="0" toLane="0" via=":J3_17_0" dir="l" state="m"/>
    <connection from=":J3_17" to="J3_S3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J3_8" to="J3_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_9" to="J3_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_10" to="J3_J2" fromLane="0" toLane="2" via=":J3_18_0" dir="l" state="m"/>
    <connection from=":J3_18" to="J3_J2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J3_11" to="J3_S3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_12" to="J3_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_12" to="J3_E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_12" to="J3_E" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J3_15" to="J3_N3" fromLane="0" toLane="0" via=":J3_19_0" dir="l" state="m"/>
    <connection from=":J3_19" to="J3_N3" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
