<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T19:52:58.887083+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="road.nod.xml"/>
        <edge-files value="road.edg.xml"/>
        <connection-files value="road.con.xml"/>
    </input>

    <output>
        <precision value="6"/>
        <output-file value="road.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.500000" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.000000,0.000000" convBoundary="0.000000,0.000000,216.506351,125.000000" origBoundary="0.000000,0.000000,216.506351,125.000000" projParameter="!"/>

    <edge id=":n000_w0" function="walkingarea">
        <lane id=":n000_w0_0" index="0" allow="pedestrian" speed="2.780000" length="5.200000" width="2.000000" shape="0.800000,-1.385641 1.800000,-3.117691 -1.800000,3.117691 -0.800000,1.385641"/>
    </edge>
    <edge id=":n030_0" function="internal">
        <lane id=":n030_0_0" index="0" disallow="pedestrian" speed="13.890000" length="2.000000" width="3.200000" shape="25.114737,14.500000 26.846787,15.500000"/>
    </edge>
    <edge id=":n030_c0" function="crossing" crossingEdges="r000">
        <lane id=":n030_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="2.000000" shape="25.180762,16.385641 26.780762,13.614359" outlineShape="24.314737,15.885641 25.914737,13.114359 27.646787,14.114359 26.046787,16.885641"/>
    </edge>
    <edge id=":n030_w0" function="walkingarea">
        <lane id=":n030_w0_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="26.046787,16.885641 24.314737,15.885641 23.314737,17.617691 25.046787,18.617691 26.046787,16.885641"/>
    </edge>
    <edge id=":n030_w1" function="walkingarea">
        <lane id=":n030_w1_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="27.646787,14.114359 28.646787,12.382309 26.914737,11.382309 25.914737,13.114359 27.646787,14.114359"/>
    </edge>
    <edge id=":n050_0" function="internal">
        <lane id=":n050_0_0" index="0" disallow="pedestrian" speed="13.890000" length="2.000000" width="3.200000" shape="42.435245,24.500000 44.167295,25.500000"/>
    </edge>
    <edge id=":n050_c0" function="crossing" crossingEdges="r030">
        <lane id=":n050_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="2.000000" shape="42.501270,26.385641 44.101270,23.614359" outlineShape="41.635245,25.885641 43.235245,23.114359 45.467295,23.248334 45.967295,22.382309 44.235245,21.382309 43.285245,23.027757 44.967295,24.114359 43.367295,26.885641 41.635245,25.885641 40.635245,27.617691 42.367295,28.617691 42.867295,27.751666"/>
    </edge>
    <edge id=":n050_w0" function="walkingarea">
        <lane id=":n050_w0_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="43.367295,26.885641 41.635245,25.885641 40.635245,27.617691 42.367295,28.617691 43.367295,26.885641"/>
    </edge>
    <edge id=":n050_w1" function="walkingarea">
        <lane id=":n050_w1_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="44.967295,24.114359 45.967295,22.382309 44.235245,21.382309 43.235245,23.114359 44.967295,24.114359"/>
    </edge>
    <edge id=":n070_0" function="internal">
        <lane id=":n070_0_0" index="0" disallow="pedestrian" speed="13.890000" length="2.000000" width="3.200000" shape="59.755753,34.500000 61.487803,35.500000"/>
    </edge>
    <edge id=":n070_c0" function="crossing" crossingEdges="r050">
        <lane id=":n070_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="2.000000" shape="59.821778,36.385641 61.421778,33.614359" outlineShape="58.955753,35.885641 60.555753,33.114359 62.787803,33.248334 63.287803,32.382309 61.555753,31.382309 60.605753,33.027757 62.287803,34.114359 60.687803,36.885641 58.955753,35.885641 57.955753,37.617691 59.687803,38.617691 60.187803,37.751666"/>
    </edge>
    <edge id=":n070_w0" function="walkingarea">
        <lane id=":n070_w0_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="60.687803,36.885641 58.955753,35.885641 57.955753,37.617691 59.687803,38.617691 60.687803,36.885641"/>
    </edge>
    <edge id=":n070_w1" function="walkingarea">
        <lane id=":n070_w1_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="62.287803,34.114359 63.287803,32.382309 61.555753,31.382309 60.555753,33.114359 62.287803,34.114359"/>
    </edge>
    <edge id=":n090_0" function="internal">
        <lane id=":n090_0_0" index="0" disallow="pedestrian" speed="13.890000" length="4.000000" width="3.200000" shape="76.210235,44.000000 79.674337,46.000000"/>
    </edge>
    <edge id=":n090_c0" function="crossing" crossingEdges="r070">
        <lane id=":n090_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="4.000000" shape="77.142286,46.385641 78.742286,43.614359" outlineShape="75.360235,45.472243 77.010235,42.614359 80.474337,44.614359 78.874337,47.385641 75.410235,45.385641 75.310235,45.558846"/>
    </edge>
    <edge id=":n090_w0" function="walkingarea">
        <lane id=":n090_w0_0" index="0" allow="pedestrian" speed="2.780000" length="2.824045" width="4.000000" shape="78.874337,47.385641 75.410235,45.385641 74.410235,47.117691 77.874337,49.117691 78.874337,47.385641"/>
    </edge>
    <edge id=":n090_w1" function="walkingarea">
        <lane id=":n090_w1_0" index="0" allow="pedestrian" speed="2.780000" length="2.824045" width="4.000000" shape="80.474337,44.614359 81.474337,42.882309 78.010235,40.882309 77.010235,42.614359 80.474337,44.614359"/>
    </edge>
    <edge id=":n110_0" function="internal">
        <lane id=":n110_0_0" index="0" disallow="pedestrian" speed="13.890000" length="2.000000" width="3.200000" shape="94.396769,54.500000 96.128819,55.500000"/>
    </edge>
    <edge id=":n110_c0" function="crossing" crossingEdges="r090">
        <lane id=":n110_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="2.000000" shape="94.462794,56.385641 96.062794,53.614359" outlineShape="93.596769,55.885641 95.196769,53.114359 97.428819,53.248334 97.928819,52.382309 96.196769,51.382309 95.196769,53.114359 96.928819,54.114359 95.328819,56.885641 93.546769,55.972243 92.596769,57.617691 94.328819,58.617691 95.328819,56.885641"/>
    </edge>
    <edge id=":n110_w0" function="walkingarea">
        <lane id=":n110_w0_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="95.328819,56.885641 93.596769,55.885641 92.596769,57.617691 94.328819,58.617691 95.328819,56.885641"/>
    </edge>
    <edge id=":n110_w1" function="walkingarea">
        <lane id=":n110_w1_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="96.928819,54.114359 97.928819,52.382309 96.196769,51.382309 95.196769,53.114359 96.928819,54.114359"/>
    </edge>
    <edge id=":n130_0" function="internal">
        <lane id=":n130_0_0" index="0" disallow="pedestrian" speed="13.890000" length="2.000000" width="3.200000" shape="111.717277,64.500000 113.449327,65.500000"/>
    </edge>
    <edge id=":n130_c0" function="crossing" crossingEdges="r110">
        <lane id=":n130_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="2.000000" shape="111.783302,66.385641 113.383302,63.614359" outlineShape="110.917277,65.885641 112.567277,63.027757 114.749327,63.248334 115.249327,62.382308 113.517277,61.382309 112.517277,63.114359 114.249327,64.114359 112.649327,66.885641 110.867277,65.972243 109.917277,67.617691 111.649327,68.617691 112.649327,66.885641"/>
    </edge>
    <edge id=":n130_w0" function="walkingarea">
        <lane id=":n130_w0_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="112.649327,66.885641 110.917277,65.885641 109.917277,67.617691 111.649327,68.617691 112.649327,66.885641"/>
    </edge>
    <edge id=":n130_w1" function="walkingarea">
        <lane id=":n130_w1_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="114.249327,64.114359 115.249327,62.382308 113.517277,61.382309 112.517277,63.114359 114.249327,64.114359"/>
    </edge>
    <edge id=":n150_0" function="internal">
        <lane id=":n150_0_0" index="0" disallow="pedestrian" speed="13.890000" length="4.000000" width="3.200000" shape="128.171760,74.000000 131.635862,76.000000"/>
    </edge>
    <edge id=":n150_c0" function="crossing" crossingEdges="r130">
        <lane id=":n150_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="4.000000" shape="129.103811,76.385641 130.703811,73.614359" outlineShape="127.371760,75.385641 128.971760,72.614359 129.021760,72.527757 132.435862,74.614359 130.835862,77.385641"/>
    </edge>
    <edge id=":n150_w0" function="walkingarea">
        <lane id=":n150_w0_0" index="0" allow="pedestrian" speed="2.780000" length="2.824045" width="4.000000" shape="130.835862,77.385641 127.371760,75.385641 126.371760,77.117692 129.835862,79.117691 130.835862,77.385641"/>
    </edge>
    <edge id=":n150_w1" function="walkingarea">
        <lane id=":n150_w1_0" index="0" allow="pedestrian" speed="2.780000" length="2.824045" width="4.000000" shape="132.435862,74.614359 133.435862,72.882309 129.971760,70.882309 128.971760,72.614359 132.435862,74.614359"/>
    </edge>
    <edge id=":n170_0" function="internal">
        <lane id=":n170_0_0" index="0" disallow="pedestrian" speed="13.890000" length="2.000000" width="3.200000" shape="146.358294,84.500000 148.090344,85.500000"/>
    </edge>
    <edge id=":n170_c0" function="crossing" crossingEdges="r150">
        <lane id=":n170_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="2.000000" shape="146.424319,86.385641 148.024319,83.614359" outlineShape="145.558294,85.885641 147.158294,83.114359 148.890344,84.114359 147.290344,86.885641"/>
    </edge>
    <edge id=":n170_w0" function="walkingarea">
        <lane id=":n170_w0_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="147.290344,86.885641 145.558294,85.885641 144.558294,87.617691 146.290344,88.617691 147.290344,86.885641"/>
    </edge>
    <edge id=":n170_w1" function="walkingarea">
        <lane id=":n170_w1_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="148.890344,84.114359 149.890344,82.382309 148.158294,81.382309 147.158294,83.114359 148.890344,84.114359"/>
    </edge>
    <edge id=":n190_0" function="internal">
        <lane id=":n190_0_0" index="0" disallow="pedestrian" speed="13.890000" length="2.000000" width="3.200000" shape="163.678802,94.500000 165.410852,95.500000"/>
    </edge>
    <edge id=":n190_c0" function="crossing" crossingEdges="r170">
        <lane id=":n190_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="2.000000" shape="163.744827,96.385641 165.344827,93.614359" outlineShape="162.878802,95.885641 164.478802,93.114359 166.210852,94.114359 164.610852,96.885641"/>
    </edge>
    <edge id=":n190_w0" function="walkingarea">
        <lane id=":n190_w0_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="164.610852,96.885641 162.878802,95.885641 161.878802,97.617691 163.610852,98.617691 164.610852,96.885641"/>
    </edge>
    <edge id=":n190_w1" function="walkingarea">
        <lane id=":n190_w1_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="166.210852,94.114359 167.210852,92.382309 165.478802,91.382309 164.478802,93.114359 166.210852,94.114359"/>
    </edge>
    <edge id=":n210_0" function="internal">
        <lane id=":n210_0_0" index="0" disallow="pedestrian" speed="13.890000" length="2.000000" width="3.200000" shape="180.999310,104.500000 182.731360,105.500000"/>
    </edge>
    <edge id=":n210_c0" function="crossing" crossingEdges="r190">
        <lane id=":n210_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="2.000000" shape="181.065335,106.385641 182.665335,103.614359" outlineShape="180.199310,105.885641 181.799310,103.114359 183.531360,104.114359 181.931360,106.885641"/>
    </edge>
    <edge id=":n210_w0" function="walkingarea">
        <lane id=":n210_w0_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="181.931360,106.885641 180.199310,105.885641 179.199310,107.617691 180.931360,108.617691 181.931360,106.885641"/>
    </edge>
    <edge id=":n210_w1" function="walkingarea">
        <lane id=":n210_w1_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="183.531360,104.114359 184.531360,102.382309 182.799310,101.382309 181.799310,103.114359 183.531360,104.114359"/>
    </edge>
    <edge id=":n230_0" function="internal">
        <lane id=":n230_0_0" index="0" disallow="pedestrian" speed="13.890000" length="2.000000" width="3.200000" shape="198.319818,114.500000 200.051868,115.500000"/>
    </edge>
    <edge id=":n230_c0" function="crossing" crossingEdges="r210">
        <lane id=":n230_c0_0" index="0" allow="pedestrian" speed="2.780000" length="3.200000" width="2.000000" shape="198.385843,116.385641 199.985843,113.614359" outlineShape="197.519818,115.885641 199.119818,113.114359 200.851868,114.114359 199.251868,116.885641"/>
    </edge>
    <edge id=":n230_w0" function="walkingarea">
        <lane id=":n230_w0_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="199.251868,116.885641 197.519818,115.885641 196.519818,117.617691 198.251868,118.617691 199.251868,116.885641"/>
    </edge>
    <edge id=":n230_w1" function="walkingarea">
        <lane id=":n230_w1_0" index="0" allow="pedestrian" speed="2.780000" length="1.609476" width="2.000000" shape="200.851868,114.114359 201.851868,112.382309 200.119818,111.382309 199.119818,113.114359 200.851868,114.114359"/>
    </edge>
    <edge id=":n250_w0" function="walkingarea">
        <lane id=":n250_w0_0" index="0" allow="pedestrian" speed="2.780000" length="5.200000" width="2.000000" shape="215.706351,126.385641 214.706351,128.117691 218.306351,121.882309 217.306351,123.614359"/>
    </edge>

    <edge id="f000" from="n030" to="n000" priority="1" spreadType="roadCenter">
        <lane id="f000_0" index="0" allow="pedestrian" speed="2.780000" length="29.000000" width="2.000000" shape="23.814737,16.751666 -1.300000,2.251666"/>
    </edge>
    <edge id="f030" from="n050" to="n030" priority="1" spreadType="roadCenter">
        <lane id="f030_0" index="0" allow="pedestrian" speed="2.780000" length="18.000000" width="2.000000" shape="41.135245,26.751666 25.546787,17.751666"/>
    </edge>
    <edge id="f050" from="n070" to="n050" priority="1" spreadType="roadCenter">
        <lane id="f050_0" index="0" allow="pedestrian" speed="2.780000" length="18.000000" width="2.000000" shape="58.455753,36.751666 42.867295,27.751666"/>
    </edge>
    <edge id="f070" from="n090" to="n070" priority="1" spreadType="roadCenter">
        <lane id="f070_0" index="0" allow="pedestrian" speed="2.780000" length="17.000000" width="2.000000" shape="74.910235,46.251666 60.187803,37.751666"/>
    </edge>
    <edge id="f090" from="n110" to="n090" priority="1" spreadType="roadCenter">
        <lane id="f090_0" index="0" allow="pedestrian" speed="2.780000" length="17.000000" width="2.000000" shape="93.096769,56.751666 78.374337,48.251666"/>
    </edge>
    <edge id="f110" from="n130" to="n110" priority="1" spreadType="roadCenter">
        <lane id="f110_0" index="0" allow="pedestrian" speed="2.780000" length="18.000000" width="2.000000" shape="110.417277,66.751666 94.828819,57.751666"/>
    </edge>
    <edge id="f130" from="n150" to="n130" priority="1" spreadType="roadCenter">
        <lane id="f130_0" index="0" allow="pedestrian" speed="2.780000" length="17.000001" width="2.000000" shape="126.871760,76.251666 112.149327,67.751666"/>
    </edge>
    <edge id="f150" from="n170" to="n150" priority="1" spreadType="roadCenter">
        <lane id="f150_0" index="0" allow="pedestrian" speed="2.780000" length="17.000000" width="2.000000" shape="145.058294,86.751666 130.335862,78.251666"/>
    </edge>
    <edge id="f170" from="n190" to="n170" priority="1" spreadType="roadCenter">
        <lane id="f170_0" index="0" allow="pedestrian" speed="2.780000" length="18.000000" width="2.000000" shape="162.378802,96.751666 146.790344,87.751666"/>
    </edge>
    <edge id="f190" from="n210" to="n190" priority="1" spreadType="roadCenter">
        <lane id="f190_0" index="0" allow="pedestrian" speed="2.780000" length="18.000000" width="2.000000" shape="179.699310,106.751666 164.110852,97.751666"/>
    </edge>
    <edge id="f210" from="n230" to="n210" priority="1" spreadType="roadCenter">
        <lane id="f210_0" index="0" allow="pedestrian" speed="2.780000" length="18.000000" width="2.000000" shape="197.019818,116.751666 181.431360,107.751666"/>
    </edge>
    <edge id="f230" from="n250" to="n230" priority="1" spreadType="roadCenter">
        <lane id="f230_0" index="0" allow="pedestrian" speed="2.780000" length="19.000000" width="2.000000" shape="215.206351,127.251666 198.751868,117.751666"/>
    </edge>
    <edge id="r000" from="n000" to="n030" priority="2" spreadType="roadCenter">
        <lane id="r000_0" index="0" allow="pedestrian" speed="13.890000" length="29.000000" width="2.000000" shape="1.300000,-2.251666 26.414737,12.248334"/>
        <lane id="r000_1" index="1" disallow="pedestrian" speed="13.890000" length="29.000000" width="3.200000" shape="0.000000,0.000000 25.114737,14.500000"/>
    </edge>
    <edge id="r030" from="n030" to="n050" priority="2" spreadType="roadCenter">
        <lane id="r030_0" index="0" allow="pedestrian" speed="13.890000" length="18.000000" width="2.000000" shape="28.146787,13.248334 43.735245,22.248334"/>
        <lane id="r030_1" index="1" disallow="pedestrian" speed="13.890000" length="18.000000" width="3.200000" shape="26.846787,15.500000 42.435245,24.500000"/>
    </edge>
    <edge id="r050" from="n050" to="n070" priority="2" spreadType="roadCenter">
        <lane id="r050_0" index="0" allow="pedestrian" speed="13.890000" length="18.000000" width="2.000000" shape="45.467295,23.248334 61.055753,32.248334"/>
        <lane id="r050_1" index="1" disallow="pedestrian" speed="13.890000" length="18.000000" width="3.200000" shape="44.167295,25.500000 59.755753,34.500000"/>
    </edge>
    <edge id="r070" from="n070" to="n090" priority="2" spreadType="roadCenter">
        <lane id="r070_0" index="0" allow="pedestrian" speed="13.890000" length="17.000000" width="2.000000" shape="62.787803,33.248334 77.510235,41.748334"/>
        <lane id="r070_1" index="1" disallow="pedestrian" speed="13.890000" length="17.000000" width="3.200000" shape="61.487803,35.500000 76.210235,44.000000"/>
    </edge>
    <edge id="r090" from="n090" to="n110" priority="2" spreadType="roadCenter">
        <lane id="r090_0" index="0" allow="pedestrian" speed="13.890000" length="17.000000" width="2.000000" shape="80.974337,43.748334 95.696769,52.248334"/>
        <lane id="r090_1" index="1" disallow="pedestrian" speed="13.890000" length="17.000000" width="3.200000" shape="79.674337,46.000000 94.396769,54.500000"/>
    </edge>
    <edge id="r110" from="n110" to="n130" priority="2" spreadType="roadCenter">
        <lane id="r110_0" index="0" allow="pedestrian" speed="13.890000" length="18.000000" width="2.000000" shape="97.428819,53.248334 113.017277,62.248334"/>
        <lane id="r110_1" index="1" disallow="pedestrian" speed="13.890000" length="18.000000" width="3.200000" shape="96.128819,55.500000 111.717277,64.500000"/>
    </edge>
    <edge id="r130" from="n130" to="n150" priority="2" spreadType="roadCenter">
        <lane id="r130_0" index="0" allow="pedestrian" speed="13.890000" length="17.000001" width="2.000000" shape="114.749327,63.248334 129.471760,71.748334"/>
        <lane id="r130_1" index="1" disallow="pedestrian" speed="13.890000" length="17.000001" width="3.200000" shape="113.449327,65.500000 128.171760,74.000000"/>
    </edge>
    <edge id="r150" from="n150" to="n170" priority="2" spreadType="roadCenter">
        <lane id="r150_0" index="0" allow="pedestrian" speed="13.890000" length="17.000000" width="2.000000" shape="132.935862,73.748334 147.658294,82.248334"/>
        <lane id="r150_1" index="1" disallow="pedestrian" speed="13.890000" length="17.000000" width="3.200000" shape="131.635862,76.000000 146.358294,84.500000"/>
    </edge>
    <edge id="r170" from="n170" to="n190" priority="2" spreadType="roadCenter">
        <lane id="r170_0" index="0" allow="pedestrian" speed="13.890000" length="18.000000" width="2.000000" shape="149.390344,83.248334 164.978802,92.248334"/>
        <lane id="r170_1" index="1" disallow="pedestrian" speed="13.890000" length="18.000000" width="3.200000" shape="148.090344,85.500000 163.678802,94.500000"/>
    </edge>
    <edge id="r190" from="n190" to="n210" priority="2" spreadType="roadCenter">
        <lane id="r190_0" index="0" allow="pedestrian" speed="13.890000" length="18.000000" width="2.000000" shape="166.710852,93.248334 182.299310,102.248334"/>
        <lane id="r190_1" index="1" disallow="pedestrian" speed="13.890000" length="18.000000" width="3.200000" shape="165.410852,95.500000 180.999310,104.500000"/>
    </edge>
    <edge id="r210" from="n210" to="n230" priority="2" spreadType="roadCenter">
        <lane id="r210_0" index="0" allow="pedestrian" speed="13.890000" length="18.000000" width="2.000000" shape="184.031360,103.248334 199.619818,112.248334"/>
        <lane id="r210_1" index="1" disallow="pedestrian" speed="13.890000" length="18.000000" width="3.200000" shape="182.731360,105.500000 198.319818,114.500000"/>
    </edge>
    <edge id="r230" from="n230" to="n250" priority="2" spreadType="roadCenter">
        <lane id="r230_0" index="0" allow="pedestrian" speed="13.890000" length="19.000000" width="2.000000" shape="201.351868,113.248334 217.806351,122.748334"/>
        <lane id="r230_1" index="1" disallow="pedestrian" speed="13.890000" length="19.000000" width="3.200000" shape="200.051868,115.500000 216.506351,125.000000"/>
    </edge>

    <junction id="n000" type="dead_end" x="0.000000" y="0.000000" incLanes="f000_0" intLanes="" shape="-0.800000,1.385641 -1.800000,3.117691 -0.800000,1.385641"/>
    <junction id="n030" type="priority" x="25.980762" y="15.000000" incLanes="f030_0 r000_0 r000_1 :n030_w0_0" intLanes=":n030_0_0 :n030_c0_0" shape="25.046787,18.617691 28.646787,12.382309 26.914737,11.382309 23.314737,17.617691">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n050" type="priority" x="43.301270" y="25.000000" incLanes="f050_0 r030_0 r030_1 :n050_w0_0" intLanes=":n050_0_0 :n050_c0_0" shape="42.367295,28.617691 45.967295,22.382309 44.235245,21.382309 40.635245,27.617691">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n070" type="priority" x="60.621778" y="35.000000" incLanes="f070_0 r050_0 r050_1 :n070_w0_0" intLanes=":n070_0_0 :n070_c0_0" shape="59.687803,38.617691 63.287803,32.382309 61.555753,31.382309 57.955753,37.617691">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n090" type="priority" x="77.942286" y="45.000000" incLanes="f090_0 r070_0 r070_1 :n090_w0_0" intLanes=":n090_0_0 :n090_c0_0" shape="77.874337,49.117691 81.474337,42.882309 78.010235,40.882309 74.410235,47.117691">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n110" type="priority" x="95.262794" y="55.000000" incLanes="f110_0 r090_0 r090_1 :n110_w0_0" intLanes=":n110_0_0 :n110_c0_0" shape="94.328819,58.617691 97.928819,52.382309 96.196769,51.382309 92.596769,57.617691">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n130" type="priority" x="112.583302" y="65.000000" incLanes="f130_0 r110_0 r110_1 :n130_w0_0" intLanes=":n130_0_0 :n130_c0_0" shape="111.649327,68.617691 115.249327,62.382308 113.517277,61.382309 109.917277,67.617691">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n150" type="priority" x="129.903811" y="75.000000" incLanes="f150_0 r130_0 r130_1 :n150_w0_0" intLanes=":n150_0_0 :n150_c0_0" shape="129.835862,79.117691 133.435862,72.882309 129.971760,70.882309 126.371760,77.117692">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n170" type="priority" x="147.224319" y="85.000000" incLanes="f170_0 r150_0 r150_1 :n170_w0_0" intLanes=":n170_0_0 :n170_c0_0" shape="146.290344,88.617691 149.890344,82.382309 148.158294,81.382309 144.558294,87.617691">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n190" type="priority" x="164.544827" y="95.000000" incLanes="f190_0 r170_0 r170_1 :n190_w0_0" intLanes=":n190_0_0 :n190_c0_0" shape="163.610852,98.617691 167.210852,92.382309 165.478802,91.382309 161.878802,97.617691">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n210" type="priority" x="181.865335" y="105.000000" incLanes="f210_0 r190_0 r190_1 :n210_w0_0" intLanes=":n210_0_0 :n210_c0_0" shape="180.931360,108.617691 184.531360,102.382309 182.799310,101.382309 179.199310,107.617691">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n230" type="priority" x="199.185843" y="115.000000" incLanes="f230_0 r210_0 r210_1 :n230_w0_0" intLanes=":n230_0_0 :n230_c0_0" shape="198.251868,118.617691 201.851868,112.382309 200.119818,111.382309 196.519818,117.617691">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n250" type="dead_end" x="216.506351" y="125.000000" incLanes="r230_0 r230_1" intLanes="" shape="215.706351,126.385641 218.306351,121.882309 215.706351,126.385641"/>

    <connection from="r000" to="r030" fromLane="1" toLane="1" via=":n030_0_0" dir="s" state="M"/>
    <connection from="r030" to="r050" fromLane="1" toLane="1" via=":n050_0_0" dir="s" state="M"/>
    <connection from="r050" to="r070" fromLane="1" toLane="1" via=":n070_0_0" dir="s" state="M"/>
    <connection from="r070" to="r090" fromLane="1" toLane="1" via=":n090_0_0" dir="s" state="m"/>
    <connection from="r090" to="r110" fromLane="1" toLane="1" via=":n110_0_0" dir="s" state="M"/>
    <connection from="r110" to="r130" fromLane="1" toLane="1" via=":n130_0_0" dir="s" state="M"/>
    <connection from="r130" to="r150" fromLane="1" toLane="1" via=":n150_0_0" dir="s" state="m"/>
    <connection from="r150" to="r170" fromLane="1" toLane="1" via=":n170_0_0" dir="s" state="M"/>
    <connection from="r170" to="r190" fromLane="1" toLane="1" via=":n190_0_0" dir="s" state="M"/>
    <connection from="r190" to="r210" fromLane="1" toLane="1" via=":n210_0_0" dir="s" state="M"/>
    <connection from="r210" to="r230" fromLane="1" toLane="1" via=":n230_0_0" dir="s" state="M"/>

    <connection from=":n030_0" to="r030" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n050_0" to="r050" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n070_0" to="r070" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n090_0" to="r090" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n110_0" to="r110" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n130_0" to="r130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n150_0" to="r150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n170_0" to="r170" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n190_0" to="r190" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n210_0" to="r210" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n230_0" to="r230" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":n000_w0" to="r000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f000" to=":n000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n030_c0" to=":n030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n030_w0" to=":n030_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n030_w0" to="f000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f030" to=":n030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n030_w1" to="r030" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r000" to=":n030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n050_c0" to=":n050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n050_w0" to=":n050_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n050_w0" to="f030" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f050" to=":n050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n050_w1" to="r050" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r030" to=":n050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n070_c0" to=":n070_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n070_w0" to=":n070_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n070_w0" to="f050" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f070" to=":n070_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n070_w1" to="r070" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r050" to=":n070_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n090_c0" to=":n090_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n090_w0" to=":n090_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n090_w0" to="f070" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f090" to=":n090_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n090_w1" to="r090" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r070" to=":n090_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n110_c0" to=":n110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n110_w0" to=":n110_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n110_w0" to="f090" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f110" to=":n110_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n110_w1" to="r110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r090" to=":n110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n130_c0" to=":n130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n130_w0" to=":n130_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n130_w0" to="f110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f130" to=":n130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n130_w1" to="r130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r110" to=":n130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n150_c0" to=":n150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n150_w0" to=":n150_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n150_w0" to="f130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f150" to=":n150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n150_w1" to="r150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r130" to=":n150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n170_c0" to=":n170_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n170_w0" to=":n170_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n170_w0" to="f150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f170" to=":n170_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n170_w1" to="r170" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r150" to=":n170_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n190_c0" to=":n190_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n190_w0" to=":n190_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n190_w0" to="f170" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f190" to=":n190_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n190_w1" to="r190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r170" to=":n190_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n210_c0" to=":n210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n210_w0" to=":n210_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n210_w0" to="f190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f210" to=":n210_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n210_w1" to="r210" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r190" to=":n210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n230_c0" to=":n230_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n230_w0" to=":n230_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n230_w0" to="f210" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f230" to=":n230_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n230_w1" to="r230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r210" to=":n230_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n250_w0" to="f230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r230" to=":n250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
