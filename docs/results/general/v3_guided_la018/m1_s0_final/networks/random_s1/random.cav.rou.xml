<?xml version="1.0" encoding="UTF-8"?>
<!-- written by xpmarl-generate: CAV reference paths -->
<routes>
    <route id="cav_0" edges="-599 -542 -228 232 547"/>
    <route id="cav_1" edges="-100 92 217 542"/>
    <route id="cav_2" edges="-11 3 246 275 465 -476"/>
    <route id="cav_3" edges="-542 -228 232 547"/>
    <route id="cav_4" edges="-542 -228 232 547"/>
    <route id="cav_5" edges="217 -228 -100 -80"/>
    <route id="cav_6" edges="-200 -87 -3 17 53"/>
    <route id="cav_7" edges="76 80 100 232"/>
    <route id="cav_8" edges="-547 -232 -100 -80"/>
    <route id="cav_9" edges="-87 246 275 465 -476"/>
    <route id="cav_10" edges="-513 -465 -275 261 390"/>
    <route id="cav_11" edges="217 542 601 644"/>
    <route id="cav_12" edges="-232 -100 -80 -76"/>
    <route id="cav_13" edges="-11 3 246 275 451"/>
    <route id="cav_14" edges="-228 -100 -80 -76"/>
    <route id="cav_15" edges="3 246 261 390 481"/>
    <route id="cav_16" edges="-513 -465 -275 -246 -3 17"/>
    <route id="cav_17" edges="-542 -228 -100 -80"/>
    <route id="cav_18" edges="-73 53 80 100"/>
    <route id="cav_19" edges="-638 -601 -542 -217"/>
    <route id="cav_20" edges="-642 -601 -542 -228"/>
    <route id="cav_21" edges="-599 -542 -217 -92 -80"/>
    <route id="cav_22" edges="80 100 232 547"/>
    <route id="cav_23" edges="-3 17 53 80"/>
    <route id="cav_24" edges="-122 -87 246 275 451"/>
    <route id="cav_25" edges="476 -465 -275 -246 -3"/>
    <route id="cav_26" edges="-451 -275 -246 -3 17"/>
    <route id="cav_27" edges="-73 -17 3 246 275"/>
    <route id="cav_28" edges="-232 -100 -80 -76"/>
    <route id="cav_29" edges="-92 100 228 542 605"/>
    <route id="cav_30" edges="-11 17 53 80"/>
    <route id="cav_31" edges="-209 -92 -80 -76"/>
    <route id="cav_32" edges="-549 -232 -100"/>
    <route id="cav_33" edges="-644 -601 -542 -228"/>
    <route id="cav_34" edges="-209 -92 -80 -76"/>
    <route id="cav_35" edges="17 53 80 100"/>
    <route id="cav_36" edges="-228 232 549 -599 605"/>
    <route id="cav_37" edges="-513 -465 -275 -246 87 -84"/>
    <route id="cav_38" edges="-642 -601 599 -549"/>
    <route id="cav_39" edges="-638 -601 599 -549 583"/>
</routes>
