<?xml version='1.0' encoding='UTF-8'?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="traffic0" type="cpm_lab" depart="0.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="traffic1" type="cpm_lab" depart="1.22" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="traffic2" type="cpm_lab" depart="2.44" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="traffic3" type="cpm_lab" depart="3.67" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="traffic4" type="cpm_lab" depart="4.89" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="traffic5" type="cpm_lab" depart="6.11" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="traffic6" type="cpm_lab" depart="7.33" departLane="best" departSpeed="max">
        <route edges="C2C3 C3top2" />
    </vehicle>
    <vehicle id="traffic7" type="cpm_lab" depart="8.55" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="traffic8" type="cpm_lab" depart="9.77" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="traffic9" type="cpm_lab" depart="11.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="traffic10" type="cpm_lab" depart="12.22" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3" />
    </vehicle>
    <vehicle id="traffic11" type="cpm_lab" depart="13.44" departLane="best" departSpeed="max">
        <route edges="C0C1 C1D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="traffic12" type="cpm_lab" depart="14.66" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <vehicle id="traffic13" type="cpm_lab" depart="15.88" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="traffic14" type="cpm_lab" depart="17.10" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2" />
    </vehicle>
    <vehicle id="traffic15" type="cpm_lab" depart="18.33" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="traffic16" type="cpm_lab" depart="19.55" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2A2" />
    </vehicle>
    <vehicle id="traffic17" type="cpm_lab" depart="20.77" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="traffic18" type="cpm_lab" depart="21.99" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1" />
    </vehicle>
    <vehicle id="traffic19" type="cpm_lab" depart="23.21" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3D3 D3top3" />
    </vehicle>
    <vehicle id="traffic20" type="cpm_lab" depart="24.43" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1B1 B1A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="traffic21" type="cpm_lab" depart="25.66" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="traffic22" type="cpm_lab" depart="26.88" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1" />
    </vehicle>
    <vehicle id="traffic23" type="cpm_lab" depart="28.10" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2B2 B2A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="traffic24" type="cpm_lab" depart="29.32" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="traffic25" type="cpm_lab" depart="30.54" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="traffic26" type="cpm_lab" depart="31.76" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3D3 D3top3" />
    </vehicle>
    <vehicle id="traffic27" type="cpm_lab" depart="32.99" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="traffic28" type="cpm_lab" depart="34.21" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="traffic29" type="cpm_lab" depart="35.43" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="traffic30" type="cpm_lab" depart="36.65" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="traffic31" type="cpm_lab" depart="37.87" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="traffic32" type="cpm_lab" depart="39.09" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="traffic33" type="cpm_lab" depart="40.32" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <vehicle id="traffic34" type="cpm_lab" depart="41.54" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="traffic35" type="cpm_lab" depart="42.76" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="traffic36" type="cpm_lab" depart="43.98" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="traffic37" type="cpm_lab" depart="45.20" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="traffic38" type="cpm_lab" depart="46.42" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="traffic39" type="cpm_lab" depart="47.65" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <vehicle id="traffic40" type="cpm_lab" depart="48.87" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="traffic41" type="cpm_lab" depart="50.09" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="traffic42" type="cpm_lab" depart="51.31" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1" />
    </vehicle>
    <vehicle id="traffic43" type="cpm_lab" depart="52.53" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="traffic44" type="cpm_lab" depart="53.75" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="traffic45" type="cpm_lab" depart="54.98" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="traffic46" type="cpm_lab" depart="56.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <vehicle id="traffic47" type="cpm_lab" depart="57.42" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="traffic48" type="cpm_lab" depart="58.64" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1D1" />
    </vehicle>
    <vehicle id="traffic49" type="cpm_lab" depart="59.86" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B0 B0A0 A0left0" />
    </vehicle>
</routes>