<?xml version='1.0' encoding='UTF-8'?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="traffic0" type="cpm_lab" depart="0.00" departLane="best" departSpeed="max">
        <route edges="-53 -17 3 246 261 450" />
    </vehicle>
    <vehicle id="traffic1" type="cpm_lab" depart="1.96" departLane="best" departSpeed="max">
        <route edges="11 76 80 92 217 -228" />
    </vehicle>
    <vehicle id="traffic2" type="cpm_lab" depart="3.91" departLane="best" departSpeed="max">
        <route edges="-100 92 217 542 601" />
    </vehicle>
    <vehicle id="traffic3" type="cpm_lab" depart="5.87" departLane="best" departSpeed="max">
        <route edges="-459 -275 -246 -3 11 76 -53" />
    </vehicle>
    <vehicle id="traffic4" type="cpm_lab" depart="7.83" departLane="best" departSpeed="max">
        <route edges="92 217" />
    </vehicle>
    <vehicle id="traffic6" type="cpm_lab" depart="11.74" departLane="best" departSpeed="max">
        <route edges="122 -388" />
    </vehicle>
    <vehicle id="traffic7" type="cpm_lab" depart="13.70" departLane="best" departSpeed="max">
        <route edges="122 -388 -261 -246 -3 11 76 80 100 232 549 619" />
    </vehicle>
    <vehicle id="traffic8" type="cpm_lab" depart="15.66" departLane="best" departSpeed="max">
        <route edges="-642 638 -227 -92 -80 -53 -17 47 476 513" />
    </vehicle>
    <vehicle id="traffic9" type="cpm_lab" depart="17.61" departLane="best" departSpeed="max">
        <route edges="227 -638 -601 -542 -228" />
    </vehicle>
    <vehicle id="traffic10" type="cpm_lab" depart="19.57" departLane="best" departSpeed="max">
        <route edges="3 246 261 390" />
    </vehicle>
    <vehicle id="traffic11" type="cpm_lab" depart="21.53" departLane="best" departSpeed="max">
        <route edges="-476 -47 11 76 80 100 228 -217" />
    </vehicle>
    <vehicle id="traffic12" type="cpm_lab" depart="23.48" departLane="best" departSpeed="max">
        <route edges="246 261 390 503 628" />
    </vehicle>
    <vehicle id="traffic13" type="cpm_lab" depart="25.44" departLane="best" departSpeed="max">
        <route edges="246 275 465 -476 -47 11 76 80 92 227 -638 644" />
    </vehicle>
    <vehicle id="traffic14" type="cpm_lab" depart="27.40" departLane="best" departSpeed="max">
        <route edges="-599 -542 -228 -100 -80 -53 73" />
    </vehicle>
    <vehicle id="traffic15" type="cpm_lab" depart="29.36" departLane="best" departSpeed="max">
        <route edges="549 -599 -542 -228 -100 -80 -53 -17 3 87 122 -388 -261" />
    </vehicle>
    <vehicle id="traffic16" type="cpm_lab" depart="31.31" departLane="best" departSpeed="max">
        <route edges="-232 -100 -80 -53 -17 3 246 275 465 -476" />
    </vehicle>
    <vehicle id="traffic17" type="cpm_lab" depart="33.27" departLane="best" departSpeed="max">
        <route edges="11 76 80 92 227 -638 -601" />
    </vehicle>
    <vehicle id="traffic18" type="cpm_lab" depart="35.23" departLane="best" departSpeed="max">
        <route edges="-638 -601 -542 -217 -92 100" />
    </vehicle>
    <vehicle id="traffic19" type="cpm_lab" depart="37.18" departLane="best" departSpeed="max">
        <route edges="-51 -17 3 246 261 388" />
    </vehicle>
    <vehicle id="traffic20" type="cpm_lab" depart="39.14" departLane="best" departSpeed="max">
        <route edges="-87 -3 11 76 80 92 227 -638 642" />
    </vehicle>
    <vehicle id="traffic21" type="cpm_lab" depart="41.10" departLane="best" departSpeed="max">
        <route edges="227 -638 644" />
    </vehicle>
    <vehicle id="traffic22" type="cpm_lab" depart="43.06" departLane="best" departSpeed="max">
        <route edges="53 80 92" />
    </vehicle>
    <vehicle id="traffic24" type="cpm_lab" depart="46.97" departLane="best" departSpeed="max">
        <route edges="53 80" />
    </vehicle>
    <vehicle id="traffic25" type="cpm_lab" depart="48.93" departLane="best" departSpeed="max">
        <route edges="601 638 -227 -92 -80 -53 -17 3" />
    </vehicle>
    <vehicle id="traffic26" type="cpm_lab" depart="50.88" departLane="best" departSpeed="max">
        <route edges="-47 11 76 80 92 217 -228" />
    </vehicle>
    <vehicle id="traffic27" type="cpm_lab" depart="52.84" departLane="best" departSpeed="max">
        <route edges="53 80 92" />
    </vehicle>
    <vehicle id="traffic29" type="cpm_lab" depart="56.75" departLane="best" departSpeed="max">
        <route edges="-476 -47 11 76 80 100 228 542" />
    </vehicle>
    <vehicle id="traffic30" type="cpm_lab" depart="58.71" departLane="best" departSpeed="max">
        <route edges="246 275 465 -476 -47 11 76 80 92 217 -228 -100 -80" />
    </vehicle>
</routes>