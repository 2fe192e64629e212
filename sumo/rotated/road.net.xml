<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T07:50:12.777086+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="road.nod.xml"/>
        <edge-files value="road.edg.xml"/>
        <connection-files value="road.con.xml"/>
    </input>

    <output>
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

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,216.51,125.00" origBoundary="0.00,0.00,216.51,125.00" projParameter="!"/>

    <edge id=":n000_w0" function="walkingarea">
        <lane id=":n000_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="2.00" shape="0.80,-1.39 1.80,-3.12 -1.80,3.12 -0.80,1.39"/>
    </edge>
    <edge id=":n030_0" function="internal">
        <lane id=":n030_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="25.11,14.50 26.85,15.50"/>
    </edge>
    <edge id=":n030_c0" function="crossing" crossingEdges="r000">
        <lane id=":n030_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="25.18,16.39 26.78,13.61" outlineShape="24.31,15.89 25.91,13.11 27.65,14.11 26.05,16.89 24.26,15.97 23.31,17.62 25.05,18.62 26.05,16.89"/>
    </edge>
    <edge id=":n030_w0" function="walkingarea">
        <lane id=":n030_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="26.05,16.89 24.31,15.89 23.31,17.62 25.05,18.62 26.05,16.89"/>
    </edge>
    <edge id=":n030_w1" function="walkingarea">
        <lane id=":n030_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="27.65,14.11 28.65,12.38 26.91,11.38 25.91,13.11 27.65,14.11"/>
    </edge>
    <edge id=":n050_0" function="internal">
        <lane id=":n050_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="42.43,24.50 44.17,25.50"/>
    </edge>
    <edge id=":n050_c0" function="crossing" crossingEdges="r030">
        <lane id=":n050_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="42.50,26.39 44.10,23.61" outlineShape="41.63,25.89 43.23,23.11 43.28,23.03 43.23,23.11 44.97,24.11 43.37,26.89 41.63,25.89 41.58,25.97"/>
    </edge>
    <edge id=":n050_w0" function="walkingarea">
        <lane id=":n050_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="43.37,26.89 41.63,25.89 40.63,27.62 42.37,28.62 43.37,26.89"/>
    </edge>
    <edge id=":n050_w1" function="walkingarea">
        <lane id=":n050_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="44.97,24.11 45.97,22.38 44.23,21.38 43.23,23.11 44.97,24.11"/>
    </edge>
    <edge id=":n070_0" function="internal">
        <lane id=":n070_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="59.75,34.50 61.49,35.50"/>
    </edge>
    <edge id=":n070_c0" function="crossing" crossingEdges="r050">
        <lane id=":n070_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="59.82,36.39 61.42,33.61" outlineShape="58.95,35.89 60.55,33.11 62.29,34.11 60.69,36.89 58.95,35.89 58.90,35.97"/>
    </edge>
    <edge id=":n070_w0" function="walkingarea">
        <lane id=":n070_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="60.69,36.89 58.95,35.89 57.95,37.62 59.69,38.62 60.69,36.89"/>
    </edge>
    <edge id=":n070_w1" function="walkingarea">
        <lane id=":n070_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="62.29,34.11 63.29,32.38 61.55,31.38 60.55,33.11 62.29,34.11"/>
    </edge>
    <edge id=":n090_0" function="internal">
        <lane id=":n090_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="76.21,44.00 79.67,46.00"/>
    </edge>
    <edge id=":n090_c0" function="crossing" crossingEdges="r070">
        <lane id=":n090_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="77.14,46.39 78.74,43.61" outlineShape="75.41,45.39 77.01,42.61 81.47,42.88 78.01,40.88 77.06,42.53 80.47,44.61 78.87,47.39 75.36,45.47 74.41,47.12 77.87,49.12"/>
    </edge>
    <edge id=":n090_w0" function="walkingarea">
        <lane id=":n090_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="78.87,47.39 75.41,45.39 74.41,47.12 77.87,49.12 78.87,47.39"/>
    </edge>
    <edge id=":n090_w1" function="walkingarea">
        <lane id=":n090_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="80.47,44.61 81.47,42.88 78.01,40.88 77.01,42.61 80.47,44.61"/>
    </edge>
    <edge id=":n110_0" function="internal">
        <lane id=":n110_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="94.39,54.50 96.13,55.50"/>
    </edge>
    <edge id=":n110_c0" function="crossing" crossingEdges="r090">
        <lane id=":n110_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="94.46,56.39 96.06,53.61" outlineShape="93.59,55.89 95.19,53.11 97.43,53.25 97.93,52.38 96.19,51.38 95.24,53.03 96.93,54.11 95.33,56.89"/>
    </edge>
    <edge id=":n110_w0" function="walkingarea">
        <lane id=":n110_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="95.33,56.89 93.59,55.89 92.59,57.62 94.33,58.62 95.33,56.89"/>
    </edge>
    <edge id=":n110_w1" function="walkingarea">
        <lane id=":n110_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="96.93,54.11 97.93,52.38 96.19,51.38 95.19,53.11 96.93,54.11"/>
    </edge>
    <edge id=":n130_0" function="internal">
        <lane id=":n130_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="111.71,64.50 113.45,65.50"/>
    </edge>
    <edge id=":n130_c0" function="crossing" crossingEdges="r110">
        <lane id=":n130_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="111.78,66.39 113.38,63.61" outlineShape="110.86,65.97 112.51,63.11 114.64,63.43 115.25,62.38 113.51,61.38 112.51,63.11 114.25,64.11 112.65,66.89 110.91,65.89 109.91,67.62 111.65,68.62 112.15,67.75"/>
    </edge>
    <edge id=":n130_w0" function="walkingarea">
        <lane id=":n130_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="112.65,66.89 110.91,65.89 109.91,67.62 111.65,68.62 112.65,66.89"/>
    </edge>
    <edge id=":n130_w1" function="walkingarea">
        <lane id=":n130_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="114.25,64.11 115.25,62.38 113.51,61.38 112.51,63.11 114.25,64.11"/>
    </edge>
    <edge id=":n150_0" function="internal">
        <lane id=":n150_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="128.17,74.00 131.63,76.00"/>
    </edge>
    <edge id=":n150_c0" function="crossing" crossingEdges="r130">
        <lane id=":n150_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="129.10,76.39 130.70,73.61" outlineShape="127.32,75.47 129.02,72.53 133.43,72.88 129.97,70.88 128.97,72.61 132.43,74.61 130.83,77.39 127.37,75.39 126.37,77.12 129.83,79.12 130.83,77.39"/>
    </edge>
    <edge id=":n150_w0" function="walkingarea">
        <lane id=":n150_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="130.83,77.39 127.37,75.39 126.37,77.12 129.83,79.12 130.83,77.39"/>
    </edge>
    <edge id=":n150_w1" function="walkingarea">
        <lane id=":n150_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="132.43,74.61 133.43,72.88 129.97,70.88 128.97,72.61 132.43,74.61"/>
    </edge>
    <edge id=":n170_0" function="internal">
        <lane id=":n170_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="146.35,84.50 148.09,85.50"/>
    </edge>
    <edge id=":n170_c0" function="crossing" crossingEdges="r150">
        <lane id=":n170_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="146.42,86.39 148.02,83.61" outlineShape="145.50,85.97 147.20,83.03 148.89,84.11 147.29,86.89"/>
    </edge>
    <edge id=":n170_w0" function="walkingarea">
        <lane id=":n170_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="147.29,86.89 145.55,85.89 144.55,87.62 146.29,88.62 147.29,86.89"/>
    </edge>
    <edge id=":n170_w1" function="walkingarea">
        <lane id=":n170_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="148.89,84.11 149.89,82.38 148.15,81.38 147.15,83.11 148.89,84.11"/>
    </edge>
    <edge id=":n190_0" function="internal">
        <lane id=":n190_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="163.67,94.50 165.41,95.50"/>
    </edge>
    <edge id=":n190_c0" function="crossing" crossingEdges="r170">
        <lane id=":n190_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="163.74,96.39 165.34,93.61" outlineShape="162.87,95.89 164.47,93.11 166.21,94.11 164.61,96.89"/>
    </edge>
    <edge id=":n190_w0" function="walkingarea">
        <lane id=":n190_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="164.61,96.89 162.87,95.89 161.87,97.62 163.61,98.62 164.61,96.89"/>
    </edge>
    <edge id=":n190_w1" function="walkingarea">
        <lane id=":n190_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="166.21,94.11 167.21,92.38 165.47,91.38 164.47,93.11 166.21,94.11"/>
    </edge>
    <edge id=":n210_0" function="internal">
        <lane id=":n210_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="181.00,104.50 182.74,105.50"/>
    </edge>
    <edge id=":n210_c0" function="crossing" crossingEdges="r190">
        <lane id=":n210_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="181.07,106.39 182.67,103.61" outlineShape="180.20,105.89 181.80,103.11 181.85,103.03 183.54,104.11 181.94,106.89"/>
    </edge>
    <edge id=":n210_w0" function="walkingarea">
        <lane id=":n210_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="181.94,106.89 180.20,105.89 179.20,107.62 180.94,108.62 181.94,106.89"/>
    </edge>
    <edge id=":n210_w1" function="walkingarea">
        <lane id=":n210_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="183.54,104.11 184.54,102.38 182.80,101.38 181.80,103.11 183.54,104.11"/>
    </edge>
    <edge id=":n230_0" function="internal">
        <lane id=":n230_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="198.32,114.50 200.06,115.50"/>
    </edge>
    <edge id=":n230_c0" function="crossing" crossingEdges="r210">
        <lane id=":n230_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="198.39,116.39 199.99,113.61" outlineShape="197.47,115.97 199.17,113.03 200.86,114.11 199.26,116.89"/>
    </edge>
    <edge id=":n230_w0" function="walkingarea">
        <lane id=":n230_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="199.26,116.89 197.52,115.89 196.52,117.62 198.26,118.62 199.26,116.89"/>
    </edge>
    <edge id=":n230_w1" function="walkingarea">
        <lane id=":n230_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="200.86,114.11 201.86,112.38 200.12,111.38 199.12,113.11 200.86,114.11"/>
    </edge>
    <edge id=":n250_w0" function="walkingarea">
        <lane id=":n250_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="2.00" shape="215.71,126.39 214.71,128.12 218.31,121.88 217.31,123.61"/>
    </edge>

    <edge id="f000" from="n030" to="n000" priority="1" spreadType="roadCenter">
        <lane id="f000_0" index="0" allow="pedestrian" speed="2.78" length="29.00" width="2.00" shape="23.81,16.75 -1.30,2.25"/>
    </edge>
    <edge id="f030" from="n050" to="n030" priority="1" spreadType="roadCenter">
        <lane id="f030_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="41.13,26.75 25.55,17.75"/>
    </edge>
    <edge id="f050" from="n070" to="n050" priority="1" spreadType="roadCenter">
        <lane id="f050_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="58.45,36.75 42.87,27.75"/>
    </edge>
    <edge id="f070" from="n090" to="n070" priority="1" spreadType="roadCenter">
        <lane id="f070_0" index="0" allow="pedestrian" speed="2.78" length="17.00" width="2.00" shape="74.91,46.25 60.19,37.75"/>
    </edge>
    <edge id="f090" from="n110" to="n090" priority="1" spreadType="roadCenter">
        <lane id="f090_0" index="0" allow="pedestrian" speed="2.78" length="17.00" width="2.00" shape="93.09,56.75 78.37,48.25"/>
    </edge>
    <edge id="f110" from="n130" to="n110" priority="1" spreadType="roadCenter">
        <lane id="f110_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="110.41,66.75 94.83,57.75"/>
    </edge>
    <edge id="f130" from="n150" to="n130" priority="1" spreadType="roadCenter">
        <lane id="f130_0" index="0" allow="pedestrian" speed="2.78" length="17.00" width="2.00" shape="126.87,76.25 112.15,67.75"/>
    </edge>
    <edge id="f150" from="n170" to="n150" priority="1" spreadType="roadCenter">
        <lane id="f150_0" index="0" allow="pedestrian" speed="2.78" length="17.00" width="2.00" shape="145.05,86.75 130.33,78.25"/>
    </edge>
    <edge id="f170" from="n190" to="n170" priority="1" spreadType="roadCenter">
        <lane id="f170_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="162.37,96.75 146.79,87.75"/>
    </edge>
    <edge id="f190" from="n210" to="n190" priority="1" spreadType="roadCenter">
        <lane id="f190_0" index="0" allow="pedestrian" speed="2.78" length="18.01" width="2.00" shape="179.70,106.75 164.11,97.75"/>
    </edge>
    <edge id="f210" from="n230" to="n210" priority="1" spreadType="roadCenter">
        <lane id="f210_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="197.02,116.75 181.44,107.75"/>
    </edge>
    <edge id="f230" from="n250" to="n230" priority="1" spreadType="roadCenter">
        <lane id="f230_0" index="0" allow="pedestrian" speed="2.78" length="19.00" width="2.00" shape="215.21,127.25 198.76,117.75"/>
    </edge>
    <edge id="r000" from="n000" to="n030" priority="2" spreadType="roadCenter">
        <lane id="r000_0" index="0" allow="pedestrian" speed="13.89" length="29.00" width="2.00" shape="1.30,-2.25 26.41,12.25"/>
        <lane id="r000_1" index="1" disallow="pedestrian" speed="13.89" length="29.00" width="3.20" shape="0.00,0.00 25.11,14.50"/>
    </edge>
    <edge id="r030" from="n030" to="n050" priority="2" spreadType="roadCenter">
        <lane id="r030_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="28.15,13.25 43.73,22.25"/>
        <lane id="r030_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="26.85,15.50 42.43,24.50"/>
    </edge>
    <edge id="r050" from="n050" to="n070" priority="2" spreadType="roadCenter">
        <lane id="r050_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="45.47,23.25 61.05,32.25"/>
        <lane id="r050_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="44.17,25.50 59.75,34.50"/>
    </edge>
    <edge id="r070" from="n070" to="n090" priority="2" spreadType="roadCenter">
        <lane id="r070_0" index="0" allow="pedestrian" speed="13.89" length="17.00" width="2.00" shape="62.79,33.25 77.51,41.75"/>
        <lane id="r070_1" index="1" disallow="pedestrian" speed="13.89" length="17.00" width="3.20" shape="61.49,35.50 76.21,44.00"/>
    </edge>
    <edge id="r090" from="n090" to="n110" priority="2" spreadType="roadCenter">
        <lane id="r090_0" index="0" allow="pedestrian" speed="13.89" length="17.00" width="2.00" shape="80.97,43.75 95.69,52.25"/>
        <lane id="r090_1" index="1" disallow="pedestrian" speed="13.89" length="17.00" width="3.20" shape="79.67,46.00 94.39,54.50"/>
    </edge>
    <edge id="r110" from="n110" to="n130" priority="2" spreadType="roadCenter">
        <lane id="r110_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="97.43,53.25 113.01,62.25"/>
        <lane id="r110_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="96.13,55.50 111.71,64.50"/>
    </edge>
    <edge id="r130" from="n130" to="n150" priority="2" spreadType="roadCenter">
        <lane id="r130_0" index="0" allow="pedestrian" speed="13.89" length="17.00" width="2.00" shape="114.75,63.25 129.47,71.75"/>
        <lane id="r130_1" index="1" disallow="pedestrian" speed="13.89" length="17.00" width="3.20" shape="113.45,65.50 128.17,74.00"/>
    </edge>
    <edge id="r150" from="n150" to="n170" priority="2" spreadType="roadCenter">
        <lane id="r150_0" index="0" allow="pedestrian" speed="13.89" length="17.00" width="2.00" shape="132.93,73.75 147.65,82.25"/>
        <lane id="r150_1" index="1" disallow="pedestrian" speed="13.89" length="17.00" width="3.20" shape="131.63,76.00 146.35,84.50"/>
    </edge>
    <edge id="r170" from="n170" to="n190" priority="2" spreadType="roadCenter">
        <lane id="r170_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="149.39,83.25 164.97,92.25"/>
        <lane id="r170_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="148.09,85.50 163.67,94.50"/>
    </edge>
    <edge id="r190" from="n190" to="n210" priority="2" spreadType="roadCenter">
        <lane id="r190_0" index="0" allow="pedestrian" speed="13.89" length="18.01" width="2.00" shape="166.71,93.25 182.30,102.25"/>
        <lane id="r190_1" index="1" disallow="pedestrian" speed="13.89" length="18.01" width="3.20" shape="165.41,95.50 181.00,104.50"/>
    </edge>
    <edge id="r210" from="n210" to="n230" priority="2" spreadType="roadCenter">
        <lane id="r210_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="184.04,103.25 199.62,112.25"/>
        <lane id="r210_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="182.74,105.50 198.32,114.50"/>
    </edge>
    <edge id="r230" from="n230" to="n250" priority="2" spreadType="roadCenter">
        <lane id="r230_0" index="0" allow="pedestrian" speed="13.89" length="19.00" width="2.00" shape="201.36,113.25 217.81,122.75"/>
        <lane id="r230_1" index="1" disallow="pedestrian" speed="13.89" length="19.00" width="3.20" shape="200.06,115.50 216.51,125.00"/>
    </edge>

    <junction id="n000" type="dead_end" x="0.00" y="0.00" incLanes="f000_0" intLanes="" shape="-0.80,1.39 -1.80,3.12 -0.80,1.39"/>
    <junction id="n030" type="priority" x="25.98" y="15.00" incLanes="f030_0 r000_0 r000_1 :n030_w0_0" intLanes=":n030_0_0 :n030_c0_0" shape="25.05,18.62 28.65,12.38 26.91,11.38 23.31,17.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n050" type="priority" x="43.30" y="25.00" incLanes="f050_0 r030_0 r030_1 :n050_w0_0" intLanes=":n050_0_0 :n050_c0_0" shape="42.37,28.62 45.97,22.38 44.23,21.38 40.63,27.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n070" type="priority" x="60.62" y="35.00" incLanes="f070_0 r050_0 r050_1 :n070_w0_0" intLanes=":n070_0_0 :n070_c0_0" shape="59.69,38.62 63.29,32.38 61.55,31.38 57.95,37.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n090" type="priority" x="77.94" y="45.00" incLanes="f090_0 r070_0 r070_1 :n090_w0_0" intLanes=":n090_0_0 :n090_c0_0" shape="77.87,49.12 81.47,42.88 78.01,40.88 74.41,47.12">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n110" type="priority" x="95.26" y="55.00" incLanes="f110_0 r090_0 r090_1 :n110_w0_0" intLanes=":n110_0_0 :n110_c0_0" shape="94.33,58.62 97.93,52.38 96.19,51.38 92.59,57.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n130" type="priority" x="112.58" y="65.00" incLanes="f130_0 r110_0 r110_1 :n130_w0_0" intLanes=":n130_0_0 :n130_c0_0" shape="111.65,68.62 115.25,62.38 113.51,61.38 109.91,67.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n150" type="priority" x="129.90" y="75.00" incLanes="f150_0 r130_0 r130_1 :n150_w0_0" intLanes=":n150_0_0 :n150_c0_0" shape="129.83,79.12 133.43,72.88 129.97,70.88 126.37,77.12">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n170" type="priority" x="147.22" y="85.00" incLanes="f170_0 r150_0 r150_1 :n170_w0_0" intLanes=":n170_0_0 :n170_c0_0" shape="146.29,88.62 149.89,82.38 148.15,81.38 144.55,87.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n190" type="priority" x="164.54" y="95.00" incLanes="f190_0 r170_0 r170_1 :n190_w0_0" intLanes=":n190_0_0 :n190_c0_0" shape="163.61,98.62 167.21,92.38 165.47,91.38 161.87,97.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n210" type="priority" x="181.87" y="105.00" incLanes="f210_0 r190_0 r190_1 :n210_w0_0" intLanes=":n210_0_0 :n210_c0_0" shape="180.94,108.62 184.54,102.38 182.80,101.38 179.20,107.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n230" type="priority" x="199.19" y="115.00" incLanes="f230_0 r210_0 r210_1 :n230_w0_0" intLanes=":n230_0_0 :n230_c0_0" shape="198.26,118.62 201.86,112.38 200.12,111.38 196.52,117.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n250" type="dead_end" x="216.51" y="125.00" incLanes="r230_0 r230_1" intLanes="" shape="215.71,126.39 218.31,121.88 215.71,126.39"/>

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
