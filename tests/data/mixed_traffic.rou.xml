<?xml version="1.0" encoding="UTF-8"?>
<!-- Test traffic on the CPM network (sumo_net/cpm.net.xml): two named routes (CAV reference paths) and SUMO
     traffic of every kind a route file can hold, a vehicle on a named route, one with an embedded route, a
     flow and a trip. "blocker" stops on L11 so that a CAV on cav_east can run into it. -->
<routes>
    <route id="cav_east" edges="L11 L37"/>
    <route id="cav_north" edges="L65 L13"/>
    <vehicle id="blocker" type="cpm_lab" depart="0" departPos="0.5" route="cav_east">
        <stop lane="L11_0" endPos="0.55" duration="1000"/>
    </vehicle>
    <vehicle id="embedded" type="cpm_lab" depart="0"><route edges="L12 L38"/></vehicle>
    <flow id="flow" type="cpm_lab" begin="0" end="20" period="4" route="cav_north"/>
    <trip id="trip" type="cpm_lab" depart="1" from="L89" to="L63"/>
</routes>
