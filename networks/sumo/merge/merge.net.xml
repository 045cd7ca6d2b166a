<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T08:11:54.056221+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="merge.nod.xml"/>
        <edge-files value="merge.edg.xml"/>
        <connection-files value="merge.con.xml"/>
    </input>

    <output>
        <output-file value="merge.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-40.00,650.00,0.00" origBoundary="0.00,-40.00,650.00,0.00" projParameter="!"/>

    <edge id=":H1_0" function="internal">
        <lane id=":H1_0_0" index="0" speed="27.80" length="3.00" shape="248.50,-4.80 251.50,-4.80"/>
        <lane id=":H1_0_1" index="1" speed="27.80" length="3.00" shape="248.50,-1.60 251.50,-1.60"/>
    </edge>
    <edge id=":H1_2" function="internal">
        <lane id=":H1_2_0" index="0" speed="25.01" length="3.00" shape="248.50,-8.00 251.50,-8.00"/>
    </edge>
    <edge id=":H2_0" function="internal">
        <lane id=":H2_0_0" index="0" speed="27.80" length="8.00" shape="446.00,-4.80 454.00,-4.80"/>
        <lane id=":H2_0_1" index="1" speed="27.80" length="8.00" shape="446.00,-1.60 454.00,-1.60"/>
    </edge>

    <edge id="hw_in" from="H0" to="H1" priority="3">
        <lane id="hw_in_0" index="0" speed="27.80" length="248.50" shape="0.00,-4.80 248.50,-4.80"/>
        <lane id="hw_in_1" index="1" speed="27.80" length="248.50" shape="0.00,-1.60 248.50,-1.60"/>
    </edge>
    <edge id="hw_merge" from="H1" to="H2" priority="3">
        <lane id="hw_merge_0" index="0" speed="27.80" length="194.50" acceleration="1" shape="251.50,-8.00 446.00,-8.00"/>
        <lane id="hw_merge_1" index="1" speed="27.80" length="194.50" shape="251.50,-4.80 446.00,-4.80"/>
        <lane id="hw_merge_2" index="2" speed="27.80" length="194.50" shape="251.50,-1.60 446.00,-1.60"/>
    </edge>
    <edge id="hw_out" from="H2" to="H3" priority="3">
        <lane id="hw_out_0" index="0" speed="27.80" length="196.00" shape="454.00,-4.80 650.00,-4.80"/>
        <lane id="hw_out_1" index="1" speed="27.80" length="196.00" shape="454.00,-1.60 650.00,-1.60"/>
    </edge>
    <edge id="ramp" from="R0" to="H1" priority="1" shape="50.00,-40.00 190.00,-6.40 250.00,-6.40">
        <lane id="ramp_0" index="0" speed="22.22" length="202.10" shape="50.37,-41.56 190.19,-8.00 248.50,-8.00"/>
    </edge>

    <junction id="H0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>
    <junction id="H1" type="priority" x="250.00" y="0.00" incLanes="hw_in_0 hw_in_1 ramp_0" intLanes=":H1_0_0 :H1_0_1 :H1_2_0" shape="251.50,0.00 251.50,-9.60 248.50,-9.60 248.50,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="H2" type="priority" x="450.00" y="0.00" incLanes="hw_merge_0 hw_merge_1 hw_merge_2" intLanes=":H2_0_0 :H2_0_1" shape="454.00,0.00 454.00,-6.40 450.97,-7.23 449.03,-8.77 447.79,-9.36 446.00,-9.60 446.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="H3" type="dead_end" x="650.00" y="0.00" incLanes="hw_out_0 hw_out_1" intLanes="" shape="650.00,-6.40 650.00,0.00"/>
    <junction id="R0" type="dead_end" x="50.00" y="-40.00" incLanes="" intLanes="" shape="50.00,-40.00 50.75,-43.11"/>

    <connection from="hw_in" to="hw_merge" fromLane="0" toLane="1" via=":H1_0_0" dir="s" state="M"/>
    <connection from="hw_in" to="hw_merge" fromLane="1" toLane="2" via=":H1_0_1" dir="s" state="M"/>
    <connection from="hw_merge" to="hw_out" fromLane="1" toLane="0" via=":H2_0_0" dir="s" state="M"/>
    <connection from="hw_merge" to="hw_out" fromLane="2" toLane="1" via=":H2_0_1" dir="s" state="M"/>
    <connection from="ramp" to="hw_merge" fromLane="0" toLane="0" via=":H1_2_0" dir="s" state="M"/>

    <connection from=":H1_0" to="hw_merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":H1_0" to="hw_merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":H1_2" to="hw_merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_0" to="hw_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_0" to="hw_out" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
