<?xml version="1.0" encoding="UTF-8"?>
<!-- Highway on-ramp merge: 2-lane highway, acceleration lane hw_merge_0 ends at H2. Written by scripts/make_sumo_networks.py. -->
<connections>
    <connection from="hw_in" to="hw_merge" fromLane="0" toLane="1"/>
    <connection from="hw_in" to="hw_merge" fromLane="1" toLane="2"/>
    <connection from="ramp" to="hw_merge" fromLane="0" toLane="0"/>
    <connection from="hw_merge" to="hw_out" fromLane="1" toLane="0"/>
    <connection from="hw_merge" to="hw_out" fromLane="2" toLane="1"/>
</connections>
