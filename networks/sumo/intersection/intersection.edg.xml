<?xml version="1.0" encoding="UTF-8"?>
<!-- Signalised four-way intersection, 2 lanes per direction, traffic light C. Written by scripts/make_sumo_networks.py. -->
<edges>
    <edge id="N_C" from="N" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="C_N" from="C" to="N" numLanes="2" speed="13.89" priority="2"/>
    <edge id="E_C" from="E" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="C_E" from="C" to="E" numLanes="2" speed="13.89" priority="2"/>
    <edge id="S_C" from="S" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="C_S" from="C" to="S" numLanes="2" speed="13.89" priority="2"/>
    <edge id="W_C" from="W" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="C_W" from="C" to="W" numLanes="2" speed="13.89" priority="2"/>
</edges>
