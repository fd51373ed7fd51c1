<?xml version="1.0" encoding="UTF-8"?>
<!-- written by xpmarl-generate: the CPM Lab vehicle, as sumo_net/cpm_vtypes.add.xml -->
<additional>
    <vType id="cpm_lab" vClass="passenger" length="0.16" width="0.08" height="0.1" minGap="0.05"
           maxSpeed="1.0" accel="2.0" decel="2.5" emergencyDecel="5.0" apparentDecel="2.5"
           sigma="0" tau="0.5" speedFactor="1" speedDev="0" carFollowModel="Krauss"
           laneChangeModel="LC2013" guiShape="passenger" color="0,0.6,1"/>
</additional>
