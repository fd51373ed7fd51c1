<?xml version='1.0' encoding='UTF-8'?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="traffic0" type="cpm_lab" depart="0.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="traffic1" type="cpm_lab" depart="1.41" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2C2" />
    </vehicle>
    <vehicle id="traffic5" type="cpm_lab" depart="7.03" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E4 E4D4 D4C4 C4C5 C5B5 B5B4" />
    </vehicle>
    <vehicle id="traffic6" type="cpm_lab" depart="8.43" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5D6 D6C6" />
    </vehicle>
    <vehicle id="traffic7" type="cpm_lab" depart="9.84" departLane="best" departSpeed="max">
        <route edges="D4D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2C2" />
    </vehicle>
    <vehicle id="traffic8" type="cpm_lab" depart="11.24" departLane="best" departSpeed="max">
        <route edges="D6D1 D1D2 D2E2" />
    </vehicle>
    <vehicle id="traffic9" type="cpm_lab" depart="12.65" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B4 B4B5 B5B6 B6C6 C6C1" />
    </vehicle>
    <vehicle id="traffic11" type="cpm_lab" depart="15.46" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D5 D5C5 C5B5 B5B6 B6B1 B1C1 C1D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="traffic12" type="cpm_lab" depart="16.87" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C5 C5C6 C6C1 C1B1" />
    </vehicle>
    <vehicle id="traffic13" type="cpm_lab" depart="18.27" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2C2 C2D2" />
    </vehicle>
    <vehicle id="traffic14" type="cpm_lab" depart="19.68" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B6 B6B5 B5B4 B4C4 C4C5" />
    </vehicle>
    <vehicle id="traffic15" type="cpm_lab" depart="21.08" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D4 D4C4 C4B4 B4B3 B3B2 B2C2 C2D2 D2E2" />
    </vehicle>
    <vehicle id="traffic16" type="cpm_lab" depart="22.49" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="traffic17" type="cpm_lab" depart="23.89" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E5 E5D5" />
    </vehicle>
    <vehicle id="traffic19" type="cpm_lab" depart="26.70" departLane="best" departSpeed="max">
        <route edges="D4D5 D5C5 C5B5 B5B6" />
    </vehicle>
    <vehicle id="traffic20" type="cpm_lab" depart="28.11" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E6 E6D6" />
    </vehicle>
    <vehicle id="traffic21" type="cpm_lab" depart="29.51" departLane="best" departSpeed="max">
        <route edges="E4D4 D4D3 D3D2 D2D1" />
    </vehicle>
    <vehicle id="traffic22" type="cpm_lab" depart="30.92" departLane="best" departSpeed="max">
        <route edges="D5D4 D4E4 E4E5 E5D5 D5C5 C5B5 B5B6 B6C6" />
    </vehicle>
    <vehicle id="traffic23" type="cpm_lab" depart="32.33" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D3" />
    </vehicle>
    <vehicle id="traffic25" type="cpm_lab" depart="35.14" departLane="best" departSpeed="max">
        <route edges="B3B4 B4B5 B5B6 B6B1 B1C1 C1D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="traffic26" type="cpm_lab" depart="36.54" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E6 E6D6 D6D5" />
    </vehicle>
    <vehicle id="traffic28" type="cpm_lab" depart="39.35" departLane="best" departSpeed="max">
        <route edges="D3D2 D2E2 E2E3 E3D3 D3C3 C3B3 B3B2 B2B1" />
    </vehicle>
    <vehicle id="traffic29" type="cpm_lab" depart="40.76" departLane="best" departSpeed="max">
        <route edges="D5D6 D6C6 C6C5 C5C4 C4C3 C3C2" />
    </vehicle>
    <vehicle id="traffic32" type="cpm_lab" depart="44.97" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="traffic33" type="cpm_lab" depart="46.38" departLane="best" departSpeed="max">
        <route edges="D3D2 D2E2 E2E3 E3D3 D3C3 C3B3 B3B4 B4B5 B5B6" />
    </vehicle>
    <vehicle id="traffic34" type="cpm_lab" depart="47.79" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2D2 D2E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="traffic35" type="cpm_lab" depart="49.19" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E6" />
    </vehicle>
    <vehicle id="traffic36" type="cpm_lab" depart="50.60" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="traffic37" type="cpm_lab" depart="52.00" departLane="best" departSpeed="max">
        <route edges="C6B6 B6B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="traffic38" type="cpm_lab" depart="53.41" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4B3 B3B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="traffic39" type="cpm_lab" depart="54.81" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="traffic41" type="cpm_lab" depart="57.62" departLane="best" departSpeed="max">
        <route edges="C5C6 C6B6 B6B5 B5C5 C5D5 D5D6" />
    </vehicle>
    <vehicle id="traffic42" type="cpm_lab" depart="59.03" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2" />
    </vehicle>
</routes>