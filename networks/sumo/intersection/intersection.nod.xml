<?xml version="1.0" encoding="UTF-8"?>
<!-- Signalised four-way intersection, 2 lanes per direction, traffic light C. Written by scripts/make_sumo_networks.py. -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="N" x="0.00" y="180.00" type="priority"/>
    <node id="E" x="180.00" y="0.00" type="priority"/>
    <node id="S" x="0.00" y="-180.00" type="priority"/>
    <node id="W" x="-180.00" y="0.00" type="priority"/>
</nodes>
